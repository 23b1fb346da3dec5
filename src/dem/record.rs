//! What a run writes: the sampled [`TimeSeries`], an optional particle
//! [`Snapshot`], optional particle frames ([`super::frames`]) and the
//! [`Summary`]. [`run_scene`] drives a [`Simulation`] over a [`RunSpec`]
//! and collects them; the Parquet (and LAMMPS dump) writing lives in
//! [`crate::io`]. The summary's wall time is the only
//! clock-dependent number and is kept out of the Parquet tables (it is in
//! `pdlab sim`'s JSON summary and on stdout only).

use serde::{Deserialize, Serialize};

use super::engine::Simulation;
use super::frames::{FrameSpec, Frames};
use super::handoff::EndState;
pub use super::steady_stop::{SteadyStop, StopRule};
pub use super::run::{run_from, run_scene, run_scene_cancellable};

/// How long to run and what to record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunSpec {
    /// Simulated time, s.
    pub duration: f64,
    /// Samples per second of simulated time, Hz.
    pub sample_rate: f64,
    /// Record only samples with t in [start, end], s.
    pub window: (f64, f64),
    /// Write a particle snapshot at the end.
    pub snapshot: bool,
    /// Stop once the box amplitude is steady (None: run the whole duration).
    /// Left out of the serialisation when unset, so runs without it keep
    /// their cache keys.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steady_stop: Option<SteadyStop>,
    /// Keep the end state ([`RunOutput::end`]) for a run that continues from
    /// it. Not serialised when false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub keep_end: bool,
    /// Particle frames to take (`output.frames`; None: none). Left out of
    /// the serialisation when unset.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frames: Option<FrameSpec>,
}

/// Time series at the sample rate. `f_part` is the mean over the interval
/// ending at the sample (impulse / interval), so that impacts far shorter than
/// the interval are not missed; the other columns are instantaneous.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TimeSeries {
    /// Time, s.
    pub t: Vec<f64>,
    /// Box (primary mass) displacement, m.
    pub z: Vec<f64>,
    /// Box velocity, m/s.
    pub zdot: Vec<f64>,
    /// Base displacement u, m (0 unless coupled).
    pub u: Vec<f64>,
    /// Force of the particles on the box along z, N (interval mean).
    pub f_part: Vec<f64>,
    /// Lowest particle centre above the floor, m.
    pub z_low: Vec<f64>,
    /// Highest particle centre above the floor, m.
    pub z_high: Vec<f64>,
    /// Particle kinetic energy (translation and rotation), J.
    pub ke: Vec<f64>,
}

impl TimeSeries {
    /// Drops the samples before `t0`, s.
    pub(super) fn trim_before(&mut self, t0: f64) {
        let k = self.t.iter().position(|&t| t >= t0).unwrap_or(self.t.len());
        for c in [&mut self.t, &mut self.z, &mut self.zdot, &mut self.u, &mut self.f_part, &mut self.z_low, &mut self.z_high, &mut self.ke] {
            c.drain(..k);
        }
    }
}

/// Particle state at the end of a run (box frame: floor at z = 0).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub t: f64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub vz: Vec<f64>,
    pub wx: Vec<f64>,
    pub wy: Vec<f64>,
    pub wz: Vec<f64>,
    /// Orientations (w, i, j, k), present only when tracked.
    pub q: Option<[Vec<f64>; 4]>,
}

/// Summary of a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Summary {
    pub steps: u64,
    /// Simulated time, s.
    pub t_end: f64,
    /// Wall-clock time of the stepping, s (not deterministic).
    pub wall_time_s: f64,
    /// Largest overlap over the radius.
    pub max_overlap_rel: f64,
    /// Largest impact (approach) speed, m/s.
    pub max_impact_speed: f64,
    /// Energy dissipated in contacts, J.
    pub e_dissipated_contacts: f64,
    /// Energy dissipated in the dashpot, J.
    pub e_dissipated_dashpot: f64,
    /// Work done by the drive, J.
    pub w_drive: f64,
    /// Change of the mechanical energy over the run, J.
    pub delta_energy: f64,
    /// Energy balance residual ΔE + dissipated − work, J.
    pub energy_residual: f64,
    /// Contact evaluations per step, mean.
    pub contacts_per_step: f64,
    /// Fraction of steps with no active contact (the most an adaptive step
    /// could skip). With `time.adaptive`: contact-free force evaluations per
    /// δt, a long step counting once (see [`AdaptiveStats`]).
    pub contact_free_fraction: f64,
    /// Neighbour-list builds.
    pub list_builds: u64,
    /// What the adaptive time step did (`time.adaptive`; absent without it,
    /// so summaries of other runs keep their bytes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<AdaptiveStats>,
}

/// The long steps of a run with `time.adaptive`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct AdaptiveStats {
    /// Integrator steps taken (a long step counts once).
    pub integrator_steps: u64,
    /// Steps longer than δt.
    pub long_steps: u64,
    /// Fraction of the run's time covered by long steps.
    pub long_time_fraction: f64,
    /// Long steps after which a contact was active (the bound failed; 0).
    pub long_step_contacts: u64,
}

/// Everything a run produces.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOutput {
    pub series: TimeSeries,
    pub snapshot: Option<Snapshot>,
    /// The frames of [`RunSpec::frames`] (empty without it).
    pub frames: Frames,
    pub summary: Summary,
    /// The end state, when [`RunSpec::keep_end`].
    pub end: Option<EndState>,
    /// The highest sphere centre above the floor at any list build, m: which
    /// lower boxes would have run the same (kept out of the summary, whose
    /// bytes it would change; [`super::neighbor::lid_never_within_reach`]).
    pub top_at_builds: f64,
}

/// Where a run starts.
#[derive(Debug, Clone, Copy)]
pub enum Start<'a> {
    /// A bed at rest (box frame), the primary mass at its static equilibrium, t = 0.
    Bed(&'a [[f64; 3]]),
    /// The end state of a neighbouring run; the drive's phase carries over
    /// ([`super::handoff::resume_time`]).
    Continue(&'a EndState),
    /// A run of the same parameters and spec cut off at a checkpoint
    /// ([`super::checkpoint`]): it goes on exactly as the uncut run would
    /// have, to the bit.
    Resume(&'a super::checkpoint::Checkpoint),
}

/// Collects samples inside the window (kept in a checkpoint).
#[derive(Clone, Serialize, Deserialize)]
pub(super) struct Recorder {
    window: (f64, f64),
    last_impulse: f64,
    last_t: f64,
    pub(super) series: TimeSeries,
}

impl Recorder {
    /// A recorder of the samples with t in `window`, s, for a run starting at `t_start`, s.
    pub(super) fn new(window: (f64, f64), t_start: f64) -> Recorder {
        Recorder { window, last_impulse: 0.0, last_t: t_start, series: TimeSeries::default() }
    }

    pub(super) fn sample(&mut self, sim: &Simulation) {
        let interval = sim.t - self.last_t;
        let f = if interval > 0.0 { (sim.acc.impulse_part - self.last_impulse) / interval } else { sim.f_part };
        self.last_t = sim.t;
        self.last_impulse = sim.acc.impulse_part;
        if sim.t < self.window.0 - 1e-12 || sim.t > self.window.1 + 1e-12 {
            return;
        }
        let s = &mut self.series;
        s.t.push(sim.t);
        s.z.push(sim.boxs.z);
        s.zdot.push(sim.boxs.v);
        s.u.push(sim.base(sim.t).0);
        s.f_part.push(f);
        let (lo, hi) = if sim.particles.is_empty() { (f64::NAN, f64::NAN) } else { sim.bed_extent() };
        s.z_low.push(lo);
        s.z_high.push(hi);
        let (t, rot) = sim.kinetic_energy();
        s.ke.push(t + rot);
    }
}

/// Takes a snapshot of the current particle state.
pub fn snapshot(sim: &Simulation) -> Snapshot {
    let p = &sim.particles;
    let v = sim.velocities();
    let q = if p.q.is_empty() {
        None
    } else {
        Some([
            p.q.iter().map(|q| q.w).collect(),
            p.q.iter().map(|q| q.i).collect(),
            p.q.iter().map(|q| q.j).collect(),
            p.q.iter().map(|q| q.k).collect(),
        ])
    };
    Snapshot {
        t: sim.t,
        x: p.x.clone(),
        y: p.y.clone(),
        z: p.z.iter().map(|z| z - sim.boxs.z).collect(),
        vx: v.vx,
        vy: v.vy,
        vz: v.vz,
        wx: v.wx,
        wy: v.wy,
        wz: v.wz,
        q,
    }
}

