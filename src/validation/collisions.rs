//! Two-body cases on the engine: head-on elastic collisions against Hertz
//! theory (contact time, peak overlap, ε = 1), viscoelastic restitution
//! against [`super::theory`], and a sphere sliding on the floor that must end
//! rolling at 5/7 of its launch speed.

use super::theory::{damping_parameter, restitution};
use super::{Check, Resolution};
use crate::dem::checks::{hertz_contact_time, hertz_peak_overlap};
use crate::dem::{DemError, Drive, Material, Params, Simulation};

/// A fixed 0.1 m box without gravity, one or two paper spheres, at step
/// `dt`, impacts up to `v`.
pub(super) fn two_body(n: usize, material: Material, v: f64, dt: f64) -> Params {
    let mut p = Params::paper(0.1, 7.6, Drive::Fixed);
    p.n = n;
    p.geom.lx = 0.1;
    p.geom.ly = 0.1;
    p.material = material;
    p.gravity = 0.0;
    p.dt = dt;
    p.guards.max_impact_speed = Some(v);
    p
}

/// Outcome of one head-on collision.
pub(super) struct Collision {
    pub contact_time: f64,
    pub peak_overlap: f64,
    pub restitution: f64,
    pub m_eff: f64,
    pub kn: f64,
    /// The contact's γ_n, kg s⁻¹ m⁻¹ᐟ².
    pub gamma_n: f64,
}

/// Collides two spheres head-on (`wall` = false) or a sphere with the floor
/// at relative speed `v`, with `steps` steps per Hertz contact time.
fn collide(material: Material, wall: bool, v: f64, steps: f64) -> Result<Collision, DemError> {
    collide_law(material, true, wall, v, steps)
}

/// As [`collide`], with the normal force clamped at zero (`clamp`) or not.
fn collide_law(material: Material, clamp: bool, wall: bool, v: f64, steps: f64) -> Result<Collision, DemError> {
    let mut p = two_body(if wall { 1 } else { 2 }, material, v, 1.0);
    p.law.clamp_normal = clamp;
    collide_scene(p, wall, v, steps)
}

/// Two spheres of `p`'s first species head-on (`wall` = false), or one on
/// the floor, in `p`'s box, at relative speed `v`, `steps` steps per Hertz
/// contact time of the contact's own constants (its δt is set here).
pub(super) fn collide_scene(mut p: Params, wall: bool, v: f64, steps: f64) -> Result<Collision, DemError> {
    let sp = p.species_list()[0];
    let (m_eff, c) = p.kind_consts(0, if wall { None } else { Some(0) });
    p.dt = hertz_contact_time(m_eff, c.kn, v) / steps;
    let r = sp.radius;
    let gap = 5.0 * v * p.dt;
    let (pos, vel) = if wall {
        (vec![[0.05, 0.05, r + gap]], vec![[0.0, 0.0, -v]])
    } else {
        (vec![[0.05 - r - gap / 2.0, 0.05, 0.05], [0.05 + r + gap / 2.0, 0.05, 0.05]], vec![[v / 2.0, 0.0, 0.0], [-v / 2.0, 0.0, 0.0]])
    };
    let dt = p.dt;
    let mut sim = Simulation::with_velocities(p, &pos, Some(&vel))?;
    let overlap = |s: &Simulation| -> f64 {
        let q = &s.particles;
        if wall {
            r - q.z[0]
        } else {
            2.0 * r - (q.x[1] - q.x[0]).abs()
        }
    };
    let (n_in, peak) = through_contact(&mut sim, (10.0 * steps) as u64, overlap)?;
    let e = if wall { sim.velocity(0).0[2] / v } else { (sim.velocity(1).0[0] - sim.velocity(0).0[0]) / v };
    Ok(Collision { contact_time: n_in as f64 * dt, peak_overlap: peak, restitution: e, m_eff, kn: c.kn, gamma_n: c.gamma_n })
}

/// Steps `sim` through one collision, at most `max_steps`: until `overlap`
/// (m, positive in contact) has been positive and is no longer. Returns the
/// steps in contact and the peak overlap, m.
pub(super) fn through_contact(sim: &mut Simulation, max_steps: u64, overlap: impl Fn(&Simulation) -> f64) -> Result<(u64, f64), DemError> {
    let (mut inside, mut n_in, mut peak) = (false, 0u64, 0.0f64);
    for _ in 0..max_steps {
        sim.step()?;
        let a = overlap(sim);
        if a > 0.0 {
            inside = true;
            n_in += 1;
            peak = peak.max(a);
        } else if inside {
            break;
        }
    }
    Ok((n_in, peak))
}

/// Elastic head-on collisions at 1 m/s: t_c and α_max within 0.5%, ε = 1 within 1e-5.
pub fn elastic(res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut mat = Material::paper();
    mat.gamma_n = 0.0;
    mat.gamma_s = 0.0;
    mat.friction = 0.0;
    let steps = if res == Resolution::Full { 5000.0 } else { 1000.0 };
    let mut out = Vec::new();
    for (wall, what) in [(false, "sphere-sphere"), (true, "sphere-wall")] {
        for v in [0.1, 1.0] {
            let c = collide(mat, wall, v, steps)?;
            out.push(Check::rel(
                format!("elastic {what} v={v}: contact time [s]"),
                c.contact_time,
                hertz_contact_time(c.m_eff, c.kn, v),
                5e-3,
            ));
            out.push(Check::rel(
                format!("elastic {what} v={v}: peak overlap [m]"),
                c.peak_overlap,
                hertz_peak_overlap(c.m_eff, c.kn, v),
                5e-3,
            ));
            out.push(Check::abs(format!("elastic {what} v={v}: restitution"), c.restitution, 1.0, 1e-5));
        }
    }
    Ok(out)
}

/// Viscoelastic (paper Table 1) restitution at 0.01, 0.1, 1 and 5 m/s against
/// the converged dimensionless collision, within 1e-3: the clamped law (the
/// default; Schwager & Pöschel 2008) and the unclamped one (`clamp_normal:
/// false`, whose attraction near separation dissipates more; Ramírez et al.
/// 1999), each against its own reference.
pub fn viscoelastic(res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut mat = Material::paper();
    mat.gamma_s = 0.0;
    mat.friction = 0.0;
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    let mut out = Vec::new();
    for (clamp, law) in [(true, "clamped"), (false, "unclamped")] {
        for (wall, what) in [(false, "sphere-sphere"), (true, "sphere-wall")] {
            for v in [0.01, 0.1, 1.0, 5.0] {
                let c = collide_law(mat, clamp, wall, v, steps)?;
                let d = damping_parameter(mat.gamma_n, c.kn, c.m_eff, v);
                let name = if clamp { format!("viscoelastic {what} v={v} (D={d:.4}): restitution") } else { format!("viscoelastic {law} {what} v={v} (D={d:.4}): restitution") };
                out.push(Check::abs(name, c.restitution, restitution(d, clamp), 1e-3));
            }
        }
    }
    Ok(out)
}

/// A sphere launched sliding without spin on the floor at v₀ = 0.5 m/s ends
/// rolling at 5/7 v₀ (within 1%).
pub fn rolling(res: Resolution) -> Result<Vec<Check>, DemError> {
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    p.n = 1;
    p.geom.lx = 0.1;
    p.dt = if res == Resolution::Full { 8.75e-8 } else { 5e-7 };
    p.guards.max_impact_speed = Some(0.05);
    let m = p.particle_mass();
    let a_eq = (m * p.gravity / p.kn_wall()).powf(2.0 / 3.0);
    let v0 = 0.5;
    let pos = [[0.005, p.geom.ly / 2.0, p.radius - a_eq]];
    let mut sim = Simulation::with_velocities(p.clone(), &pos, Some(&[[v0, 0.0, 0.0]]))?;
    let t_slide = 2.0 * v0 / (7.0 * p.material.friction * p.gravity);
    let n = (1.5 * t_slide / p.dt) as u64;
    sim.run(n, u64::MAX, |_| {})?;
    Ok(vec![Check::rel("rolling after sliding: v / v0", sim.velocity(0).0[0] / v0, 5.0 / 7.0, 1e-2)])
}
