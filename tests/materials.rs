//! Beds of two materials (`particles.species[k].material`): the physics
//! cases of `src/validation/materials.rs` at the test suite's resolution,
//! the scene keys (defaults from the scene's `material`, softening applied
//! alike, errors naming the key), the time-step check over the stiffest
//! pair, and that a species of the scene's own material keeps its key and
//! its bits.

use pdlab::dem::checks::check_time_step;
use pdlab::dem::deposit::{deposit, DepositionParams};
use pdlab::dem::record::{run_scene, RunSpec};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::species::{Sizes, Species};
use pdlab::dem::{DemError, Drive, Material, Params};
use pdlab::validation::{materials, Resolution};

mod common;
use common::assert_all;

#[test]
fn steel_and_glass_collide_as_hertz_and_the_viscoelastic_theory_say() {
    assert_all("steel-glass collisions", materials::unlike_collisions(Resolution::Quick).unwrap());
}

#[test]
fn glass_meets_the_steel_walls_with_the_mixed_constants() {
    assert_all("glass on steel", materials::on_steel(Resolution::Quick).unwrap());
}

#[test]
fn glass_slides_on_steel_at_the_mixed_friction() {
    assert_all("sliding", materials::sliding(Resolution::Quick).unwrap());
}

#[test]
fn a_conservative_steel_glass_bed_keeps_its_energy() {
    assert_all("steel-glass energy", materials::energy(Resolution::Quick).unwrap());
}

#[test]
fn a_steel_glass_bed_at_rest_weighs_its_weight() {
    assert_all("steel-glass bed", materials::static_bed(Resolution::Quick).unwrap());
}

const TWO: &str = "\
material: {friction: 0.4}
particles:
  species:
    - {n: 50, radius: 0.003}
    - {n: 50, radius: 0.003, density: 2500, material: {young: 6.3e10, poisson: 0.23, gamma_n: 1000}}
";

#[test]
fn a_species_material_defaults_to_the_scenes_and_softens_with_it() {
    let p = parse_scene(TWO).unwrap().params;
    let list = p.species.as_ref().unwrap();
    assert_eq!(list[0].material, None);
    let g = list[1].material.unwrap();
    // what the species leaves out is the scene's: friction 0.4, steel's γ_s
    assert_eq!(g, Material { young: 6.3e10, poisson: 0.23, friction: 0.4, gamma_n: 1000.0, gamma_s: 10980.0 });
    let soft = parse_scene(&TWO.replace("friction: 0.4}", "friction: 0.4, softening: 100}")).unwrap().params;
    let gs = soft.species.as_ref().unwrap()[1].material.unwrap();
    assert_eq!(gs.young, 6.3e10 / 100.0);
    assert_eq!(gs.gamma_n, 1000.0 * 100f64.powf(-0.6));
    assert_eq!(soft.material.young, 2.03e11 / 100.0);
    // every binary restitution kept: k_n and γ_n of each pair scale alike
    let (a, b) = (Sizes::of(&p), Sizes::of(&soft));
    for (x, y) in a.pair.iter().chain(&a.wall).zip(b.pair.iter().chain(&b.wall)) {
        assert!((y.kn / x.kn - 0.01).abs() < 1e-12 && (y.gamma_n / x.gamma_n - 100f64.powf(-0.6)).abs() < 1e-12);
        assert_eq!(y.mu, x.mu);
    }
}

#[test]
fn the_pair_tables_mix_the_materials_and_the_walls_are_the_scenes() {
    let p = parse_scene(TWO).unwrap().params;
    let s = Sizes::of(&p);
    let (steel, glass) = (p.material, p.species.as_ref().unwrap()[1].material.unwrap());
    // steel-steel and steel on a wall: the one-material constants
    assert_eq!(s.pair_consts(0, 1).kn, p.stiffness(0.0015));
    assert_eq!(s.wall_consts(0).kn, p.stiffness(0.003));
    // glass-steel between spheres and glass on a (steel) wall: E*, √(μ μ), √(γ γ)
    let e_star = 1.0 / ((1.0 - 0.28f64.powi(2)) / 2.03e11 + (1.0 - 0.23f64.powi(2)) / 6.3e10);
    let c = s.pair_consts(0, 99);
    assert!((c.kn / (4.0 / 3.0 * e_star * 0.0015f64.sqrt()) - 1.0).abs() < 1e-13);
    assert_eq!(s.pair_consts(99, 0), c);
    assert!((s.wall_consts(99).kn / (4.0 / 3.0 * e_star * 0.003f64.sqrt()) - 1.0).abs() < 1e-13);
    assert!((c.gamma_n - (3660.0f64 * 1000.0).sqrt()).abs() < 1e-9 && c.mu == 0.4);
    // glass-glass: glass alone
    let gg = s.pair_consts(60, 99);
    assert!((gg.kn / (2.0 / 3.0 * glass.plane_modulus() * 0.0015f64.sqrt()) - 1.0).abs() < 1e-15);
    assert_eq!(gg.gamma_n, 1000.0);
    assert!(steel != glass);
}

#[test]
fn bad_species_materials_are_refused_naming_the_key() {
    let cases = [
        (TWO.replace("poisson: 0.23", "poisson: 0.6"), "particles.species[1].material.poisson"),
        (TWO.replace("young: 6.3e10", "young: -1"), "particles.species[1].material.young"),
        (TWO.replace("gamma_n: 1000", "gamma_n: -5"), "particles.species[1].material.gamma_n"),
        (TWO.replace("gamma_n: 1000", "softening: 10"), "softening"),
        (TWO.replace("gamma_n: 1000", "youngs: 10"), "youngs"),
    ];
    for (text, want) in cases {
        let e = parse_scene(&text).expect_err(&text).to_string();
        assert!(e.contains(want), "{text}\n-> {e}");
    }
}

#[test]
fn the_time_step_check_takes_the_stiffest_pair() {
    // a species 100 times stiffer than steel (not a real solid) shortens its
    // contacts by 100^(2/5): the paper's δt, which the steel bed passes, is refused
    let p = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
    check_time_step(&p, 0.0).unwrap();
    let mut q = p.clone();
    let hard = Material { young: 100.0 * p.material.young, ..p.material };
    q.species = Some(vec![Species { n: 125, radius: 0.003, density: 8030.0, material: None }, Species { n: 125, radius: 0.003, density: 8030.0, material: Some(hard) }]);
    let e = check_time_step(&q, 0.0).unwrap_err();
    assert!(matches!(e, DemError::TimeStepTooLarge { .. }), "{e}");
    // and a softer one (glass) does not change what the steel needs
    let mut r = p.clone();
    r.species = Some(vec![Species { n: 125, radius: 0.003, density: 8030.0, material: None }, Species { n: 125, radius: 0.003, density: 2500.0, material: Some(materials::glass()) }]);
    check_time_step(&r, 0.0).unwrap();
}

#[test]
fn a_species_of_the_scenes_own_material_keeps_its_key_and_its_bits() {
    // written out or left out, the scene's material is no material of its own
    let base = "material: {softening: 1000}\ntime: {steps_per_contact: 40}\ndrive: {mode: coupled, f: 15}\n";
    let plain = format!("{base}particles:\n  species:\n    - {{n: 30, radius: 0.003}}\n    - {{n: 30, radius: 0.002}}\n");
    let same = plain.replace("radius: 0.002}", "radius: 0.002, material: {young: 2.03e11, friction: 0.3}}");
    let (a, b) = (parse_scene(&plain).unwrap().params, parse_scene(&same).unwrap().params);
    assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
    assert!(!serde_json::to_string(&a).unwrap().contains("material\":{\"young\":6.3"));
    // a material of its own enters the key
    let other = parse_scene(&plain.replace("radius: 0.002}", "radius: 0.002, material: {friction: 0.5}}")).unwrap().params;
    assert_ne!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&other).unwrap());
    // and a run of a species given the scene's material explicitly, built by
    // code, is the run without it, bit for bit
    let mut c = a.clone();
    c.species.as_mut().unwrap()[1].material = Some(a.material);
    let mut q = a.clone();
    q.drive = Drive::Fixed;
    let bed = deposit(&q, &DepositionParams::default()).unwrap();
    let spec = RunSpec { duration: 0.01, sample_rate: 2e4, window: (0.0, 0.01), snapshot: false, steady_stop: None, keep_end: false, frames: None };
    let x = run_scene(&a, &bed.positions, &spec, |_| {}).unwrap();
    let y = run_scene(&c, &bed.positions, &spec, |_| {}).unwrap();
    assert_eq!(x.series.z, y.series.z);
    assert_eq!(x.series.f_part, y.series.f_part);
}

#[test]
fn a_sweep_varies_a_species_material_by_its_index() {
    // the species has no material section: the sweep makes one, the rest
    // of it the scene's, softened with it
    let text = "\
scene:
  material: {softening: 10}
  particles:
    species: [{n: 40, radius: 0.003}, {n: 40, radius: 0.003, density: 2500}]
sweep:
  particles.species.1.material.young: [6.3e10, 2.03e11]
  drive.f: [15]
";
    let plan = pdlab::experiment::plan::from_text(text, "glass.yaml").unwrap();
    let mut got: Vec<Option<f64>> = plan.points.iter().map(|p| p.scene.params.species.as_ref().unwrap()[1].material.map(|m| m.young)).collect();
    got.sort_by(|a, b| a.partial_cmp(b).unwrap());
    // steel's modulus is the scene's own: no material of its own
    assert_eq!(got, [None, Some(6.3e9)]);
    let e = pdlab::experiment::plan::from_text(&text.replace("[6.3e10, 2.03e11]", "[6.3e10, -1]"), "glass.yaml").unwrap_err().to_string();
    assert!(e.contains("particles.species.1.material.young") && e.contains("-1"), "{e}");
}
