//! Beds of several species (`particles.species`): the physics cases of
//! `src/validation/mixtures.rs` at the test suite's resolution, the scene
//! keys and their errors, the deposition of a binary bed, the time-step
//! check over every pair of species, the outputs' size columns, and that a
//! scene of one size keeps its key and its code path.

use pdlab::dem::checks::check_time_step;
use pdlab::dem::deposit::{deposit, DepositionParams};
use pdlab::dem::record::{run_scene, RunSpec};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::species::Species;
use pdlab::dem::start::check_positions;
use pdlab::dem::{DemError, Drive, Params};
use pdlab::io;
use pdlab::validation::{mixtures, Resolution};

mod common;
use common::assert_all;


#[test]
fn unequal_spheres_collide_as_hertz_and_the_viscoelastic_theory_say() {
    assert_all("unequal collisions", mixtures::unequal_collisions(Resolution::Quick).unwrap());
}

#[test]
fn an_oblique_collision_of_unequal_spheres_keeps_its_angular_momentum() {
    assert_all("oblique", mixtures::oblique(Resolution::Quick).unwrap());
}

#[test]
fn a_conservative_mixture_keeps_its_energy() {
    assert_all("mixture energy", mixtures::energy(Resolution::Quick).unwrap());
}

#[test]
fn a_binary_bed_at_rest_weighs_its_weight() {
    assert_all("binary bed", mixtures::static_bed(Resolution::Quick).unwrap());
}

const MIXTURE: &str = "particles:\n  density: 7800\n  species:\n    - {n: 50, radius: 0.003}\n    - {n: 100, radius: 0.0015, density: 2500}\n";

#[test]
fn species_resolve_in_order_with_the_shared_density_as_default() {
    let s = parse_scene(MIXTURE).unwrap();
    let p = &s.params;
    assert_eq!((p.n, p.radius, p.r_min()), (150, 0.003, 0.0015));
    let list = p.species.as_ref().unwrap();
    assert_eq!(list[0], Species { n: 50, radius: 0.003, density: 7800.0, material: None });
    assert_eq!(list[1], Species { n: 100, radius: 0.0015, density: 2500.0, material: None });
    let radii = p.radii();
    assert_eq!(radii.len(), 150);
    assert!(radii[..50].iter().all(|&r| r == 0.003) && radii[50..].iter().all(|&r| r == 0.0015));
    let m = 50.0 * list[0].mass() + 100.0 * list[1].mass();
    assert!((p.total_particle_mass() - m).abs() < 1e-15);
    // particles.n may repeat the sum
    parse_scene(&MIXTURE.replace("  density: 7800\n", "  density: 7800\n  n: 150\n")).unwrap();
}

#[test]
fn bad_species_are_refused_naming_the_key_and_the_fix() {
    let cases = [
        (MIXTURE.replace("  density: 7800\n", "  radius: 0.003\n"), "particles.radius"),
        (MIXTURE.replace("  density: 7800\n", "  n: 250\n"), "particles.n"),
        ("particles: {species: []}".to_string(), "particles.species"),
        (MIXTURE.replace("radius: 0.0015", "radius: -0.0015"), "particles.species[1].radius"),
        (MIXTURE.replace("{n: 50,", "{n: 0,"), "particles.species[0].n"),
        (MIXTURE.replace("density: 2500", "density: 0"), "particles.species[1].density"),
        (MIXTURE.replace("density: 2500", "densty: 2500"), "density"),
        (format!("{MIXTURE}drive: {{mode: empty}}\n"), "mode `empty`"),
        (MIXTURE.replace("  density: 7800\n", "  positions: [[0.01, 0.01, 0.01]]\n"), "one centre per sphere of particles.species (150)"),
    ];
    for (text, want) in cases {
        let e = parse_scene(&text).expect_err(&text).to_string();
        assert!(e.contains(want), "{text}\n-> {e}");
    }
    // the box must hold the species' mean volume at close packing
    let e = parse_scene("particles:\n  species:\n    - {n: 4000, radius: 0.003}\n    - {n: 10, radius: 0.001}\n").unwrap_err().to_string();
    assert!(e.contains("4010") || e.contains("spheres"), "{e}");
}

#[test]
fn the_time_step_check_covers_the_smallest_species() {
    // at the paper's δt the paper's spheres pass; 0.2 mm ones added to the bed
    // contact 15 times faster and must be refused, naming time.dt
    let p = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
    check_time_step(&p, 0.0).unwrap();
    let mut q = p.clone();
    q.species = Some(vec![Species { n: 250, radius: 0.003, density: 8030.0, material: None }, Species { n: 10, radius: 0.0002, density: 8030.0, material: None }]);
    q.n = 260;
    let e = check_time_step(&q, 0.0).unwrap_err();
    assert!(matches!(e, DemError::TimeStepTooLarge { .. }), "{e}");
    assert!(e.to_string().contains("time.dt"), "{e}");
}

/// The mixture in soft grains (E/1000, restitution kept), settled at its
/// automatic step.
fn binary() -> (Params, pdlab::dem::deposit::Bed) {
    let mut p = parse_scene(&format!("{MIXTURE}material: {{softening: 1000}}
time: {{steps_per_contact: 40}}
")).unwrap().params;
    p.drive = Drive::Fixed;
    let dp = DepositionParams::default();
    let bed = deposit(&p, &dp).unwrap();
    (p, bed)
}

#[test]
fn a_binary_bed_deposits_without_overlap_and_reports_its_top() {
    let (p, bed) = binary();
    assert_eq!(bed.positions.len(), 150);
    check_positions(&p, &bed.positions).unwrap();
    let radii = p.radii();
    let top = bed.positions.iter().zip(&radii).map(|(q, r)| q[2] + r).fold(0.0, f64::max);
    assert_eq!(bed.top, top);
    // every sphere rests on the floor or on others: none hangs above its
    // own radius with a gap, and none is below the floor
    for (q, r) in bed.positions.iter().zip(&radii) {
        assert!(q[2] > r * (1.0 - 1e-2), "{q:?} r = {r}");
    }
    // deterministic
    let (_, again) = binary();
    assert_eq!(again.positions, bed.positions);
}

#[test]
fn outputs_carry_each_spheres_species_and_radius() {
    let (p, bed) = binary();
    let spec = RunSpec { duration: 1e-3, sample_rate: 1e4, window: (0.0, 1e-3), snapshot: true, steady_stop: None, keep_end: false, frames: None };
    let out = run_scene(&p, &bed.positions, &spec, |_| {}).unwrap();
    let df = io::sized_snapshot_frame(out.snapshot.as_ref().unwrap(), &p).unwrap();
    let names: Vec<String> = df.get_column_names().iter().map(|s| s.to_string()).collect();
    assert_eq!(names[..3].join(" "), "id species radius");
    let r = io::f64_column(&df, "radius").unwrap();
    assert_eq!(r, p.radii());
    // one size: the snapshot keeps its columns
    let one = Params::paper(0.1225, 7.6, Drive::Fixed);
    let df1 = io::sized_snapshot_frame(out.snapshot.as_ref().unwrap(), &one).unwrap();
    assert!(df1.column("radius").is_err() && df1.column("species").is_err());
    // the overlap the summary reports is relative to the smallest radius
    assert!(out.summary.max_overlap_rel > 0.0 && out.summary.max_overlap_rel < 0.01, "{}", out.summary.max_overlap_rel);
}

#[test]
fn a_scene_of_one_size_keeps_its_key() {
    // Params serialise without `species` when it is unset: every cached run
    // of one size keeps its key
    let p = parse_scene("").unwrap().params;
    let json = serde_json::to_string(&p).unwrap();
    assert!(!json.contains("species"), "{json}");
    let q = parse_scene(MIXTURE).unwrap().params;
    assert!(serde_json::to_string(&q).unwrap().contains("\"species\":[{\"n\":50"));
}

#[test]
fn two_species_of_one_size_run_as_one_size_to_round_off() {
    // the mixed code path (each sphere's radius, mass and constants by
    // species) against the one-size path on the same bed: the same physics,
    // so the box's motion agrees to round-off over a short driven run
    let base = "drive: {mode: coupled, f: 15}\nbox: {lz: 0.1225}\n";
    let one = parse_scene(&format!("{base}particles: {{n: 60}}\n")).unwrap().params;
    let two = parse_scene(&format!("{base}particles:\n  species:\n    - {{n: 30, radius: 0.003}}\n    - {{n: 30, radius: 0.003}}\n")).unwrap().params;
    let dp = DepositionParams { dt: Some(4e-7), ..DepositionParams::default() };
    let bed = deposit(&one, &dp).unwrap();
    let spec = RunSpec { duration: 0.01, sample_rate: 2e4, window: (0.0, 0.01), snapshot: false, steady_stop: None, keep_end: false, frames: None };
    let a = run_scene(&one, &bed.positions, &spec, |_| {}).unwrap();
    let b = run_scene(&two, &bed.positions, &spec, |_| {}).unwrap();
    assert_eq!(a.series.z.len(), b.series.z.len());
    let scale = a.series.z.iter().fold(0.0f64, |m, z| m.max(z.abs()));
    let worst = a.series.z.iter().zip(&b.series.z).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(worst <= 1e-9 * scale, "box z differs by {worst} of {scale}");
    let (fa, fb) = (&a.series.f_part, &b.series.f_part);
    let fscale = fa.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let fworst = fa.iter().zip(fb).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(fworst <= 1e-6 * fscale, "F_part differs by {fworst} of {fscale}");
    // and not to the bit: the paths are two
    assert_ne!(a.series.f_part, b.series.f_part);
}

const RATIO: &str = "\
scene:
  particles:
    species: [{n: 40, radius: 0.003}, {n: 40, radius: 0.002}]
sweep:
  particles.species.1.radius: [0.0015, 0.002]
  drive.f: [14, 15]
";

#[test]
fn a_sweep_varies_a_species_field_by_its_index() {
    let plan = pdlab::experiment::plan::from_text(RATIO, "ratio.yaml").unwrap();
    assert_eq!(plan.points.len(), 4);
    // each value is a curve group of its own, and the value reaches the bed
    let mut small: Vec<f64> = plan.points.iter().map(|p| p.scene.params.species.as_ref().unwrap()[1].radius).collect();
    small.sort_by(f64::total_cmp);
    assert_eq!(small, [0.0015, 0.0015, 0.002, 0.002]);
    assert!(plan.points.iter().all(|p| p.scene.params.species.as_ref().unwrap()[0].radius == 0.003));
    assert_eq!(plan.curves.len(), 2);
    // an index the list lacks, and a bad value, are named at the sweep's line
    let e = pdlab::experiment::plan::from_text(&RATIO.replace("species.1.radius", "species.2.radius"), "ratio.yaml").unwrap_err().to_string();
    assert!(e.contains("list of 2 entries") && e.contains("particles.species.0.radius") && e.contains("line 5"), "{e}");
    let e = pdlab::experiment::plan::from_text(&RATIO.replace("[0.0015, 0.002]", "[0.0015, -0.002]"), "ratio.yaml").unwrap_err().to_string();
    assert!(e.contains("sweep.particles.species.1.radius") && e.contains("-0.002") && e.contains("line 5"), "{e}");
    // a whole list is not a sweep value
    let e = pdlab::experiment::plan::from_text(&RATIO.replace("particles.species.1.radius: [0.0015, 0.002]", "particles.species: [[{n: 1, radius: 0.003}]]"), "ratio.yaml").unwrap_err().to_string();
    assert!(e.contains("sweep values are numbers"), "{e}");
}

#[test]
fn the_lammps_dump_and_the_frames_name_each_spheres_species_and_radius() {
    // the fixture `make interop` reads with ASE: 4 spheres of 3 mm, 4 of 2 mm
    let s = parse_scene(include_str!("fixtures/frames-mixture.yaml")).unwrap();
    let out = run_scene(&s.params, s.positions.as_ref().unwrap(), &s.run, |_| {}).unwrap();
    assert!(out.frames.len() > 5);
    let mut buf = Vec::new();
    io::frames::dump_to(&mut buf, &out.frames, &s.params).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let head = text.lines().find(|l| l.starts_with("ITEM: ATOMS")).unwrap();
    assert_eq!(head, "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius");
    let rows: Vec<Vec<&str>> = text.lines().skip_while(|l| !l.starts_with("ITEM: ATOMS")).skip(1).take(8).map(|l| l.split(' ').collect()).collect();
    for (i, r) in rows.iter().enumerate() {
        let (ty, rad) = if i < 4 { ("1", "0.003") } else { ("2", "0.002") };
        assert_eq!((r[0], r[1], r[11]), ((i + 1).to_string().as_str(), ty, rad), "row {i}: {r:?}");
    }
    let df = io::frames::frames_frame(&out.frames, &s.params).unwrap();
    let names: Vec<String> = df.get_column_names().iter().map(|s| s.to_string()).collect();
    assert_eq!(names[..7].join(" "), "frame step t box_z id species radius");
    assert_eq!(df.height(), 8 * out.frames.len());
}
