//! The hand-off between the runs of one FRF curve (issue 6's "start each
//! frequency from the steady state of its neighbour"): the [`EndState`] a run
//! leaves — particles, the primary mass, the time and the drive frequency —
//! and the start time of the next run, chosen so that the drive's phase
//! carries over. Written by [`super::record`] (`RunSpec::keep_end`), stored
//! by the experiment's dem stage as `end.parquet` ([`crate::io`]), read back
//! by [`super::Simulation::resume`].

use std::f64::consts::PI;

use super::engine::Simulation;
use super::record::{snapshot, Snapshot};

/// The state at the end of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EndState {
    /// Drive frequency of the run, Hz.
    pub f: f64,
    /// Primary-mass displacement z, m, and velocity ż, m/s.
    pub box_z: f64,
    pub box_v: f64,
    /// The particles (box frame, whole-step velocities) and the time, s;
    /// orientations are not carried.
    pub particles: Snapshot,
}

/// The end state of `sim`: whole-step velocities, so that a run resumed from
/// it starts exactly as a run from given initial conditions.
pub fn end_state(sim: &Simulation) -> EndState {
    EndState {
        f: sim.params.drive.omega() / (2.0 * PI),
        box_z: sim.boxs.z,
        box_v: sim.boxs.v,
        particles: Snapshot { q: None, ..snapshot(sim) },
    }
}

/// The start time, s, of a run at `f` Hz that continues from `end`: the
/// phase of the drive (ω t for u = U cos ωt, or the shaker's sin ωt) at the
/// end, φ = 2π·frac(f_end t_end), carried over, t₀ = frac(f_end t_end)/f, in
/// [0, 1/f). The base displacement is continuous across the hand-off; its
/// velocity scales by f/f_end.
pub fn resume_time(end: &EndState, f: f64) -> f64 {
    let cycles = end.f * end.particles.t;
    (cycles - cycles.floor()) / f
}
