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
use super::stages::{self, key, DepositInput, Output, StageError, Versions};
use crate::analysis::{FitResult, Numerator, SteadyPoint};
use crate::dem::deposit::Bed;

mod fit_warnings;
mod points;
pub mod progress;
mod schedule;
pub use progress::{Progress, Silent, Tracker};
pub(crate) use points::Job;
use points::{chain, family, PointResult};
pub use schedule::schedule;
pub(crate) use schedule::{job_costs, jobs_of};
use schedule::{in_order, longest_first, to_run};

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
    /// Wall-clock seconds between the checkpoints of a DEM run in flight
    /// (`<cache>/dem/<key>.checkpoint`, [`crate::dem::checkpoint`]), which
    /// the next run of the same entry resumes from, to the same bits; a
    /// cancel writes one whatever this is. `f64::INFINITY`: on a cancel only.
    pub checkpoint_every_s: f64,
}

/// The default of [`RunOptions::checkpoint_every_s`] (`pdlab run
/// --checkpoint-every`): a kill loses at most this much of a run in flight,
/// and a checkpoint of the paper's scene (62 kB of state plus 64 bytes a
/// recorded sample, about 1 MB for 8 s recorded at 2 kHz; 1.3 ms to encode
/// and write on machine E, `make bench`) costs nothing at this rate.
pub const CHECKPOINT_EVERY_S: f64 = 120.0;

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
    /// DEM runs resumed from a checkpoint of an earlier, cut-off run.
    pub resumed: usize,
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
    let mut unique: BTreeMap<Hash, (DepositInput, String, crate::dem::params::Guards)> = BTreeMap::new();
    for p in plan.points.iter().filter(|p| p.rigid.is_none()) {
        let input = DepositInput::of(&p.scene);
        let k = key(v, "deposit", &input, &[]);
        unique.entry(k).or_insert((input, p.label.clone(), p.scene.params.guards));
    }
    let done: Vec<Result<(Hash, (Hash, Bed)), RunError>> = unique
        .par_iter()
        .map(|(k, (input, label, guards))| {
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
            let bed = stages::read_bed(&files, &input.params).map_err(|e| RunError::Entry { stage: "deposit".into(), key: k.clone(), error: e })?;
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
