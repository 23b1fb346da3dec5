//! Whole-system cases: the empty box against the analytic steady response
//! (paper Eq. 5 with M and C), energy conservation of a conservative bouncing
//! bed, the energy balance of the driven dissipative system at the paper's δt,
//! and the weight of a deposited bed at rest.


use super::{bed, Check, Resolution};
use crate::dem::checks::sdof_transmissibility;
use crate::dem::{DemError, Drive, Material, Params, Simulation};

/// Empty box, coupled, from rest: the steady amplitude (half peak-to-peak of
/// z over the last whole periods) against Eq. 5, within 1e-4 at 0.5, 5,
/// 14.5, 20 and 30 Hz.
pub fn empty_box(res: Resolution) -> Result<Vec<Check>, DemError> {
    let dt = if res == Resolution::Full { 1e-6 } else { 1e-5 };
    let mut out = Vec::new();
    for f in [0.5, 5.0, 14.5, 20.0, 30.0] {
        let mut p = Params::paper(0.1225, 7.6, Drive::Coupled { f, u: 0.0045 });
        p.n = 0;
        p.dt = dt;
        let t_end = 12.0;
        let periods = ((2.0 * f).floor()).max(1.0);
        let t_start = t_end - periods / f;
        let mut sim = Simulation::new(p.clone(), &[])?;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        sim.run((t_end / dt).round() as u64, 1, |s| {
            if s.t >= t_start {
                lo = lo.min(s.boxs.z);
                hi = hi.max(s.boxs.z);
            }
        })?;
        let x = 0.5 * (hi - lo);
        let reference = 0.0045 * sdof_transmissibility(p.sdof.m, p.sdof.k, p.sdof.c, 2.0 * std::f64::consts::PI * f);
        out.push(Check::rel(format!("empty box f={f} Hz: amplitude X [m]"), x, reference, 1e-4));
    }
    Ok(out)
}

/// A bed with random velocities (seeded), box on a spring without dashpot or
/// drive: conservative material, 1e5 steps at the paper's δt; and the paper's
/// material driven at 15 Hz for 0.1 s: ΔE + dissipated = work of the base.
pub fn energy(res: Resolution) -> Result<Vec<Check>, DemError> {
    let (p0, b) = bed(res)?;
    let mut out = Vec::new();

    // conservative: γ_n = γ_s = μ = 0, C = 0, U = 0
    let mut p = p0.clone();
    p.material = Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    p.sdof.c = 0.0;
    p.drive = Drive::Coupled { f: 15.0, u: 0.0 };
    p.guards.max_impact_speed = Some(1.0);
    let mut rng = crate::random::Stream::seeded(3);
    let vel: Vec<[f64; 3]> =
        (0..p.n).map(|_| [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)]).collect();
    let mut sim = Simulation::with_velocities(p, &b.positions, Some(&vel))?;
    let e0 = sim.energy();
    let scale = e0.kinetic + e0.elastic + e0.box_kinetic + e0.spring;
    let mut worst = 0.0f64;
    // every step, so no peak between samples escapes the check
    sim.run(100_000, 1, |s| worst = worst.max((s.energy().total() - e0.total()).abs()))?;
    out.push(Check::abs("conservative bouncing bed, 1e5 steps (every step): max |dE| / E_kin+el(0)", worst / scale, 0.0, 1e-5));

    // dissipative and driven, paper δt, 0.1 s
    let mut p = p0.clone();
    p.geom.lz = 0.1225;
    p.drive = Drive::Coupled { f: 15.0, u: 0.0045 };
    let mut sim = Simulation::new(p.clone(), &b.positions)?;
    let e0 = sim.energy().total();
    sim.run((0.1 / p.dt).round() as u64, u64::MAX, |_| {})?;
    let de = sim.energy().total() - e0;
    let a = sim.acc;
    let balance = de + a.e_contacts + a.e_dashpot;
    out.push(Check::rel("driven 15 Hz, 0.1 s: dE + dissipated vs base work [J]", balance, a.w_drive, 1e-3));
    Ok(out)
}

/// A deposited bed at rest in a fixed box: mean F_part over 0.01 s equals
/// minus its weight within 0.1%; at full resolution (250 spheres) the bed
/// height is within 5% of the paper's "about 0.039 m".
pub fn static_bed(res: Resolution) -> Result<Vec<Check>, DemError> {
    let (p, b) = bed(res)?;
    let mut sim = Simulation::new(p.clone(), &b.positions)?;
    // the mean of F_part over t differs from the weight by the bed's change of
    // momentum over t (it starts at rest and keeps a small vibration of its
    // contacts): m_p Δv / t, which falls as 1/t. 0.01 s left 9.3e-4 of the
    // 1e-3 tolerance at full resolution; 0.05 s leaves a fifth of it
    let t = if res == Resolution::Full { 0.05 } else { 0.02 };
    sim.run((t / p.dt).round() as u64, u64::MAX, |_| {})?;
    let mean = sim.acc.impulse_part / sim.t;
    let weight = p.total_particle_mass() * p.gravity;
    let mut out = vec![Check::rel(format!("static bed of {}: mean F_part / (-m_p g)", p.n), -mean / weight, 1.0, 1e-3)];
    if p.n == 250 {
        // the paper: "h = 0.039 m the approximate height of the granular bed at rest"
        out.push(Check::rel("bed of 250: height (2 x mean centre height) vs paper h [m]", b.height, 0.039, 0.05));
    }
    Ok(out)
}
