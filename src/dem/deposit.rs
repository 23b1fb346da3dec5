//! Deposition (paper §3): from a dilute random non-overlapping arrangement
//! (seeded), settle under gravity in a fixed box until at rest. The box used
//! here has the run's cross-section and a height set by the dilute fill, not
//! by the run's Lz, so one [`Bed`] serves every box at least as tall as its
//! top (the experiment cache shares one deposition across many Lz).
//!
//! Rest criterion: the largest particle speed stays below `v_rest` at
//! `hold` consecutive checks `check_interval` apart.


use super::engine::Simulation;
use super::error::DemError;
use super::params::{Drive, Params};

/// Deposition settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DepositionParams {
    /// Seed of the random arrangement.
    pub seed: u64,
    /// Packing fraction of the dilute starting arrangement (default 0.15).
    pub fill_fraction: f64,
    /// Rest criterion: largest particle speed, m/s (default 2e-3).
    pub v_rest: f64,
    /// Time between rest checks, s (default 2e-3).
    pub check_interval: f64,
    /// Consecutive checks below `v_rest` (default 5).
    pub hold: u32,
    /// Give up after this long, s (default 3).
    pub max_time: f64,
    /// Time step of the settling, s. `None`: 1/50 of the Hertz contact time
    /// at the free-fall speed from the top of the dilute fill (1/
    /// `checks.min_steps_per_contact` where that asks for more), within the
    /// friction guard; the run's δt plays no part. The settled bed is a static
    /// equilibrium, which does not depend on δt.
    pub dt: Option<f64>,
}

impl Default for DepositionParams {
    fn default() -> Self {
        DepositionParams { seed: 1, fill_fraction: 0.15, v_rest: 2e-3, check_interval: 2e-3, hold: 5, max_time: 3.0, dt: None }
    }
}

/// A settled bed, positions in the box frame (floor at z = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Bed {
    /// Sphere centres, m.
    pub positions: Vec<[f64; 3]>,
    /// Top of the highest sphere above the floor, m (a lid must be above it).
    pub top: f64,
    /// Bed height from the mean packing: top of the sphere volume spread at the
    /// bed's mean centre height (2 × mean centre height), m.
    pub height: f64,
    /// Simulated settling time, s.
    pub settle_time: f64,
    /// Steps taken.
    pub steps: u64,
    /// Largest particle speed at the end, m/s.
    pub final_speed: f64,
}

/// Places `n` spheres at random without overlap (gap 5% of the diameter)
/// in Lx × Ly × height.
pub fn dilute_arrangement(p: &Params, height: f64, seed: u64) -> Result<Vec<[f64; 3]>, DemError> {
    let mut rng = crate::random::Stream::seeded(seed);
    let r = p.radius;
    let m = 1.05 * r;
    let dmin2 = (2.1 * r).powi(2);
    let mut pos: Vec<[f64; 3]> = Vec::with_capacity(p.n);
    let max_attempts = 10_000 * p.n.max(1);
    let mut attempts = 0;
    while pos.len() < p.n {
        attempts += 1;
        if attempts > max_attempts {
            return Err(DemError::PlacementFailed { n: p.n, attempts });
        }
        let q = [
            rng.uniform(m, p.geom.lx - m),
            rng.uniform(m, p.geom.ly - m),
            rng.uniform(m, height - m),
        ];
        let free = pos.iter().all(|o| (o[0] - q[0]).powi(2) + (o[1] - q[1]).powi(2) + (o[2] - q[2]).powi(2) >= dmin2);
        if free {
            pos.push(q);
        }
    }
    Ok(pos)
}

/// 1/50 of the shortest Hertz contact time at the free-fall speed over
/// `height` (sphere–sphere and sphere–wall), capped by the tangential damping
/// time; the default settling step.
fn auto_step(p: &Params, height: f64) -> f64 {
    use super::checks::{hertz_contact_time, hertz_peak_overlap};
    let v = (2.0 * p.gravity * height).sqrt().max(1e-3);
    let m = p.particle_mass();
    let mut dt = f64::INFINITY;
    for (m_eff, kn) in [(0.5 * m, p.kn_pair()), (m, p.kn_wall())] {
        dt = dt.min(hertz_contact_time(m_eff, kn, v) / p.guards.min_steps_per_contact.max(50.0));
        let gs = p.material.gamma_s * hertz_peak_overlap(m_eff, kn, v).sqrt();
        if gs > 0.0 {
            dt = dt.min(0.5 * 2.0 / 7.0 * m_eff / gs);
        }
    }
    dt
}

/// Deposits the particles of `p` (its box height, drive and orientation
/// options are ignored) and returns the settled bed.
pub fn deposit(p: &Params, dp: &DepositionParams) -> Result<Bed, DemError> {
    if !(dp.fill_fraction > 0.0 && dp.fill_fraction < 0.4) {
        return Err(DemError::invalid("deposition.fill_fraction", dp.fill_fraction, "must lie in (0, 0.4)"));
    }
    for (f, v) in [("deposition.v_rest", dp.v_rest), ("deposition.check_interval", dp.check_interval), ("deposition.max_time", dp.max_time)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(DemError::invalid(f, v, "must be a finite number > 0"));
        }
    }
    if dp.hold == 0 {
        return Err(DemError::invalid("deposition.hold", dp.hold, "must be at least 1 (consecutive checks at rest; default 5)"));
    }
    if let Some(dt) = dp.dt {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(DemError::invalid("deposition.dt", dt, "must be a finite number > 0 s, or left out to choose one"));
        }
    }
    let vs = 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3);
    let height = p.n as f64 * vs / (dp.fill_fraction * p.geom.lx * p.geom.ly) + 2.2 * p.radius;
    let mut q = p.clone();
    q.geom.lz = height;
    q.drive = Drive::Fixed;
    q.orientations = false;
    q.adaptive = None;
    q.linear_start = None;
    q.dt = match dp.dt {
        Some(dt) => dt,
        None => auto_step(&q, height),
    };
    let pos = dilute_arrangement(&q, height, dp.seed)?;
    // the settling's step is deposition.dt, not time.dt: say so in its errors
    let mut sim = Simulation::new(q.clone(), &pos).map_err(|e| match e {
        DemError::TimeStepTooLarge { .. } | DemError::FrictionStepTooLarge { .. } => DemError::invalid(
            "deposition.dt",
            format!("{:e} s", q.dt),
            &format!(
                "too large for the settling's contacts: {}; or leave deposition.dt out to choose one",
                e.to_string().replace("time.dt = ", "the step ").replace("time.dt", "deposition.dt")
            ),
        ),
        other => other,
    })?;
    let every = ((dp.check_interval / q.dt).round() as u64).max(1);
    let mut calm = 0;
    let mut vmax = f64::INFINITY;
    while sim.t < dp.max_time {
        sim.run(every, every, |_| {})?;
        vmax = sim.max_speed();
        calm = if vmax < dp.v_rest { calm + 1 } else { 0 };
        if calm >= dp.hold {
            let positions = sim.positions_box_frame();
            let top = positions.iter().map(|q| q[2]).fold(f64::NEG_INFINITY, f64::max) + p.radius;
            let mean = positions.iter().map(|q| q[2]).sum::<f64>() / positions.len().max(1) as f64;
            return Ok(Bed { positions, top, height: 2.0 * mean, settle_time: sim.t, steps: sim.steps, final_speed: vmax });
        }
    }
    Err(DemError::NotSettled { max_time: dp.max_time, max_speed: vmax, v_rest: dp.v_rest })
}
