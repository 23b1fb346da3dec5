//! The stages, each a pure function of its keyed input: the input struct is
//! serialised into the key ([`super::canon::stage_key`]) together with the
//! content hashes of the entries it reads, and the function reads nothing
//! else. Outputs are Parquet bytes (and a JSON summary for the DEM run) that
//! [`super::runner`] stores in the [`super::cache`].
//!
//! - deposit: the bed of one (particles, material, cross-section, deposition)
//!   — shared by every box height and frequency.
//! - dem: one run (all of [`Params`] and the recorded tail) from its bed, or
//!   from the end state of the curve's previous run
//!   (`shortcuts.neighbour_start`).
//! - steady: one [`SteadyPoint`] from one run's recorded tail.
//! - fit: one [`FitResult`] per curve and numerator from its steady points.

use std::sync::atomic::AtomicBool;

use serde::Serialize;

use super::canon::{self, Hash};
use crate::analysis::fit::{fit_frf, FitOptions, FitResult, FrfData, Weights};
use crate::analysis::steady::steady_point_in;
use crate::analysis::{FrfModel, Numerator, SteadyOptions, SteadyPoint};
use crate::dem::deposit::{deposit, Bed, DepositionParams};
use crate::dem::params::{Guards, Sdof};
use crate::dem::handoff::EndState;
use crate::dem::checkpoint::{inputs_hash, Checkpoint, Checkpointing};
use crate::dem::record::{RunSpec, Start, Summary};
use crate::dem::run::run_checkpointed;
use crate::dem::scene::Scene;
use crate::dem::{Drive, Params};
use crate::io;

/// Stage versions: bump one when its code changes what it computes; that
/// stage and every stage after it rerun. deposit and dem 2: the integrator
/// stores half-step velocities (one merged kick per step), which changes the
/// rounding of every trajectory. fit 2: sandwich standard errors for
/// weighted fits and the stalled-solver check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Versions {
    pub deposit: u32,
    pub dem: u32,
    pub steady: u32,
    pub fit: u32,
}

impl Default for Versions {
    fn default() -> Self {
        Versions { deposit: 2, dem: 2, steady: 1, fit: 2 }
    }
}

impl Versions {
    /// The version chain of `stage`: its own and those upstream of it.
    pub fn chain(&self, stage: &str) -> Vec<(&'static str, u32)> {
        let all = [("deposit", self.deposit), ("dem", self.dem), ("steady", self.steady), ("fit", self.fit)];
        let n = all.iter().position(|(s, _)| *s == stage).expect("a known stage") + 1;
        all[..n].to_vec()
    }
}

/// Errors of a stage, with the point it ran for.
#[derive(Debug, thiserror::Error)]
pub enum StageError {
    #[error("{stage} stage at {label}: {error}")]
    Dem { stage: &'static str, label: String, error: crate::dem::DemError },
    #[error("{stage} stage at {label}: {error}")]
    Analysis { stage: &'static str, label: String, error: crate::analysis::AnalysisError },
    #[error("{stage} stage at {label}: reading or writing a table: {error}")]
    Table { stage: &'static str, label: String, error: polars::error::PolarsError },
}

/// Output files of a stage: (suffix, bytes), and its work units.
pub struct Output {
    pub files: Vec<(&'static str, Vec<u8>)>,
    pub work: f64,
    /// A DEM run's reach, recorded in its metadata.
    pub extent: super::cache::Extent,
}

fn table<'a>(stage: &'static str, label: &'a str) -> impl Fn(polars::error::PolarsError) -> StageError + 'a {
    move |e| StageError::Table { stage, label: label.into(), error: e }
}

// ---- deposit ----------------------------------------------------------------

/// What a deposition reads: the run's parameters with those it ignores (box
/// height, primary system, drive, orientations, and δt when deposition.dt is
/// given) set to fixed values, so that they play no part in its key.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DepositInput {
    pub params: Params,
    pub deposition: DepositionParams,
}

/// The guards as they enter a key: not at all. Guards only decide whether a
/// run stops with an error; a run that passes them gives the same bits under
/// any guards. A cached run is reused only if it passes the current guards
/// ([`passes_guards`]).
pub fn keyed_guards() -> Guards {
    Guards { max_overlap: 0.0, min_steps_per_contact: 0.0, max_impact_speed: None }
}

impl DepositInput {
    pub fn of(scene: &Scene) -> Self {
        let mut p = scene.params.clone();
        p.guards = keyed_guards();
        p.geom.lz = 1.0;
        p.sdof = Sdof::paper(0.0);
        p.drive = Drive::Fixed;
        p.orientations = false;
        p.adaptive = None; // the deposition never takes long steps
        p.linear_start = None; // nor starts on an orbit
        // the settling step is deposition.dt, or derived from the material
        // alone: the run's δt plays no part
        p.dt = scene.deposition.dt.unwrap_or(1.0);
        DepositInput { params: p, deposition: scene.deposition }
    }
}

/// Deposits under the run's `guards`.
pub fn run_deposit(input: &DepositInput, guards: Guards, label: &str) -> Result<Output, StageError> {
    let params = Params { guards, ..input.params.clone() };
    let bed = deposit(&params, &input.deposition).map_err(|e| StageError::Dem { stage: "deposit", label: label.into(), error: e })?;
    let bytes = io::parquet_bytes(&mut io::bed_frame(&bed.positions).map_err(table("deposit", label))?).map_err(table("deposit", label))?;
    Ok(Output { files: vec![("bed.parquet", bytes)], work: bed.steps as f64, extent: Default::default() })
}

/// The bed of a stored deposit entry.
pub fn read_bed(files: &[Vec<u8>], params: &Params) -> Result<Bed, polars::error::PolarsError> {
    let positions = io::read_bed(&io::frame_from_bytes(&files[0])?)?;
    let top = params.bed_top(&positions);
    let mean = positions.iter().map(|q| q[2]).sum::<f64>() / positions.len().max(1) as f64;
    Ok(Bed { positions, top, height: 2.0 * mean, settle_time: f64::NAN, steps: 0, final_speed: f64::NAN })
}

// ---- dem --------------------------------------------------------------------

/// What a DEM run reads (besides its bed).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DemInput {
    pub params: Params,
    pub run: RunSpec,
}

impl DemInput {
    pub fn of(scene: &Scene) -> Self {
        DemInput { params: Params { guards: keyed_guards(), ..scene.params.clone() }, run: scene.run }
    }
    /// Steps of the run (the work unit for estimates and progress).
    pub fn steps(&self) -> u64 {
        (self.run.duration / self.params.dt).round() as u64
    }
}

/// Where a DEM run keeps its checkpoint, and how often (wall-clock s).
pub struct DemCheckpoint<'a> {
    pub path: &'a std::path::Path,
    pub every_s: f64,
    /// The entry's key: a checkpoint of another key is not resumed.
    pub key: &'a str,
}

/// The checkpoint at `path` when it is one a run of `key` with `params`
/// (its guards included) and `spec` resumes from: readable, undamaged, of
/// this format, this key and these inputs.
pub fn resumable(path: &std::path::Path, key: &str, params: &Params, spec: &RunSpec) -> Option<Checkpoint> {
    let k = Checkpoint::read(path).ok()?;
    (k.label() == key && k.inputs() == inputs_hash(params, spec)).then_some(k)
}

/// Runs one point under `guards`, from its bed or, when `start` is given,
/// from its neighbour's end state (whose content hash is then in the key).
/// With `checkpoint`, the run resumes from the checkpoint there when it is
/// one of this key and these inputs (else starts afresh and overwrites it),
/// and keeps one there as it goes; the output is the same to the bit. The
/// bool says whether it resumed.
/// Files: `series.parquet`, `summary.json` (deterministic: wall time
/// zeroed), `snapshot.parquet` when asked and `end.parquet` when the run
/// keeps its end state (`RunSpec::keep_end`).
#[allow(clippy::too_many_arguments)] // explicit inputs: the stage reads nothing else
pub fn run_dem(
    input: &DemInput,
    guards: Guards,
    bed: &[[f64; 3]],
    start: Option<&EndState>,
    label: &str,
    progress: impl FnMut(f64),
    cancel: &AtomicBool,
    checkpoint: Option<DemCheckpoint>,
) -> Result<(Output, Summary, bool), StageError> {
    let positions: &[[f64; 3]] = if input.params.n == 0 { &[] } else { bed };
    let params = Params { guards, ..input.params.clone() };
    let resume = checkpoint.as_ref().and_then(|c| resumable(c.path, c.key, &params, &input.run));
    let from = match (&resume, start) {
        (Some(k), _) => Start::Resume(k),
        (None, Some(e)) => Start::Continue(e),
        (None, None) => Start::Bed(positions),
    };
    let dem = |e| StageError::Dem { stage: "dem", label: label.into(), error: e };
    let out = match checkpoint {
        Some(c) => {
            // through the cache's own atomic write: its temporaries name a
            // writer `gc` knows to be alive
            let path = c.path.to_path_buf();
            let save = move |k: &Checkpoint| {
                super::cache::write_atomic(&path, &k.to_bytes())
                    .map_err(|e| crate::dem::DemError::Checkpoint { path: path.display().to_string(), reason: format!("cannot be written: {e}") })
            };
            let mut ck = Checkpointing { every_s: c.every_s, label: c.key.to_string(), save: Box::new(save) };
            run_checkpointed(&params, from, &input.run, progress, cancel, Some(&mut ck))
        }
        None => run_checkpointed(&params, from, &input.run, progress, cancel, None),
    }
    .map_err(dem)?;
    let t = table("dem", label);
    let mut files = vec![("series.parquet", io::parquet_bytes(&mut io::timeseries_frame(&out.series).map_err(&t)?).map_err(&t)?)];
    let mut summary = out.summary.clone();
    summary.wall_time_s = 0.0;
    files.push(("summary.json", serde_json::to_vec_pretty(&summary).expect("summary serialises")));
    if let Some(s) = &out.snapshot {
        files.push(("snapshot.parquet", io::parquet_bytes(&mut io::sized_snapshot_frame(s, &params).map_err(&t)?).map_err(&t)?));
    }
    if let Some(e) = &out.end {
        files.push((END_FILE, io::parquet_bytes(&mut io::end_state_frame(e).map_err(&t)?).map_err(&t)?));
    }
    let extent = super::cache::Extent { top_at_builds: Some(out.top_at_builds), same_as: None };
    Ok((Output { files, work: out.summary.steps as f64, extent }, out.summary, resume.is_some()))
}

/// Whether a cached run passes `guards`: the time-step check before the run
/// and the largest overlap its summary records.
pub fn passes_guards(input: &DemInput, guards: Guards, summary_json: &[u8], label: &str) -> Result<(), StageError> {
    let params = Params { guards, ..input.params.clone() };
    let dem = |e| StageError::Dem { stage: "dem", label: label.into(), error: e };
    crate::dem::checks::check_time_step(&params, 0.0).map_err(dem)?;
    let v: serde_json::Value = serde_json::from_slice(summary_json).unwrap_or_default();
    let overlap = v["max_overlap_rel"].as_f64().unwrap_or(f64::INFINITY);
    if overlap > guards.max_overlap {
        return Err(dem(crate::dem::DemError::invalid(
            "checks.max_overlap",
            guards.max_overlap,
            &format!("the cached run reached an overlap of {overlap:.4} of the radius; raise checks.max_overlap above it, or reduce time.dt or stiffen the grains"),
        )));
    }
    Ok(())
}

/// The file of a DEM entry that holds its end state.
pub const END_FILE: &str = "end.parquet";

/// The hash of a DEM entry's end state (what a continued run's key reads).
pub fn end_hash(meta: &super::cache::Meta) -> Option<Hash> {
    meta.files.iter().find(|f| f.0 == END_FILE).map(|f| f.1.clone())
}

/// The hash of a DEM entry's time series: what the steady stage reads, so
/// its key depends on this and not on the run's snapshot or summary.
pub fn series_hash(meta: &super::cache::Meta) -> Option<Hash> {
    meta.files.iter().find(|f| f.0 == "series.parquet").map(|f| f.1.clone())
}

// ---- steady -----------------------------------------------------------------

/// What the steady analysis of one run reads (besides the run's series).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyInput {
    /// Drive frequency, Hz.
    pub f: f64,
    /// Run length, s (the upper limit when the run stops itself).
    pub duration: f64,
    pub options: SteadyOptions,
    /// The run stops itself once steady (`time.steady_stop`): the window is
    /// then measured back from its last sample. Not serialised when false,
    /// so other points keep their keys.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub stops_itself: bool,
    /// The run continues from a neighbour's end state, so it starts at its
    /// own time origin: it spans (last sample − duration, last sample). Not
    /// serialised when false.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub continued: bool,
}

pub fn run_steady(input: &SteadyInput, series_parquet: &[u8], label: &str) -> Result<(Output, SteadyPoint), StageError> {
    let t = table("steady", label);
    let series = io::read_timeseries(&io::frame_from_bytes(series_parquet).map_err(&t)?).map_err(&t)?;
    let last = series.t.last().copied().unwrap_or(input.duration);
    let span = if input.stops_itself {
        (0.0, last)
    } else if input.continued {
        (last - input.duration, last)
    } else {
        (0.0, input.duration)
    };
    let p = steady_point_in(&series, span, input.f, &input.options)
        .map_err(|e| StageError::Analysis { stage: "steady", label: label.into(), error: e })?;
    let bytes = io::parquet_bytes(&mut io::analysis::steady_frame(&[p]).map_err(&t)?).map_err(&t)?;
    Ok((Output { files: vec![("point.parquet", bytes)], work: 1.0, extent: Default::default() }, p))
}

pub fn read_steady(files: &[Vec<u8>]) -> Result<SteadyPoint, polars::error::PolarsError> {
    let v = io::analysis::read_steady(&io::frame_from_bytes(&files[0])?)?;
    v.into_iter().next().ok_or_else(|| polars::error::PolarsError::NoData("empty steady entry".into()))
}

// ---- fit --------------------------------------------------------------------

/// What a fit reads (besides the (f, x) of its steady points, in ascending f).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitInput {
    pub model: FrfModel,
    pub max_iters: u64,
    /// Left out of the key when uniform, so unweighted fits keep their keys.
    #[serde(skip_serializing_if = "is_uniform")]
    pub weights: Weights,
}

fn is_uniform(w: &Weights) -> bool {
    *w == Weights::Uniform
}

impl FitInput {
    pub fn new(model: FrfModel, numerator: Numerator, max_iters: u64, weights: Weights) -> Self {
        FitInput { model: FrfModel { numerator, ..model }, max_iters, weights }
    }
}

pub fn run_fit(input: &FitInput, points: &[SteadyPoint], label: &str) -> Result<(Output, FitResult), StageError> {
    let d = FrfData { f: points.iter().map(|p| p.f).collect(), x: points.iter().map(|p| p.x).collect() };
    let opts = FitOptions { max_iters: input.max_iters, weights: input.weights, ..FitOptions::new(input.model) };
    let r = fit_frf(&d, &opts).map_err(|e| StageError::Analysis { stage: "fit", label: label.into(), error: e })?;
    let t = table("fit", label);
    let bytes = io::parquet_bytes(&mut io::analysis::fit_frame(std::slice::from_ref(&r)).map_err(&t)?).map_err(&t)?;
    Ok((Output { files: vec![("fit.parquet", bytes)], work: 1.0, extent: Default::default() }, r))
}

pub fn read_fit(files: &[Vec<u8>]) -> Result<FitResult, polars::error::PolarsError> {
    let v = io::analysis::read_fit(&io::frame_from_bytes(&files[0])?)?;
    v.into_iter().next().ok_or_else(|| polars::error::PolarsError::NoData("empty fit entry".into()))
}

/// The key of a stage entry.
pub fn key(versions: &Versions, stage: &str, input: &impl Serialize, deps: &[&str]) -> Hash {
    canon::stage_key(stage, &versions.chain(stage), &canon::value(input), deps)
}
