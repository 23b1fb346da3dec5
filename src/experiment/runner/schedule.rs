//! The runner's schedule: the jobs of the worker pool (a chain of
//! neighbour starts, or a family of box heights), their estimated compute
//! at the prior, the order the workers take them in (longest first), and
//! the runs to do that the progress account counts. [`super::run`] hands the
//! ordered jobs to [`in_order`]; `examples/eta.rs` replays [`schedule`].

use std::collections::BTreeSet;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use super::points::Job;
use crate::experiment::canon::Hash;
use crate::experiment::cache::Store;
use crate::experiment::keys::PlanKeys;
use crate::experiment::plan::Plan;
use crate::experiment::stages::{DemInput, Versions};
use crate::experiment::{keys, lid, status};

/// The jobs of the worker pool, in plan order. One job per point: runs
/// differ in cost by 10× (a jammed bed against a gas), and rayon does not
/// split a chunk once a thread is working on it. The lone points of a family
/// of box heights (`families`, from [`lid::families`]) run as one
/// job, the tallest first; the rest as their chains.
pub(crate) fn jobs_of<'a>(plan: &'a Plan, families: &'a [Vec<usize>]) -> Vec<Job<'a>> {
    let mut in_family: Vec<Option<usize>> = vec![None; plan.points.len()];
    for (f, m) in families.iter().enumerate() {
        for &i in m {
            in_family[i] = Some(f);
        }
    }
    // a family's job where its first point's chain was (chains are in index order)
    let mut jobs: Vec<Job> = Vec::with_capacity(plan.chains.len());
    for c in &plan.chains {
        match in_family[c[0]] {
            Some(f) if families[f].iter().min() == Some(&c[0]) => jobs.push(Job::Family(&families[f])),
            Some(_) => {}
            None => jobs.push(Job::Chain(c)),
        }
    }
    jobs
}

/// Orders `jobs` by their estimated compute, largest first (a stable sort:
/// ties keep the plan's order). The workers take them in that order
/// (`in_order`), so the long runs start early and none starts last to
/// leave a core idle at the end (an incremental rerun of a few 24 s runs
/// among short ones, say). A
/// job's estimate: the steps of its points' missing DEM runs times their
/// prior cost per step ([`status::prior_s_per_step`]), a run shared
/// with a job before it in the plan counted there only (the later job finds
/// it computed, or waits on its key's lock). Outputs do not depend on the
/// order: each run is a pure function of its key, and the report and the
/// published tables are assembled by point.
pub(super) fn longest_first(jobs: &mut [Job], plan: &Plan, store: &Store, keys: &PlanKeys, v: &Versions) {
    let costs = job_costs(jobs, plan, store, keys, v, &|i| status::prior_s_per_step(&plan.points[i].scene.params));
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
    let sorted: Vec<Job> = order.iter().map(|&k| jobs[k]).collect();
    jobs.copy_from_slice(&sorted);
}

/// The jobs of the worker pool in the order the runner starts them
/// (`longest_first`), each as its points in the order it runs them: for
/// tools that replay a run (`examples/eta.rs`).
pub fn schedule(plan: &Plan, store: &Store, v: &Versions) -> Vec<Vec<usize>> {
    let keys = keys::plan_keys(plan, store, v);
    let families = lid::families(plan, v);
    let mut jobs = jobs_of(plan, &families);
    longest_first(&mut jobs, plan, store, &keys, v);
    jobs.iter()
        .map(|j| match j {
            Job::Chain(m) | Job::Family(m) => m.to_vec(),
        })
        .collect()
}

/// Each job's estimated compute, s, at `per_step(point)` seconds per step
/// (the prior in [`longest_first`]; calibrated in the status).
pub(crate) fn job_costs(jobs: &[Job], plan: &Plan, store: &Store, keys: &PlanKeys, v: &Versions, per_step: &dyn Fn(usize) -> f64) -> Vec<f64> {
    let mut claimed: BTreeSet<Hash> = BTreeSet::new();
    let mut cost = |members: &[usize]| -> f64 {
        let mut c = 0.0;
        for &i in members {
            let p = &plan.points[i];
            if p.rigid.is_some() {
                continue;
            }
            let todo = match keys.run_id(plan, v, i) {
                Some(k) => !store.has("dem", &k) && claimed.insert(k),
                None => true,
            };
            if todo {
                c += DemInput::of(&p.scene).steps() as f64 * per_step(i);
            }
        }
        c
    };
    jobs.iter()
        .map(|j| match j {
            Job::Chain(m) | Job::Family(m) => cost(m),
        })
        .collect()
}

/// The runs to do of `plan`, as point indices: each shared run once, and
/// none that [`lid::outlook`] knows will be stored from a taller
/// box's cached run (as `pdlab status` counts them).
pub(super) fn to_run(plan: &Plan, store: &Store, keys: &PlanKeys, v: &Versions, families: &[Vec<usize>]) -> BTreeSet<usize> {
    let copied = lid::outlook(plan, families, store, &keys.dem);
    let mut runs = BTreeSet::new();
    (0..plan.points.len())
        .filter(|&i| plan.points[i].rigid.is_none() && keys.dem[i].as_ref().map_or(true, |k| !store.has("dem", k)) && copied.get(&i) != Some(&true))
        .filter(|&i| keys.run_id(plan, v, i).map_or(true, |k| runs.insert(k)))
        .collect()
}

/// Runs `work` on every job with `workers` workers of the current pool,
/// each taking the next job in order as it becomes free, so the jobs start
/// in the order given (a `par_iter` would have rayon split the list in
/// halves, the second worker starting from its middle). A job's own
/// parallel work (a family's lower boxes) goes to whichever worker is idle.
/// The results come back in job order.
pub(super) fn in_order<J: Sync, R: Send>(jobs: &[J], workers: usize, work: impl Fn(&J) -> R + Sync) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<(usize, R)>> = Mutex::new(Vec::with_capacity(jobs.len()));
    rayon::scope(|s| {
        for _ in 0..workers.clamp(1, jobs.len().max(1)) {
            s.spawn(|_| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(j) = jobs.get(k) else { break };
                let r = work(j);
                out.lock().unwrap_or_else(|e| e.into_inner()).push((k, r));
            });
        }
    });
    let mut out = out.into_inner().unwrap_or_else(|e| e.into_inner());
    out.sort_by_key(|r| r.0);
    out.into_iter().map(|r| r.1).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rayon::prelude::*;

    #[test]
    fn the_workers_run_every_job_once_and_return_the_results_in_job_order() {
        // (that they take the jobs in order is by construction: one shared
        // counter hands out the indices; a test of the start order would
        // race with the OS's scheduling of the threads)
        let jobs: Vec<u64> = (0..40).collect();
        for workers in [1, 2, 3, 64] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(workers.min(4)).build().unwrap();
            let ran = Mutex::new(Vec::new());
            // each job does parallel work of its own, as a family does
            let out = pool.install(|| {
                in_order(&jobs, workers, |&j| {
                    ran.lock().unwrap().push(j);
                    (0..1000u64).into_par_iter().map(|x| x * j).sum::<u64>()
                })
            });
            assert_eq!(out, jobs.iter().map(|j| j * 499_500).collect::<Vec<_>>(), "{workers} workers");
            let mut ran = ran.into_inner().unwrap();
            ran.sort();
            assert_eq!(ran, jobs, "{workers} workers");
        }
        assert!(in_order(&[] as &[u64], 2, |&j| j).is_empty());
    }

    #[test]
    fn jobs_run_longest_first_and_a_shared_run_counts_once() {
        // the tiny experiment with a second run length: the 1.25 s runs cost
        // 2.5 times the 0.5 s runs at the same point
        let text = include_str!("../../../tests/fixtures/tiny.yaml").replace("  drive.f: [6.0, 10.0, 14.0, 18.0]", "  drive.f: [6.0, 10.0, 14.0, 18.0]\n  time.duration: [0.5, 1.25]");
        let plan = crate::experiment::plan::from_text(&text, "tiny.yaml").unwrap();
        let store = Store::new(std::env::temp_dir().join(format!("pdlab-longest-first-{}", std::process::id())));
        let v = Versions::default();
        let keys = keys::plan_keys(&plan, &store, &v);
        let mut jobs: Vec<Job> = plan.chains.iter().map(|c| Job::Chain(c)).collect();
        assert_eq!(jobs.len(), 16);
        let duration = |j: &Job| match j {
            Job::Chain(m) | Job::Family(m) => plan.points[m[0]].scene.run.duration,
        };
        let prior = |i: usize| status::prior_s_per_step(&plan.points[i].scene.params);
        let costs = job_costs(&jobs, &plan, &store, &keys, &v, &prior);
        assert!(costs.iter().all(|&c| c > 0.0), "{costs:?}");
        // a run twice in the list (settings that differ only in their
        // analysis share it) is counted where it comes first
        jobs.push(jobs[0]);
        assert_eq!(job_costs(&jobs, &plan, &store, &keys, &v, &prior)[16], 0.0);
        jobs.pop();
        longest_first(&mut jobs, &plan, &store, &keys, &v);
        let sorted = job_costs(&jobs, &plan, &store, &keys, &v, &prior);
        assert!(sorted.windows(2).all(|w| w[0] >= w[1]), "{sorted:?}");
        // each 1.25 s run costs 2.5 times the 0.5 s run of its (lz, f), and
        // comes before it
        let at = |j: &Job| match j {
            Job::Chain(m) | Job::Family(m) => (plan.points[m[0]].scene.params.geom.lz, plan.points[m[0]].f),
        };
        for a in 0..jobs.len() {
            if duration(&jobs[a]) != 1.25 {
                continue;
            }
            let b = (0..jobs.len()).find(|&b| duration(&jobs[b]) == 0.5 && at(&jobs[b]) == at(&jobs[a])).expect("its 0.5 s run");
            assert!(a < b && (sorted[a] / sorted[b] - 2.5).abs() < 1e-3, "{:?}: {} and {}", at(&jobs[a]), sorted[a], sorted[b]);
        }
    }
}
