//! Executes a [`Plan`]: for every stage, the entries whose keys are not in
//! the [`Store`] are computed (rayon over independent entries, `jobs`
//! threads) and stored as soon as each finishes, so a kill or Ctrl-C loses
//! at most the runs in flight. Cached entries are reused; a corrupted one is
//! reported and recomputed. The results go to [`super::publish`].

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use super::cache::{CacheError, Lookup, Store};
use super::canon::Hash;
use super::keys::{fit_input, fittable, steady_input, NUMERATORS};
use super::plan::Plan;
use super::publish::{publish, Published};
use super::stages::{self, key, DemInput, DepositInput, Output, StageError, Versions};
use crate::analysis::{FitResult, Numerator, SteadyPoint};
use crate::dem::deposit::Bed;
use crate::dem::handoff::EndState;

/// Progress of the DEM runs, in steps (the CLI draws it as a bar).
pub trait Progress: Send + Sync {
    fn start(&self, total_steps: u64, runs: usize);
    fn advance(&self, steps: u64);
    fn finish(&self);
}

/// No progress display.
pub struct Silent;
impl Progress for Silent {
    fn start(&self, _: u64, _: usize) {}
    fn advance(&self, _: u64) {}
    fn finish(&self) {}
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
}

enum Got {
    Data(Hash, Vec<Vec<u8>>),
    Missing,
}

impl Ctx<'_> {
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

/// One job of the worker pool.
enum Job<'a> {
    /// A chain of runs, in order (most are one point).
    Chain(&'a [usize]),
    /// A family of box heights, tallest first.
    Family(&'a [usize]),
}

/// A run's end state with its content hash: what the next run of a chain
/// starts from and puts in its key.
type End = (Hash, EndState);

#[allow(clippy::large_enum_variant)] // one per sweep point, moved once
enum PointResult {
    /// The steady entry's content hash and point, and the run's end state
    /// where it keeps one.
    Done(Hash, SteadyPoint, Option<End>),
    Cancelled,
    /// Not run: an earlier run of its chain failed.
    Blocked,
}

/// The end state stored with a DEM entry (None: the entry has none, or its
/// file does not match its hash).
fn stored_end(cx: &Ctx, key: &str) -> Option<End> {
    let meta = cx.store.meta("dem", key)?;
    let hash = stages::end_hash(&meta)?;
    let bytes = cx.store.file("dem", key, stages::END_FILE)?;
    let e = crate::io::frame_from_bytes(&bytes).and_then(|df| crate::io::read_end_state(&df)).ok()?;
    Some((hash, e))
}

/// One chain of points, in order: each continues from the end state of the
/// one before it (or starts from its bed when alone).
fn chain(cx: &Ctx, plan: &Plan, chain: &[usize], beds: &BTreeMap<Hash, (Hash, Bed)>) -> Vec<(usize, Result<PointResult, RunError>)> {
    let mut out = Vec::with_capacity(chain.len());
    let mut prev: Option<End> = None;
    let mut stop: Option<PointResult> = None;
    for &i in chain {
        if let Some(s) = &stop {
            out.push((i, Ok(if matches!(s, PointResult::Cancelled) { PointResult::Cancelled } else { PointResult::Blocked })));
            continue;
        }
        let start = if plan.points[i].after.is_some() { prev.take() } else { None };
        let r = point(cx, plan, i, beds, start.as_ref(), None);
        match &r {
            Ok(PointResult::Done(_, _, end)) => prev = end.clone(),
            Ok(PointResult::Cancelled) => stop = Some(PointResult::Cancelled),
            _ => stop = Some(PointResult::Blocked),
        }
        out.push((i, r));
    }
    out
}

/// A family of box heights ([`super::lid::families`]): the tallest first,
/// then the others, each stored from the tallest's run where its bed never
/// came within reach of their lid, else run.
fn family(cx: &Ctx, plan: &Plan, members: &[usize], beds: &BTreeMap<Hash, (Hash, Bed)>) -> Vec<(usize, Result<PointResult, RunError>)> {
    let tall = members[0];
    let first = point(cx, plan, tall, beds, None, None);
    let tall_key = match &first {
        Ok(PointResult::Done(..)) => Some(dem_key_of(cx, &plan.points[tall], beds, None).0),
        _ => None,
    };
    let rest: Vec<(usize, Result<PointResult, RunError>)> =
        members[1..].par_iter().with_max_len(1).map(|&i| (i, point(cx, plan, i, beds, None, tall_key.as_deref()))).collect();
    std::iter::once((tall, first)).chain(rest).collect()
}

/// The DEM key of point `p` and its bed, continuing from `start`.
fn dem_key_of<'b>(cx: &Ctx, p: &super::plan::Point, beds: &'b BTreeMap<Hash, (Hash, Bed)>, start: Option<&End>) -> (Hash, &'b Bed) {
    let v = &cx.opts.versions;
    let (bed_hash, bed) = &beds[&key(v, "deposit", &DepositInput::of(&p.scene), &[])];
    (super::keys::dem_key(v, p, bed_hash, start.map(|s| s.0.as_str())), bed)
}

/// One point: its DEM run (if missing or needed) and its steady analysis.
/// `start`: the end state it continues from (a chained point after the
/// first). `taller`: the key of a taller box's run of the same scene, which
/// this point's entry is stored from where its bed never reached this lid.
fn point(cx: &Ctx, plan: &Plan, i: usize, beds: &BTreeMap<Hash, (Hash, Bed)>, start: Option<&End>, taller: Option<&str>) -> Result<PointResult, RunError> {
    let v = &cx.opts.versions;
    let p = &plan.points[i];
    if let (Some(sp), Some(h)) = (p.rigid, super::keys::rigid_hash(plan, i)) {
        cx.reused("rigid");
        return Ok(PointResult::Done(h, sp, None));
    }
    let (dem_key, bed) = dem_key_of(cx, p, beds, start);
    let dem_input = DemInput::of(&p.scene);
    let lock = cx.key_lock(&dem_key);
    let _held = lock.lock().unwrap_or_else(|e| e.into_inner());
    let keeps_end = p.scene.run.keep_end;
    let sin = steady_input(plan, i);
    let guards = p.scene.params.guards;
    // a cached run is reused only if it passes the current guards
    let check_guards = || -> Result<(), RunError> {
        if let Some(summary) = cx.store.file("dem", &dem_key, "summary.json") {
            stages::passes_guards(&dem_input, guards, &summary, &p.label)?;
        }
        Ok(())
    };
    let dem_meta = cx.store.meta("dem", &dem_key);
    let checked = dem_meta.is_some();
    if checked {
        check_guards()?;
    }
    // fast path: the run's metadata and its steady entry (and the end state
    // it keeps) are cached
    let stored = if keeps_end { stored_end(cx, &dem_key) } else { None };
    if let Some(series) = dem_meta.and_then(|m| stages::series_hash(&m)).filter(|_| !keeps_end || stored.is_some()) {
        let sk = key(v, "steady", &sin, &[&series]);
        if let Got::Data(h, files) = cx.get("steady", &sk) {
            let sp = stages::read_steady(&files).map_err(|e| RunError::Entry { stage: "steady".into(), key: sk.clone(), error: e })?;
            cx.reused("dem");
            cx.reused("steady");
            return Ok(PointResult::Done(h, sp, stored));
        }
    }
    let dem_files: Option<(Hash, Vec<Vec<u8>>)> = match cx.get("dem", &dem_key) {
        Got::Data(h, f) => {
            if !checked {
                check_guards()?; // written by another process since
            }
            cx.reused("dem");
            Some((h, f))
        }
        Got::Missing => {
            if cx.cancelled() {
                return Ok(PointResult::Cancelled);
            }
            // a taller box's run, where this bed never came within reach of the lid
            let copy = match taller.filter(|&t| t != dem_key) {
                Some(t) => {
                    let params = crate::dem::Params { guards, ..dem_input.params.clone() };
                    super::lid::copy_if_lid_free(cx.store, t, &params, &bed.positions, &p.label)?
                }
                None => None,
            };
            if let Some(out) = copy {
                cx.log.lock().unwrap().lid_free += 1;
                Some(cx.put("dem", &dem_key, &p.label, &dem_input, out, 0.0)?)
            } else {
                run_dem_entry(cx, p, &dem_key, &dem_input, guards, bed, start)?
            }
        }
    };
    let Some((_, dem_files)) = dem_files else { return Ok(PointResult::Cancelled) };
    let sk = key(v, "steady", &sin, &[&super::canon::hash_bytes(&dem_files[0])]);
    let (h, files) = match cx.get("steady", &sk) {
        Got::Data(h, f) => {
            cx.reused("steady");
            (h, f)
        }
        Got::Missing => {
            let (res, wall) = timed(|| stages::run_steady(&sin, &dem_files[0], &p.label));
            cx.put("steady", &sk, &p.label, &sin, res?.0, wall)?
        }
    };
    let sp = stages::read_steady(&files).map_err(|e| RunError::Entry { stage: "steady".into(), key: sk, error: e })?;
    // the end state as stored (and verified) with the entry
    let end = match keeps_end {
        false => None,
        true => Some(stored_end(cx, &dem_key).ok_or(RunError::NoEndState { key: dem_key })?),
    };
    Ok(PointResult::Done(h, sp, end))
}

/// Runs the DEM of point `p` into the cache under `dem_key`; None when
/// cancelled.
fn run_dem_entry(
    cx: &Ctx,
    p: &super::plan::Point,
    dem_key: &str,
    dem_input: &DemInput,
    guards: crate::dem::params::Guards,
    bed: &Bed,
    start: Option<&End>,
) -> Result<Option<(Hash, Vec<Vec<u8>>)>, RunError> {
    let steps = dem_input.steps();
    let mut last = 0u64;
    let progress = |frac: f64| {
        let now = (frac * steps as f64) as u64;
        cx.opts.progress.advance(now.saturating_sub(last));
        last = now;
    };
    let trace = std::env::var_os("PDLAB_TRACE").is_some();
    if trace {
        eprintln!("dem start {}", p.label);
    }
    let from = start.map(|s| &s.1);
    let (res, wall) = timed(|| stages::run_dem(dem_input, guards, &bed.positions, from, &p.label, progress, &cx.opts.cancel));
    if trace {
        eprintln!("dem end   {} {wall:.1} s {}", p.label, if res.is_ok() { "ok" } else { "error" });
    }
    let out = match res {
        Err(StageError::Dem { error: crate::dem::DemError::Cancelled { .. }, .. }) => return Ok(None),
        r => r?.0,
    };
    Ok(Some(cx.put("dem", dem_key, &p.label, dem_input, out, wall)?))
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
    let cx = Ctx { store, opts, log: Mutex::new(Report::default()), locks: Mutex::default() };
    for (ci, c) in plan.curves.iter().enumerate() {
        if c.model.is_none() {
            cx.log.lock().unwrap().warnings.push(format!("{}: no base motion (shaker), so no FRF fit", c.label));
        } else if !fittable(plan, ci) {
            cx.log.lock().unwrap().warnings.push(format!("{}: {} frequencies; a fit needs at least 3, so none is made", c.label, c.points.len()));
        }
    }
    let beds = deposits(&cx, plan)?;
    // progress total: the DEM runs not in the cache
    let keys = super::keys::plan_keys(plan, store, &opts.versions);
    let missing: Vec<usize> =
        (0..plan.points.len()).filter(|&i| plan.points[i].rigid.is_none() && keys.dem[i].as_ref().map_or(true, |k| !store.has("dem", k))).collect();
    let total: u64 = missing.iter().map(|&i| DemInput::of(&plan.points[i].scene).steps()).sum();
    opts.progress.start(total, missing.len());
    // one job per point: runs differ in cost by 10× (a jammed bed against a
    // gas), and rayon does not split a chunk once a thread is working on it
    // the lone points of a family of box heights run as one job, the
    // tallest first (super::lid); the rest as their chains
    let families = super::lid::families(plan, &opts.versions);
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
    let done: Vec<Vec<(usize, Result<PointResult, RunError>)>> = jobs
        .par_iter()
        .with_max_len(1)
        .map(|j| match j {
            Job::Chain(c) => chain(&cx, plan, c, &beds),
            Job::Family(m) => family(&cx, plan, m, &beds),
        })
        .collect();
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
    let cx = Ctx { store, opts, log: Mutex::new(report), locks: Mutex::default() };
    let fitted = fits(&cx, plan, &steady)?;
    let mut report = cx.log.into_inner().unwrap();
    report.executed.sort();
    let published = publish(plan, store, &opts.versions, &opts.results, &steady, &fitted).map_err(|e| RunError::Publish(e.to_string()))?;
    if let Some(root) = &opts.figures {
        report.drew_figures = super::figures_stage::figures(plan, &published, root)?;
    }
    report.published = Some(published);
    Ok(report)
}
