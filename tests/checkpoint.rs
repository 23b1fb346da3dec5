//! Checkpoints (`src/dem/checkpoint.rs`): a run cut off at any checkpoint
//! and resumed from its bytes ends with the output of the run that was
//! never cut, to the bit — time series, snapshot, frames, end state and
//! every summary number but the wall time — in a flying bed with
//! orientations and frames, and in a jammed soft bed under a lid with the
//! adaptive step and the steady stop; taking checkpoints changes nothing;
//! a cancel leaves one; a checkpoint refuses other parameters, a damaged
//! file and another format version, naming the fix.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

use pdlab::dem::checkpoint::{Checkpoint, Checkpointing};
use pdlab::dem::deposit::{deposit, Bed};
use pdlab::dem::frames::FrameSpec;
use pdlab::dem::record::{run_from, RunOutput, RunSpec, Start, Summary};
use pdlab::dem::run::run_checkpointed;
use pdlab::dem::scene::{parse_scene, Scene};
use pdlab::dem::{DemError, Drive, Params};
use pdlab::validation::{bed, Resolution};

mod common;

/// The 60-sphere bed of the paper's grains shaken at 15 Hz with A = 2 cm
/// (18 g: it flies), 0.02 s with orientations, frames, a snapshot and the
/// end state.
fn flying() -> &'static (Params, Bed, RunSpec) {
    static B: OnceLock<(Params, Bed, RunSpec)> = OnceLock::new();
    B.get_or_init(|| {
        let (p, b) = bed(Resolution::Quick).unwrap();
        let mut p = p.clone();
        p.drive = Drive::Shaker { f: 15.0, a: 0.02 };
        p.orientations = true;
        let spec = RunSpec {
            duration: 0.02,
            sample_rate: 20_000.0,
            window: (0.005, 0.02),
            snapshot: true,
            steady_stop: None,
            keep_end: true,
            frames: Some(FrameSpec { interval: 0.002, window: (0.0, 0.02) }),
        };
        (p, b, spec)
    })
}

/// 45 soft spheres jammed under a lid 2 mm above the bed's top, coupled at
/// 12 Hz, with the adaptive step and the transient steady stop, which ends
/// the run before its 3 s.
fn jammed() -> &'static (Scene, Bed) {
    static B: OnceLock<(Scene, Bed)> = OnceLock::new();
    B.get_or_init(|| {
        let yaml = "particles: {n: 45}\n\
                    material: {young: 2.03e9, gamma_n: 231.0, gamma_s: 693.0}\n\
                    box: {lz: 0.03}\n\
                    drive: {mode: coupled, f: 12.0, u: 0.0045}\n\
                    time: {dt: 5.0e-7, duration: 3.0, adaptive: {}, steady_stop: {rule: transient, tolerance: 0.02}}\n\
                    deposition: {seed: 3}\n\
                    output: {sample_rate: 2000, window: [1.5, 3.0]}\n";
        let s = parse_scene(yaml).unwrap();
        let b = deposit(&s.params, &s.deposition).unwrap();
        (s, b)
    })
}

/// The output with the wall time zeroed: the one clock-dependent number.
fn comparable(mut o: RunOutput) -> RunOutput {
    o.summary = Summary { wall_time_s: 0.0, ..o.summary };
    o
}

/// Runs `params` from `bed` with a checkpoint at every chunk; the output
/// and the checkpoints' bytes.
fn with_checkpoints(params: &Params, bed: &Bed, spec: &RunSpec) -> (RunOutput, Vec<Vec<u8>>) {
    let mut saved = Vec::new();
    let out = {
        let mut c = Checkpointing { every_s: 0.0, label: "bed".into(), save: Box::new(|c: &Checkpoint| {
            saved.push(c.to_bytes());
            Ok(())
        }) };
        run_checkpointed(params, Start::Bed(&bed.positions), spec, |_| {}, &AtomicBool::new(false), Some(&mut c)).unwrap()
    };
    (out, saved)
}

fn resumed(params: &Params, spec: &RunSpec, bytes: &[u8]) -> RunOutput {
    let c = Checkpoint::from_bytes(bytes, "test").unwrap();
    run_from(params, Start::Resume(&c), spec, |_| {}, &AtomicBool::new(false)).unwrap()
}

fn check_resumes(params: &Params, bed: &Bed, spec: &RunSpec) -> usize {
    let straight = comparable(run_from(params, Start::Bed(&bed.positions), spec, |_| {}, &AtomicBool::new(false)).unwrap());
    let (out, saved) = with_checkpoints(params, bed, spec);
    assert_eq!(comparable(out), straight, "taking checkpoints changed the run");
    assert!(saved.len() >= 20, "{} checkpoints", saved.len());
    for k in [0, saved.len() / 3, saved.len() - 1] {
        assert_eq!(comparable(resumed(params, spec, &saved[k])), straight, "resumed from checkpoint {k} of {}", saved.len());
    }
    saved.len()
}

#[test]
fn a_flying_bed_resumes_to_the_bit() {
    let (p, b, spec) = flying();
    check_resumes(p, b, spec);
    let straight = run_from(p, Start::Bed(&b.positions), spec, |_| {}, &AtomicBool::new(false)).unwrap();
    // the run did what the case is for: the bed left the floor, frames and
    // orientations were kept
    assert!(straight.series.z_low.iter().any(|&z| z > 2.0 * p.radius), "the bed never flew");
    assert_eq!(straight.frames.len(), 11);
    assert!(straight.snapshot.as_ref().unwrap().q.is_some());
}

#[test]
fn a_jammed_bed_with_adaptive_steps_and_a_steady_stop_resumes_to_the_bit() {
    let (s, b) = jammed();
    let n = check_resumes(&s.params, b, &s.run);
    let straight = run_from(&s.params, Start::Bed(&b.positions), &s.run, |_| {}, &AtomicBool::new(false)).unwrap();
    // the lid was reached, long steps were taken, and the run stopped itself
    assert!(straight.summary.t_end < 0.9 * s.run.duration, "no steady stop: {}", straight.summary.t_end);
    assert!(straight.summary.adaptive.unwrap().long_steps > 0);
    assert!(straight.series.z_high.iter().any(|&z| z > s.params.geom.lz - 1.5 * s.params.radius), "the lid was never reached");
    assert!(n >= 20);
}

#[test]
fn a_cancelled_run_leaves_a_checkpoint_it_resumes_from() {
    let (p, b, spec) = flying();
    let straight = comparable(run_from(p, Start::Bed(&b.positions), spec, |_| {}, &AtomicBool::new(false)).unwrap());
    let cancel = AtomicBool::new(false);
    let mut last = None;
    let mut chunks = 0;
    let res = {
        let mut c = Checkpointing { every_s: f64::INFINITY, label: "bed".into(), save: Box::new(|c: &Checkpoint| {
            last = Some(c.to_bytes());
            Ok(())
        }) };
        run_checkpointed(
            p,
            Start::Bed(&b.positions),
            spec,
            |_| {
                chunks += 1;
                if chunks == 40 {
                    cancel.store(true, Ordering::Relaxed);
                }
            },
            &cancel,
            Some(&mut c),
        )
    };
    assert!(matches!(res, Err(DemError::Cancelled { .. })), "{res:?}");
    let bytes = last.expect("a checkpoint on cancel (none by the clock: every_s = ∞)");
    let c = Checkpoint::from_bytes(&bytes, "test").unwrap();
    assert_eq!(c.label(), "bed");
    assert!((c.fraction(p, spec) - 0.4).abs() < 0.011, "{}", c.fraction(p, spec));
    assert!(c.t() > 0.3 * spec.duration && c.t() < 0.5 * spec.duration, "{}", c.t());
    assert_eq!(comparable(resumed(p, spec, &bytes)), straight);
}

#[test]
fn a_checkpoint_refuses_what_it_cannot_resume() {
    let (p, b, spec) = flying();
    let (_, saved) = with_checkpoints(p, b, &RunSpec { duration: 0.002, frames: None, ..*spec });
    let bytes = &saved[0];
    let c = Checkpoint::from_bytes(bytes, "run.checkpoint").unwrap();
    // other parameters, another spec
    let mut other = p.clone();
    other.sdof.c = 26.3;
    for (params, spec) in [(&other, RunSpec { duration: 0.002, frames: None, ..*spec }), (p, RunSpec { duration: 0.003, frames: None, ..*spec })] {
        let e = run_from(params, Start::Resume(&c), &spec, |_| {}, &AtomicBool::new(false)).unwrap_err().to_string();
        assert!(e.contains("other parameters") && e.contains("delete it"), "{e}");
    }
    // a damaged file, another version, not a checkpoint
    let mut bad = bytes.clone();
    let i = bad.len() - 100;
    bad[i] ^= 1;
    let e = Checkpoint::from_bytes(&bad, "run.checkpoint").unwrap_err().to_string();
    assert!(e.contains("run.checkpoint") && e.contains("content hash") && e.contains("delete it"), "{e}");
    let mut v2 = bytes.clone();
    v2[16] = 2;
    let e = Checkpoint::from_bytes(&v2, "run.checkpoint").unwrap_err().to_string();
    assert!(e.contains("format version 2"), "{e}");
    let e = Checkpoint::from_bytes(b"PAR1 not a checkpoint at all, but long enough to have a header", "x.parquet").unwrap_err().to_string();
    assert!(e.contains("not a pdlab checkpoint"), "{e}");
    // through a file: written atomically, read back equal
    let dir = common::tmp("checkpoint-file");
    let path = dir.join("run.checkpoint");
    c.write(&path).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), *bytes);
    assert_eq!(Checkpoint::read(&path).unwrap().to_bytes(), *bytes);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "a temporary file was left");
}

/// `pdlab sim` of `scene` into `dir` with `extra` arguments.
fn sim(dir: &std::path::Path, scene: &std::path::Path, extra: &[&str]) -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_pdlab"));
    c.args(["sim", "--quiet", scene.to_str().unwrap(), "--out", dir.join("run.parquet").to_str().unwrap()]).args(extra);
    c
}

/// The bytes of the tables `pdlab sim` wrote into `dir`.
fn tables(dir: &std::path::Path) -> Vec<Vec<u8>> {
    ["run.parquet", "run.snapshot.parquet", "run.frames.parquet", "run.summary.parquet"].iter().map(|f| std::fs::read(dir.join(f)).unwrap()).collect()
}

#[test]
fn pdlab_sim_killed_or_interrupted_resumes_to_the_same_bytes() {
    let dir = common::tmp("checkpoint-cli");
    let scene = dir.join("scene.yaml");
    std::fs::write(
        &scene,
        "particles: {n: 8, positions: [[0.008, 0.008, 0.003], [0.028, 0.008, 0.003], [0.008, 0.028, 0.003], [0.028, 0.028, 0.003],\n\
         \x20 [0.012, 0.010, 0.012], [0.024, 0.012, 0.015], [0.011, 0.025, 0.018], [0.025, 0.026, 0.021]]}\n\
         box: {lz: 0.05}\n\
         drive: {mode: shaker, f: 15.0, a: 0.01}\n\
         time: {duration: 0.6}\n\
         output: {sample_rate: 4000, snapshot: true, frames: {interval: 0.01}}\n",
    )
    .unwrap();
    let straight = dir.join("straight");
    std::fs::create_dir_all(&straight).unwrap();
    assert!(sim(&straight, &scene, &[]).status().unwrap().success());
    let want = tables(&straight);
    for signal in ["-KILL", "-INT"] {
        let cut = dir.join(&signal[1..]);
        std::fs::create_dir_all(&cut).unwrap();
        let ck = cut.join("run.checkpoint");
        let mut child = sim(&cut, &scene, &["--checkpoint-every", "0.05"]).stderr(std::process::Stdio::piped()).spawn().unwrap();
        let t = std::time::Instant::now();
        while !ck.exists() && t.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        assert!(ck.exists(), "{signal}: no checkpoint within 60 s");
        std::process::Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
        let status = child.wait().unwrap();
        assert!(!status.success(), "{signal}: the run ended before it was cut; lengthen it");
        assert!(ck.exists() && !cut.join("run.parquet").exists());
        if signal == "-INT" {
            assert_eq!(status.code(), Some(130));
        }
        let c = Checkpoint::read(&ck).unwrap();
        assert!(c.t() > 0.0 && c.t() < 0.6);
        let again = sim(&cut, &scene, &["--checkpoint-every", "0.05"]).output().unwrap();
        let err = String::from_utf8_lossy(&again.stderr);
        assert!(again.status.success() && err.contains("resuming from"), "{signal}: {err}");
        assert!(tables(&cut) == want, "{signal}: the resumed run's tables differ from the uncut run's");
        assert!(!ck.exists(), "{signal}: the checkpoint was left after the run");
    }
    // a checkpoint of another scene is refused, naming the file and the fix
    let other = dir.join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::copy(dir.join("KILL").join("run.parquet"), other.join("run.parquet")).unwrap();
    let (p, b, spec) = flying();
    let (_, saved) = with_checkpoints(p, b, &RunSpec { duration: 0.002, frames: None, ..*spec });
    std::fs::write(other.join("run.checkpoint"), &saved[0]).unwrap();
    let o = sim(&other, &scene, &["--checkpoint-every", "1"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("run.checkpoint") && err.contains("another scene") && err.contains("delete it"), "{err}");
}
