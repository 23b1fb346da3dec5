//! Adaptive time steps (`time.adaptive`, issue 6), each against the same
//! scene at a fixed δt: free flight is exact; a fast head-on collision that a
//! long step would tunnel through is resolved as at δt; a bouncing sphere
//! and a driven gas match the fixed-step run, conserve the energy balance
//! and never end a long step in contact; `max_factor: 1` changes no bit;
//! misspelt keys are named (out-of-range values are tested with the other
//! scene fields in `src/dem/scene.rs`).

use pdlab::dem::deposit::dilute_arrangement;
use pdlab::dem::params::Adaptive;
use pdlab::dem::record::{run_scene, RunSpec};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::{Drive, Params, Simulation};

fn adaptive(p: &Params, max_factor: u32) -> Params {
    Params { adaptive: Some(Adaptive { max_factor, margin: 0.5 }), ..p.clone() }
}

fn spec(duration: f64, sample_rate: f64) -> RunSpec {
    RunSpec { duration, sample_rate, window: (0.0, duration), snapshot: true, steady_stop: None, keep_end: false, frames: None }
}

/// Runs `p` from `pos` with velocities `vel` for `n` steps of δt, sampling
/// `every` steps; returns the simulation at the end and the samples (t, box z, highest z).
fn run(p: Params, pos: &[[f64; 3]], vel: &[[f64; 3]], n: u64, every: u64) -> (Simulation, Vec<[f64; 3]>) {
    let mut sim = Simulation::with_velocities(p, pos, Some(vel)).unwrap();
    let mut out = Vec::new();
    sim.run(n, every, |s| out.push([s.t, s.boxs.z, s.bed_extent().1])).unwrap();
    (sim, out)
}

fn one_sphere(drive: Drive) -> Params {
    Params { n: 1, ..Params::paper(0.1225, 7.6, drive) }
}

/// Under gravity alone the leapfrog is exact for any step length, so long
/// steps reproduce the fixed-step flight to rounding, in a 64th of the steps.
#[test]
fn free_flight_matches_fixed_steps_to_rounding() {
    let p = one_sphere(Drive::Fixed);
    let (pos, vel) = ([[0.018, 0.018, 0.06]], [[0.3, -0.2, 0.5]]);
    let n = (0.01 / p.dt) as u64;
    let (a, sa) = run(p.clone(), &pos, &vel, n, 10_000);
    let (b, sb) = run(adaptive(&p, 64), &pos, &vel, n, 10_000);
    assert_eq!(a.steps, b.steps);
    assert_eq!(sa.len(), sb.len());
    for (x, y) in sa.iter().zip(&sb) {
        assert_eq!(x[0], y[0], "samples fall on the same times");
        assert!((x[2] - y[2]).abs() < 1e-13, "height {} vs {}", x[2], y[2]);
    }
    let (va, vb) = (a.velocities(), b.velocities());
    assert!((va.vz[0] - vb.vz[0]).abs() < 1e-12 && (va.vx[0] - vb.vx[0]).abs() < 1e-14);
    assert!((a.particles.x[0] - b.particles.x[0]).abs() < 1e-14);
    assert_eq!(b.acc.long_step_contacts, 0);
    let integrator_steps = b.integrator_steps();
    assert!(integrator_steps * 60 < b.steps, "{integrator_steps} integrator steps for {} δt", b.steps);
}

/// Two spheres closing at 10 m/s from a 1 mm gap: a step of 10⁴ δt would
/// carry them 8.75 mm, through each other. The closing bound shortens the
/// steps before the contact, which then runs at δt: the outgoing velocities
/// equal the fixed-step ones.
#[test]
fn fast_head_on_collision_is_not_tunnelled() {
    let mut p = Params { n: 2, gravity: 0.0, ..Params::paper(0.1225, 7.6, Drive::Fixed) };
    p.guards.max_impact_speed = Some(10.0);
    let (x0, gap) = (0.01, 1e-3);
    let pos = [[x0, 0.018, 0.05], [x0 + 0.006 + gap, 0.018, 0.05]];
    let vel = [[5.0, 0.0, 0.0], [-5.0, 0.0, 0.0]];
    let n = (4e-4 / p.dt) as u64;
    let (a, _) = run(p.clone(), &pos, &vel, n, u64::MAX);
    let (b, _) = run(adaptive(&p, 10_000), &pos, &vel, n, u64::MAX);
    let (va, vb) = (a.velocities(), b.velocities());
    assert!(va.vx[0] < -4.0, "the spheres bounced at δt: {}", va.vx[0]);
    for i in 0..2 {
        assert!((va.vx[i] - vb.vx[i]).abs() < 1e-9 * 5.0, "sphere {i}: {} vs {}", va.vx[i], vb.vx[i]);
    }
    assert!((a.acc.max_overlap - b.acc.max_overlap).abs() < 1e-9 * a.acc.max_overlap);
    assert_eq!(b.acc.long_step_contacts, 0);
    assert!(b.acc.long_steps > 0 && b.acc.long_ticks > n / 2, "long steps covered {} of {n} δt", b.acc.long_ticks);
}

/// A sphere dropped on the floor bounces several times: its heights and the
/// energy it dissipates match the fixed step. (The box is fixed: on a box
/// vibrating near g a bouncing ball is chaotic and any rounding grows; the
/// coupled box is compared over a short time in the gas test.)
#[test]
fn bouncing_sphere_matches_fixed_steps() {
    let p = one_sphere(Drive::Fixed);
    let (pos, vel) = ([[0.018, 0.018, 0.02]], [[0.0, 0.0, 0.0]]);
    let n = (0.3 / p.dt) as u64;
    let (a, sa) = run(p.clone(), &pos, &vel, n, 2_000);
    let (b, sb) = run(adaptive(&p, 64), &pos, &vel, n, 2_000);
    assert!(a.acc.contact_evals > 300, "the sphere bounced a few times: {} contact evaluations", a.acc.contact_evals);
    let resid = |s: &Simulation| (s.acc.e_contacts - a.acc.e_contacts).abs() / a.acc.e_contacts;
    let worst = sa.iter().zip(&sb).map(|(x, y)| (x[2] - y[2]).abs()).fold(0.0, f64::max);
    // in flight the two agree to rounding (about 1e-12 m after 10⁶ fixed
    // steps' additions); a rounding-level difference can move a contact's
    // onset by one δt, which changes a bounce by O(v δt · δt/t_c) ~ 1e-9 m
    assert!(worst < 1e-8, "sphere height differs by {worst:e} m");
    assert!(resid(&b) < 1e-5, "contact dissipation differs by {:e} relative", resid(&b));
    assert_eq!(b.acc.long_step_contacts, 0);
    assert!(b.acc.long_ticks * 2 > n, "long steps covered {} of {n} δt", b.acc.long_ticks);
}

/// What the gas test compares.
struct GasRun {
    e_contacts: f64,
    w_drive: f64,
    residual: f64,
    box_z: f64,
    long_step_contacts: u64,
    integrator_steps: u64,
    steps: u64,
}

fn gas(adapt: Option<u32>) -> GasRun {
    let base = Params { n: 150, ..Params::paper(0.372, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }) };
    let p = match adapt {
        Some(m) => adaptive(&base, m),
        None => base,
    };
    let pos = dilute_arrangement(&p, 0.3, 3).unwrap();
    let mut rng = pdlab::random::Stream::seeded(5);
    let vel: Vec<[f64; 3]> = (0..p.n).map(|_| [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)]).collect();
    let mut sim = Simulation::with_velocities(p.clone(), &pos, Some(&vel)).unwrap();
    let e0 = sim.energy().total();
    sim.run((0.03 / p.dt) as u64, u64::MAX, |_| {}).unwrap();
    let a = sim.acc;
    GasRun {
        e_contacts: a.e_contacts,
        w_drive: a.w_drive,
        residual: (sim.energy().total() - e0) + a.e_contacts + a.e_dashpot - a.w_drive,
        box_z: sim.boxs.z,
        long_step_contacts: a.long_step_contacts,
        integrator_steps: sim.integrator_steps(),
        steps: sim.steps,
    }
}

/// A driven gas of 150 spheres over 0.03 s (hundreds of collisions): the
/// contact dissipation and the box match the fixed step, the energy
/// balance holds to 1e-3 of the work, and no long step ends in contact.
#[test]
fn driven_gas_matches_fixed_steps_and_balances_energy() {
    let (a, b) = (gas(None), gas(Some(64)));
    assert!(a.e_contacts > 1e-4, "the gas collides: {} J", a.e_contacts);
    let de = (a.e_contacts - b.e_contacts).abs() / a.e_contacts;
    assert!(de < 1e-3, "contact dissipation differs by {de:e} relative");
    assert!((a.box_z - b.box_z).abs() < 1e-8, "box z {} vs {}", a.box_z, b.box_z);
    assert!(b.residual.abs() < 1e-3 * b.w_drive.abs(), "residual {} J of work {} J", b.residual, b.w_drive);
    assert_eq!(b.long_step_contacts, 0, "long steps ending in contact");
    assert!(b.integrator_steps * 2 < b.steps, "{} integrator steps for {} δt", b.integrator_steps, b.steps);
}

/// `max_factor: 1` is the fixed-step integrator, bit for bit.
#[test]
fn max_factor_one_changes_no_bit() {
    let p = one_sphere(Drive::Coupled { f: 12.0, u: 0.0045 });
    let pos = [[0.018, 0.018, 0.01]];
    let a = run_scene(&p, &pos, &spec(0.05, 4000.0), |_| {}).unwrap();
    let b = run_scene(&adaptive(&p, 1), &pos, &spec(0.05, 4000.0), |_| {}).unwrap();
    assert_eq!(a.series, b.series);
    assert_eq!(a.snapshot, b.snapshot);
}

#[test]
fn adaptive_keys_are_checked() {
    // out-of-range values: with the other fields in src/dem/scene.rs's
    // `bad_values_name_the_field`
    let e = parse_scene("time: {adaptive: {max_factr: 8}}").unwrap_err().to_string();
    assert!(e.contains("max_factor"), "{e}");
    let s = parse_scene("time: {adaptive: {}}").unwrap();
    assert_eq!(s.params.adaptive, Some(Adaptive::default()));
}
