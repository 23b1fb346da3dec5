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
    /// at the free-fall speed from the top of the dilute fill, within the
    /// friction guard; neither the run's δt nor its guards
    /// (`time.min_steps_per_contact`, a check on the run) play a part, so the
    /// deposit stage's key holds everything the settling reads. The settled
    /// bed is a static equilibrium, which does not depend on δt.
    pub dt: Option<f64>,
}

impl DepositionParams {
    /// The ranges of every field, checked when a scene is read (so `pdlab
    /// status` and `--dry-run` catch them) and again by [`deposit`].
    pub fn validate(&self) -> Result<(), DemError> {
        if !(self.fill_fraction > 0.0 && self.fill_fraction < 0.4) {
            return Err(DemError::invalid("deposition.fill_fraction", self.fill_fraction, "use a packing fraction of the dilute start in (0, 0.4), e.g. 0.15 (the default)"));
        }
        for (f, v) in [("deposition.v_rest", self.v_rest), ("deposition.check_interval", self.check_interval), ("deposition.max_time", self.max_time)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(DemError::invalid(f, v, "must be a finite number > 0"));
            }
        }
        if self.hold == 0 {
            return Err(DemError::invalid("deposition.hold", self.hold, "must be at least 1 (consecutive checks at rest; default 5)"));
        }
        if let Some(dt) = self.dt {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(DemError::invalid("deposition.dt", dt, "must be a finite number > 0 s, or left out to choose one"));
            }
        }
        Ok(())
    }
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
/// in Lx × Ly × height: by random sequential addition, and where that stalls
/// (near its jamming limit: at the paper's fill of 0.3 in its 36.75 mm box,
/// 25 of seeds 1–40 do, and every seed from 0.33 on), on a jittered lattice
/// drawn from the same stream.
///
/// The fallback runs only where the first method fails within its budget
/// (10 000 attempts a sphere), so every arrangement the first method places
/// is the one it always placed, and the deposit stage's version did not
/// change with it (2026-12-20): no cached bed came from a seed that fails.
pub fn dilute_arrangement(p: &Params, height: f64, seed: u64) -> Result<Vec<[f64; 3]>, DemError> {
    let mut rng = crate::random::Stream::seeded(seed);
    let max_attempts = 10_000 * p.n.max(1);
    if let Some(pos) = random_sequential(p, height, &mut rng, max_attempts) {
        return Ok(pos);
    }
    jittered_lattice(p, height, &mut rng).map_err(|capacity| DemError::PlacementFailed { n: p.n, attempts: max_attempts, capacity })
}

/// The height of the dilute fill at packing `fill`, m: the spheres'
/// volume over fill × Lx Ly, plus 2.2 of the largest R.
pub fn fill_height(p: &Params, fill: f64) -> f64 {
    match &p.species {
        None => {
            let vs = 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3);
            p.n as f64 * vs / (fill * p.geom.lx * p.geom.ly) + 2.2 * p.radius
        }
        Some(list) => {
            let v: f64 = list.iter().map(|s| s.n as f64 * s.volume()).sum();
            v / (fill * p.geom.lx * p.geom.ly) + 2.2 * p.radius
        }
    }
}

/// Random sequential addition: uniform draws, each kept if it is at least
/// 2.1 R from every sphere kept so far; None after `max_attempts` draws.
/// With species, sphere i (in index order, species by species) is kept
/// 1.05 (R_i + R_j) from every sphere j kept and 1.05 R_i from the walls.
fn random_sequential(p: &Params, height: f64, rng: &mut crate::random::Stream, max_attempts: usize) -> Option<Vec<[f64; 3]>> {
    // one size: 1.05 (R + R) is 2.1 R to the bit (2 × 1.05 is 2.1 in
    // binary, and doubling is exact), so its beds are those it always placed
    let radii = p.radii();
    let mut pos: Vec<[f64; 3]> = Vec::with_capacity(p.n);
    let mut attempts = 0;
    while pos.len() < p.n {
        attempts += 1;
        if attempts > max_attempts {
            return None;
        }
        let ri = radii[pos.len()];
        let m = 1.05 * ri;
        let q = [
            rng.uniform(m, p.geom.lx - m),
            rng.uniform(m, p.geom.ly - m),
            rng.uniform(m, height - m),
        ];
        let free = pos.iter().zip(&radii).all(|(o, &rj)| {
            let d = 1.05 * (ri + rj);
            (o[0] - q[0]).powi(2) + (o[1] - q[1]).powi(2) + (o[2] - q[2]).powi(2) >= d * d
        });
        if free {
            pos.push(q);
        }
    }
    Some(pos)
}

/// `n` of the sites of the simple lattice with the most sites a line that
/// fit the centres' range [1.05 R, L − 1.05 R] at spacing s ≥ 2.1 R with a
/// jitter of ±(s − 2.1 R)/2 on each axis inside it, chosen at random, each
/// moved at random within that jitter (so two sites a lattice step apart on
/// some axis stay 2.1 R apart there, and every centre stays in its range).
/// Err(the lattice's number of sites) where it has fewer than `n`. With
/// species, R is the largest radius: every pair then stays 1.05 (R_i + R_j)
/// apart, every sphere 1.05 R_i from the walls.
fn jittered_lattice(p: &Params, height: f64, rng: &mut crate::random::Stream) -> Result<Vec<[f64; 3]>, usize> {
    let (m, d) = (1.05 * p.radius, 2.1 * p.radius);
    // per axis: sites k, spacing s, the jitter's half-width a; the sites at
    // m + a + i s, so that (k − 1) s + 2a = range exactly
    let axis = |len: f64| -> (usize, f64, f64) {
        let range = len - 2.0 * m;
        if range < 0.0 {
            return (0, 0.0, 0.0);
        }
        let k = (range / d).floor() as usize + 1;
        let s = (range + d) / k as f64;
        (k, s, 0.5 * (s - d).max(0.0))
    };
    let ax = [axis(p.geom.lx), axis(p.geom.ly), axis(height)];
    let capacity = ax[0].0 * ax[1].0 * ax[2].0;
    if capacity < p.n {
        return Err(capacity);
    }
    let mut sites: Vec<usize> = (0..capacity).collect();
    rng.shuffle(&mut sites);
    let centre = |i: usize, (_, s, a): (usize, f64, f64)| m + a + i as f64 * s;
    Ok(sites[..p.n]
        .iter()
        .map(|&site| {
            let idx = [site % ax[0].0, (site / ax[0].0) % ax[1].0, site / (ax[0].0 * ax[1].0)];
            std::array::from_fn(|j| {
                let c = centre(idx[j], ax[j]);
                let a = ax[j].2;
                if a > 0.0 { c + rng.uniform(-a, a) } else { c }
            })
        })
        .collect())
}

/// Steps per Hertz contact time of the default settling step: 50, above the
/// runs' guard (`time.min_steps_per_contact`, default 30). Fixed, not read
/// from the guard: until 2026-12-20 a guard above 50 set this step without
/// entering the deposit key (every shipped experiment leaves it at 30).
const SETTLE_STEPS_PER_CONTACT: f64 = 50.0;

/// 1/[`SETTLE_STEPS_PER_CONTACT`] of the shortest Hertz contact time at the
/// free-fall speed over `height` (sphere–sphere and sphere–wall), capped by
/// the tangential damping time; the default settling step.
fn auto_step(p: &Params, height: f64) -> f64 {
    use super::checks::{hertz_contact_time, hertz_peak_overlap};
    let v = (2.0 * p.gravity * height).sqrt().max(1e-3);
    let mut dt = f64::INFINITY;
    for k in p.contact_kinds() {
        let (m_eff, kn) = (k.m_eff, k.consts.kn);
        dt = dt.min(hertz_contact_time(m_eff, kn, v) / SETTLE_STEPS_PER_CONTACT);
        let gs = k.consts.gamma_s * hertz_peak_overlap(m_eff, kn, v).sqrt();
        if gs > 0.0 {
            dt = dt.min(0.5 * 2.0 / 7.0 * m_eff / gs);
        }
    }
    dt
}

/// Deposits the particles of `p` (its box height, drive and orientation
/// options are ignored) and returns the settled bed.
pub fn deposit(p: &Params, dp: &DepositionParams) -> Result<Bed, DemError> {
    dp.validate()?;
    let height = fill_height(p, dp.fill_fraction);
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
    let pos = dilute_arrangement(&q, height, dp.seed).map_err(|e| match e {
        DemError::PlacementFailed { n, attempts, capacity } => DemError::invalid(
            "deposition.fill_fraction",
            dp.fill_fraction,
            &format!("{n} spheres fit no dilute arrangement this dense (random addition stalled after {attempts} attempts, and the jittered lattice of its height has {capacity} sites); lower it"),
        ),
        other => other,
    })?;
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
            let top = p.bed_top(&positions);
            let mean = positions.iter().map(|q| q[2]).sum::<f64>() / positions.len().max(1) as f64;
            return Ok(Bed { positions, top, height: 2.0 * mean, settle_time: sim.t, steps: sim.steps, final_speed: vmax });
        }
    }
    Err(DemError::NotSettled { max_time: dp.max_time, max_speed: vmax, v_rest: dp.v_rest })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's box, 250 spheres, and the height of the dilute fill `fill`.
    fn paper_fill(fill: f64) -> (Params, f64) {
        let p = Params::paper(0.3, 7.6, Drive::Fixed);
        let vs = 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3);
        let h = p.n as f64 * vs / (fill * p.geom.lx * p.geom.ly) + 2.2 * p.radius;
        (p, h)
    }

    /// The smallest centre distance / R; panics if a centre leaves its range.
    fn min_gap(p: &Params, pos: &[[f64; 3]], h: f64) -> f64 {
        let m = 1.05 * p.radius;
        let mut dmin = f64::INFINITY;
        for (i, a) in pos.iter().enumerate() {
            for (j, hi) in [p.geom.lx, p.geom.ly, h].into_iter().enumerate() {
                assert!(a[j] >= m * (1.0 - 1e-12) && a[j] <= hi - m * (1.0 - 1e-12), "{a:?} outside [{m}, {hi} - {m}]");
            }
            for b in &pos[..i] {
                dmin = dmin.min(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt());
            }
        }
        dmin / p.radius
    }

    #[test]
    fn a_stalled_random_addition_falls_back_to_a_jittered_lattice() {
        // seed 4 at the paper's fill of 0.3 stalls random addition (as 25 of
        // seeds 1-40 do); 0.35 stalls every seed
        for (fill, seed) in [(0.3, 4), (0.35, 1), (0.35, 2)] {
            let (p, h) = paper_fill(fill);
            let mut rng = crate::random::Stream::seeded(seed);
            assert!(random_sequential(&p, h, &mut rng, 10_000 * p.n).is_none(), "fill {fill}, seed {seed}: no longer stalls; pick a seed that does");
            let pos = dilute_arrangement(&p, h, seed).unwrap();
            assert_eq!(pos.len(), p.n);
            let gap = min_gap(&p, &pos, h);
            assert!(gap >= 2.1 * (1.0 - 1e-12), "fill {fill}, seed {seed}: centres {gap} R apart, under 2.1 R");
            // random: another seed gives another arrangement
            assert_ne!(pos, dilute_arrangement(&p, h, seed + 10).unwrap());
        }
    }

    #[test]
    fn an_arrangement_random_addition_places_is_unchanged_by_the_fallback() {
        // seed 1 at 0.3 is placed by random addition: the bed every cached
        // deposition of that seed holds
        let (p, h) = paper_fill(0.3);
        let mut rng = crate::random::Stream::seeded(1);
        let direct = random_sequential(&p, h, &mut rng, 10_000 * p.n).expect("seed 1 at 0.3 places by random addition");
        assert_eq!(dilute_arrangement(&p, h, 1).unwrap(), direct);
        assert!(min_gap(&p, &direct, h) >= 2.1);
    }

    #[test]
    fn a_fill_no_lattice_holds_names_the_field_and_the_fix() {
        let p = Params::paper(0.3, 7.6, Drive::Fixed);
        let dp = DepositionParams { fill_fraction: 0.39, ..DepositionParams::default() };
        let e = deposit(&p, &dp).expect_err("250 spheres at fill 0.39 must not place").to_string();
        assert!(e.contains("deposition.fill_fraction") && e.contains("0.39") && e.contains("225 sites") && e.contains("lower it"), "{e}");
    }
}

