//! The hand-off between the runs of one FRF curve (issue 6's "start each
//! frequency from the steady state of its neighbour"): the [`EndState`] a run
//! leaves — particles, the primary mass, the time and the drive frequency —
//! and the start time of the next run, chosen so that the drive's phase
//! carries over. Written by [`super::record`] (`RunSpec::keep_end`), stored
//! by the experiment's dem stage as `end.parquet` ([`crate::io`]), read back
//! by [`super::Simulation::resume`].

use std::f64::consts::PI;

use super::engine::Simulation;

/// The state at the end of a run (box frame: floor at z = 0).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EndState {
    /// Time, s.
    pub t: f64,
    /// Drive frequency of the run, Hz.
    pub f: f64,
    /// Primary-mass displacement z, m, and velocity ż, m/s.
    pub box_z: f64,
    pub box_v: f64,
    /// Positions, m (box frame).
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// Whole-step velocities, m/s.
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub vz: Vec<f64>,
    /// Whole-step angular velocities, rad/s.
    pub wx: Vec<f64>,
    pub wy: Vec<f64>,
    pub wz: Vec<f64>,
}

/// The end state of `sim`: whole-step velocities, so that a run resumed from
/// it starts exactly as a run from given initial conditions.
pub fn end_state(sim: &Simulation) -> EndState {
    let p = &sim.particles;
    let v = sim.velocities();
    EndState {
        t: sim.t,
        f: sim.params.drive.omega() / (2.0 * PI),
        box_z: sim.boxs.z,
        box_v: sim.boxs.v,
        x: p.x.clone(),
        y: p.y.clone(),
        z: p.z.iter().map(|z| z - sim.boxs.z).collect(),
        vx: v.vx,
        vy: v.vy,
        vz: v.vz,
        wx: v.wx,
        wy: v.wy,
        wz: v.wz,
    }
}

/// The start time, s, of a run at `f` Hz that continues from `end`: the
/// phase of the drive (ω t for u = U cos ωt, or the shaker's sin ωt) at the
/// end, φ = 2π·frac(f_end t_end), carried over, t₀ = frac(f_end t_end)/f, in
/// [0, 1/f). The base displacement is continuous across the hand-off; its
/// velocity scales by f/f_end.
pub fn resume_time(end: &EndState, f: f64) -> f64 {
    let cycles = end.f * end.t;
    (cycles - cycles.floor()) / f
}
