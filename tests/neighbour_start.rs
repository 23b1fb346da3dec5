//! The neighbour start (`shortcuts.neighbour_start`, issue 6): a run that
//! continues from another's end state. In the engine: continuing at the same
//! frequency reproduces the uninterrupted run (to rounding, amplified by the
//! impacts), and at another frequency the base displacement is continuous
//! across the hand-off. In the runner: chains of runs per curve, keys that
//! follow the chain, identical bytes on 1 and 2 threads, clear errors.

use std::f64::consts::PI;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use pdlab::dem::deposit::deposit;
use pdlab::dem::handoff::{resume_time, EndState};
use pdlab::dem::record::{run_from, RunOutput, RunSpec, Start};
use pdlab::dem::scene::{parse_scene, Scene};
use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::{from_text, ChainOrder};
use pdlab::experiment::runner::{run, Report, RunOptions, Silent};
use pdlab::experiment::stages::Versions;

/// 45 soft spheres (E/100) on the paper's primary system near resonance.
fn scene(f: f64) -> Scene {
    parse_scene(&format!(
        "particles: {{n: 45}}\nmaterial: {{young: 2.03e9, gamma_n: 231.0, gamma_s: 693.0}}\nbox: {{lz: 0.05}}\nsdof: {{c: 7.6}}\n\
         drive: {{f: {f}}}\ntime: {{dt: 5.0e-7}}\n"
    ))
    .unwrap()
}

fn spec(duration: f64) -> RunSpec {
    RunSpec { duration, sample_rate: 4000.0, window: (0.0, duration), snapshot: false, steady_stop: None, keep_end: true, frames: None }
}

fn go(s: &Scene, start: Start, duration: f64) -> RunOutput {
    run_from(&s.params, start, &spec(duration), |_| {}, &AtomicBool::new(false)).unwrap()
}

/// Largest distance between the particles of two end states, m.
fn max_gap(a: &EndState, b: &EndState) -> f64 {
    let (a, b) = (&a.particles, &b.particles);
    (0..a.x.len()).map(|i| ((a.x[i] - b.x[i]).powi(2) + (a.y[i] - b.y[i]).powi(2) + (a.z[i] - b.z[i]).powi(2)).sqrt()).fold(0.0, f64::max)
}

/// 0.25 s, then 0.01 s continued at the same frequency, against 0.26 s
/// straight (45 spheres at 5 Hz): the drive's phase carries over
/// (t₀ = frac(f t)/f = 0.05 s, not 0.25 s) and the state is handed over
/// exactly but for the re-derived half-step velocities and the first
/// damping prediction, so the two agree to rounding: box and particles
/// within 1e-15 m (measured 4e-18 and 7e-18 m). Rounding differences then
/// grow as in any granular flow: 3e-12 m after 0.05 s and 2 mm after 0.25 s
/// (measured), so a continued run is a new realisation of the same steady
/// state, not a bitwise extension.
#[test]
fn continuing_at_the_same_frequency_reproduces_the_straight_run() {
    let s = scene(5.0);
    let bed = deposit(&s.params, &s.deposition).unwrap();
    let straight = go(&s, Start::Bed(&bed.positions), 0.26);
    let first = go(&s, Start::Bed(&bed.positions), 0.25);
    let e1 = first.end.as_ref().unwrap();
    let t0 = resume_time(e1, 5.0);
    assert!((t0 - 0.05).abs() < 1e-9, "t0 = {t0}");
    let second = go(&s, Start::Continue(e1), 0.01);
    let (a, b) = (straight.end.as_ref().unwrap(), second.end.as_ref().unwrap());
    // the same phase: 1.3 periods against 0.3
    assert!((a.particles.t - 0.26).abs() < 1e-9 && (b.particles.t - (t0 + 0.01)).abs() < 1e-9, "{} {}", a.particles.t, b.particles.t);
    let (dz, dx) = ((a.box_z - b.box_z).abs(), max_gap(a, b));
    assert!(dz < 1e-15 && dx < 1e-15, "box differs by {dz:e} m, particles by {dx:e} m");
    // and the box really moved
    assert!((e1.box_z - b.box_z).abs() > 1e-5, "{} {}", e1.box_z, b.box_z);
}

/// At another frequency the base displacement u = U cos ωt is continuous
/// across the hand-off (the phase carries over), and the continued run's
/// energy balance closes within 1e-3 of the drive's work.
#[test]
fn at_another_frequency_the_drive_phase_carries_over() {
    let s15 = scene(15.0);
    let bed = deposit(&s15.params, &s15.deposition).unwrap();
    let first = go(&s15, Start::Bed(&bed.positions), 0.137);
    let e = first.end.as_ref().unwrap();
    let s16 = scene(16.0);
    let second = go(&s16, Start::Continue(e), 0.1);
    let u = 0.0045;
    let u_end = u * (2.0 * PI * 15.0 * e.particles.t).cos();
    let u_start = second.series.u[0];
    assert!((u_end - u_start).abs() < 1e-9 * u, "u jumps from {u_end} to {u_start}");
    assert_eq!(second.series.z[0], e.box_z);
    let t0 = resume_time(e, 16.0);
    assert!((0.0..1.0 / 16.0).contains(&t0) && second.series.t[0] == t0);
    let r = &second.summary;
    assert!(r.energy_residual.abs() <= 1e-3 * r.w_drive.abs(), "residual {} of {}", r.energy_residual, r.w_drive);
}

/// A continued state must match the scene.
#[test]
fn a_state_of_another_scene_is_refused() {
    let s = scene(15.0);
    let bed = deposit(&s.params, &s.deposition).unwrap();
    let mut e = go(&s, Start::Bed(&bed.positions), 0.01).end.unwrap();
    e.particles.x.pop();
    let err = run_from(&s.params, Start::Continue(&e), &spec(0.01), |_| {}, &AtomicBool::new(false)).unwrap_err().to_string();
    assert!(err.contains("start state") && err.contains("44 spheres"), "{err}");
}

// ---- the runner -------------------------------------------------------------

const TINY: &str = include_str!("fixtures/tiny.yaml");

fn chained(extra: &str) -> String {
    format!("{TINY}shortcuts: {{neighbour_start: {{duration: 0.4{extra}}}}}\n")
}

mod common;

use common::tmp;

fn run_in(root: &Path, text: &str, jobs: usize) -> Report {
    let opts = RunOptions { jobs, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: None, checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
    run(&from_text(text, "tiny.yaml").unwrap(), &Store::new(root.join("results/cache")), &opts).unwrap()
}

fn counts(r: &Report) -> (usize, usize, usize, usize) {
    (r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit"))
}

#[test]
fn each_curve_is_a_chain_in_frequency_order() {
    let p = from_text(&chained(""), "tiny.yaml").unwrap();
    assert_eq!(p.chains.len(), 2);
    for c in &p.chains {
        let f: Vec<f64> = c.iter().map(|&i| p.points[i].f).collect();
        assert_eq!(f, [6.0, 10.0, 14.0, 18.0]);
        assert_eq!(p.points[c[0]].after, None);
        assert_eq!(p.points[c[0]].scene.run.duration, 0.5);
        for k in 1..c.len() {
            assert_eq!(p.points[c[k]].after, Some(c[k - 1]));
            assert_eq!(p.points[c[k]].scene.run.duration, 0.4);
        }
        assert!(c.iter().all(|&i| p.points[i].scene.run.keep_end));
    }
    let down = from_text(&chained(", order: descending"), "tiny.yaml").unwrap();
    assert_eq!(down.curves[0].neighbour.unwrap().order, ChainOrder::Descending);
    let f: Vec<f64> = down.chains[0].iter().map(|&i| down.points[i].f).collect();
    assert_eq!(f, [18.0, 14.0, 10.0, 6.0]);
    // without the shortcut every point is its own chain
    assert_eq!(from_text(TINY, "tiny.yaml").unwrap().chains.len(), 8);
}

#[test]
fn a_chain_runs_identically_on_one_and_two_threads_and_reruns_from_a_changed_frequency() {
    let (a, b) = (tmp("j1"), tmp("j2"));
    assert_eq!(counts(&run_in(&a, &chained(""), 1)), (1, 8, 8, 4));
    assert_eq!(counts(&run_in(&b, &chained(""), 2)), (1, 8, 8, 4));
    for f in ["frf.parquet", "fits.parquet"] {
        assert_eq!(std::fs::read(a.join("results/tiny").join(f)).unwrap(), std::fs::read(b.join("results/tiny").join(f)).unwrap(), "{f}");
    }
    let frf = pdlab::io::read_parquet(&a.join("results/tiny/frf.parquet")).unwrap();
    assert!(pdlab::io::f64_column(&frf, "x").unwrap().iter().all(|x| x.is_finite() && *x > 0.0));
    // 14 → 15 Hz: the 6 and 10 Hz runs stay, the chain reruns from 15 Hz on
    let moved = chained("").replace("drive.f: [6.0, 10.0, 14.0, 18.0]", "drive.f: [6.0, 10.0, 15.0, 18.0]").replace("f: 14.0}]", "f: 15.0}]");
    let r = run_in(&a, &moved, 2);
    assert_eq!(counts(&r), (0, 4, 4, 4), "{:?}", r.executed);
    assert!(r.executed.iter().filter(|e| e.stage == "dem").all(|e| e.label.contains("drive.f=15") || e.label.contains("drive.f=18")));
    // nothing changed: nothing runs
    assert_eq!(counts(&run_in(&a, &moved, 2)), (0, 0, 0, 0));
    // status names the chain as the reason a run waits
    let p = from_text(&moved.replace("duration: 0.4", "duration: 0.35"), "tiny.yaml").unwrap();
    let st = pdlab::experiment::status::status(&p, &Store::new(a.join("results/cache")), &Versions::default(), &a.join("results"));
    let dem = &st.stages[1].reasons;
    assert_eq!(dem.get("waits on the run before it in its chain"), Some(&4), "{dem:?}");
}

#[test]
fn bad_neighbour_starts_get_clear_errors() {
    let e = from_text(&chained("").replace("duration: 0.4", "duration: -1"), "t.yaml").unwrap_err().to_string();
    assert!(e.contains("shortcuts.neighbour_start.duration") && e.contains("> 0 s"), "{e}");
    let stop = chained("").replace("duration: 0.5}", "duration: 0.5, steady_stop: {tolerance: 0.1}}");
    let e = from_text(&stop, "t.yaml").unwrap_err().to_string();
    assert!(e.contains("shortcuts.neighbour_start") && e.contains("steady_stop"), "{e}");
    let e = from_text(&chained("").replace("duration: 0.4", "duration: 0.4, order: upward"), "t.yaml").unwrap_err().to_string();
    assert!(e.contains("ascending") || e.contains("unknown variant"), "{e}");
}
