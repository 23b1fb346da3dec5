//! Executes a [`Plan`]: for every stage, the entries whose keys are not in
//! the [`Store`] are computed (rayon over independent entries, `jobs`
//! threads) and stored as soon as each finishes, so a kill or Ctrl-C loses
//! at most the runs in flight. Cached entries are reused; a corrupted one is
//! reported and recomputed (`points` does each job's points). The results
//! go to [`super::publish`].

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use super::cache::{CacheError, Lookup, Store};
use super::canon::Hash;
use super::keys::{fit_input, fittable, NUMERATORS};
use super::plan::Plan;
use super::publish::{publish, Published};
use super::stages::{self, key, DemInput, DepositInput, Output, StageError, Versions};
use crate::analysis::{FitResult, Numerator, SteadyPoint};
use crate::dem::deposit::Bed;

mod fit_warnings;
mod points;
pub mod progress;
pub use progress::{Progress, Silent, Tracker};
pub(crate) use points::Job;
use points::{chain, family, PointResult};

/// A point's part in the [`Tracker`] while it is worked on: its run's
/// start, steps and end go to the account, and each change to the
/// [`Progress`]. Dropped (the point done, copied, found cached, cancelled or
/// failed), the point leaves the account.
pub(super) struct Ticket<'b, 'a> {
    cx: &'b Ctx<'a>,
    i: usize,
    /// The steps its run ran, once it has ended well.
    ran: Option<u64>,
}

impl Ticket<'_, '_> {
    /// Its run starts.
    pub(super) fn start(&self) {
        self.cx.track(|t, now| t.started(self.i, now));
    }

    /// Its run has done `steps` steps.
    pub(super) fn steps(&self, steps: u64) {
        self.cx.track(|t, _| t.stepped(self.i, steps));
    }

    /// Its run ended well, having run `steps` steps.
    pub(super) fn ran(&mut self, steps: u64) {
        self.ran = Some(steps);
    }
}

impl Drop for Ticket<'_, '_> {
    fn drop(&mut self) {
        let ran = self.ran;
        self.cx.track(|t, now| t.ended(self.i, now, ran));
    }
}

pub struct RunOptions {
    /// Worker threads (each DEM run is single-threaded).
    pub jobs: usize,
    pub versions: Versions,
    /// Set it (Ctrl-C) to stop: runs in flight stop at their next 1% mark,
    /// finished entries are kept, nothing is published.
    pub cancel: Arc<AtomicBool>,
    pub progress: Arc<dyn Progress>,
    /// Where `<name>/` is published (default `results`).
    pub results: std::path::PathBuf,
    /// Where the figures go, `<figures>/<name>/`; `None`: draw none.
    pub figures: Option<std::path::PathBuf>,
}

/// A stage entry that was computed.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Executed {
    pub stage: String,
    pub label: String,
    pub key: Hash,
}

#[derive(Debug, Default)]
pub struct Report {
    /// Computed entries, sorted.
    pub executed: Vec<Executed>,
    /// Reused entries per stage.
    pub reused: BTreeMap<String, usize>,
    /// Corrupted entries found (and recomputed).
    pub corrupt: Vec<String>,
    pub cancelled: bool,
    pub warnings: Vec<String>,
    pub published: Option<Published>,
    /// The figures were drawn (false: up to date, or not asked for).
    pub drew_figures: bool,
    /// DEM entries stored from a taller box's run, the bed never having come
    /// within reach of their lid ([`super::lid`]); also in `executed`.
    pub lid_free: usize,
}

impl Report {
    /// How many entries of `stage` were computed.
    pub fn ran(&self, stage: &str) -> usize {
        self.executed.iter().filter(|e| e.stage == stage).count()
    }
}

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Stage(#[from] StageError),
    #[error(transparent)]
    Cache(#[from] CacheError),
    #[error("{n} points failed; the first: {first}")]
    Several { n: usize, first: Box<StageError> },
    #[error("cannot read the cached {stage} entry {key}: {error}")]
    Entry { stage: String, key: String, error: polars::error::PolarsError },
    #[error("the cached dem entry {key} has no end state for the next run of its chain; run `pdlab verify`, or remove results/cache/dem/{key}.* and rerun")]
    NoEndState { key: String },
    #[error("cannot publish the results: {0}")]
    Publish(String),
    #[error(transparent)]
    Figure(#[from] crate::figures::FigureError),
    #[error("cannot start {jobs} worker threads: {error}")]
    Pool { jobs: usize, error: rayon::ThreadPoolBuildError },
}

struct Ctx<'a> {
    store: &'a Store,
    opts: &'a RunOptions,
    log: Mutex<Report>,
    /// One lock per DEM key in flight: two points with the same run (settings
    /// that differ only in their analysis) compute it once.
    locks: Mutex<BTreeMap<Hash, Arc<Mutex<()>>>>,
    /// The progress account, and when the runner began.
    tracker: Mutex<Option<Tracker<'a>>>,
    began: std::time::Instant,
}

enum Got {
    Data(Hash, Vec<Vec<u8>>),
    Missing,
}

impl<'a> Ctx<'a> {
    fn get(&self, stage: &str, key: &str) -> Got {
        match self.store.load(stage, key) {
            Ok(e) => Got::Data(e.meta.content_hash, e.files),
            Err(Lookup::Missing) => Got::Missing,
            Err(Lookup::Corrupt(why)) => {
                self.log.lock().unwrap().corrupt.push(format!("{stage}/{key}: {why}"));
                self.store.remove(stage, key);
                Got::Missing
            }
        }
    }

    fn reused(&self, stage: &str) {
        *self.log.lock().unwrap().reused.entry(stage.into()).or_default() += 1;
    }

    fn put(&self, stage: &str, key: &str, label: &str, input: &impl serde::Serialize, out: Output, wall: f64) -> Result<(Hash, Vec<Vec<u8>>), RunError> {
        let version = self.opts.versions.chain(stage).last().expect("a stage").1;
        let meta = self.store.store(stage, key, version, super::canon::value(input), &out.files, wall, out.work, out.extent)?;
        self.log.lock().unwrap().executed.push(Executed { stage: stage.into(), label: label.into(), key: key.into() });
        Ok((meta.content_hash, out.files.into_iter().map(|(_, b)| b).collect()))
    }

    fn key_lock(&self, key: &str) -> Arc<Mutex<()>> {
        self.locks.lock().unwrap().entry(key.into()).or_default().clone()
    }

    /// Point `i`'s [`Ticket`].
    fn ticket(&self, i: usize) -> Ticket<'_, 'a> {
        Ticket { cx: self, i, ran: None }
    }

    /// Applies `f` to the progress account at the time since the runner
    /// began, and reports the account.
    fn track(&self, f: impl FnOnce(&mut Tracker, f64)) {
        let mut g = self.tracker.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(t) = g.as_mut() {
            let now = self.began.elapsed().as_secs_f64();
            f(t, now);
            self.opts.progress.update(t.done_s(now), t.left_s(now), t.open());
        }
    }

    fn cancelled(&self) -> bool {
        self.opts.cancel.load(Ordering::Relaxed)
    }
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = std::time::Instant::now();
    let r = f();
    (r, t.elapsed().as_secs_f64())
}

/// Deposits: one per distinct input.
fn deposits(cx: &Ctx, plan: &Plan) -> Result<BTreeMap<Hash, (Hash, Bed)>, RunError> {
    let v = &cx.opts.versions;
    let mut unique: BTreeMap<Hash, (DepositInput, String, f64, crate::dem::params::Guards)> = BTreeMap::new();
    for p in plan.points.iter().filter(|p| p.rigid.is_none()) {
        let input = DepositInput::of(&p.scene);
        let k = key(v, "deposit", &input, &[]);
        unique.entry(k).or_insert((input, p.label.clone(), p.scene.params.radius, p.scene.params.guards));
    }
    let done: Vec<Result<(Hash, (Hash, Bed)), RunError>> = unique
        .par_iter()
        .map(|(k, (input, label, radius, guards))| {
            let (hash, files) = match cx.get("deposit", k) {
                Got::Data(h, f) => {
                    cx.reused("deposit");
                    (h, f)
                }
                Got::Missing => {
                    let (out, wall) = timed(|| stages::run_deposit(input, *guards, label));
                    cx.put("deposit", k, label, input, out?, wall)?
                }
            };
            let bed = stages::read_bed(&files, *radius).map_err(|e| RunError::Entry { stage: "deposit".into(), key: k.clone(), error: e })?;
            Ok((k.clone(), (hash, bed)))
        })
        .collect();
    done.into_iter().collect()
}

/// The fitted curves: (curve, numerator) → result.
pub type Fits = BTreeMap<(usize, &'static str), FitResult>;

fn fits(cx: &Ctx, plan: &Plan, steady: &[(Hash, SteadyPoint)]) -> Result<Fits, RunError> {
    let v = &cx.opts.versions;
    let jobs: Vec<(usize, Numerator)> =
        (0..plan.curves.len()).filter(|&c| fittable(plan, c)).flat_map(|c| NUMERATORS.iter().map(move |&n| (c, n))).collect();
    let done: Vec<Result<((usize, &'static str), FitResult), RunError>> = jobs
        .par_iter()
        .with_max_len(1)
        .map(|&(ci, numerator)| {
            let curve = &plan.curves[ci];
            let input = fit_input(plan, ci, numerator).expect("fittable");
            let hashes: Vec<&str> = curve.points.iter().map(|&i| steady[i].0.as_str()).collect();
            let k = key(v, "fit", &input, &hashes);
            let label = format!("{} ({})", curve.label, numerator.name());
            let files = match cx.get("fit", &k) {
                Got::Data(_, f) => {
                    cx.reused("fit");
                    f
                }
                Got::Missing => {
                    let pts: Vec<SteadyPoint> = curve.points.iter().map(|&i| steady[i].1).collect();
                    let (res, wall) = timed(|| stages::run_fit(&input, &pts, &label));
                    cx.put("fit", &k, &label, &input, res?.0, wall)?.1
                }
            };
            let r = stages::read_fit(&files).map_err(|e| RunError::Entry { stage: "fit".into(), key: k, error: e })?;
            Ok(((ci, numerator.name()), r))
        })
        .collect();
    done.into_iter().collect()
}

/// The jobs of the worker pool, in plan order. One job per point: runs
/// differ in cost by 10× (a jammed bed against a gas), and rayon does not
/// split a chunk once a thread is working on it. The lone points of a family
/// of box heights (`families`, from [`super::lid::families`]) run as one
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
/// prior cost per step ([`super::status::prior_s_per_step`]), a run shared
/// with a job before it in the plan counted there only (the later job finds
/// it computed, or waits on its key's lock). Outputs do not depend on the
/// order: each run is a pure function of its key, and the report and the
/// published tables are assembled by point.
fn longest_first(jobs: &mut [Job], plan: &Plan, store: &Store, keys: &super::keys::PlanKeys, v: &Versions) {
    let costs = job_costs(jobs, plan, store, keys, v, &|i| super::status::prior_s_per_step(&plan.points[i].scene.params));
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
    let sorted: Vec<Job> = order.iter().map(|&k| jobs[k]).collect();
    jobs.copy_from_slice(&sorted);
}

/// The jobs of the worker pool in the order the runner starts them
/// (`longest_first`), each as its points in the order it runs them: for
/// tools that replay a run (`examples/eta.rs`).
pub fn schedule(plan: &Plan, store: &Store, v: &Versions) -> Vec<Vec<usize>> {
    let keys = super::keys::plan_keys(plan, store, v);
    let families = super::lid::families(plan, v);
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
pub(crate) fn job_costs(jobs: &[Job], plan: &Plan, store: &Store, keys: &super::keys::PlanKeys, v: &Versions, per_step: &dyn Fn(usize) -> f64) -> Vec<f64> {
    let mut claimed: std::collections::BTreeSet<Hash> = std::collections::BTreeSet::new();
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
/// none that [`super::lid::outlook`] knows will be stored from a taller
/// box's cached run (as `pdlab status` counts them).
fn to_run(plan: &Plan, store: &Store, keys: &super::keys::PlanKeys, v: &Versions, families: &[Vec<usize>]) -> std::collections::BTreeSet<usize> {
    let copied = super::lid::outlook(plan, families, store, &keys.dem);
    let mut runs = std::collections::BTreeSet::new();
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
fn in_order<J: Sync, R: Send>(jobs: &[J], workers: usize, work: impl Fn(&J) -> R + Sync) -> Vec<R> {
    let next = std::sync::atomic::AtomicUsize::new(0);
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

/// Runs every missing stage of `plan` and publishes the results.
pub fn run(plan: &Plan, store: &Store, opts: &RunOptions) -> Result<Report, RunError> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(opts.jobs.max(1)).build().map_err(|e| RunError::Pool { jobs: opts.jobs, error: e })?;
    pool.install(|| run_in_pool(plan, store, opts))
}

fn run_in_pool(plan: &Plan, store: &Store, opts: &RunOptions) -> Result<Report, RunError> {
    let cx = Ctx { store, opts, log: Mutex::new(Report::default()), locks: Mutex::default(), tracker: Mutex::new(None), began: std::time::Instant::now() };
    for (ci, c) in plan.curves.iter().enumerate() {
        if c.model.is_none() {
            cx.log.lock().unwrap().warnings.push(format!("{}: no base motion (shaker), so no FRF fit", c.label));
        } else if !fittable(plan, ci) {
            cx.log.lock().unwrap().warnings.push(format!("{}: {} frequencies; a fit needs at least 3, so none is made", c.label, c.points.len()));
        }
    }
    let beds = deposits(&cx, plan)?;
    // the account of the DEM runs not in the cache, for the progress
    let keys = super::keys::plan_keys(plan, store, &opts.versions);
    let families = super::lid::families(plan, &opts.versions);
    let tracker = Tracker::new(plan, super::estimate::samples(plan, store, &keys.dem), &to_run(plan, store, &keys, &opts.versions, &families));
    opts.progress.start(tracker.open(), tracker.left_s(0.0));
    *cx.tracker.lock().unwrap() = Some(tracker);
    let mut jobs = jobs_of(plan, &families);
    longest_first(&mut jobs, plan, store, &keys, &opts.versions);
    let done = in_order(&jobs, opts.jobs, |j| match j {
        Job::Chain(c) => chain(&cx, plan, c, &beds),
        Job::Family(m) => family(&cx, plan, m, &beds),
    });
    opts.progress.finish();
    let mut results: Vec<Option<Result<PointResult, RunError>>> = (0..plan.points.len()).map(|_| None).collect();
    for (i, r) in done.into_iter().flatten() {
        results[i] = Some(r);
    }
    let mut steady = Vec::with_capacity(results.len());
    let mut errors = Vec::new();
    let mut cancelled = false;
    for r in results {
        match r.expect("every point is in one chain") {
            Ok(PointResult::Done(h, p, _)) => steady.push((h, p)),
            Ok(PointResult::Cancelled) => cancelled = true,
            Ok(PointResult::Blocked) => {}
            Err(e) => errors.push(e),
        }
    }
    let mut report = cx.log.into_inner().unwrap();
    report.executed.sort();
    if !errors.is_empty() {
        let n = errors.len();
        return Err(match errors.into_iter().next().expect("one error") {
            RunError::Stage(s) if n > 1 => RunError::Several { n, first: Box::new(s) },
            e => e,
        });
    }
    if cancelled {
        report.cancelled = true;
        return Ok(report);
    }
    let cx = Ctx { store, opts, log: Mutex::new(report), locks: Mutex::default(), tracker: Mutex::new(None), began: std::time::Instant::now() };
    let fitted = fits(&cx, plan, &steady)?;
    let mut report = cx.log.into_inner().unwrap();
    report.warnings.extend(fit_warnings::fit_warnings(plan, &fitted));
    report.executed.sort();
    let published = publish(plan, store, &opts.versions, &opts.results, &steady, &fitted).map_err(|e| RunError::Publish(e.to_string()))?;
    if let Some(root) = &opts.figures {
        report.drew_figures = super::figures_stage::figures(plan, &published, root)?;
    }
    report.published = Some(published);
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let plan = super::super::plan::from_text(&text, "tiny.yaml").unwrap();
        let store = Store::new(std::env::temp_dir().join(format!("pdlab-longest-first-{}", std::process::id())));
        let v = Versions::default();
        let keys = super::super::keys::plan_keys(&plan, &store, &v);
        let mut jobs: Vec<Job> = plan.chains.iter().map(|c| Job::Chain(c)).collect();
        assert_eq!(jobs.len(), 16);
        let duration = |j: &Job| match j {
            Job::Chain(m) | Job::Family(m) => plan.points[m[0]].scene.run.duration,
        };
        let prior = |i: usize| super::super::status::prior_s_per_step(&plan.points[i].scene.params);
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
