//! Engine properties that are not physics: determinism across thread counts,
//! orientations that change nothing else, bed reuse across box heights, and
//! clear errors for bad input and unstable runs.

// `.err().expect(…)`: the Ok types (Simulation, Bed, Report) are not Debug
#![allow(clippy::err_expect)]

use std::sync::OnceLock;

use pdlab::dem::deposit::Bed;
use pdlab::dem::record::{run_scene, RunOutput, RunSpec};
use pdlab::dem::{DemError, Drive, Params, Simulation};
use pdlab::io;
use pdlab::validation::{bed, Resolution};

mod common;

fn quick_bed() -> &'static (Params, Bed) {
    static B: OnceLock<(Params, Bed)> = OnceLock::new();
    B.get_or_init(|| bed(Resolution::Quick).unwrap())
}

fn coupled(f: f64) -> Params {
    let mut p = quick_bed().0.clone();
    p.drive = Drive::Coupled { f, u: 0.0045 };
    p
}

fn spec(snapshot: bool) -> RunSpec {
    RunSpec { duration: 0.01, sample_rate: 20_000.0, window: (0.0, 0.01), snapshot, steady_stop: None, keep_end: false, frames: None }
}

/// The bytes of the three tables `pdlab sim` writes: time series, snapshot
/// (empty without one) and summary.
fn parquet_bytes(out: &RunOutput, tag: &str) -> (Vec<u8>, Vec<u8>, Vec<u8>) {
    let dir = common::tmp(tag);
    let ts = dir.join("run.parquet");
    let sn = dir.join("run.snapshot.parquet");
    let su = dir.join("run.summary.parquet");
    io::write_parquet(&ts, &mut io::timeseries_frame(&out.series).unwrap()).unwrap();
    io::write_parquet(&su, &mut io::summary_frame(&out.summary).unwrap()).unwrap();
    let snap = match &out.snapshot {
        Some(s) => {
            io::write_parquet(&sn, &mut io::snapshot_frame(s).unwrap()).unwrap();
            std::fs::read(&sn).unwrap()
        }
        None => Vec::new(),
    };
    (std::fs::read(&ts).unwrap(), snap, std::fs::read(&su).unwrap())
}

#[test]
fn parquet_output_is_bit_identical_on_one_and_two_threads() {
    use rayon::prelude::*;
    let b = &quick_bed().1;
    let freqs = [12.0, 15.0, 18.0];
    let go = |threads: usize| -> Vec<(Vec<u8>, Vec<u8>, Vec<u8>)> {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            freqs
                .par_iter()
                .map(|&f| {
                    let out = run_scene(&coupled(f), &b.positions, &spec(true), |_| {}).unwrap();
                    parquet_bytes(&out, &format!("{threads}-{f}"))
                })
                .collect()
        })
    };
    let one = go(1);
    let two = go(2);
    assert_eq!(one.len(), 3);
    for (a, b) in one.iter().zip(&two) {
        assert!(a.0.len() > 1000);
        assert!(a == b, "outputs differ between 1 and 2 threads");
    }
    // and the outputs are not all the same (the test can tell runs apart)
    assert_ne!(one[0].0, one[1].0);
}

#[test]
fn the_run_summary_is_a_one_row_table() {
    let b = &quick_bed().1;
    let out = run_scene(&coupled(15.0), &b.positions, &spec(false), |_| {}).unwrap();
    let df = io::summary_frame(&out.summary).unwrap();
    assert_eq!(df.height(), 1);
    let get = |c: &str| df.column(c).unwrap().get(0).unwrap().to_string();
    assert_eq!(get("steps"), out.summary.steps.to_string());
    assert_eq!(get("list_builds"), out.summary.list_builds.to_string());
    let e = df.column("e_dissipated_contacts").unwrap().f64().unwrap().get(0).unwrap();
    assert_eq!(e.to_bits(), out.summary.e_dissipated_contacts.to_bits());
    for c in ["max_overlap_rel", "max_impact_speed", "e_dissipated_dashpot", "w_drive", "energy_residual"] {
        assert!(df.column(c).is_ok(), "{c}");
    }
    // the clock stays out of the table, so the same run writes the same bytes
    assert!(df.column("wall_time_s").is_err());
    let again = run_scene(&coupled(15.0), &b.positions, &spec(false), |_| {}).unwrap();
    assert_ne!(out.summary.wall_time_s.to_bits(), 0);
    assert_eq!(parquet_bytes(&out, "sum-a").2, parquet_bytes(&again, "sum-b").2);
}

#[test]
fn orientations_change_no_other_output_bit() {
    let b = &quick_bed().1;
    let off = run_scene(&coupled(15.0), &b.positions, &spec(true), |_| {}).unwrap();
    let mut p = coupled(15.0);
    p.orientations = true;
    let on = run_scene(&p, &b.positions, &spec(true), |_| {}).unwrap();
    // bit for bit as written: the time series and the summary tables
    let (bo, bn) = (parquet_bytes(&off, "orient-off"), parquet_bytes(&on, "orient-on"));
    assert_eq!((bo.0, bo.2), (bn.0, bn.2));
    assert_eq!(off.series, on.series);
    let (so, sn) = (off.snapshot.unwrap(), on.snapshot.unwrap());
    assert!(so.q.is_none());
    let q = sn.q.clone().unwrap();
    // quaternions stay unit
    for (((a, b), c), d) in q[0].iter().zip(&q[1]).zip(&q[2]).zip(&q[3]) {
        let n2 = a.powi(2) + b.powi(2) + c.powi(2) + d.powi(2);
        assert!((n2 - 1.0).abs() < 1e-12);
    }
    let strip = |mut s: pdlab::dem::record::Snapshot| {
        s.q = None;
        s
    };
    assert_eq!(strip(so), strip(sn));
    let mut sum_off = off.summary.clone();
    let mut sum_on = on.summary.clone();
    sum_off.wall_time_s = 0.0;
    sum_on.wall_time_s = 0.0;
    assert_eq!(sum_off, sum_on);
}

#[test]
fn tracked_orientation_follows_the_spin() {
    // a sphere rolling about y: the quaternion angle equals the integral of ω
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    p.n = 1;
    p.geom.lx = 0.1;
    p.dt = 5e-7;
    p.orientations = true;
    p.guards.max_impact_speed = Some(0.05);
    let a_eq = (p.particle_mass() * p.gravity / p.kn_wall()).powf(2.0 / 3.0);
    let mut sim =
        Simulation::with_velocities(p.clone(), &[[0.005, 0.018, p.radius - a_eq]], Some(&[[0.5, 0.0, 0.0]])).unwrap();
    let mut angle = 0.0;
    for _ in 0..40_000 {
        sim.step().unwrap();
        angle += sim.particles.hwy[0] * p.dt; // the half-step ω is the one each drift uses
    }
    let q = sim.particles.q[0];
    let got = q.angle() * q.axis().map(|a| a.y.signum()).unwrap_or(1.0);
    assert!(angle > 0.3, "the sphere rolled {angle} rad");
    assert!((got - angle).abs() < 1e-3 * angle, "quaternion {got} vs integral {angle}");
}

#[test]
fn one_bed_serves_every_box_at_least_as_tall() {
    let (p, b) = quick_bed();
    for lz in [b.top + 1e-4, 0.057, 0.372] {
        let mut q = p.clone();
        q.geom.lz = lz;
        q.drive = Drive::Coupled { f: 15.0, u: 0.0045 };
        let mut sim = Simulation::new(q, &b.positions).unwrap();
        sim.run(20_000, u64::MAX, |_| {}).unwrap();
    }
    let mut q = p.clone();
    q.geom.lz = b.top - 0.002;
    let e = Simulation::new(q, &b.positions).err().unwrap();
    assert!(matches!(e, DemError::LidBelowBed { .. }), "{e}");
    assert!(e.to_string().contains("box.lz"));
}

#[test]
fn quick_bed_is_settled_and_plausibly_high() {
    // 60 spheres in a 36.75 mm square: under two layers of 6 mm spheres
    // (the 250-sphere bed's height is checked against the paper's 0.039 m by
    // `pdlab validate`).
    let (p, b) = quick_bed();
    assert_eq!(b.positions.len(), p.n);
    assert!(b.top > 0.010 && b.top < 0.016, "top {}", b.top);
    assert!(b.final_speed < 2e-3);
}

#[test]
fn overlapping_positions_are_rejected() {
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    p.n = 2;
    let e = Simulation::new(p, &[[0.01, 0.01, 0.01], [0.014, 0.01, 0.01]]).err().unwrap();
    assert!(matches!(e, DemError::OverlappingPositions { i: 0, j: 1, .. }), "{e}");
}

#[test]
fn given_positions_may_overlap_only_as_much_as_a_static_contact() {
    // 0.67% of R between two spheres: inside the 1% a settled bed may have,
    // but ~50× the static overlap of the whole bed's weight on one contact,
    // so as `particles.positions` it is stored energy, not a contact
    let yaml = |gap: f64| {
        format!(
            "particles: {{n: 2, positions: [[0.01, 0.01, 0.01], [{}, 0.01, 0.01]]}}\ndrive: {{mode: shaker, f: 15, a: 0.001}}\n",
            0.01 + 0.006 - gap
        )
    };
    let e = pdlab::dem::scene::parse_scene(&yaml(2e-5)).err().expect("refused");
    assert!(e.to_string().contains("particles 0 and 1 overlap"), "{e}");
    let p = pdlab::dem::scene::parse_scene(&yaml(0.0)).expect("touching is fine").params;
    let tol = pdlab::dem::start::given_overlap_tolerance(&p);
    assert!(tol > 1e-8 && tol < 1e-7, "two of the paper's grains: {tol} m");
    assert!(pdlab::dem::scene::parse_scene(&yaml(0.5 * tol)).is_ok());
    // the same pair as a settled bed (a contact of soft grains) is accepted
    let mut q = Params::paper(0.1225, 7.6, Drive::Fixed);
    q.n = 2;
    assert!(Simulation::new(q, &[[0.01, 0.01, 0.01], [0.01 + 0.006 - 2e-5, 0.01, 0.01]]).is_ok());
    // and a lid below a bed that is otherwise in the box names box.lz
    let e = pdlab::dem::scene::parse_scene(
        "particles: {n: 2, positions: [[0.01, 0.01, 0.003], [0.01, 0.01, 0.009]]}\nbox: {lz: 0.008}\n",
    )
    .err()
    .expect("refused");
    assert!(e.to_string().contains("box.lz = 0.008"), "{e}");
}

#[test]
fn bad_deposition_settings_name_their_field() {
    let (p, _) = quick_bed();
    let dp = pdlab::dem::deposit::DepositionParams::default();
    for (dp, field) in [
        (pdlab::dem::deposit::DepositionParams { hold: 0, ..dp }, "deposition.hold"),
        (pdlab::dem::deposit::DepositionParams { dt: Some(-1.0), ..dp }, "deposition.dt"),
        // a settling step too large for the contacts is deposition.dt's, not time.dt's
        (pdlab::dem::deposit::DepositionParams { dt: Some(1e-4), ..dp }, "deposition.dt <="),
    ] {
        let e = pdlab::dem::deposit::deposit(p, &dp).err().expect("refused");
        assert!(e.to_string().contains(field), "{field}: {e}");
    }
}

#[test]
fn too_many_particles_and_bad_fields_are_named() {
    let mut p = Params::paper(0.05, 7.6, Drive::Fixed);
    p.n = 5000;
    let e = p.validate().unwrap_err();
    assert!(matches!(e, DemError::TooManyParticles { .. }));
    assert!(e.to_string().contains("particles.n = 5000"), "{e}");
    let mut p = Params::paper(0.05, 7.6, Drive::Fixed);
    p.sdof.k = -1.0;
    assert!(p.validate().unwrap_err().to_string().contains("sdof.k"));
    p.sdof.k = 1.0;
    p.material.poisson = -1.5;
    assert!(p.validate().unwrap_err().to_string().contains("material.poisson"));
}

#[test]
fn too_large_a_step_is_refused_before_running() {
    let (p, b) = quick_bed();
    let mut q = p.clone();
    q.drive = Drive::Coupled { f: 15.0, u: 0.0045 };
    q.dt = 2e-6;
    let e = Simulation::new(q, &b.positions).err().unwrap();
    assert!(matches!(e, DemError::TimeStepTooLarge { .. }), "{e}");
    assert!(e.to_string().contains("time.dt <="));
}

#[test]
fn an_unstable_run_stops_with_an_error_not_numbers() {
    // Bypass the pre-run check: a fast sphere on a floor with far too large a step.
    let mut p = Params::paper(0.1225, 7.6, Drive::Fixed);
    p.n = 1;
    p.gravity = 0.0;
    p.dt = 1e-5;
    p.guards.min_steps_per_contact = 0.1;
    p.guards.max_impact_speed = Some(0.1);
    let mut sim = Simulation::with_velocities(p, &[[0.018, 0.018, 0.0031]], Some(&[[0.0, 0.0, -50.0]])).unwrap();
    let e = sim.run(10_000, u64::MAX, |_| {}).unwrap_err();
    assert!(
        matches!(e, DemError::OverlapTooLarge { .. } | DemError::ParticleEscaped { .. } | DemError::NonFinite { .. }),
        "{e}"
    );
}

#[test]
fn every_shipped_scene_resolves_and_passes_the_time_step_check() {
    // the scene files in experiments/ are documentation users copy: each
    // must read, validate and be accepted by `pdlab sim`'s first check
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(root.join("experiments"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with("scene-"))
        .collect();
    files.sort();
    for f in &files {
        let s = pdlab::dem::scene::parse_scene(&std::fs::read_to_string(f).unwrap()).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        pdlab::dem::checks::check_time_step(&s.params, 0.0).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
    }
    assert!(files.len() >= 8, "{files:?}");
    assert!(files.iter().any(|f| f.ends_with("scene-frames.yaml")));
}
