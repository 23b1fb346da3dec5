//! Checkpoints of a run in progress: everything [`super::run`] holds
//! between two chunks — the [`Simulation`]'s state (spheres, primary mass,
//! time, totals, neighbour lists, the forces of the last two steps), the
//! samples and frames recorded so far, the steady stop's watch, the steps
//! done — so that a run cut off (a kill, a crash, Ctrl-C) goes on from its
//! last checkpoint and ends with the output, to the bit, of the run that
//! was never cut (`tests/checkpoint.rs`). The parameters are not stored:
//! the resumed run gives them again, and a checkpoint refuses parameters or
//! a spec whose hash differs from its own. `pdlab sim --checkpoint` keeps
//! one beside its output.
//!
//! On disk: the magic `pdlab-checkpoint`, the format version (u32, little
//! endian), the blake3 of the payload, then the payload in bincode. Written
//! to a temporary file and renamed into place, so a kill during a write
//! leaves the previous checkpoint; a file whose hash fails is refused.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::engine::{Accumulators, Simulation};
use super::error::DemError;
use super::frames::FrameRecorder;
use super::neighbor::NeighborLists;
use super::params::Params;
use super::record::{Recorder, RunSpec};
use super::state::{BoxState, Particles, Scratch};
use super::steady_stop::StopWatch;

/// The format of the payload; a checkpoint of another version is refused.
pub const CHECKPOINT_VERSION: u32 = 1;
const MAGIC: &[u8; 16] = b"pdlab-checkpoint";

/// When and where a run hands its checkpoints ([`super::run::run_checkpointed`]).
pub struct Checkpointing<'a> {
    /// Wall-clock seconds between checkpoints (at the next chunk boundary,
    /// about 1% of the run, after each interval). Where they fall changes
    /// nothing the run outputs.
    pub every_s: f64,
    /// The caller's name for what the run starts from (the bed: `pdlab sim`
    /// puts the blake3 of the deposition settings or given positions here),
    /// kept in each checkpoint ([`Checkpoint::label`]), so that the caller
    /// resumes only a run of its own start.
    pub label: String,
    /// Receives each checkpoint, and one more on a cancel.
    pub save: Box<dyn FnMut(&Checkpoint) -> Result<(), DemError> + 'a>,
}

/// What [`super::run`] keeps besides the simulation.
#[derive(Clone, Serialize, Deserialize)]
pub(super) struct RunProgress {
    pub(super) rec: Recorder,
    pub(super) framer: Option<FrameRecorder>,
    pub(super) watch: Option<StopWatch>,
    /// Steps of δt done, a whole number of chunks.
    pub(super) done: u64,
    /// Mechanical energy at the start, J.
    pub(super) e0: f64,
    /// The run's start time, s.
    pub(super) t_start: f64,
    /// Wall-clock seconds of stepping before this part of the run (the
    /// summary's `wall_time_s`, never in a table).
    pub(super) wall_s: f64,
}

impl RunProgress {
    /// Records a sample of `sim` (time series and frames).
    pub(super) fn record(&mut self, sim: &Simulation) {
        self.rec.sample(sim);
        if let Some(f) = self.framer.as_mut() {
            f.sample(sim);
        }
    }

    /// Records a sample and feeds the steady stop; true when the run may stop.
    pub(super) fn sample(&mut self, sim: &Simulation) -> bool {
        self.record(sim);
        match self.watch.as_mut() {
            Some(w) => w.feed(sim.t - self.t_start, sim.boxs.z),
            None => false,
        }
    }
}

/// A [`Simulation`] without its parameters and the constants derived from
/// them.
#[derive(Clone, Serialize, Deserialize)]
struct SimState {
    particles: Particles,
    boxs: BoxState,
    t: f64,
    t0: f64,
    steps: u64,
    acc: Accumulators,
    f_part: f64,
    lists: NeighborLists,
    scratch: Scratch,
    f_box: f64,
    f_spring: f64,
    du_now: f64,
    contacts: usize,
    dt_last: f64,
    vmax_rel: f64,
}

/// A run in progress, resumable with `Start::Resume`.
#[derive(Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    /// blake3 of the parameters and the spec it belongs to ([`inputs_hash`]).
    inputs: String,
    /// [`Checkpointing::label`].
    label: String,
    sim: SimState,
    run: RunProgress,
}

impl std::fmt::Debug for Checkpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Checkpoint").field("inputs", &self.inputs).field("t", &self.sim.t).field("steps_done", &self.run.done).finish()
    }
}

/// blake3 (hex) of the JSON of `params` and `spec`: which run a checkpoint
/// belongs to. Floats are written exactly (serde_json's round trip).
pub fn inputs_hash(params: &Params, spec: &RunSpec) -> String {
    let text = serde_json::to_string(&(params, spec)).expect("parameters serialise");
    blake3::hash(text.as_bytes()).to_hex().to_string()
}

impl Checkpoint {
    pub(super) fn take(params: &Params, spec: &RunSpec, label: &str, sim: &Simulation, run: &RunProgress) -> Checkpoint {
        let sim = SimState {
            particles: sim.particles.clone(),
            boxs: sim.boxs,
            t: sim.t,
            t0: sim.t0,
            steps: sim.steps,
            acc: sim.acc,
            f_part: sim.f_part,
            lists: sim.lists.clone(),
            scratch: sim.scratch.clone(),
            f_box: sim.f_box,
            f_spring: sim.f_spring,
            du_now: sim.du_now,
            contacts: sim.contacts,
            dt_last: sim.dt_last,
            vmax_rel: sim.vmax_rel,
        };
        Checkpoint { inputs: inputs_hash(params, spec), label: label.to_string(), sim, run: run.clone() }
    }

    /// The simulation and the run's progress, for `params` and `spec`,
    /// which must be those the checkpoint was taken with.
    pub(super) fn restore(&self, params: &Params, spec: &RunSpec) -> Result<(Simulation, RunProgress), DemError> {
        if inputs_hash(params, spec) != self.inputs {
            return Err(DemError::Checkpoint {
                path: "(given)".into(),
                reason: "it belongs to other parameters or another run spec; resume it only with the scene it was taken from, or delete it to start afresh".into(),
            });
        }
        let s = self.sim.clone();
        let mut sim = Simulation::from_parts(params.clone(), s.particles, s.boxs, s.lists, s.scratch)?;
        (sim.t, sim.t0, sim.steps, sim.acc, sim.f_part) = (s.t, s.t0, s.steps, s.acc, s.f_part);
        (sim.f_box, sim.f_spring, sim.du_now, sim.contacts, sim.dt_last, sim.vmax_rel) = (s.f_box, s.f_spring, s.du_now, s.contacts, s.dt_last, s.vmax_rel);
        let mut run = self.run.clone();
        if let (Some(w), Some(rule)) = (run.watch.take(), spec.steady_stop) {
            run.watch = Some(w.with_rule(rule));
        }
        Ok((sim, run))
    }

    /// The simulated time it was taken at, s.
    pub fn t(&self) -> f64 {
        self.sim.t
    }

    /// The steps of δt done.
    pub fn steps_done(&self) -> u64 {
        self.run.done
    }

    /// What the run started from, in its caller's words ([`Checkpointing::label`]).
    pub fn label(&self) -> &str {
        &self.label
    }

    /// The share of the run's planned steps done, 0–1, for `params` and
    /// `spec` of the run.
    pub fn fraction(&self, params: &Params, spec: &RunSpec) -> f64 {
        self.run.done as f64 / (spec.duration / params.dt).round().max(1.0)
    }

    /// The run's inputs hash ([`inputs_hash`]).
    pub fn inputs(&self) -> &str {
        &self.inputs
    }

    /// The file's bytes: magic, version, blake3 of the payload, payload.
    pub fn to_bytes(&self) -> Vec<u8> {
        let payload = bincode::serialize(self).expect("a checkpoint serialises");
        let mut out = Vec::with_capacity(payload.len() + 52);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
        out.extend_from_slice(blake3::hash(&payload).as_bytes());
        out.extend_from_slice(&payload);
        out
    }

    /// Reads [`Checkpoint::to_bytes`] back; `path` names the file in errors.
    pub fn from_bytes(bytes: &[u8], path: &str) -> Result<Checkpoint, DemError> {
        let err = |reason: &str| DemError::Checkpoint { path: path.into(), reason: reason.into() };
        if bytes.len() < 52 || &bytes[..16] != MAGIC {
            return Err(err("not a pdlab checkpoint; delete it or give another --checkpoint path"));
        }
        let version = u32::from_le_bytes(bytes[16..20].try_into().expect("4 bytes"));
        if version != CHECKPOINT_VERSION {
            return Err(err(&format!("format version {version}, this pdlab reads {CHECKPOINT_VERSION}; delete it to start the run afresh")));
        }
        let payload = &bytes[52..];
        if blake3::hash(payload).as_bytes() != &bytes[20..52] {
            return Err(err("its content hash does not match (a damaged file); delete it to start the run afresh"));
        }
        bincode::deserialize(payload).map_err(|e| err(&format!("cannot be decoded ({e}); delete it to start the run afresh")))
    }

    /// Writes the checkpoint to `path` through a temporary file and a rename.
    pub fn write(&self, path: &Path) -> Result<(), DemError> {
        let err = |e: std::io::Error| DemError::Checkpoint { path: path.display().to_string(), reason: format!("cannot be written: {e}") };
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::fs::create_dir_all(dir).map_err(err)?;
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        let res = (|| {
            let mut f = std::fs::File::create(&tmp)?;
            std::io::Write::write_all(&mut f, &self.to_bytes())?;
            f.sync_all()?;
            std::fs::rename(&tmp, path)
        })();
        if res.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        res.map_err(err)
    }

    /// Reads a checkpoint file.
    pub fn read(path: &Path) -> Result<Checkpoint, DemError> {
        let bytes = std::fs::read(path).map_err(|e| DemError::Checkpoint { path: path.display().to_string(), reason: format!("cannot be read: {e}") })?;
        Checkpoint::from_bytes(&bytes, &path.display().to_string())
    }
}
