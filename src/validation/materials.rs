//! Cases of beds of two materials (`particles.species[k].material`): the
//! paper's steel and a glass-like test material, of one size, so that only
//! the materials and the masses differ. Each reference is computed here from
//! the textbook formula, not from pdlab's tables: Hertz's contact time and
//! peak overlap with the effective modulus of two bodies written as
//! 1/E* = (1−ν_a²)/E_a + (1−ν_b²)/E_b (k_n = (4/3) E* √R_eff), the
//! viscoelastic restitution of [`super::theory`] for the pair's damping
//! √(γ_a γ_b), the sliding of a glass sphere on the steel floor at the
//! friction √(μ_a μ_b) (the mixing rules of [`crate::dem::material`]), the
//! energy of a conservative bouncing bed of both and the weight of a
//! settled one.

use super::collisions::through_contact;
use super::mixtures::{bouncing, head_on_of, mixed, settled};
use super::theory::{damping_parameter, restitution};
use super::{Check, Resolution};
use crate::dem::checks::{hertz_contact_time, hertz_peak_overlap};
use crate::dem::species::{reduced, Species};
use crate::dem::{DemError, Material, Simulation};

/// The test material: glass-like elastic constants (E = 63 GPa, ν = 0.23),
/// friction 0.5 and damping below the steel's, so that every mixed constant
/// differs from both of its parts.
pub fn glass() -> Material {
    Material { young: 6.3e10, poisson: 0.23, friction: 0.5, gamma_n: 1.0e3, gamma_s: 3.0e3 }
}

/// A 3 mm steel sphere (the scene's material) and a 3 mm sphere of `own`
/// (density 2500 kg/m³).
fn steel_and(own: Material) -> [Species; 2] {
    [Species { n: 1, radius: 0.003, density: 8030.0, material: None }, Species { n: 1, radius: 0.003, density: 2500.0, material: Some(own) }]
}

/// Hertz's k_n, N m⁻³ᐟ², of bodies of `a` and `b` with reduced radius `r`.
fn hertz_k(a: &Material, b: &Material, r: f64) -> f64 {
    let e_star = 1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
    4.0 / 3.0 * e_star * r.sqrt()
}

/// Steel against glass head-on: elastic at 0.1 and 1 m/s (t_c and α_max
/// within 0.5% of Hertz with E*, ε = 1 within 1e-5) and viscoelastic at
/// 0.01, 0.1, 1 and 5 m/s (ε within 1e-3 of the theory at the pair's D,
/// γ_n = √(γ_steel γ_glass)).
pub fn unlike_collisions(res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut out = Vec::new();
    let steel = Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    let glass0 = Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..glass() };
    let steps = if res == Resolution::Full { 5000.0 } else { 1000.0 };
    let [a, b] = steel_and(glass0);
    let r_eff = reduced(a.mass(), a.radius, b.mass(), b.radius).1;
    for v in [0.1, 1.0] {
        let c = head_on_of([a, b], steel, hertz_k(&steel, &glass0, r_eff), v, steps)?;
        out.push(Check::rel(format!("steel-glass elastic v={v}: contact time [s]"), c.contact_time, hertz_contact_time(c.m_eff, c.kn, v), 5e-3));
        out.push(Check::rel(format!("steel-glass elastic v={v}: peak overlap [m]"), c.peak_overlap, hertz_peak_overlap(c.m_eff, c.kn, v), 5e-3));
        out.push(Check::abs(format!("steel-glass elastic v={v}: restitution"), c.restitution, 1.0, 1e-5));
    }
    let steel = Material { gamma_s: 0.0, friction: 0.0, ..Material::paper() };
    let glass1 = Material { gamma_s: 0.0, friction: 0.0, ..glass() };
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    let gamma = (steel.gamma_n * glass1.gamma_n).sqrt();
    for v in [0.01, 0.1, 1.0, 5.0] {
        let c = head_on_of(steel_and(glass1), steel, hertz_k(&steel, &glass1, r_eff), v, steps)?;
        let d = damping_parameter(gamma, c.kn, c.m_eff, v);
        out.push(Check::abs(format!("steel-glass viscoelastic v={v} (D={d:.4}): restitution"), c.restitution, restitution(d, true), 1e-3));
    }
    Ok(out)
}

/// A glass sphere dropped head-on onto the steel floor (no gravity, at 1
/// m/s): elastic, t_c within 0.5% of Hertz with E* and R_eff = R; with the
/// damping, ε within 1e-3 of the theory at γ_n = √(γ_steel γ_glass).
pub fn on_steel(res: Resolution) -> Result<Vec<Check>, DemError> {
    let v = 1.0;
    let mut out = Vec::new();
    for elastic in [true, false] {
        let strip = |m: Material| if elastic { Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..m } } else { Material { gamma_s: 0.0, friction: 0.0, ..m } };
        let (steel, own) = (strip(Material::paper()), strip(glass()));
        let g = steel_and(own)[1];
        let kn = hertz_k(&own, &steel, g.radius);
        let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
        let dt = hertz_contact_time(g.mass(), kn, v) / steps;
        let gap = 5.0 * v * dt;
        let mut sim = Simulation::with_velocities(mixed(&[g], steel, v, dt), &[[0.05, 0.05, g.radius + gap]], Some(&[[0.0, 0.0, -v]]))?;
        let (n_in, _) = through_contact(&mut sim, (10.0 * steps) as u64, |s| g.radius - s.particles.z[0])?;
        let e = sim.velocity(0).0[2] / v;
        if elastic {
            out.push(Check::rel("glass on a steel wall, elastic v=1: contact time [s]", n_in as f64 * dt, hertz_contact_time(g.mass(), kn, v), 5e-3));
            out.push(Check::abs("glass on a steel wall, elastic v=1: restitution", e, 1.0, 1e-5));
        } else {
            let d = damping_parameter((steel.gamma_n * own.gamma_n).sqrt(), kn, g.mass(), v);
            out.push(Check::abs(format!("glass on a steel wall, viscoelastic v=1 (D={d:.4}): restitution"), e, restitution(d, true), 1e-3));
        }
    }
    Ok(out)
}

/// A glass sphere launched sliding without spin at v₀ = 0.5 m/s on the steel
/// floor: while it slides, its slip speed v − ωR falls at (7/2) μ g, so it
/// halves at t = v₀/(7 μ g) with μ = √(0.3 × 0.5) (within 1%; the steel's
/// μ alone would be 29% late, the glass's 23% early), and it ends rolling
/// at 5/7 v₀ (within 1%).
pub fn sliding(res: Resolution) -> Result<Vec<Check>, DemError> {
    let g = steel_and(glass())[1];
    let mut p = mixed(&[g], Material::paper(), 0.05, if res == Resolution::Full { 8.75e-8 } else { 5e-7 });
    p.gravity = 9.8;
    p.geom.lz = 0.1225;
    let w = p.material;
    let a_eq = (g.mass() * p.gravity / p.contact(&glass(), &w, g.radius).kn).powf(2.0 / 3.0);
    let v0 = 0.5;
    let mu = (w.friction * glass().friction).sqrt();
    let t_half = v0 / (7.0 * mu * p.gravity);
    let mut sim = Simulation::with_velocities(p.clone(), &[[0.005, 0.05, g.radius - a_eq]], Some(&[[v0, 0.0, 0.0]]))?;
    let slip = |s: &Simulation| {
        let (v, om) = s.velocity(0);
        v[0] - om[1] * g.radius
    };
    let (mut t_prev, mut s_prev, mut crossed) = (0.0, slip(&sim), None);
    let n = (3.0 * 2.0 * t_half / p.dt) as u64;
    for _ in 0..n {
        sim.step()?;
        let s = slip(&sim);
        if crossed.is_none() && s <= 0.5 * v0 {
            crossed = Some(t_prev + (s_prev - 0.5 * v0) / (s_prev - s) * (sim.t - t_prev));
        }
        (t_prev, s_prev) = (sim.t, s);
    }
    Ok(vec![
        Check::rel("glass sliding on steel: time to half the slip [s]", crossed.unwrap_or(f64::INFINITY), t_half, 1e-2),
        Check::rel("glass sliding on steel: v / v0 once rolling", sim.velocity(0).0[0] / v0, 5.0 / 7.0, 1e-2),
    ])
}

/// A conservative bouncing bed of 20 steel and 40 glass spheres (every
/// material without damping or friction): energy kept within 1e-5, at 1/200
/// of the shortest contact time, about the paper's δt for its steel at 1
/// m/s. Over 2e4 steps it drifts by 3.5e-5 at 1/50 (the mixture of sizes'
/// step, whose energetic large spheres have longer contacts than its
/// shortest), 5.0e-6 at 1/100 and 1.0e-6 at 1/200: Verlet's error,
/// converging; over 1e5 steps at 1/100, 1.03e-5.
pub fn energy(res: Resolution) -> Result<Vec<Check>, DemError> {
    let none = |m: Material| Material { gamma_n: 0.0, gamma_s: 0.0, friction: 0.0, ..m };
    let [a, b] = steel_and(none(glass()));
    bouncing([Species { n: 20, ..a }, Species { n: 40, ..b }], none(Material::paper()), "conservative bouncing steel-glass bed", 200.0, res)
}

/// A settled bed of 60 steel and 60 glass spheres weighs its weight within 0.1%.
pub fn static_bed(res: Resolution) -> Result<Vec<Check>, DemError> {
    let [a, b] = steel_and(glass());
    settled(vec![Species { n: 60, ..a }, Species { n: 60, ..b }], "static steel-glass bed of 60 + 60", res)
}
