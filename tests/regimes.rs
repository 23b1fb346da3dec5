//! Regimes (`regimes.<name>`): a sweep split into parts that run at their own
//! fidelity. Each part gets its overlay and nothing else; the split plays no
//! part in any key (a part whose scene is unchanged reruns nothing); the
//! published tables keep the order of the unsplit sweep and name each
//! point's regime; overlapping or malformed regimes are clear errors.
//! On `tests/fixtures/tiny.yaml` (45 soft spheres, 0.5 s runs).

mod common;

use common::tmp;

use std::path::Path;

use pdlab::experiment::plan::{from_text, Plan};
use pdlab::experiment::runner::Report;

const TINY: &str = include_str!("fixtures/tiny.yaml");

/// The tiny experiment split by box height: 0.03 m as written, 0.04 m with
/// shorter runs.
const SPLIT: &str = "regimes:
  low:
    description: as written
    sweep: {box.lz: [0.03]}
  high:
    scene: {time: {duration: 0.4}}
    sweep: {box.lz: [0.04]}
";


fn run_text(root: &Path, text: &str) -> Report {
    common::run_text(root, text, "tiny.yaml")
}

fn err(text: &str) -> String {
    from_text(text, "tiny.yaml").unwrap_err().to_string()
}

fn strings(df: &polars::prelude::DataFrame, col: &str) -> Vec<String> {
    df.column(col).unwrap().str().unwrap().into_iter().map(|s| s.unwrap_or("").to_string()).collect()
}

#[test]
fn each_regime_runs_its_part_at_its_own_fidelity() {
    let whole: Plan = from_text(TINY, "tiny.yaml").unwrap();
    let split: Plan = from_text(&format!("{TINY}{SPLIT}"), "tiny.yaml").unwrap();
    // the same points in the same order, the same curves
    let labels = |p: &Plan| p.points.iter().map(|x| x.label.clone()).collect::<Vec<_>>();
    assert_eq!(labels(&split), labels(&whole));
    assert_eq!(split.curves.iter().map(|c| (c.c, c.lz)).collect::<Vec<_>>(), whole.curves.iter().map(|c| (c.c, c.lz)).collect::<Vec<_>>());
    assert_eq!(split.axes, whole.axes, "the plan's axes are the union of the regimes'");
    for (a, b) in split.points.iter().zip(&whole.points) {
        let lz = a.scene.params.geom.lz;
        let (regime, duration) = if lz == 0.03 { ("low", 0.5) } else { ("high", 0.4) };
        assert_eq!((a.regime.as_deref(), a.scene.run.duration), (Some(regime), duration), "{}", a.label);
        assert_eq!(a.scene.params, b.scene.params, "the overlay touches only the run length");
        if lz == 0.03 {
            assert_eq!(a.scene, b.scene, "a regime without a scene overlay is the experiment as written");
        }
    }
    assert_eq!(split.curves.iter().map(|c| c.regime.as_deref()).collect::<Vec<_>>(), vec![Some("low"), Some("high")]);
    assert!(whole.points.iter().all(|p| p.regime.is_none()));
}

#[test]
fn the_split_enters_no_key_and_is_published() {
    let d = tmp("publish");
    let r = run_text(&d, TINY);
    assert_eq!(r.ran("dem"), 8);
    // 0.03 m keeps its scene: nothing of it reruns; 0.04 m runs 0.4 s now
    let r = run_text(&d, &format!("{TINY}{SPLIT}"));
    assert_eq!((r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit")), (0, 4, 4, 2), "{:?}", r.executed);
    assert!(r.executed.iter().filter(|e| e.stage == "dem").all(|e| e.label.contains("box.lz=0.04")), "{:?}", r.executed);
    let frf = pdlab::io::read_parquet(&d.join("results/tiny/frf.parquet")).unwrap();
    let lz: Vec<f64> = frf.column("lz").unwrap().f64().unwrap().into_no_null_iter().collect();
    let regime = strings(&frf, "regime");
    assert_eq!(regime.len(), 8);
    for (l, r) in lz.iter().zip(&regime) {
        assert_eq!(r, if *l == 0.03 { "low" } else { "high" });
    }
    let fits = pdlab::io::read_parquet(&d.join("results/tiny/fits.parquet")).unwrap();
    assert!(strings(&fits, "regime").iter().all(|r| r == "low" || r == "high"));
    let manifest: serde_json::Value = serde_json::from_slice(&std::fs::read(d.join("results/tiny/manifest.json")).unwrap()).unwrap();
    let regimes = &manifest["resolved"]["regimes"];
    assert_eq!((regimes["low"]["points"].as_u64(), regimes["high"]["run"]["duration"].as_f64()), (Some(4), Some(0.4)), "{regimes}");
    // every point carries its regime and its own resolved scene
    let points = manifest["points"].as_array().unwrap();
    assert_eq!(points.len(), 8);
    for p in points {
        let lz = p["coords"]["box.lz"].as_f64().unwrap();
        assert_eq!(p["regime"].as_str(), Some(if lz == 0.03 { "low" } else { "high" }), "{p}");
        assert_eq!(p["scene"]["params"]["geom"]["lz"].as_f64(), Some(lz), "{p}");
        assert_eq!(p["scene"]["params"]["drive"]["Coupled"]["f"], p["coords"]["drive.f"], "{p}");
        assert_eq!(p["scene"]["run"]["duration"].as_f64(), Some(if lz == 0.03 { 0.5 } else { 0.4 }), "{p}");
        assert_eq!(p["rigid"].as_bool(), Some(false), "{p}");
    }
    // renaming a regime reruns nothing
    let r = run_text(&d, &format!("{TINY}{}", SPLIT.replace("high:", "short:")));
    assert_eq!(r.ran("dem") + r.ran("steady") + r.ran("fit"), 0, "{:?}", r.executed);
    // without regimes the column is there, empty
    run_text(&d, TINY);
    let frf = pdlab::io::read_parquet(&d.join("results/tiny/frf.parquet")).unwrap();
    assert!(strings(&frf, "regime").iter().all(String::is_empty));
}

#[test]
fn a_preset_brings_its_own_regimes() {
    let text = format!(
        "{TINY}fidelity:\n  presets:\n    split:\n      scene: {{time: {{duration: 0.45}}}}\n      regimes:\n        a: {{sweep: {{box.lz: [0.03]}}}}\n        b: {{sweep: {{box.lz: [0.04]}}, scene: {{time: {{duration: 0.4}}}}}}\n"
    );
    let raw = pdlab::experiment::config::RawExperiment::parse(&text, "tiny.yaml").unwrap();
    let p = pdlab::experiment::plan::resolve_at(raw, "tiny.yaml", &text, Some("split")).unwrap();
    let d: Vec<(f64, f64)> = p.points.iter().map(|x| (x.scene.params.geom.lz, x.scene.run.duration)).collect();
    assert!(d.iter().all(|&(lz, t)| t == if lz == 0.03 { 0.45 } else { 0.4 }), "{d:?}");
    // the file as written has none
    assert!(from_text(&text, "tiny.yaml").unwrap().points.iter().all(|x| x.regime.is_none()));
}

#[test]
fn malformed_regimes_are_clear_errors() {
    // a point in two regimes
    let e = err(&format!("{TINY}regimes:\n  a: {{sweep: {{box.lz: [0.03, 0.04]}}}}\n  b: {{sweep: {{box.lz: [0.04]}}}}\n"));
    assert!(e.contains("in regimes `a` and `b`") && e.contains("box.lz=0.04") && e.contains("disjoint"), "{e}");
    // a regime without its part of the sweep
    let e = err(&format!("{TINY}regimes:\n  a: {{scene: {{time: {{duration: 0.4}}}}}}\n"));
    assert!(e.contains("regimes.a.sweep") && e.contains("give each regime the part of the sweep"), "{e}");
    // regimes that sweep different parameters
    let e = err(&format!("{TINY}regimes:\n  a: {{sweep: {{box.lz: [0.03]}}}}\n  b: {{sweep: {{box.lz: [0.04], deposition.seed: [4]}}}}\n"));
    assert!(e.contains("same parameters"), "{e}");
    // with the same parameters it is a plan (an integer parameter swept, too)
    let p = from_text(&format!("{TINY}regimes:\n  a: {{sweep: {{box.lz: [0.03], deposition.seed: [4, 5]}}}}\n  b: {{sweep: {{box.lz: [0.04], deposition.seed: [4]}}}}\n"), "tiny.yaml").unwrap();
    assert_eq!((p.points.len(), p.curves.len()), (12, 3));
    assert_eq!(p.points.iter().map(|x| x.scene.deposition.seed).collect::<std::collections::BTreeSet<_>>().into_iter().collect::<Vec<_>>(), vec![4, 5]);
    // nesting, `against`, and unknown keys
    let e = err(&format!("{TINY}regimes:\n  a: {{sweep: {{box.lz: [0.03]}}, regimes: {{b: {{sweep: {{box.lz: [0.03]}}}}}}}}\n"));
    assert!(e.contains("regimes.a.regimes") && e.contains("do not nest"), "{e}");
    let e = err(&format!("{TINY}regimes:\n  a: {{sweep: {{box.lz: [0.03]}}, against: b}}\n"));
    assert!(e.contains("regimes.a.against"), "{e}");
    let e = err(&format!("{TINY}regimes:\n  a: {{sweeps: {{box.lz: [0.03]}}}}\n"));
    assert!(e.contains("did you mean `sweep`"), "{e}");
}

#[test]
fn a_curve_split_by_frequency_must_cover_the_sweeps_frequencies() {
    // the split of the paper's tall boxes: the resonance in one regime, the rest in another
    let split = |low: &str, high: &str| format!("{TINY}regimes:\n  off: {{sweep: {{drive.f: [{low}]}}}}\n  res: {{sweep: {{drive.f: [{high}]}}, scene: {{time: {{duration: 0.4}}}}}}\n");
    let p = from_text(&split("6.0, 18.0", "10.0, 14.0"), "tiny.yaml").unwrap();
    assert_eq!(p.curves.iter().map(|c| (c.points.len(), c.regime.clone().unwrap())).collect::<Vec<_>>(), vec![(4, "off+res".to_string()); 2]);
    // a frequency of the sweep in neither half would drop out of the fits unseen
    let e = err(&split("6.0", "10.0, 14.0"));
    assert!(e.contains("`regimes`") && e.contains("split across the regimes `off`, `res`") && e.contains("drive.f = 18 Hz") && e.contains("in none of them"), "{e}");
    assert!(e.contains("line "), "the error points into the file: {e}");
    // and a frequency the sweep does not list is one the user did not ask for
    let e = err(&split("6.0, 18.0, 22.0", "10.0, 14.0"));
    assert!(e.contains("drive.f = 22 Hz that the sweep does not list"), "{e}");
    // in a preset, the error names the preset's regimes
    let text = format!("{TINY}fidelity:\n  presets:\n    fast:\n      regimes:\n        off: {{sweep: {{drive.f: [6.0]}}}}\n        res: {{sweep: {{drive.f: [10.0, 14.0]}}}}\n");
    let raw = pdlab::experiment::config::RawExperiment::parse(&text, "tiny.yaml").unwrap();
    let e = pdlab::experiment::plan::resolve_at(raw, "tiny.yaml", &text, Some("fast")).unwrap_err().to_string();
    assert!(e.contains("`fidelity.presets.fast.regimes`") && e.contains("drive.f = 18 Hz"), "{e}");
    // a curve inside one regime that lists its own frequencies is that regime's choice
    let p = from_text(&format!("{TINY}regimes:\n  low: {{sweep: {{box.lz: [0.03], drive.f: [6.0, 14.0]}}}}\n  high: {{sweep: {{box.lz: [0.04]}}}}\n"), "tiny.yaml").unwrap();
    assert_eq!(p.curves.iter().map(|c| c.points.len()).collect::<Vec<_>>(), vec![2, 4]);
}
