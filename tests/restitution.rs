//! Stated restitutions (`material.restitution`): the engine's collisions
//! against the stated e (`src/validation/restitution.rs` at the test
//! suite's resolution), the derived γ_n against the viscoelastic theory
//! written out here, what a material inherits and what it does not, the
//! cache key of a derived γ_n, and every error naming its key.

use pdlab::dem::restitution::{damping_parameter, restitution};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::Material;
use pdlab::validation::{restitution as stated, Resolution};

mod common;
use common::assert_all;

#[test]
fn the_engine_bounces_at_the_stated_restitution() {
    assert_all("stated restitutions", stated::stated(Resolution::Quick).unwrap());
}

/// Two 3 mm steel spheres: m_eff = m/2, k_n = (2/3) E/(1−ν²) √(R/2).
fn steel_pair() -> (f64, f64) {
    let m = 8030.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    let kn = 2.0 / 3.0 * 2.03e11 / (1.0 - 0.28f64 * 0.28) * 0.0015f64.sqrt();
    (0.5 * m, kn)
}

#[test]
fn the_derived_gamma_n_gives_the_stated_e_in_theory_and_gamma_s_follows_it() {
    let s = parse_scene("material: {restitution: {e: 0.9, speed: 0.5}}").unwrap();
    let g = s.params.material;
    let (m_eff, kn) = steel_pair();
    let e = restitution(damping_parameter(g.gamma_n, kn, m_eff, 0.5), true);
    assert!((e - 0.9).abs() < 1e-8, "{e}");
    // the paper's ratio γ_s/γ_n = 3; the rest the paper's steel
    assert!((g.gamma_s / g.gamma_n - 3.0).abs() < 1e-12);
    assert_eq!(Material { gamma_n: 3660.0, gamma_s: 10980.0, ..g }, Material::paper());
    assert_eq!(s.notes.len(), 1);
    assert!(s.notes[0].contains("material: gamma_n = ") && s.notes[0].contains("e = 0.9 at 0.5 m/s"), "{}", s.notes[0]);
    // a given γ_s is kept
    let g2 = parse_scene("material: {restitution: {e: 0.9, speed: 0.5}, gamma_s: 5000}").unwrap().params.material;
    assert_eq!((g2.gamma_n, g2.gamma_s), (g.gamma_n, 5000.0));
    // the paper's γ_n at its own restitution comes back
    let e_paper = restitution(damping_parameter(3660.0, kn, m_eff, 0.5), true);
    let back = parse_scene(&format!("material: {{restitution: {{e: {e_paper}, speed: 0.5}}}}")).unwrap().params.material;
    assert!((back.gamma_n / 3660.0 - 1.0).abs() < 1e-7, "{}", back.gamma_n);
}

#[test]
fn the_papers_steel_has_the_restitutions_the_docs_quote() {
    // README, "Stated restitution": two spheres, and one on a wall (k_n at R, m_eff = m)
    let (m_eff, kn) = steel_pair();
    let (m_w, kn_w) = (2.0 * m_eff, kn * 2f64.sqrt());
    for (v, pair, wall) in [(0.1, 0.923, 0.952), (0.5, 0.896, 0.934), (1.0, 0.881, 0.925), (2.0, 0.865, 0.914), (5.0, 0.841, 0.898)] {
        let e = restitution(damping_parameter(3660.0, kn, m_eff, v), true);
        let e_w = restitution(damping_parameter(3660.0, kn_w, m_w, v), true);
        assert!((e - pair).abs() < 5e-4 && (e_w - wall).abs() < 5e-4, "v {v}: {e} {e_w}");
    }
}

#[test]
fn more_elastic_faster_heavier_and_against_a_wall_each_move_gamma_n_the_right_way() {
    let g = |keys: &str| parse_scene(keys).unwrap().params.material.gamma_n;
    let base = g("material: {restitution: {e: 0.9, speed: 0.5}}");
    assert!(g("material: {restitution: {e: 0.95, speed: 0.5}}") < base);
    // ε falls as v^(1/5) grows: the same e at a higher speed needs less γ_n
    let fast = g("material: {restitution: {e: 0.9, speed: 2.0}}");
    assert!((fast / base - 4f64.powf(-0.2)).abs() < 1e-12, "{}", fast / base);
    // bigger spheres need more γ_n for the same e (D ∝ γ_n R^(-3/2))
    let big = g("particles: {n: 50, radius: 0.006}\nmaterial: {restitution: {e: 0.9, speed: 0.5}}");
    assert!((big / base - 2f64.powf(1.5)).abs() < 1e-9, "{}", big / base);
    // a wall of the material: D is 2^0.7 smaller for one γ_n, so γ_n is 2^0.7 larger
    let wall = g("material: {restitution: {e: 0.9, speed: 0.5, against: wall}}");
    assert!((wall / base - 2f64.powf(0.7)).abs() < 1e-9, "{}", wall / base);
    // softening keeps D: γ_n × s^(−3/5) of the unsoftened derivation
    let soft = g("material: {restitution: {e: 0.9, speed: 0.5}, softening: 1000}");
    assert!((soft / (base * 1000f64.powf(-0.6)) - 1.0).abs() < 1e-12);
    // the √2 softer paper-literal k_n: D ∝ γ_n k^(−3/5), so γ_n × 2^(−3/10)
    let lit = g("material: {restitution: {e: 0.9, speed: 0.5}}\ncontact: {stiffness: paper-literal}");
    assert!((lit / base - 2f64.powf(-0.3)).abs() < 1e-12, "{}", lit / base);
}

#[test]
fn species_inherit_the_scenes_restitution_with_their_own_spheres() {
    let scene = "material: {restitution: {e: 0.9, speed: 0.5}}\nparticles:\n  species:\n    - {n: 10, radius: 0.003}\n    - {n: 10, radius: 0.002, material: {friction: 0.5}}\n";
    let p = parse_scene(scene).unwrap().params;
    let list = p.species.as_ref().unwrap();
    assert_eq!(list[0].material, None, "the reference species is of the scene's material");
    let own = list[1].material.unwrap();
    // the same e for its own pair: γ_n ∝ R^(3/2) at one material and density
    assert!((own.gamma_n / p.material.gamma_n - (2.0f64 / 3.0).powf(1.5)).abs() < 1e-9);
    assert!((own.gamma_s / own.gamma_n - 3.0).abs() < 1e-12 && own.friction == 0.5);
    // a species that gives γ_n keeps it, with the scene's derived γ_s
    let given = parse_scene(&scene.replace("friction: 0.5", "gamma_n: 1000")).unwrap().params;
    let g = given.species.as_ref().unwrap()[1].material.unwrap();
    assert_eq!((g.gamma_n, g.gamma_s), (1000.0, given.material.gamma_s));
}

#[test]
fn a_derived_gamma_n_is_a_number_like_any_other_in_the_cache_key() {
    // the same γ_n given or derived: the same Params, so the same key
    let derived = parse_scene("material: {restitution: {e: 0.9, speed: 0.5}}").unwrap().params;
    let m = derived.material;
    let given = parse_scene(&format!("material: {{gamma_n: {:e}, gamma_s: {:e}}}", m.gamma_n, m.gamma_s)).unwrap().params;
    assert_eq!(serde_json::to_string(&derived).unwrap(), serde_json::to_string(&given).unwrap());
    // and the same scene twice gives the same bits
    let again = parse_scene("material: {restitution: {e: 0.9, speed: 0.5}}").unwrap().params;
    assert_eq!(again.material.gamma_n.to_bits(), m.gamma_n.to_bits());
}

#[test]
fn bad_restitutions_name_the_key_and_the_fix() {
    for (y, want) in [
        ("material: {restitution: {speed: 0.5}}", "material.restitution.e"),
        ("material: {restitution: {e: 1.2, speed: 0.5}}", "[0.05, 1]"),
        ("material: {restitution: {e: 0.01, speed: 0.5}}", "material.restitution.e"),
        ("material: {restitution: {e: 0.9}}", "material.restitution.speed"),
        ("material: {restitution: {e: 0.9, speed: -1}}", "material.restitution.speed"),
        ("material: {restitution: {e: 0.9, speed: 0.5, against: floor}}", "`sphere`"),
        ("material: {restitution: {e: 0.9, speed: 0.5}, gamma_n: 100}", "not both"),
        ("material: {restitution: {e: 0.9, speed: 0.5, bounce: 1}}", "bounce"),
        (
            "material: {restitution: {e: 0.9, speed: 0.5}}\nparticles: {species: [{n: 5, radius: 0.003}, {n: 5, radius: 0.002}]}",
            "different sizes",
        ),
        (
            "particles: {species: [{n: 5, radius: 0.003}, {n: 5, radius: 0.002, material: {gamma_n: 10, restitution: {e: 0.9, speed: 1}}}]}",
            "particles.species[1].material.gamma_n",
        ),
        (
            "material: {gamma_n: 0}\nparticles: {species: [{n: 5, radius: 0.003}, {n: 5, radius: 0.002, material: {young: 1.0e10, restitution: {e: 0.9, speed: 1, against: wall}}}]}",
            "particles.species[1].material.restitution.against",
        ),
    ] {
        let e = parse_scene(y).unwrap_err().to_string();
        assert!(e.contains(want), "{y}: {e}");
    }
    // a scene restitution whose reference species are all alike is fine
    parse_scene("material: {restitution: {e: 0.9, speed: 0.5}}\nparticles: {species: [{n: 5, radius: 0.003}, {n: 5, radius: 0.003}, {n: 5, radius: 0.002, material: {gamma_n: 100}}]}").unwrap();
}
