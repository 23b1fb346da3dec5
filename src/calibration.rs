//! How fast this machine runs the DEM, against the machine the cost prior of
//! [`crate::experiment::status::prior_s_per_step`] was fitted on (machine A
//! of the README), measured in a fraction of a second. `pdlab status` and
//! `pdlab run --dry-run` use it to scale their estimate when the cache holds
//! no run of this CPU to calibrate on (a fresh clone, a new machine): the
//! prior alone was 1.6 times too high on machine B.
//!
//! The scene: the paper's 250 spheres and δt in a fixed box, stacked as a
//! lattice (square layers of 6 × 6 alternating with 5 × 5 layers in their
//! hollows, each sphere touching the four below it: a bed 0.04 m high, as
//! the deposited one), loaded by gravity: it rings as it settles, with
//! 600–940 active contacts a step (the same sequence on every machine),
//! about the work of the benchmark's bed at rest. No deposition is needed,
//! so the whole measurement takes about half a second. Timing is read from
//! the clock, so nothing it returns may enter a key or a written result; it
//! only scales a printed estimate.

use std::time::Instant;

use crate::dem::{Drive, Params, Simulation};

/// Seconds per step of the calibration scene on machine A, as [`factor`]
/// measures it. Machine A is not at hand: this is machine B's
/// (19.6 µs: the fastest of three [`measure`] calls, whose single values on
/// 2026-12-14 were 19.3–21.4 µs with bursts to 27.6 in 45 calls) divided by
/// B's speed relative to A on the whole default study (3286 core-seconds
/// against 5334 for the same 260 runs: 0.616).
pub const MACHINE_A_S_PER_STEP: f64 = 19.6e-6 / 0.616;

/// The calibration scene: the paper's grains and step, Lz = 0.1225 m, a
/// fixed box.
pub fn scene() -> (Params, Vec<[f64; 3]>) {
    let p = Params::paper(0.1225, 7.6, Drive::Fixed);
    let r = p.radius;
    let d = 2.0 * r;
    let dz = std::f64::consts::SQRT_2 * r;
    let mut pos = Vec::with_capacity(p.n);
    let mut layer = 0usize;
    while pos.len() < p.n {
        // even layers: 6 × 6 from x = R; odd layers: 5 × 5 in the hollows
        let (k, x0) = if layer % 2 == 0 { (6, r) } else { (5, d) };
        let z = r + layer as f64 * dz;
        for iy in 0..k {
            for ix in 0..k {
                if pos.len() < p.n {
                    pos.push([x0 + d * ix as f64, x0 + d * iy as f64, z]);
                }
            }
        }
        layer += 1;
    }
    (p, pos)
}

/// Runs the calibration scene: 500 steps to let gravity load the contacts,
/// then twenty segments of 250 steps; returns the fastest segment's seconds per
/// step (interruptions only ever add time, so the fastest is the machine's
/// speed) and the mean active contacts per step.
pub fn measure() -> Result<(f64, f64), crate::dem::DemError> {
    let (p, pos) = scene();
    let mut sim = Simulation::new(p, &pos)?;
    sim.run(500, u64::MAX, |_| {})?;
    let c0 = sim.acc.contact_evals;
    let mut fastest = f64::INFINITY;
    for _ in 0..20 {
        let t0 = Instant::now();
        sim.run(250, u64::MAX, |_| {})?;
        fastest = fastest.min(t0.elapsed().as_secs_f64() / 250.0);
    }
    Ok((fastest, (sim.acc.contact_evals - c0) as f64 / 5000.0))
}

/// This machine's time over machine A's on the calibration scene (about
/// 0.62 on machine B): the fastest of at least three [`measure`] calls
/// (about 0.5 s), so that a burst of another process's load is not read as
/// the machine's speed, and more, up to eight, while the fastest still
/// improves by more than 3%: a CPU woken from idle runs the first calls
/// slower (on machine B the first `pdlab status` after a pause read 0.90
/// with three calls alone, the following ones 0.61–0.64).
pub fn factor() -> Result<f64, crate::dem::DemError> {
    let mut best = f64::INFINITY;
    for call in 0..8 {
        let t = measure()?.0;
        let improved = t < 0.97 * best;
        best = best.min(t);
        if call >= 2 && !improved {
            break;
        }
    }
    Ok(best / MACHINE_A_S_PER_STEP)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scene is a valid start (no overlap beyond a static contact, inside
    /// the box), and loaded by gravity it carries the contacts of a bed at
    /// rest: what the factor is meant to time.
    #[test]
    fn the_calibration_scene_is_a_bed_of_resting_contacts() {
        let (p, pos) = scene();
        assert_eq!(pos.len(), 250);
        let top = pos.iter().map(|q| q[2]).fold(0.0, f64::max) + p.radius;
        assert!((0.035..0.045).contains(&top), "bed height {top}");
        let (s, contacts) = measure().unwrap();
        assert!(s.is_finite() && s > 0.0);
        // 214 upper spheres on four below, plus the floor's 36: ~890
        assert!((600.0..1000.0).contains(&contacts), "{contacts} contacts per step");
    }
}
