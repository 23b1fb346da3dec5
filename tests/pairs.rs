//! A pair's own constants (`contact.pairs`): the engine's collisions at a
//! pair's stated restitution (`src/validation/restitution.rs`, `pairs`, at
//! the test suite's resolution), the tables the contact loop reads, the
//! time-step check seeing what the loop sees, the cache key of a scene
//! without the key, the softening, and every error naming its entry.

use pdlab::dem::checks::check_time_step;
use pdlab::dem::restitution::{damping_parameter, restitution};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::species::Sizes;
use pdlab::validation::{restitution as stated, Resolution};

mod common;
use common::assert_all;

const TWO: &str = "particles: {species: [{n: 20, radius: 0.003}, {n: 20, radius: 0.002, density: 2500, material: {young: 6.3e10, poisson: 0.23, gamma_n: 1000}}]}\n";

#[test]
fn the_engine_bounces_at_a_pairs_stated_restitution() {
    assert_all("pairs' restitutions", stated::pairs(Resolution::Quick).unwrap());
}

#[test]
fn an_override_reaches_its_contacts_only_and_keeps_the_hertz_stiffness() {
    let plain = Sizes::of(&parse_scene(TWO).unwrap().params);
    let p = parse_scene(&format!("{TWO}contact: {{pairs: [{{between: [1, 0], friction: 0.1, gamma_s: 50}}, {{between: [1, wall], gamma_n: 20}}]}}")).unwrap().params;
    let s = Sizes::of(&p);
    for (i, j) in [(0, 1), (1, 0)] {
        let (c, c0) = (s.pair[i * 2 + j], plain.pair[i * 2 + j]);
        assert_eq!((c.mu, c.gamma_s, c.gamma_n, c.kn), (0.1, 50.0, c0.gamma_n, c0.kn));
    }
    assert_eq!((s.pair[0], s.pair[3], s.wall[0]), (plain.pair[0], plain.pair[3], plain.wall[0]));
    assert_eq!(s.wall[1].gamma_n, 20.0);
    assert_eq!(s.wall[1].kn, plain.wall[1].kn);
    // the time-step checks read the same tables
    let kinds = p.contact_kinds();
    assert!(kinds.iter().any(|k| !k.wall && k.consts.mu == 0.1) && kinds.iter().any(|k| k.wall && k.consts.gamma_n == 20.0));
}

#[test]
fn a_bed_of_one_size_takes_its_wall_override_on_its_own_path() {
    let p = parse_scene("contact: {pairs: [{between: [0, wall], friction: 0.5}]}").unwrap().params;
    let s = Sizes::of(&p);
    assert!(s.mono);
    assert_eq!((s.wall[0].mu, s.pair[0].mu), (0.5, 0.3));
    // without the key, no `pairs` in the serialised scene: every cache key stays
    let json = serde_json::to_string(&parse_scene("{}").unwrap().params).unwrap();
    assert!(!json.contains("pairs"), "{json}");
    assert!(serde_json::to_string(&p).unwrap().contains("\"pairs\""));
}

#[test]
fn a_pairs_derived_gamma_n_gives_its_e_in_theory_and_softens_with_the_grains() {
    let scene = format!("{TWO}contact: {{pairs: [{{between: [0, 1], restitution: {{e: 0.7, speed: 1.0}}}}]}}");
    let s = parse_scene(&scene).unwrap();
    let o = s.params.pairs[0];
    // written out: E* of steel and glass, R_eff and m_eff of 3 mm and 2 mm
    let e_star = 1.0 / ((1.0 - 0.28f64 * 0.28) / 2.03e11 + (1.0 - 0.23f64 * 0.23) / 6.3e10);
    let (ra, rb) = (0.003, 0.002);
    let (ma, mb) = (8030.0 * 4.0 / 3.0 * std::f64::consts::PI * ra * ra * ra, 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * rb * rb * rb);
    let kn = 4.0 / 3.0 * e_star * (ra * rb / (ra + rb)).sqrt();
    let e = restitution(damping_parameter(o.gamma_n.unwrap(), kn, ma * mb / (ma + mb), 1.0), true);
    assert!((e - 0.7).abs() < 1e-8, "{e}");
    assert!((o.gamma_s.unwrap() / o.gamma_n.unwrap() - 3.0).abs() < 1e-12 && o.friction.is_none());
    assert!(s.notes.iter().any(|n| n.starts_with("contact.pairs[0] [0, 1]: gamma_n = ")), "{:?}", s.notes);
    let soft = parse_scene(&scene.replace("contact:", "material: {softening: 1000}\ncontact:")).unwrap().params.pairs[0];
    assert!((soft.gamma_n.unwrap() / (o.gamma_n.unwrap() * 1000f64.powf(-0.6)) - 1.0).abs() < 1e-12);
    let given = parse_scene(&format!("{TWO}material: {{softening: 100}}\ncontact: {{pairs: [{{between: [0, 0], gamma_n: 500}}]}}")).unwrap().params.pairs[0];
    assert_eq!(given.gamma_n, Some(500.0 * 100f64.powf(-0.6)));
}

#[test]
fn the_time_step_check_refuses_what_an_override_makes_too_stiff_to_step() {
    let p = parse_scene("contact: {pairs: [{between: [0, 0], gamma_s: 1.0e9}]}").unwrap().params;
    let e = check_time_step(&p, 0.0).unwrap_err().to_string();
    assert!(e.contains("tangential"), "{e}");
    check_time_step(&parse_scene("{}").unwrap().params, 0.0).unwrap();
}

#[test]
fn bad_pairs_name_the_entry_and_the_fix() {
    for (y, want) in [
        ("contact: {pairs: [{friction: 0.1}]}", "contact.pairs[0].between"),
        ("contact: {pairs: [{between: [0], friction: 0.1}]}", "contact.pairs[0].between"),
        ("contact: {pairs: [{between: [0, 1], friction: 0.1}]}", "species 0 only"),
        (&format!("{TWO}contact: {{pairs: [{{between: [0, 2], friction: 0.1}}]}}"), "0 to 1"),
        ("contact: {pairs: [{between: [wall, wall], friction: 0.1}]}", "a wall touches only spheres"),
        ("contact: {pairs: [{between: [0, floor], friction: 0.1}]}", "`wall`"),
        (&format!("{TWO}contact: {{pairs: [{{between: [0, 1], friction: 0.1}}, {{between: [1, 0], gamma_n: 5}}]}}"), "contact.pairs[1].between"),
        ("contact: {pairs: [{between: [0, wall]}]}", "at least one of"),
        ("contact: {pairs: [{between: [0, wall], gamma_n: 5, restitution: {e: 0.5, speed: 1}}]}", "not both"),
        ("contact: {pairs: [{between: [0, wall], restitution: {e: 0.5, speed: 1, against: wall}}]}", "remove against"),
        ("contact: {pairs: [{between: [0, wall], restitution: {e: 0.5}}]}", "contact.pairs[0].restitution.speed"),
        ("contact: {pairs: [{between: [0, wall], friction: -0.1}]}", "contact.pairs[0].friction"),
        ("contact: {pairs: [{between: [0, wall], mu: 0.1}]}", "mu"),
    ] {
        let e = parse_scene(y).unwrap_err().to_string();
        assert!(e.contains(want), "{y}: {e}");
    }
}
