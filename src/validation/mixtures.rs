//! Cases of beds of several species (`particles.species`): the contact law
//! between spheres of unequal size and density against Hertz theory with
//! the reduced mass and radius, the viscoelastic restitution of such a pair
//! against [`super::theory`] (ε depends on them only through D), the
//! angular momentum of an oblique frictional collision of unequal spheres
//! (which checks each sphere's own lever arm), the energy of a conservative
//! bouncing mixture, and the weight of a settled binary bed.

use super::theory::{damping_parameter, restitution};
use super::{Check, Resolution};
use crate::dem::checks::{hertz_contact_time, hertz_peak_overlap};
use crate::dem::deposit::{deposit, DepositionParams};
use crate::dem::species::{reduced, Species};
use crate::dem::{DemError, Drive, Material, Params, Simulation};

/// The large and small species of the cases: the paper's 3 mm steel and a
/// 1.5 mm sphere of density 2500 kg/m³ (glass), one material for both.
pub fn pair_species() -> [Species; 2] {
    [Species { n: 1, radius: 0.003, density: 8030.0, material: None }, Species { n: 1, radius: 0.0015, density: 2500.0, material: None }]
}

/// `species` in the fixed 0.1 m box without gravity of
/// `collisions::two_body`, at step `dt`, impacts up to `v`.
pub fn mixed(species: &[Species], material: Material, v: f64, dt: f64) -> Params {
    let mut p = super::collisions::two_body(species.iter().map(|s| s.n).sum(), material, v, dt);
    p.radius = species.iter().map(|s| s.radius).fold(0.0, f64::max);
    p.species = Some(species.to_vec());
    p
}

/// Outcome of a head-on collision of two species.
pub(super) struct Collision {
    pub contact_time: f64,
    pub peak_overlap: f64,
    pub restitution: f64,
    /// Total momentum after, over m_eff v.
    pub momentum: f64,
    pub m_eff: f64,
    pub kn: f64,
}

/// The large sphere against the small one head-on at relative speed `v`,
/// centre of mass at rest, `steps` steps per Hertz contact time.
fn head_on(material: Material, v: f64, steps: f64) -> Result<Collision, DemError> {
    let [a, b] = pair_species();
    let r_eff = reduced(a.mass(), a.radius, b.mass(), b.radius).1;
    let kn = mixed(&[a, b], material, v, 1.0).stiffness(r_eff);
    head_on_of([a, b], material, kn, v, steps)
}

/// Sphere `a` against sphere `b` head-on at relative speed `v` in a scene of
/// `material`, centre of mass at rest, `steps` steps per the Hertz contact
/// time of stiffness `kn` (the reference's, N m⁻³ᐟ²).
pub(super) fn head_on_of([a, b]: [Species; 2], material: Material, kn: f64, v: f64, steps: f64) -> Result<Collision, DemError> {
    head_on_scene(mixed(&[a, b], material, v, 1.0), [a, b], kn, v, steps)
}

/// As [`head_on_of`], in the scene `p` of the two spheres of `a` and `b`
/// (its δt is set here).
pub(super) fn head_on_scene(mut p: Params, [a, b]: [Species; 2], kn: f64, v: f64, steps: f64) -> Result<Collision, DemError> {
    let (ma, mb) = (a.mass(), b.mass());
    let m_eff = reduced(ma, a.radius, mb, b.radius).0;
    let dt = hertz_contact_time(m_eff, kn, v) / steps;
    p.dt = dt;
    let gap = 5.0 * v * dt;
    let pos = [[0.05 - a.radius - gap / 2.0, 0.05, 0.05], [0.05 + b.radius + gap / 2.0, 0.05, 0.05]];
    let (va, vb) = (v * mb / (ma + mb), -v * ma / (ma + mb));
    let mut sim = Simulation::with_velocities(p, &pos, Some(&[[va, 0.0, 0.0], [vb, 0.0, 0.0]]))?;
    let overlap = |s: &Simulation| (a.radius + b.radius) - (s.particles.x[1] - s.particles.x[0]);
    let (n_in, peak) = super::collisions::through_contact(&mut sim, (10.0 * steps) as u64, overlap)?;
    let (ua, ub) = (sim.velocity(0).0[0], sim.velocity(1).0[0]);
    Ok(Collision {
        contact_time: n_in as f64 * dt,
        peak_overlap: peak,
        restitution: (ub - ua) / v,
        momentum: (ma * ua + mb * ub) / (m_eff * v),
        m_eff,
        kn,
    })
}

/// Unequal spheres head-on: elastic at 0.1 and 1 m/s (t_c and α_max within
/// 0.5% of Hertz with the reduced mass and radius, ε = 1 within 1e-5,
/// momentum kept within 1e-9 of m_eff v) and viscoelastic at 0.01, 0.1, 1
/// and 5 m/s (ε within 1e-3 of the converged theory for its D).
pub fn unequal_collisions(res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut out = Vec::new();
    let elastic = Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    let steps = if res == Resolution::Full { 5000.0 } else { 1000.0 };
    for v in [0.1, 1.0] {
        let c = head_on(elastic, v, steps)?;
        out.push(Check::rel(format!("mixture 3/1.5 mm elastic v={v}: contact time [s]"), c.contact_time, hertz_contact_time(c.m_eff, c.kn, v), 5e-3));
        out.push(Check::rel(format!("mixture 3/1.5 mm elastic v={v}: peak overlap [m]"), c.peak_overlap, hertz_peak_overlap(c.m_eff, c.kn, v), 5e-3));
        out.push(Check::abs(format!("mixture 3/1.5 mm elastic v={v}: restitution"), c.restitution, 1.0, 1e-5));
        out.push(Check::abs(format!("mixture 3/1.5 mm elastic v={v}: momentum / m_eff v"), c.momentum, 0.0, 1e-9));
    }
    let visco = Material { gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    for v in [0.01, 0.1, 1.0, 5.0] {
        let c = head_on(visco, v, steps)?;
        let d = damping_parameter(visco.gamma_n, c.kn, c.m_eff, v);
        out.push(Check::abs(format!("mixture 3/1.5 mm viscoelastic v={v} (D={d:.4}): restitution"), c.restitution, restitution(d, true), 1e-3));
    }
    Ok(out)
}

/// Total angular momentum about the origin, z-component, kg m²/s, and the
/// spins' share Σ I ω_z.
fn angular_momentum_z(sim: &Simulation, species: &[Species]) -> (f64, f64) {
    let (mut orbit, mut spin) = (0.0, 0.0);
    for (i, s) in species.iter().enumerate() {
        let (v, w) = sim.velocity(i);
        let (x, y) = (sim.particles.x[i], sim.particles.y[i]);
        let m = s.mass();
        orbit += m * (x * v[1] - y * v[0]);
        spin += 0.4 * m * s.radius * s.radius * w[2];
    }
    (orbit + spin, spin)
}

/// An oblique collision of the two species with the paper's friction and
/// damping, impact parameter half the touching distance, at 1 m/s: the
/// friction spins both spheres, and the total angular momentum changes by
/// less than 1% of the spins' angular momentum (the torques balance the
/// change of orbital momentum only if each sphere's torque has its own
/// radius; what remains is the lever arm's overlap, α/R, of order 1e-3).
pub fn oblique(res: Resolution) -> Result<Vec<Check>, DemError> {
    let [a, b] = pair_species();
    let v = 1.0;
    let (m_eff, r_eff) = reduced(a.mass(), a.radius, b.mass(), b.radius);
    let probe = mixed(&[a, b], Material::paper(), v, 1.0);
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    let dt = hertz_contact_time(m_eff, probe.stiffness(r_eff), v) / steps;
    let d = a.radius + b.radius;
    let gap = 5.0 * v * dt;
    let pos = [[0.05, 0.05, 0.05], [0.05 + d * 0.75f64.sqrt() + gap, 0.05 + 0.5 * d, 0.05]];
    let sp = [a, b];
    let mut sim = Simulation::with_velocities(mixed(&sp, Material::paper(), v, dt), &pos, Some(&[[0.0, 0.0, 0.0], [-v, 0.0, 0.0]]))?;
    let (l0, _) = angular_momentum_z(&sim, &sp);
    sim.run((20.0 * steps) as u64, u64::MAX, |_| {})?;
    let (l1, spin) = angular_momentum_z(&sim, &sp);
    let mut out = vec![Check::abs("mixture oblique collision: |dL_z| / |L_spin|", (l1 - l0).abs() / spin.abs(), 0.0, 1e-2)];
    // the friction must have acted for the check to mean anything
    out.push(Check::rel("mixture oblique collision: L_spin / L_z(0), at least", (spin / l0).abs().min(0.01), 0.01, 1e-9));
    Ok(out)
}

/// A conservative bouncing mixture (γ_n = γ_s = μ = 0): 20 large and 40
/// small spheres on a dilute lattice with random velocities in the fixed
/// box, 2e4 steps at 1/50 of the shortest contact time at 1 m/s: the total
/// energy within 1e-5 of the initial kinetic energy at every step.
pub fn energy(res: Resolution) -> Result<Vec<Check>, DemError> {
    let [a, b] = pair_species();
    let mat = Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    bouncing([Species { n: 20, ..a }, Species { n: 40, ..b }], mat, "conservative bouncing mixture", 50.0, res)
}

/// As [`energy`] for the species `sp` (20 and 40 of them) in a scene of
/// `mat` (conservative: every material involved without damping or
/// friction), at 1/`per_contact` of the shortest contact time, checks named
/// after `what`.
pub(super) fn bouncing(sp: [Species; 2], mat: Material, what: &str, per_contact: f64, res: Resolution) -> Result<Vec<Check>, DemError> {
    let probe = mixed(&sp, mat, 1.0, 1.0);
    let tc = crate::dem::checks::contact_times(&probe, 1.0).0;
    let mut p = mixed(&sp, mat, 1.0, tc / per_contact);
    p.geom = crate::dem::params::BoxGeom { lx: 0.03, ly: 0.03, lz: 0.03 };
    let mut rng = crate::random::Stream::seeded(5);
    // a 4 x 4 x 4 lattice of 7 mm spacing: no sphere touches another or a wall
    let pos: Vec<[f64; 3]> = (0..p.n).map(|k| [0.0045 + 0.007 * (k % 4) as f64, 0.0045 + 0.007 * ((k / 4) % 4) as f64, 0.0045 + 0.007 * (k / 16) as f64]).collect();
    let vel: Vec<[f64; 3]> = (0..p.n).map(|_| [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)]).collect();
    let mut sim = Simulation::with_velocities(p, &pos, Some(&vel))?;
    let e0 = sim.energy();
    let steps = if res == Resolution::Full { 100_000 } else { 20_000 };
    let mut worst = 0.0f64;
    sim.run(steps, 1, |s| worst = worst.max((s.energy().total() - e0.total()).abs()))?;
    let collisions = sim.acc.contact_evals;
    Ok(vec![
        Check::abs(format!("{what}, {steps} steps (every step): max |dE| / E_kin(0)"), worst / e0.kinetic, 0.0, 1e-5),
        // the spheres must have met for the check to mean anything
        Check::rel(format!("{what}: contact evaluations, at least 100"), (collisions as f64).min(100.0), 100.0, 1e-9),
    ])
}

/// A settled binary bed (the large and small species, 40 and 80 of them, in
/// the paper's box) at rest: the mean F_part over 0.02 s is minus its weight
/// within 0.1%. The paper's steel at full resolution; at the test suite's,
/// grains 1000 times softer (`material.softening`: E/1000, γ × 1000^(−3/5))
/// at a step 1000^(2/5) times longer, which leave the weight unchanged.
pub fn static_bed(res: Resolution) -> Result<Vec<Check>, DemError> {
    let [a, b] = pair_species();
    settled(vec![Species { n: 40, ..a }, Species { n: 80, ..b }], "static binary bed of 40 + 80", res)
}

/// As [`static_bed`] for the species `sp` in the paper's box and steel
/// walls, softened alike at the test suite's resolution; the check named
/// after `what`.
pub(super) fn settled(mut sp: Vec<Species>, what: &str, res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    p.n = sp.iter().map(|s| s.n).sum();
    if res == Resolution::Quick {
        let s: f64 = 1000.0;
        p.material = p.material.softened(s, s.powf(-0.6));
        for x in &mut sp {
            x.material = x.material.map(|m| m.softened(s, s.powf(-0.6)));
        }
        p.dt *= s.powf(0.4);
        p.guards.max_overlap = 0.45;
    }
    p.radius = sp.iter().map(|s| s.radius).fold(0.0, f64::max);
    p.species = Some(sp);
    let bed = deposit(&p, &DepositionParams::default())?;
    let mut sim = Simulation::new(p.clone(), &bed.positions)?;
    let t = 0.02;
    sim.run((t / p.dt).round() as u64, u64::MAX, |_| {})?;
    let mean = sim.acc.impulse_part / sim.t;
    let weight = p.total_particle_mass() * p.gravity;
    Ok(vec![Check::rel(format!("{what}: mean F_part / (-m_p g)"), -mean / weight, 1.0, 1e-3)])
}
