//! How well the progress bar of `pdlab run` foresees the end of a run (its
//! ETA), replayed from the cache of a finished run. Each DEM run of the plan
//! takes the wall time it recorded; two workers take the runner's jobs in
//! its order ([`pdlab::experiment::runner::schedule`] on an empty cache: the
//! order of a fresh run) front to back as each becomes free, as the runner
//! does (`--rayon`: as the runner's rayon `par_iter` handed them out until
//! 2026-12-24), a job's runs one after the other. The bar follows one of two
//! accounts:
//! - `tracker`: the runner's own, [`pdlab::experiment::runner::Tracker`], fed
//!   each run's start, its steps at every 1% and its end: core-seconds
//!   spent against core-seconds expected still, recalibrated as runs end;
//! - `steps`: the runner's before: DEM steps, a self-stopping run jumping to
//!   its full length when it stops and a run stored from a taller box's run
//!   never advancing.
//!
//! The ETA is what remains of the bar over its rate in the last 15 s
//! (indicatif, which draws the bar, weighs the last 15 s by 90%; for the
//! tracker the rate is the busy workers), against the time that really
//! remained. No DEM runs: run the experiment first.
//!
//! cargo run --release --example eta -- experiments/paper.yaml                                  # make figures from a fresh clone
//! cargo run --release --example eta -- experiments/paper.yaml all-heights --cached-from fast    # all-heights after make figures
//! cargo run --release --example eta -- experiments/paper.yaml --rayon                          # the runner's order before

use std::collections::BTreeSet;
use std::path::Path;

use pdlab::experiment::cache::Store;
use pdlab::experiment::estimate::samples;
use pdlab::experiment::keys::plan_keys;
use pdlab::experiment::plan::load_at;
use pdlab::experiment::runner::Tracker;
use pdlab::experiment::stages::{DemInput, Versions};

/// One DEM run as the replay sees it.
struct Run {
    point: usize,
    /// Wall time it recorded, s (0: stored from a taller box's run).
    wall: f64,
    /// Steps it ran, and of its full duration.
    work: f64,
    full: f64,
    /// Start and end in the replay, s.
    start: f64,
    end: f64,
}

/// What happens to the account: a run starts, has done so many steps, or
/// ends having run so many (None: it needed no run).
enum Event {
    Start,
    Steps(u64),
    End(Option<u64>),
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let file = args.first().map(String::as_str).unwrap_or("experiments/paper.yaml");
    let fidelity = args.get(1).filter(|a| !a.starts_with("--")).map(String::as_str);
    let cached_from = args.iter().position(|a| a == "--cached-from").and_then(|i| args.get(i + 1));
    let plan = load_at(Path::new(file), fidelity)?;
    let store = Store::new("results/cache");
    let v = Versions::default();
    let keys = plan_keys(&plan, &store, &v);
    // the runs already cached when the replayed run started
    let cached: BTreeSet<String> = match cached_from {
        Some(f) => plan_keys(&load_at(Path::new(file), Some(f))?, &store, &v).dem.into_iter().flatten().collect(),
        None => BTreeSet::new(),
    };
    let cached_keys: Vec<Option<String>> = keys.dem.iter().map(|k| k.clone().filter(|k| cached.contains(k))).collect();
    let mut runs: Vec<Option<Run>> = (0..plan.points.len()).map(|_| None).collect();
    let mut counted = BTreeSet::new();
    let mut seen = BTreeSet::new();
    for (i, p) in plan.points.iter().enumerate() {
        let Some(k) = &keys.dem[i] else { continue };
        let Some(m) = store.meta("dem", k) else { continue };
        if p.rigid.is_some() || cached.contains(k) || !seen.insert(k.clone()) {
            continue;
        }
        // stored from a cached taller run: the runner foresees it, not counted
        if !m.extent.same_as.as_ref().is_some_and(|t| cached.contains(t)) {
            counted.insert(i);
        }
        runs[i] = Some(Run { point: i, wall: m.wall_s, work: m.work, full: DemInput::of(&p.scene).steps() as f64, start: 0.0, end: 0.0 });
    }
    if runs.iter().all(Option::is_none) {
        anyhow::bail!("no cached DEM runs of {file} to replay: run it first");
    }
    // two workers take the jobs of the runner's order of a fresh run front
    // to back as each becomes free (the runner since 2026-12-24); with
    // `--rayon` as a rayon `par_iter` hands them out (the runner before): a
    // worker splits the range it holds in halves down to one job, keeping
    // the halves on its own deque; it takes its newest piece first, and an
    // idle worker steals the other's oldest (the largest piece)
    let order = pdlab::experiment::runner::schedule(&plan, &Store::new(std::env::temp_dir().join("pdlab-eta-empty")), &v);
    let queue = !args.iter().any(|a| a == "--rayon");
    let mut deques: [std::collections::VecDeque<(usize, usize)>; 2] = Default::default();
    deques[0].push_back((0, order.len()));
    let mut next = 0;
    let mut free = [0.0f64; 2];
    let mut busy = [true; 2];
    while busy[0] || busy[1] {
        let w = if busy[0] && (!busy[1] || free[0] <= free[1]) { 0 } else { 1 };
        let job = if queue {
            next += 1;
            (next <= order.len()).then(|| next - 1)
        } else {
            deques[w].pop_back().or_else(|| deques[1 - w].pop_front()).map(|(a, mut b)| {
                while b - a > 1 {
                    let mid = a + (b - a) / 2;
                    deques[w].push_back((mid, b));
                    b = mid;
                }
                a
            })
        };
        let Some(j) = job else {
            busy[w] = false;
            continue;
        };
        for &i in &order[j] {
            if let Some(r) = runs[i].as_mut() {
                r.start = free[w];
                r.end = free[w] + r.wall;
                free[w] = r.end;
            }
        }
    }
    let runs: Vec<Run> = runs.into_iter().flatten().collect();
    let t_end = free[0].max(free[1]);
    let mut tracker = Tracker::new(&plan, samples(&plan, &store, &cached_keys), &counted);
    println!(
        "{file} ({}): {} DEM runs replayed, {:.0} s on two workers, {:.0} core-s; {} cached runs to calibrate on; the tracker expects {:.0} core-s at the start",
        plan.fidelity,
        runs.len(),
        t_end,
        runs.iter().map(|r| r.wall).sum::<f64>(),
        cached.len(),
        tracker.left_s(0.0)
    );
    // the tracker's events in time order (at a tie: ends, steps, starts)
    let mut events: Vec<(f64, u8, usize, Event)> = Vec::new();
    for r in &runs {
        if r.wall == 0.0 {
            events.push((r.start, 0, r.point, Event::End(None)));
            continue;
        }
        events.push((r.start, 2, r.point, Event::Start));
        for k in 1..100 {
            events.push((r.start + r.wall * k as f64 / 100.0, 1, r.point, Event::Steps((r.work * k as f64 / 100.0) as u64)));
        }
        events.push((r.end, 0, r.point, Event::End(Some(r.work as u64))));
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    // each second: the tracker's (done, left) and the steps bar's (position, length)
    let frac = |r: &Run, t: f64| if r.end <= t { 1.0 } else if r.start >= t { 0.0 } else { (t - r.start) / r.wall };
    let steps = |t: f64| {
        let pos: f64 = runs.iter().map(|r| if r.wall == 0.0 { 0.0 } else if r.end <= t { r.full } else { frac(r, t) * r.work }).sum();
        (pos, runs.iter().map(|r| r.full).sum::<f64>())
    };
    let mut next_event = 0;
    let mut track: Vec<(f64, f64)> = Vec::new();
    let mut bar: Vec<(f64, f64)> = Vec::new();
    for s in 0..=(t_end.ceil() as usize) {
        let t = s as f64;
        while next_event < events.len() && events[next_event].0 <= t {
            let (at, _, i, e) = &events[next_event];
            match e {
                Event::Start => tracker.started(*i, *at),
                Event::Steps(n) => tracker.stepped(*i, *n),
                Event::End(n) => tracker.ended(*i, *at, *n),
            }
            next_event += 1;
        }
        track.push((tracker.done_s(t), tracker.left_s(t)));
        let (p, l) = steps(t);
        bar.push((p, l - p));
    }
    // ETA at second s: what is left over the rate of the last 15 s
    let window = 15;
    let eta = |h: &[(f64, f64)], s: usize| {
        let rate = (h[s].0 - h[s.saturating_sub(window)].0) / window as f64;
        if rate > 0.0 { h[s].1 / rate } else { f64::INFINITY }
    };
    println!("{:>6} {:>7} {:>8} {:>13} {:>13}", "at", "t, s", "remains", "tracker, 15 s", "steps, 15 s");
    for f in [0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95] {
        let s = (f * t_end) as usize;
        println!("{:>5.0}% {s:>7} {:>8.0} {:>13.0} {:>13.0}", 100.0 * f, t_end - s as f64, eta(&track, s), eta(&bar, s));
    }
    // over 10-90% of the run, each second: |ETA / remaining - 1|
    let lo = (0.1 * t_end) as usize;
    let hi = (0.9 * t_end) as usize;
    let schemes: [(&str, &dyn Fn(usize) -> f64); 2] = [("tracker, 15 s", &|s| eta(&track, s)), ("steps, 15 s", &|s| eta(&bar, s))];
    for (name, f) in schemes {
        let mut err: Vec<f64> = (lo..=hi).map(|s| (f(s) / (t_end - s as f64) - 1.0).abs()).collect();
        err.sort_by(f64::total_cmp);
        let q = |x: f64| err[((err.len() - 1) as f64 * x).round() as usize];
        println!("{name:>16}: |ETA / remaining - 1| over 10-90% of the run: median {:.2}, 90th percentile {:.2}, largest {:.2}", q(0.5), q(0.9), q(1.0));
    }
    let (p, l) = steps(t_end);
    println!("at the end the steps bar stood at {:.1}%; the tracker had {:.1} core-s left", 100.0 * p / l, track.last().map_or(0.0, |x| x.1));
    Ok(())
}
