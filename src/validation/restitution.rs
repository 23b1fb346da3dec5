//! Stated restitutions (`material.restitution`): each scene is read by the
//! scene reader, which derives γ_n from the stated e and impact speed
//! ([`crate::dem::scene_material`]); the engine then collides the scene's
//! spheres head-on at that speed with velocity Verlet, and the restitution
//! it measures must be the stated e within 1e-3 (the tolerance of the
//! viscoelastic checks). So the chain read → inverted theory → derived
//! γ_n → integrated collision is checked as a user meets it, under each
//! option that enters the derivation: the reference pair (two spheres, a
//! sphere on a wall), the contact end (clamped or not), the stiffness
//! reading, softened grains, and a species' own material against the walls
//! of another. A round trip closes it: the paper's steel, its restitution
//! measured at 0.5 m/s, stated back, must give back its γ_n.

use super::collisions::collide_scene;
use super::mixtures::head_on_scene;
use super::{Check, Resolution};
use crate::dem::scene::{parse_scene, SceneError};
use crate::dem::pairs::PairOverride;
use crate::dem::restitution::{damping_parameter, restitution};
use crate::dem::{DemError, Params};

/// The scene `keys` (YAML lines: material, contact, particles) in a fixed
/// 0.1 m box without gravity, impacts up to `v`.
fn scene(keys: &str, v: f64) -> Result<Params, DemError> {
    let text = format!("{keys}\ndrive: {{mode: fixed}}\ngravity: 0\nbox: {{lx: 0.1, ly: 0.1, lz: 0.1}}\ntime: {{max_impact_speed: {v}}}\n");
    parse_scene(&text).map(|s| s.params).map_err(|e| match e {
        SceneError::Invalid(d) => d,
        SceneError::Yaml { message } => DemError::invalid("validation scene", message, "a bug in the validation case"),
    })
}

/// Two spheres of species `k` (of `p`'s list) head-on (`wall` false), or
/// one on the floor, at relative speed `v`, `steps` steps per Hertz contact
/// time: the measured restitution and the γ_n of the contact.
fn collide(mut p: Params, k: usize, wall: bool, v: f64, steps: f64) -> Result<(f64, f64), DemError> {
    let mut sp = p.species_list()[k];
    sp.n = if wall { 1 } else { 2 };
    p.n = sp.n;
    p.radius = sp.radius;
    if p.species.is_some() {
        p.species = Some(vec![sp]);
        // the species is now the only one, 0: so are its pairs' overrides
        let b = if wall { None } else { Some(k) };
        p.pairs = p.pairs.iter().filter(|q| q.is(k, b)).map(|q| PairOverride { a: 0, b: q.b.map(|_| 0), ..*q }).collect();
    }
    let c = collide_scene(p, wall, v, steps)?;
    Ok((c.restitution, c.gamma_n))
}

/// Each stated restitution, measured (module docs).
pub fn stated(res: Resolution) -> Result<Vec<Check>, DemError> {
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    let glass = "young: 6.3e10, poisson: 0.23";
    let cases: [(&str, String, f64, f64, usize, bool); 7] = [
        ("two steel spheres", "material: {restitution: {e: 0.9, speed: 0.5}}".into(), 0.9, 0.5, 0, false),
        ("steel on a steel wall", "material: {restitution: {e: 0.8, speed: 1.0, against: wall}}".into(), 0.8, 1.0, 0, true),
        ("two steel spheres, unclamped law", "material: {restitution: {e: 0.7, speed: 0.2}}\ncontact: {clamp_normal: false}".into(), 0.7, 0.2, 0, false),
        ("two steel spheres, paper-literal k_n", "material: {restitution: {e: 0.9, speed: 0.5}}\ncontact: {stiffness: paper-literal}".into(), 0.9, 0.5, 0, false),
        ("two steel spheres at E/1000", "material: {restitution: {e: 0.9, speed: 0.5}, softening: 1000}".into(), 0.9, 0.5, 0, false),
        (
            "glass species on a steel wall",
            format!("particles: {{species: [{{n: 1, radius: 0.003}}, {{n: 1, radius: 0.003, density: 2500, material: {{{glass}, restitution: {{e: 0.95, speed: 1.0, against: wall}}}}}}]}}"),
            0.95,
            1.0,
            1,
            true,
        ),
        (
            "two 2 mm glass spheres of a steel bed",
            format!("particles: {{species: [{{n: 1, radius: 0.003}}, {{n: 1, radius: 0.002, density: 2500, material: {{{glass}, restitution: {{e: 0.85, speed: 0.3}}}}}}]}}"),
            0.85,
            0.3,
            1,
            false,
        ),
    ];
    let mut out = Vec::new();
    for (what, keys, e, v, k, wall) in cases {
        let (measured, _) = collide(scene(&keys, v)?, k, wall, v, steps)?;
        out.push(Check::abs(format!("stated e={e} at v={v}, {what}: restitution"), measured, e, 1e-3));
    }
    // the round trip: the paper's steel's own restitution, stated back
    let v = 0.5;
    let (e_paper, g_paper) = collide(scene("", v)?, 0, false, v, steps)?;
    let (_, g_back) = collide(scene(&format!("material: {{restitution: {{e: {e_paper}, speed: {v}}}}}"), v)?, 0, false, v, steps)?;
    out.push(Check::rel(format!("paper steel's measured e={e_paper:.5} at v={v} stated back: gamma_n"), g_back, g_paper, 1e-3));
    Ok(out)
}

/// Sphere 0 against sphere 1 of a scene of two spheres of two species,
/// head-on at relative speed `v`, centre of mass at rest, `steps` steps per
/// Hertz contact time: the measured restitution.
fn collide_two(p: Params, v: f64, steps: f64) -> Result<f64, DemError> {
    let list = p.species_list();
    let kn = p.kind_consts(0, Some(1)).1.kn;
    Ok(head_on_scene(p, [list[0], list[1]], kn, v, steps)?.restitution)
}

/// A pair's own stated restitution (`contact.pairs`), measured: steel
/// against glass (e = 0.7 at 1 m/s, where the mixing rule alone gives
/// 0.87), glass on the steel walls (0.6 at 0.5 m/s), and the walls of a bed
/// of one size (0.6 at 1 m/s) while its sphere–sphere contacts keep the
/// paper's γ_n (against the theory at 3660).
pub fn pairs(res: Resolution) -> Result<Vec<Check>, DemError> {
    let steps = if res == Resolution::Full { 2000.0 } else { 400.0 };
    let two = "particles: {species: [{n: 1, radius: 0.003}, {n: 1, radius: 0.003, density: 2500, material: {young: 6.3e10, poisson: 0.23, gamma_n: 1000}}]}";
    let mut out = Vec::new();
    let p = scene(&format!("{two}\ncontact: {{pairs: [{{between: [0, 1], restitution: {{e: 0.7, speed: 1.0}}}}]}}"), 1.0)?;
    out.push(Check::abs("pair's stated e=0.7 at v=1, steel against glass: restitution", collide_two(p, 1.0, steps)?, 0.7, 1e-3));
    let p = scene(&format!("{two}\ncontact: {{pairs: [{{between: [wall, 1], restitution: {{e: 0.6, speed: 0.5}}}}]}}"), 0.5)?;
    out.push(Check::abs("pair's stated e=0.6 at v=0.5, glass on the steel walls: restitution", collide(p, 1, true, 0.5, steps)?.0, 0.6, 1e-3));
    let p = scene("contact: {pairs: [{between: [0, wall], restitution: {e: 0.6, speed: 1.0}}]}", 1.0)?;
    out.push(Check::abs("pair's stated e=0.6 at v=1, steel on the walls of a bed of one size: restitution", collide(p.clone(), 0, true, 1.0, steps)?.0, 0.6, 1e-3));
    let (e_ss, g_ss) = collide(p.clone(), 0, false, 1.0, steps)?;
    let d = damping_parameter(g_ss, p.kn_pair(), 0.5 * p.particle_mass(), 1.0);
    out.push(Check::abs(format!("same bed, two spheres at v=1 (gamma_n {g_ss}, D={d:.4}): restitution"), e_ss, restitution(d, true), 1e-3));
    out.push(Check::abs("same bed, two spheres: gamma_n kept [kg s^-1 m^-1/2]", g_ss, 3660.0, 0.0));
    Ok(out)
}
