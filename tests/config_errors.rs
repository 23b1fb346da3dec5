//! Bad experiment files get errors that name the field, its value, its
//! line and column, and the fix: unknown keys (with the nearest valid one),
//! wrongly typed values, empty or duplicated sweeps, windows out of range,
//! and a time step too large for the contacts, refused when the plan is
//! resolved (so by `pdlab status` and `run --dry-run`), before any run.

use std::process::Command;

use pdlab::experiment::plan::from_text;

mod common;

const TINY: &str = include_str!("fixtures/tiny.yaml");
const BIN: &str = env!("CARGO_BIN_EXE_pdlab");

fn err(t: &str) -> String {
    from_text(t, "e.yaml").unwrap_err().to_string()
}

/// The tiny experiment with `from` replaced by `to` (which must occur).
fn edited(from: &str, to: &str) -> String {
    assert!(TINY.contains(from), "{from}");
    TINY.replacen(from, to, 1)
}

/// The line of `needle` in `text`, 1-based.
fn line_of(text: &str, needle: &str) -> usize {
    text[..text.find(needle).unwrap()].matches('\n').count() + 1
}

#[test]
fn bad_experiments_get_clear_errors() {
    let e = err("sweep:\n  box.lzz: [0.1]\n");
    assert!(e.contains("box.lzz") && e.contains("did you mean `lz`") && e.contains("line 2"), "{e}");
    let e = err("sweep:\n  box.lz: []\n");
    assert!(e.contains("empty sweep") && e.contains("line 2"), "{e}");
    let e = err("sweep:\n  drive.f: {from: 1, to: 5, stp: 1}\n");
    assert!(e.contains("did you mean `step`"), "{e}");
    let e = err("name: x\nanalysis: {numerator: effectiv}\n");
    assert!(e.contains("did you mean `effective`") && e.contains("line 2"), "{e}");
    let e = err("scene: {box: {lz: 0.1}\n");
    assert!(e.contains("line"), "{e}");
    let e = err("sweep:\n  drive.f: [1, 2, 1]\n");
    assert!(e.contains("appears twice"), "{e}");
    // an axis given twice is refused, not the last one kept
    let e = err("sweep:\n  drive.f: [1, 2, 3]\n  box.lz: [0.03]\n  drive.f: [4]\n");
    assert!(e.contains("`drive.f` is given twice") && e.contains("line"), "{e}");
    let e = err("fidelity:\n  presets:\n    fast: {}\n    fast: {}\n");
    assert!(e.contains("`fast` is given twice"), "{e}");
    // a top-level key twice, a document that is not a mapping, a wrong type:
    // the place, and the YAML's words rather than the Rust types'
    let e = err("name: a\nsweep: {drive.f: [1, 2, 3]}\nname: b\n");
    assert!(e.contains("duplicate field `name`") && e.contains("line 3"), "{e}");
    let e = err("- 1\n- 2\n");
    assert!(e.contains("a mapping of sections") && !e.contains("RawExperiment"), "{e}");
    let e = err("sweep: {drive.f: [1, 2, 3]}\nrecord: {fraction: lots}\n");
    assert!(e.contains("expected a number") && e.contains("line 2") && !e.contains("f64"), "{e}");
    // no sweep at all: one point and no fit, refused with the fix
    for doc in ["name: x\n", "name: x\nsweep: {}\n"] {
        let e = err(doc);
        assert!(e.contains("without sweep axes") && e.contains("drive.f"), "{doc}: {e}");
    }
    // a typo in the base scene is the scene's, not the first swept value's,
    // and points at its own line
    let e = err("scene:\n  box: {lx: 0.03675}\n  particles:\n    radus: 0.003\nsweep:\n  box.lz: [0.03, 0.04]\n");
    assert!(e.contains("scene.particles.radus") && e.contains("did you mean `radius`") && e.contains("line 4"), "{e}");
    assert!(!e.contains("sweep.box.lz"), "{e}");
    let e = pdlab::experiment::plan::resolve_at(pdlab::experiment::config::RawExperiment::parse("fidelity: {presets: {fast: {}}}\n", "e.yaml").unwrap(), "e.yaml", "", Some("fats")).unwrap_err().to_string();
    assert!(e.contains("did you mean `fast`") && e.contains("`--fidelity` = fats") && !e.contains("line"), "{e}");
    let e = err("fidelity: {default: fats, presets: {fast: {}}}\n");
    assert!(e.contains("`fidelity.default` = fats") && e.contains("did you mean `fast`") && e.contains("line 1"), "{e}");
    // -j 0 is refused by the command line, naming the default
    let out = Command::new(BIN).args(["status", "experiments/quick.yaml", "-j", "0"]).current_dir(env!("CARGO_MANIFEST_DIR")).output().unwrap();
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && msg.contains("workers ≥ 1"), "{msg}");
    // the run length of the published time series
    let e = err(&format!("{TINY}  timeseries_duration: -1\n"));
    assert!(e.contains("publish.timeseries_duration") && e.contains("-1") && e.contains("> 0") && e.contains(&format!("line {}", TINY.lines().count() + 1)), "{e}");
    let e = err("sweep: {drive.f: [1, 2, 3]}\nfigures: [fig7]\n");
    assert!(e.contains("known figures"), "{e}");
    let out = Command::new(BIN).args(["run", "no/such.yaml"]).output().unwrap();
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && msg.contains("does not exist") && msg.contains("experiments/"), "{msg}");
}

#[test]
fn particle_frames_are_refused_in_an_experiment() {
    let t = edited("output: {sample_rate: 2000}", "output: {sample_rate: 2000, frames: {interval: 0.01}}");
    let e = err(&t);
    assert!(e.contains("scene.output.frames") && e.contains("pdlab sim") && e.contains("publish.snapshot"), "{e}");
    assert!(e.contains(&format!("line {}", line_of(&t, "output:"))), "{e}");
}

#[test]
fn a_wrongly_typed_scene_value_is_named_at_its_line() {
    // the merged scene of a sweep point has lost the file's positions; the
    // error is read from the base scene itself
    let t = edited("particles: {n: 45}", "particles: {n: 45, density: heavy}");
    let e = err(&t);
    let line = line_of(&t, "density: heavy");
    assert!(e.contains("`scene.particles.density`") && e.contains("string \"heavy\", expected f64"), "{e}");
    assert!(e.contains(&format!("line {line} ")) && e.contains("(the base scene)"), "{e}");
    assert!(!e.contains("sweep."), "{e}");
    let t = edited("time: {dt: 5.0e-7", "time: {dt: [5.0e-7]");
    let e = err(&t);
    assert!(e.contains("`scene.time.dt`") && e.contains("sequence") && e.contains(&format!("line {} ", line_of(&t, "dt: ["))), "{e}");
    // an unknown key names the key itself, with the suggestion
    let e = err(&edited("particles: {n: 45}", "particles: {n: 45, radiuss: 0.003}"));
    assert!(e.contains("`scene.particles.radiuss`") && e.contains("did you mean `radius`"), "{e}");
}

#[test]
fn window_errors_name_the_field_that_is_wrong() {
    // each field of `record` and `analysis.window` on its own, at its line
    let cases = [
        ("record: {fraction: 0.5}", "record: {fraction: 1.5}", "`record.fraction` = 1.5", "(0, 1]"),
        ("record: {fraction: 0.5}", "record: {fraction: 0.5, min_periods: 0}", "`record.min_periods` = 0", "at least 1"),
        ("window: {fraction: 0.5}", "window: {fraction: 1.5}", "`analysis.window.fraction` = 1.5", "(0, 1]"),
        ("window: {fraction: 0.5}", "window: {fraction: 0.5, skip: 0.6}", "`analysis.window.skip` = 0.6", "fraction is 0.5"),
        ("window: {fraction: 0.5}", "window: {fraction: 0.5, min_periods: 0}", "`analysis.window.min_periods` = 0", "at least 1"),
    ];
    for (from, to, named, fix) in cases {
        let t = edited(from, to);
        let e = err(&t);
        assert!(e.contains(named) && e.contains(fix), "{to}: {e}");
        assert!(e.contains(&format!("line {} ", line_of(&t, to))), "{to}: {e}");
    }
    // the record must hold the analysis window
    let e = err(&edited("record: {fraction: 0.5}", "record: {fraction: 0.2}"));
    assert!(e.contains("`record`") && e.contains("raise record.fraction"), "{e}");
}

#[test]
fn a_time_step_too_large_is_refused_before_any_run() {
    // the engine's own check, applied when the plan is resolved
    let t = edited("dt: 5.0e-7", "dt: 5.0e-5");
    let e = err(&t);
    assert!(e.contains("`time.dt` = 5e-5 s") && e.contains("steps per contact (need at least 30)"), "{e}");
    assert!(e.contains(&format!("line {} ", line_of(&t, "dt: 5.0e-5"))) && e.contains("at box.lz="), "{e}");
    // the suggested limit, copied into the file, resolves
    let limit = e.split("use time.dt <= ").nth(1).and_then(|r| r.split(' ').next()).unwrap();
    assert!(from_text(&edited("dt: 5.0e-7", &format!("dt: {limit}")), "e.yaml").is_ok(), "{limit}: {e}");
    // and `pdlab status` says so with a non-zero exit
    let d = common::tmp("dt");
    std::fs::write(d.join("e.yaml"), &t).unwrap();
    let out = Command::new(BIN).current_dir(&d).args(["status", "e.yaml"]).output().unwrap();
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && msg.contains("time.dt") && !d.join("results/cache").exists(), "{msg}");
}

#[test]
fn a_bad_scene_file_is_reported_once() {
    // `pdlab sim` prints the error chain; serde's message must not appear
    // twice (once as the error, once as its source)
    let d = common::tmp("scene");
    for (text, says) in [
        ("box: {lz: 0.1225}\nparticles: {n: 250, radus: 0.003}\n", "did you mean `radius`"),
        ("box: {lz: 0.1225}\nsdof: {c: fast}\n", "sdof.c: invalid type: string \"fast\""),
    ] {
        std::fs::write(d.join("s.yaml"), text).unwrap();
        let out = Command::new(BIN).current_dir(&d).args(["sim", "s.yaml"]).output().unwrap();
        let msg = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && msg.contains(says) && msg.contains("line 2"), "{msg}");
        assert_eq!(msg.matches("line 2 column").count(), 1, "{msg}");
    }
}

#[test]
fn a_figure_without_its_data_is_refused_before_anything_runs() {
    // tiny.yaml: box.lz [0.03, 0.04] at C = 7.6, a time series and a snapshot
    let with = |figs: &str| format!("{TINY}figures: [{figs}]\n");
    // Figs. 2, 3 and the added mass default to the paper's heights: the
    // message names them and lists the sweep's
    let e = err(&with("fig2"));
    assert!(e.contains("figure_curves.lz") && e.contains("0.057") && e.contains("paper's heights") && e.contains("0.03, 0.04"), "{e}");
    let ok = |t: &str| from_text(t, "e.yaml").unwrap_or_else(|e| panic!("{e}"));
    let p = ok(&format!("{}figure_curves: {{lz: [0.03, 0.04]}}\n", with("fig2, fig3, added-mass")));
    assert_eq!((p.figure_curves.c, p.figure_curves.lz.as_slice()), (7.6, [0.03, 0.04].as_slice()));
    let t = format!("{}figure_curves: {{lz: [0.03, 0.05]}}\n", with("fig2"));
    let e = err(&t);
    assert!(e.contains("`figure_curves.lz` = 0.05") && e.contains(&format!("line {}", line_of(&t, "figure_curves"))), "{e}");
    let e = err(&format!("{}figure_curves: {{c: 26.3, lz: [0.03]}}\n", with("fig3")));
    assert!(e.contains("`figure_curves.c` = 26.3") && e.contains("one of 7.6"), "{e}");
    for (bad, says) in [("{lz: []}", "1 to 8"), ("{lz: [0.03, 0.03]}", "distinct"), ("{lz: [-0.03]}", "> 0"), ("{c: -1}", "≥ 0"), ("{heights: [0.03]}", "unknown field")] {
        let e = err(&format!("{}figure_curves: {bad}\n", with("fig2")));
        assert!(e.contains(says), "{bad}: {e}");
    }
    // the other figures' data
    let no_publish = TINY.split("publish:").next().unwrap().to_string();
    let e = err(&format!("{no_publish}figures: [fig6]\n"));
    assert!(e.contains("`figures` = fig6") && e.contains("publish.timeseries"), "{e}");
    let e = err(&format!("{no_publish}figures: [fig1b]\n"));
    assert!(e.contains("`figures` = fig1b") && e.contains("publish.snapshot"), "{e}");
    let e = err(&with("fig4, fig5, fig4"));
    assert!(e.contains("`figures` = fig4") && e.contains("twice"), "{e}");
    let e = err(&with("speed-error"));
    assert!(e.contains("compare"), "{e}");
    let one_lz = TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.04]").replace("{c: 7.6, lz: 0.03, f: 14.0}", "{c: 7.6, lz: 0.04, f: 14.0}");
    let e = err(&format!("{one_lz}figures: [fig5]\n"));
    assert!(e.contains("`figures` = fig5") && e.contains("two or more"), "{e}");
    // a run listed twice would be published twice, and drawn as one
    let e = err(&TINY.replace("timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]", "timeseries: [{c: 7.6, lz: 0.03, f: 14.0}, {c: 7.6, lz: 0.04, f: 6.0}, {c: 7.6, lz: 0.03, f: 14.0}]"));
    assert!(e.contains("`publish.timeseries[2]`") && e.contains("publish.timeseries[0]") && e.contains("once"), "{e}");
    // and `pdlab status` says so before it estimates anything
    let d = common::tmp("figure-data");
    let f = d.join("e.yaml");
    std::fs::write(&f, with("fig2")).unwrap();
    let out = Command::new(BIN).args(["status", f.to_str().unwrap()]).output().unwrap();
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && msg.contains("figure_curves.lz"), "{msg}");
}

#[test]
fn a_selection_names_its_group_or_is_told_which_groups_there_are() {
    let seeds = TINY.replace("sweep:\n", "sweep:\n  deposition.seed: [3, 4]\n");
    let with_ts = |sel: &str| seeds.replace("timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]", &format!("timeseries: [{sel}]"));
    // the group a selection names picks its run; without one, the first group's
    let p = from_text(&with_ts("{c: 7.6, lz: 0.03, f: 14.0}, {c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 4}}"), "e.yaml").unwrap();
    let group = |i: usize| p.curves[p.points[p.timeseries[i]].curve].group.clone();
    assert_eq!((group(0), group(1)), ("deposition.seed=3".to_string(), "deposition.seed=4".to_string()));
    assert!(p.group_columns.timeseries && !p.group_columns.snapshot);
    let plain = from_text(&seeds, "e.yaml").unwrap();
    assert!(!plain.group_columns.timeseries, "no selection names a group: the table keeps its columns");
    // an axis that makes no groups, with the nearest one suggested
    let e = err(&with_ts("{c: 7.6, lz: 0.03, f: 14.0, group: {deposition.sed: 4}}"));
    assert!(e.contains("publish.timeseries[0]") && e.contains("deposition.sed") && e.contains("did you mean `deposition.seed`"), "{e}");
    let e = err(&with_ts("{c: 7.6, lz: 0.03, f: 14.0, group: {box.lz: 0.03}}"));
    assert!(e.contains("`box.lz` is not a swept axis that makes groups") && e.contains("deposition.seed"), "{e}");
    // a group without the point lists the groups that have it
    let e = err(&with_ts("{c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 5}}"));
    assert!(e.contains("group: {deposition.seed: 5}") && e.contains("deposition.seed=3; deposition.seed=4"), "{e}");
    // two axes make groups: naming one leaves two runs
    let two = seeds.replace("sweep:\n", "sweep:\n  particles.n: [40, 45]\n");
    let e = err(&two.replace("timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]", "timeseries: [{c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 4}}]"));
    assert!(e.contains("2 runs") && e.contains("name a value for particles.n too"), "{e}");
    // one run twice, once by its group and once as the first group's
    let e = err(&with_ts("{c: 7.6, lz: 0.03, f: 14.0}, {c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 3}}"));
    assert!(e.contains("publish.timeseries[1]") && e.contains("once") && e.contains("group"), "{e}");
    // `pdlab status` says whose runs are published
    let d = common::tmp("group-status");
    std::fs::write(d.join("e.yaml"), with_ts("{c: 7.6, lz: 0.03, f: 14.0}, {c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 4}}")).unwrap();
    let out = Command::new(BIN).current_dir(&d).args(["status", "e.yaml"]).output().unwrap();
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && said.contains("publish: time series of deposition.seed=3 (1), deposition.seed=4 (1); the snapshot of deposition.seed=3"), "{said}");
    // a sweep without groups has nothing to name
    let e = err(&TINY.replace("{c: 7.6, lz: 0.04, f: 10.0}", "{c: 7.6, lz: 0.04, f: 10.0, group: {deposition.seed: 3}}"));
    assert!(e.contains("publish.snapshot") && e.contains("makes no groups") && e.contains("remove group"), "{e}");
}

#[test]
fn every_preset_is_checked_when_the_file_is_read() {
    // a typo in a preset nobody asked for is still an error of the file
    let dir = common::tmp("presets-checked");
    let path = dir.join("p.yaml");
    let text = format!("{TINY}fidelity:\n  default: fast\n  presets:\n    fast: {{}}\n    slow:\n      scene: {{time: {{durtion: 1.0}}}}\n");
    std::fs::write(&path, &text).unwrap();
    let e = pdlab::experiment::plan::load(&path).unwrap_err().to_string();
    assert!(e.contains("durtion") && e.contains("did you mean `duration`") && e.contains("line"), "{e}");
    // and a bad deposition value is refused on reading, not by the deposit stage
    let e = err(&edited("deposition: {seed: 3}", "deposition: {seed: 3, fill_fraction: 0.5}"));
    assert!(e.contains("deposition.fill_fraction") && e.contains("0.5") && e.contains("(0, 0.4)"), "{e}");
}
