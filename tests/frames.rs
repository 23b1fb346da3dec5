//! Particle frames (`output.frames`): each frame is the state at its sample
//! (checked against the run's own time series and final snapshot), taking
//! them changes no other output bit, the Parquet table and the LAMMPS text
//! dump hold the same numbers to the bit (the dump read back by a parser
//! written here from the LAMMPS `dump custom` layout; `make interop` reads
//! it with ASE as well), and bad settings are refused naming the key.

use std::sync::OnceLock;

use pdlab::dem::deposit::Bed;
use pdlab::dem::frames::{FrameFormat, FrameSpec, Frames};
use pdlab::dem::record::{run_scene, RunOutput, RunSpec};
use pdlab::dem::scene::parse_scene;
use pdlab::dem::{Drive, Params};
use pdlab::io;
use pdlab::validation::{bed, Resolution};

mod common;

fn quick_bed() -> &'static (Params, Bed) {
    static B: OnceLock<(Params, Bed)> = OnceLock::new();
    B.get_or_init(|| bed(Resolution::Quick).unwrap())
}

/// The sample interval of [`shaken`]: 500 steps of the paper's δt, s.
const H: f64 = 500.0 * 8.75e-8;

/// The 60-sphere bed shaken hard enough to fly (A = 2 cm at 15 Hz) for
/// 400 samples (17.5 ms).
fn shaken(frames: Option<FrameSpec>, orientations: bool) -> (Params, RunOutput) {
    let (p, b) = quick_bed();
    let mut p = p.clone();
    p.drive = Drive::Shaker { f: 15.0, a: 0.02 };
    p.orientations = orientations;
    assert_eq!(p.dt, 8.75e-8);
    let spec = RunSpec { duration: 400.0 * H, sample_rate: 1.0 / H, window: (0.0, 400.0 * H), snapshot: true, steady_stop: None, keep_end: false, frames };
    let out = run_scene(&p, &b.positions, &spec, |_| {}).unwrap();
    (p, out)
}

/// Every 50th sample, the first and the last included (9 frames).
fn every_50() -> Option<FrameSpec> {
    Some(FrameSpec { interval: 50.0 * H, window: (0.0, 400.0 * H) })
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn frames_are_the_state_at_their_samples_and_change_nothing_else() {
    let (p, with) = shaken(every_50(), false);
    let (_, without) = shaken(None, false);
    let f = &with.frames;
    assert_eq!(f.len(), 9);
    assert!(without.frames.is_empty());
    for (k, s) in f.snaps.iter().enumerate() {
        assert!((s.t - 50.0 * H * k as f64).abs() < 1e-12, "frame {k} at {}", s.t);
        assert_eq!(s.x.len(), p.n);
        // the same sample of the time series: floor position and bed extent
        let i = with.series.t.iter().position(|&t| t == s.t).expect("a frame at a sample");
        assert_eq!(f.box_z[k].to_bits(), with.series.z[i].to_bits());
        let lo = s.z.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = s.z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert_eq!((lo.to_bits(), hi.to_bits()), (with.series.z_low[i].to_bits(), with.series.z_high[i].to_bits()), "frame {k}");
        if k > 0 {
            assert!(f.step[k] > f.step[k - 1]);
        }
    }
    // the bed moved: frames are not copies of one state
    assert_ne!(bits(&f.snaps[0].z), bits(&f.snaps[8].z));
    // the last frame, at the end of the run, is the final snapshot
    assert_eq!(f.snaps.last(), with.snapshot.as_ref());
    assert_eq!(*f.step.last().unwrap(), with.summary.steps);
    // no other output changes
    assert_eq!(with.series, without.series);
    assert_eq!(with.snapshot, without.snapshot);
    let strip = |o: &RunOutput| pdlab::dem::record::Summary { wall_time_s: 0.0, ..o.summary.clone() };
    assert_eq!(strip(&with), strip(&without));
}

#[test]
fn a_frame_is_the_sample_nearest_its_time() {
    // nominal times 5, 8, 11, 14 ms: none on a sample
    let (_, out) = shaken(Some(FrameSpec { interval: 0.003, window: (0.005, 0.015) }), false);
    let t: Vec<f64> = out.frames.snaps.iter().map(|s| s.t).collect();
    assert_eq!(t.len(), 4, "{t:?}");
    for (k, t) in t.iter().enumerate() {
        let nominal = 0.005 + 0.003 * k as f64;
        assert!((t - nominal).abs() <= 0.5 * H + 1e-15, "frame {k}: {t} for {nominal}");
        // on a sample
        assert!((t / H - (t / H).round()).abs() < 1e-6, "{t}");
    }
}

/// One frame of a dump as this parser reads the `dump custom` layout.
struct DumpFrame {
    time: f64,
    step: u64,
    bounds: [[f64; 2]; 3],
    columns: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn parse_dump(text: &str) -> Vec<DumpFrame> {
    let mut lines = text.lines();
    let mut out = Vec::new();
    let num = |s: &str| -> f64 { s.parse().unwrap() };
    while let Some(l) = lines.next() {
        assert_eq!(l, "ITEM: TIME");
        let time = num(lines.next().unwrap());
        assert_eq!(lines.next(), Some("ITEM: TIMESTEP"));
        let step = lines.next().unwrap().parse().unwrap();
        assert_eq!(lines.next(), Some("ITEM: NUMBER OF ATOMS"));
        let n: usize = lines.next().unwrap().parse().unwrap();
        assert_eq!(lines.next(), Some("ITEM: BOX BOUNDS ff ff ff"));
        let mut bounds = [[0.0; 2]; 3];
        for b in &mut bounds {
            let v: Vec<f64> = lines.next().unwrap().split(' ').map(num).collect();
            *b = [v[0], v[1]];
        }
        let head = lines.next().unwrap();
        let columns: Vec<String> = head.strip_prefix("ITEM: ATOMS ").unwrap().split(' ').map(String::from).collect();
        let rows = (0..n).map(|_| lines.next().unwrap().split(' ').map(String::from).collect()).collect();
        out.push(DumpFrame { time, step, bounds, columns, rows });
    }
    out
}

fn dump_text(p: &Params, f: &Frames) -> String {
    let mut buf = Vec::new();
    io::frames::dump_to(&mut buf, f, p).unwrap();
    String::from_utf8(buf).unwrap()
}

#[test]
fn the_dump_holds_the_frames_to_the_bit() {
    for orientations in [false, true] {
        let (p, out) = shaken(every_50(), orientations);
        let f = &out.frames;
        let dump = parse_dump(&dump_text(&p, f));
        assert_eq!(dump.len(), f.len());
        for (k, (d, s)) in dump.iter().zip(&f.snaps).enumerate() {
            assert_eq!((d.time.to_bits(), d.step), (s.t.to_bits(), f.step[k]));
            assert_eq!(d.bounds, [[0.0, p.geom.lx], [0.0, p.geom.ly], [f.box_z[k], f.box_z[k] + p.geom.lz]]);
            let mut want = "id type x y z vx vy vz omegax omegay omegaz radius".to_string();
            if orientations {
                want += " quatw quati quatj quatk";
            }
            assert_eq!(d.columns.join(" "), want);
            for (i, row) in d.rows.iter().enumerate() {
                let v = |c: usize| row[c].parse::<f64>().unwrap().to_bits();
                assert_eq!((row[0].as_str(), row[1].as_str()), ((i + 1).to_string().as_str(), "1"));
                let lab_z = s.z[i] + f.box_z[k];
                let want = [s.x[i], s.y[i], lab_z, s.vx[i], s.vy[i], s.vz[i], s.wx[i], s.wy[i], s.wz[i], p.radius];
                for (c, w) in want.iter().enumerate() {
                    assert_eq!(v(c + 2), w.to_bits(), "frame {k} sphere {i} column {}", d.columns[c + 2]);
                }
                // inside the box the bounds describe
                let z = f64::from_bits(v(4));
                assert!(z >= d.bounds[2][0] && z <= d.bounds[2][1]);
                if orientations {
                    let q: Vec<f64> = (12..16).map(|c| f64::from_bits(v(c))).collect();
                    assert!((q.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
                }
            }
        }
    }
}

#[test]
fn the_parquet_table_holds_the_frames_to_the_bit() {
    let (p, out) = shaken(every_50(), false);
    let f = &out.frames;
    let mut df = io::frames::frames_frame(f, &p).unwrap();
    let back = io::frame_from_bytes(&io::parquet_bytes(&mut df).unwrap()).unwrap();
    assert_eq!(back.height(), f.len() * p.n);
    let names: Vec<String> = back.get_column_names().iter().map(|s| s.to_string()).collect();
    assert_eq!(names.join(" "), "frame step t box_z id x y z vx vy vz wx wy wz");
    let frame: Vec<u32> = back.column("frame").unwrap().u32().unwrap().into_no_null_iter().collect();
    let z = io::f64_column(&back, "z").unwrap();
    let box_z = io::f64_column(&back, "box_z").unwrap();
    for (k, s) in f.snaps.iter().enumerate() {
        let rows = k * p.n..(k + 1) * p.n;
        assert!(frame[rows.clone()].iter().all(|&x| x == k as u32));
        assert_eq!(bits(&z[rows.clone()]), bits(&s.z));
        assert!(box_z[rows].iter().all(|b| b.to_bits() == f.box_z[k].to_bits()));
    }
    // no frame in the window: the columns and no rows
    assert_eq!(io::frames::frames_frame(&Frames::default(), &p).unwrap().height(), 0);
}

#[test]
fn scene_keys_resolve_and_bad_values_name_the_key() {
    let s = parse_scene("time: {duration: 0.5}\noutput: {frames: {}}").unwrap();
    assert_eq!(s.run.frames, Some(FrameSpec { interval: 0.005, window: (0.0, 0.5) }));
    assert_eq!(s.frame_formats, vec![FrameFormat::Parquet]);
    let s = parse_scene("time: {duration: 0.5}\noutput: {frames: {interval: 0.01, window: [0.1, 0.4], format: [lammps-dump, parquet, lammps-dump]}}").unwrap();
    assert_eq!(s.run.frames, Some(FrameSpec { interval: 0.01, window: (0.1, 0.4) }));
    assert_eq!(s.frame_formats, vec![FrameFormat::Parquet, FrameFormat::LammpsDump]);
    assert_eq!(parse_scene("{}").unwrap().run.frames, None);
    for (y, want) in [
        ("output: {frames: {interval: -1}}", "output.frames.interval"),
        ("output: {sample_rate: 2000, frames: {interval: 0.0001}}", "at least one sample interval"),
        ("time: {duration: 1}\noutput: {frames: {window: [0.5, 2]}}", "output.frames.window"),
        ("output: {frames: {format: []}}", "output.frames.format"),
        ("output: {frames: {format: [vtk]}}", "lammps-dump"),
        ("output: {frames: {every: 0.01}}", "interval"),
        ("time: {duration: 13.12}\noutput: {frames: {interval: 0.0005}}", "at most 5000000"),
    ] {
        let e = parse_scene(y).unwrap_err().to_string();
        assert!(e.contains(want), "{y}: {e}");
    }
}

#[test]
fn pdlab_sim_writes_the_frames_it_is_asked_for() {
    let dir = common::tmp("frames-sim");
    let scene = dir.join("scene.yaml");
    std::fs::write(
        &scene,
        "particles: {n: 2, positions: [[0.01, 0.01, 0.003], [0.02, 0.02, 0.003]]}\n\
         drive: {mode: shaker, f: 15, a: 0.001}\n\
         time: {duration: 0.0101}\n\
         output: {sample_rate: 1000, frames: {interval: 0.005, format: [parquet, lammps-dump]}}\n",
    )
    .unwrap();
    let out = dir.join("run.parquet");
    let st = std::process::Command::new(env!("CARGO_BIN_EXE_pdlab"))
        .args(["sim", "--quiet", scene.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    let table = io::read_parquet(&dir.join("run.frames.parquet")).unwrap();
    assert_eq!(table.height(), 3 * 2);
    let dump = parse_dump(&std::fs::read_to_string(dir.join("run.lammpstrj")).unwrap());
    assert_eq!(dump.len(), 3);
    assert!(String::from_utf8_lossy(&st.stderr).contains("3 frames of 2 spheres"));
}
