//! The experiment runner: what reruns after which change (from the log of
//! executed stages), determinism across thread counts, crash and
//! concurrency safety of the cache (bad experiment files: `tests/config_errors.rs`).
//! All on `tests/fixtures/tiny.yaml` (45 soft spheres, 0.5 s runs).

// `.err().expect(…)`: the Ok types (Simulation, Bed, Report) are not Debug
#![allow(clippy::err_expect)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, OnceLock};

use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::{from_text, Plan};
use pdlab::experiment::runner::{run, Report, RunOptions, Silent};
use pdlab::experiment::stages::Versions;
use pdlab::experiment::{archive, maintenance, status};

const TINY: &str = include_str!("fixtures/tiny.yaml");
const BIN: &str = env!("CARGO_BIN_EXE_pdlab");

mod common;

use common::tmp;

fn plan(text: &str) -> Plan {
    from_text(text, "tiny.yaml").unwrap()
}

fn try_run_in(root: &Path, text: &str, versions: Versions, jobs: usize) -> Result<Report, pdlab::experiment::runner::RunError> {
    let opts = RunOptions { jobs, versions, cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: None };
    run(&plan(text), &Store::new(root.join("results/cache")), &opts)
}

fn run_in(root: &Path, text: &str, versions: Versions, jobs: usize) -> Report {
    try_run_in(root, text, versions, jobs).unwrap()
}

/// Every file under `dir`, by its path relative to `root`, with its bytes.
fn read_tree(root: &Path, dir: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        if e.path().is_dir() {
            read_tree(root, &e.path(), out);
        } else {
            out.push((e.path().strip_prefix(root).unwrap().to_path_buf(), std::fs::read(e.path()).unwrap()));
        }
    }
}

/// A root holding a finished run of the tiny experiment (computed once and
/// kept in memory, so no template directory outlives the tests).
fn seeded(tag: &str) -> common::Scratch {
    static TEMPLATE: OnceLock<Vec<(PathBuf, Vec<u8>)>> = OnceLock::new();
    let files = TEMPLATE.get_or_init(|| {
        let d = tmp("template");
        let r = run_in(&d, TINY, Versions::default(), 2);
        assert_eq!((r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit")), (1, 8, 8, 4), "{r:?}");
        let mut files = Vec::new();
        read_tree(&d, &d, &mut files);
        files
    });
    let d = tmp(tag);
    for (rel, bytes) in files {
        let p = d.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
    d
}

fn counts(r: &Report) -> (usize, usize, usize, usize) {
    (r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit"))
}

#[test]
fn a_rerun_and_a_reformatted_reordered_yaml_run_nothing() {
    let d = seeded("reformat");
    let before = std::fs::read(d.join("results/tiny/frf.parquet")).unwrap();
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (0, 0, 0, 0));
    let reformatted = r#"
# the same experiment: keys reordered, flow and block style swapped, values reordered, comments
publish:
  snapshot: {f: 10, lz: 0.04, c: 7.6}
  timeseries:
    - {lz: 0.03, f: 14, c: 7.6}
analysis: {window: {fraction: 0.5}}
record:
  fraction: 0.50
sweep:
  drive.f: [18.0, 6, 14.0, 10]   # out of order
  box.lz: [0.04, 0.03]
scene:
  deposition: {seed: 3}
  output: {sample_rate: 2000.0}
  time: {duration: 0.5, dt: 5e-7}
  material: {gamma_s: 693, gamma_n: 231, young: 2.03e9}
  particles:
    n: 45
name: tiny
"#;
    assert_eq!(counts(&run_in(&d, reformatted, Versions::default(), 2)), (0, 0, 0, 0));
    assert_eq!(std::fs::read(d.join("results/tiny/frf.parquet")).unwrap(), before, "the published table is the same");
}

#[test]
fn adding_one_lz_runs_only_that_lz() {
    let d = seeded("add-lz");
    let r = run_in(&d, &TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"), Versions::default(), 2);
    assert_eq!(counts(&r), (0, 4, 4, 2), "{:?}", r.executed);
    assert!(r.executed.iter().all(|e| e.label.contains("box.lz=0.05")), "{:?}", r.executed);
}

#[test]
fn changing_an_analysis_option_runs_no_dem_stage() {
    let d = seeded("analysis");
    let r = run_in(&d, &TINY.replace("window: {fraction: 0.5}", "window: {fraction: 0.4}"), Versions::default(), 2);
    let (dep, dem, steady, _) = counts(&r);
    assert_eq!((dep, dem, steady), (0, 0, 8), "{:?}", r.executed);
}

#[test]
fn without_a_record_section_an_analysis_change_reruns_dem_only_for_more_data() {
    // the default record (the last half, ≥ 2 periods) is what tiny.yaml
    // sets: a narrower window reuses every run, a wider one needs longer tails
    let d = seeded("no-record");
    let bare = TINY.replace("record: {fraction: 0.5}\n", "");
    assert_ne!(bare, TINY);
    let r = run_in(&d, &bare.replace("window: {fraction: 0.5}", "window: {fraction: 0.25}"), Versions::default(), 2);
    assert_eq!(counts(&r).1, 0, "{:?}", r.executed);
    // 0.6 of 0.5 s: longer tails, except at 6 Hz, where 0.5 and 0.6 of the
    // run's three periods both widen to the two-period minimum
    let r = run_in(&d, &bare.replace("window: {fraction: 0.5}", "window: {fraction: 0.6}"), Versions::default(), 2);
    assert_eq!(counts(&r).1, 6, "{:?}", r.executed);
    assert!(r.executed.iter().filter(|e| e.stage == "dem").all(|e| !e.label.contains("drive.f=6")), "{:?}", r.executed);
}

#[test]
fn changing_the_frequency_list_reuses_the_depositions() {
    let d = seeded("freq");
    let r = run_in(&d, &TINY.replace("drive.f: [6.0, 10.0, 14.0, 18.0]", "drive.f: [6.0, 10.0, 14.0, 18.0, 22.0]"), Versions::default(), 2);
    assert_eq!(counts(&r), (0, 2, 2, 4), "{:?}", r.executed);
}

#[test]
fn bumping_the_dem_version_reruns_dem_and_what_follows() {
    let d = seeded("version");
    let v = Versions::default().dem;
    let r = run_in(&d, TINY, Versions { dem: v + 1, ..Versions::default() }, 2);
    assert_eq!(counts(&r), (0, 8, 8, 4));
    let st = status::status(&plan(TINY), &Store::new(d.join("results/cache")), &Versions { dem: v + 2, ..Versions::default() }, &d.join("results"));
    let dem = &st.stages[1];
    assert_eq!(dem.to_run, 8);
    let why = format!("dem version {} → {}", v + 1, v + 2);
    assert!(dem.reasons.keys().any(|r| r.contains(&why)), "{:?}", dem.reasons);
}

#[test]
fn a_rerun_with_bit_identical_output_does_not_rerun_what_follows() {
    // Tracking orientations changes the DEM key but no bit of the time series
    // (issue 2's test): the DEM runs again, the analysis does not.
    let d = seeded("identical");
    let r = run_in(&d, &TINY.replace("output: {sample_rate: 2000}", "output: {sample_rate: 2000, orientations: true}"), Versions::default(), 2);
    assert_eq!(counts(&r), (0, 8, 0, 0), "{:?}", r.executed);
}

#[test]
fn one_and_two_threads_publish_identical_bytes() {
    let a = tmp("j1");
    let b = seeded("j2");
    run_in(&a, TINY, Versions::default(), 1);
    for f in ["frf.parquet", "fits.parquet", "timeseries.parquet", "snapshot.parquet", "manifest.json"] {
        let x = std::fs::read(a.join("results/tiny").join(f)).unwrap();
        let y = std::fs::read(b.join("results/tiny").join(f)).unwrap();
        assert!(x == y, "{f} differs between -j 1 and -j 2");
    }
}

#[test]
fn published_time_series_say_which_run_they_are() {
    let d = seeded("tags");
    let df = pdlab::io::read_parquet(&d.join("results/tiny/timeseries.parquet")).unwrap();
    let one = |c: &str| {
        let v = pdlab::io::f64_column(&df, c).unwrap();
        assert!(!v.is_empty() && v.iter().all(|x| *x == v[0]), "{c}: {v:?}");
        v[0]
    };
    // tests/fixtures/tiny.yaml: the point c = 7.6, lz = 0.03, f = 14 at E = 2.03e9 Pa, δt = 5e-7 s, 0.5 s, seed 3
    assert_eq!([one("c"), one("lz"), one("f"), one("young"), one("dt"), one("duration")], [7.6, 0.03, 14.0, 2.03e9, 5.0e-7, 0.5]);
    let seed = df.column("seed").unwrap().u64().unwrap().into_no_null_iter().collect::<Vec<_>>();
    assert!(seed.iter().all(|&s| s == 3), "{seed:?}");
}

#[test]
fn a_sweep_over_another_axis_groups_the_curves_in_the_optimum_and_the_figures() {
    // a second deposition seed: two groups of curves, each its own M_eff(Lz)
    // line; the seed-3 runs are reused (a key reads the scene, not the sweep)
    let d = seeded("groups");
    let text = TINY.replace("sweep:\n", "sweep:\n  deposition.seed: [3, 4]\n");
    let p = plan(&text);
    let groups: Vec<&str> = p.curves.iter().map(|c| c.group.as_str()).collect();
    // curves in coordinate order: box.lz, then the seed
    assert_eq!(groups, ["deposition.seed=3", "deposition.seed=4", "deposition.seed=3", "deposition.seed=4"]);
    let r = run_in(&d, &text, Versions::default(), 2);
    assert_eq!(counts(&r), (1, 8, 8, 4), "{:?}", r.executed);
    let dir = d.join("results/tiny");
    let opt = pdlab::io::read_parquet(&dir.join("optimum.parquet")).unwrap();
    let col = |n: &str| pdlab::io::str_column(&opt, n).unwrap();
    assert_eq!(col("group"), ["deposition.seed=3", "deposition.seed=3", "deposition.seed=4", "deposition.seed=4"]);
    assert_eq!(col("numerator"), ["effective", "primary", "effective", "primary"]);
    // each group's optimum sees its own two box heights, not four
    assert!(col("note").iter().all(|n| n.contains("2 points") || n.is_empty() || n.contains("never")), "{:?}", col("note"));
    // the figures: the first group's curves, and every group's fits
    let g = pdlab::experiment::figures_stage::groups(&p);
    assert_eq!(g.names, ["deposition.seed=3", "deposition.seed=4"]);
    let data = pdlab::figures::FigureData::load(&dir, &g, p.numerator, p.figure_curves.clone()).unwrap();
    assert_eq!((data.frf.len(), data.fits.len(), data.others.len(), data.others[0].fits.len()), (8, 2, 1, 2));
    let fits = pdlab::io::read_parquet(&dir.join("fits.parquet")).unwrap();
    let m = pdlab::io::f64_column(&fits, "m_eff").unwrap();
    let labels = pdlab::io::str_column(&fits, "curve").unwrap();
    let of = |seed: u64, lz: f64| m.iter().zip(&labels).find(|(_, l)| l.contains(&format!("seed={seed}")) && l.contains(&format!("lz={lz}"))).map(|(m, _)| *m);
    assert_eq!(data.fits.iter().find(|f| f.lz == 0.04).map(|f| f.fit.m_eff), of(3, 0.04));
    assert_eq!(data.others[0].fits.iter().find(|f| f.lz == 0.04).map(|f| f.fit.m_eff), of(4, 0.04));
    assert_ne!(of(3, 0.04), of(4, 0.04), "two beds, two fits");
    let files = pdlab::figures::lz::fig5(&data, &d.join("fig")).unwrap();
    assert_eq!(files.len(), 2);
    // the unswept experiment has one unnamed group
    let one = pdlab::experiment::figures_stage::groups(&plan(TINY));
    assert_eq!((one.names.as_slice(), one.of_curve.len()), ([String::new()].as_slice(), 2));
}

#[test]
fn a_selection_that_names_its_group_publishes_that_groups_run_with_a_group_column() {
    // two seeds at one (c, lz, f) in Fig. 6, and the second seed's snapshot
    let d = seeded("group-series");
    let seeds = TINY.replace("sweep:\n", "sweep:\n  deposition.seed: [3, 4]\n");
    let text = seeds
        .replace(
            "timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]",
            "timeseries: [{c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 3}}, {c: 7.6, lz: 0.03, f: 14.0, group: {deposition.seed: 4}}]",
        )
        .replace("snapshot: {c: 7.6, lz: 0.04, f: 10.0}", "snapshot: {c: 7.6, lz: 0.04, f: 10.0, group: {deposition.seed: 4}}");
    run_in(&d, &text, Versions::default(), 2);
    let dir = d.join("results/tiny");
    let ts = pdlab::io::read_parquet(&dir.join("timeseries.parquet")).unwrap();
    let groups = pdlab::io::str_column(&ts, "group").unwrap();
    let seed = ts.column("seed").unwrap().u64().unwrap().into_no_null_iter().collect::<Vec<_>>();
    let n = groups.len() / 2;
    assert!(groups[..n].iter().all(|g| g == "deposition.seed=3") && groups[n..].iter().all(|g| g == "deposition.seed=4"), "{groups:?}");
    assert!(seed[..n].iter().all(|&s| s == 3) && seed[n..].iter().all(|&s| s == 4), "each row's group is its run's");
    let snap = pdlab::io::read_parquet(&dir.join("snapshot.parquet")).unwrap();
    assert!(pdlab::io::str_column(&snap, "group").unwrap().iter().all(|g| g == "deposition.seed=4"));
    // Figs. 6 and 1b read the runs apart and draw them
    let p = plan(&text);
    let g = pdlab::experiment::figures_stage::groups(&p);
    let data = pdlab::figures::FigureData::load(&dir, &g, p.numerator, p.figure_curves.clone()).unwrap();
    let names: Vec<Option<&str>> = data.series.iter().map(|s| s.group.as_deref()).collect();
    assert_eq!(names, [Some("deposition.seed=3"), Some("deposition.seed=4")]);
    assert_ne!(data.series[0].z, data.series[1].z, "two beds, two motions");
    assert_eq!(data.snapshot.as_ref().and_then(|s| s.group.as_deref()), Some("deposition.seed=4"));
    // Fig. 1b draws the box and grains of the snapshot's own group
    assert!(std::ptr::eq(data.consts_of(Some("deposition.seed=4")), &data.others[0].consts));
    assert!(std::ptr::eq(data.consts_of(None), &data.consts) && std::ptr::eq(data.consts_of(Some("deposition.seed=3")), &data.consts));
    assert_eq!(pdlab::figures::trajectories::fig6(&data, &d.join("fig")).unwrap().len(), 2);
    assert_eq!(pdlab::figures::snapshot::fig1b(&data, &d.join("fig")).unwrap().len(), 2);
    // without a group the first group's runs, in the tables as before: no group column
    let x_seed4 = pdlab::io::f64_column(&snap, "x").unwrap();
    run_in(&d, &seeds, Versions::default(), 2);
    let snap = pdlab::io::read_parquet(&dir.join("snapshot.parquet")).unwrap();
    assert!(snap.column("group").is_err() && pdlab::io::read_parquet(&dir.join("timeseries.parquet")).unwrap().column("group").is_err());
    assert_ne!(pdlab::io::f64_column(&snap, "x").unwrap(), x_seed4, "the first group's run is seed 3's");
}

#[test]
fn a_fit_that_does_not_converge_is_named_with_the_frequencies_it_lacks() {
    // the tiny experiment at C = 7.6: four frequencies, none within 0.7 Hz of
    // the resonance (about 14.7 Hz), and a lighter damping always fits them
    // better: C_eff walks to zero and the fit stalls
    let d = seeded("fit-warnings");
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!(r.warnings.len(), 2, "{:?}", r.warnings);
    for (w, lz) in r.warnings.iter().zip(["0.03", "0.04"]) {
        assert!(w.starts_with(&format!("box.lz={lz}: the fit (")) && w.contains("did not converge (stalled"), "{w}");
        assert!(w.contains("C_eff went to zero") && w.contains("between 14 and 18 Hz") && w.contains("drive.f"), "{w}");
    }
    // the same curves at C = 26.3 bound their damping: no warning
    let r = run_in(&d, &TINY.replace("sweep:\n", "sweep:\n  sdof.c: [26.3]\n").replace("c: 7.6", "c: 26.3"), Versions::default(), 2);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn a_longer_time_series_run_is_its_own_and_changes_no_frf_table() {
    let d = seeded("series");
    let read = |n: &str| std::fs::read(d.join("results/tiny").join(n)).unwrap();
    let (frf, fits, series) = (read("frf.parquet"), read("fits.parquet"), read("timeseries.parquet"));
    // as long as the FRF runs (0.5 s): they serve, nothing runs, nothing changes
    let same = format!("{TINY}  timeseries_duration: 0.5\n");
    assert_eq!(plan(&same).points.len(), 8);
    assert_eq!(counts(&run_in(&d, &same, Versions::default(), 2)), (0, 0, 0, 0));
    assert_eq!(read("timeseries.parquet"), series);
    // longer: one more DEM run and its steady entry, no fit; the FRF tables are untouched
    let longer = format!("{TINY}  timeseries_duration: 0.8\n");
    let p = plan(&longer);
    assert_eq!(p.points.len(), 9);
    let s = &p.points[8];
    let of = s.series_of.expect("a time-series run");
    assert_eq!((p.points[of].f, p.points[of].scene.params.geom.lz, p.timeseries.as_slice()), (14.0, 0.03, &[8][..]));
    assert_eq!((s.scene.run.duration, s.after), (0.8, None));
    assert!(p.curves.iter().all(|c| !c.points.contains(&8)), "in no curve");
    assert!(p.chains.contains(&vec![8]));
    assert_eq!(counts(&run_in(&d, &longer, Versions::default(), 2)), (0, 1, 1, 0));
    assert_eq!((read("frf.parquet"), read("fits.parquet")), (frf, fits));
    let df = pdlab::io::read_parquet(&d.join("results/tiny/timeseries.parquet")).unwrap();
    let dur = pdlab::io::f64_column(&df, "duration").unwrap();
    let t = pdlab::io::f64_column(&df, "t").unwrap();
    assert!(dur.iter().all(|&x| x == 0.8), "{:?}", &dur[..3]);
    // the last 50% recorded (record.fraction), trimmed to whole periods (5 at 14 Hz), to the end of the 0.8 s run
    assert!((0.44..0.445).contains(&t[0]) && *t.last().unwrap() > 0.79, "{} {}", t[0], t.last().unwrap());
    assert_eq!(pdlab::io::bool_column(&df, "steady").unwrap().len(), t.len());
    let manifest = String::from_utf8(read("manifest.json")).unwrap();
    assert_eq!(manifest.matches("\"series_of\": ").count(), 1);
    assert!(manifest.contains(&format!("\"series_of\": \"{}\"", p.points[of].label)), "{}", p.points[of].label);
    // gc keeps the longer run: it is the experiment's
    let (removed, _) = maintenance::gc(&[plan(&longer)], &Store::new(d.join("results/cache")), &Versions::default());
    assert!(removed.is_empty(), "{removed:?}");
    assert_eq!(counts(&run_in(&d, &longer, Versions::default(), 2)), (0, 0, 0, 0));
}

fn dem_series_files(root: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root.join("results/cache/dem"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.to_string_lossy().ends_with(".series.parquet"))
        .collect();
    v.sort();
    v
}

#[test]
fn a_corrupted_entry_is_reported_and_recomputed() {
    let d = seeded("corrupt");
    let f = &dem_series_files(&d)[0];
    let mut bytes = std::fs::read(f).unwrap();
    let n = bytes.len();
    bytes[n / 2] ^= 0xff;
    std::fs::write(f, bytes).unwrap();
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert_eq!(v.corrupt.len(), 1, "{v:?}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    // the run is recomputed, bit-identical, so its analysis is not
    assert_eq!(counts(&r), (0, 1, 0, 0));
    assert!(maintenance::verify(&store).unwrap().corrupt.is_empty());
}

#[test]
fn a_corrupted_published_run_is_removed_then_recomputed() {
    // without `verify` first: the runner reuses DEM entries by their
    // metadata, and publishing the time series of c = 7.6, lz = 0.03, f = 14
    // and the snapshot of lz = 0.04, f = 10 (tiny.yaml) find their files
    // corrupt. That run fails, removes both entries and says so; the next run
    // recomputes those two alone (bit-identical, so no analysis reruns).
    let d = seeded("corrupt-published");
    for f in dem_series_files(&d) {
        let mut bytes = std::fs::read(&f).unwrap();
        let n = bytes.len();
        bytes[n / 2] ^= 0xff;
        std::fs::write(&f, bytes).unwrap();
    }
    let e = try_run_in(&d, TINY, Versions::default(), 2).err().expect("publishing a corrupt series fails");
    assert!(e.to_string().contains("was corrupt") && e.to_string().contains("removed"), "{e}");
    assert!(e.to_string().contains("and 1 more"), "{e}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!(counts(&r), (0, 2, 0, 0), "{:?}", r.executed);
}

#[test]
fn a_table_no_longer_published_is_removed() {
    let d = seeded("stale");
    let snap = d.join("results/tiny/snapshot.parquet");
    assert!(snap.exists());
    let r = run_in(&d, &TINY.replace("  snapshot: {c: 7.6, lz: 0.04, f: 10.0}\n", ""), Versions::default(), 2);
    // the snapshot flag is part of that run's key (the run writes its end
    // particles): it reruns, bit-identical, and no analysis follows
    assert_eq!(counts(&r), (0, 1, 0, 0));
    assert!(!snap.exists(), "a stale snapshot.parquet would be drawn as Fig. 1b");
    assert!(d.join("results/tiny/timeseries.parquet").exists());
}

#[test]
fn gc_keeps_every_fidelity_of_an_experiment() {
    // `pdlab gc experiments/paper.yaml` keeps the entries of the presets
    // not run today (the comparison's settings, the study as written)
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let f = pdlab::experiment::plan::fidelities(&root.join("experiments/paper.yaml")).unwrap();
    assert_eq!(f[0], "as-written");
    assert!(f.iter().any(|x| x == "fast"), "{f:?}");
    // a comparison's settings are one plan, its one fidelity
    let f = pdlab::experiment::plan::fidelities(&root.join("experiments/speed-vs-error.yaml")).unwrap();
    assert_eq!(f, ["as-written"]);
}

fn write(d: &Path, name: &str, text: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn pdlab(d: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(BIN);
    c.args(args).args(["--results", d.join("results").to_str().unwrap(), "--figures", d.join("figures").to_str().unwrap()]).env("CI", "1");
    c
}

fn wait_for_dem_entries(d: &Path, n: usize, child: &mut std::process::Child) {
    let dir = d.join("results/cache/dem");
    for _ in 0..3000 {
        let k = std::fs::read_dir(&dir).map(|r| r.flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".meta.json")).count()).unwrap_or(0);
        if k >= n {
            return;
        }
        assert!(child.try_wait().unwrap().is_none(), "the run finished before it could be interrupted");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("no DEM entries appeared");
}

#[test]
fn kill_9_mid_sweep_leaves_no_corrupt_entry_and_the_rerun_computes_only_the_rest() {
    let d = tmp("kill");
    let exp = write(&d, "tiny.yaml", TINY);
    let mut child = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "2"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    wait_for_dem_entries(&d, 2, &mut child);
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert!(v.corrupt.is_empty(), "{v:?}");
    let done = v.ok - 1; // minus the deposition
    assert!((2..8 + 8).contains(&done), "{v:?}");
    let cached_dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!(r.ran("deposit"), 0);
    assert_eq!(r.ran("dem"), 8 - cached_dem, "{:?}", r.executed);
}

/// Crashes at chosen points of the writes, not wherever a timer lands: the
/// k-th atomic write of a process aborts it between writing the temporary
/// and renaming it (`PDLAB_FAULT_ABORT_AT_WRITE`, see `cache.rs`). Writes
/// 1–2 are the deposition's bed and metadata, then each DEM run's files
/// and metadata, so these points die mid-file, between an entry's files and
/// its metadata, and between entries. After each crash the cache verifies
/// clean, and the next process goes on from what the last one left; a last
/// clean run computes only what is missing and publishes the same bytes as
/// a run never interrupted.
#[test]
fn crashes_at_every_kind_of_write_point_lose_and_corrupt_nothing() {
    let d = tmp("abort");
    let exp = write(&d, "tiny.yaml", TINY);
    let store = Store::new(d.join("results/cache"));
    let mut dem_before = 0;
    for k in [1, 2, 3, 4, 5, 7] {
        let status = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"])
            .env("PDLAB_FAULT_ABORT_AT_WRITE", k.to_string())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(!status.success() && status.code().is_none(), "write {k}: the run should have aborted, {status:?}");
        let v = maintenance::verify(&store).unwrap();
        assert!(v.corrupt.is_empty(), "write {k}: {v:?}");
        let dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
        assert!(dem >= dem_before, "write {k}: finished runs were lost ({dem} < {dem_before})");
        dem_before = dem;
        let temps = walk(&d.join("results/cache")).into_iter().filter(|p| p.file_name().unwrap().to_string_lossy().ends_with(".tmp")).count();
        assert!(temps >= 1, "write {k}: the abort left no temporary; it did not land mid-write");
    }
    assert!(dem_before >= 2, "the crashes should have let some runs finish: {dem_before}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!((r.ran("deposit"), r.ran("dem")), (0, 8 - dem_before), "{:?}", r.executed);
    let clean = seeded("abort-reference");
    for t in ["frf.parquet", "fits.parquet", "manifest.json"] {
        assert!(std::fs::read(d.join("results/tiny").join(t)).unwrap() == std::fs::read(clean.join("results/tiny").join(t)).unwrap(), "{t} differs");
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if e.path().is_dir() {
            out.extend(walk(&e.path()));
        } else {
            out.push(e.path());
        }
    }
    out
}

#[test]
fn ctrl_c_finishes_cleanly_and_keeps_finished_runs() {
    let d = tmp("sigint");
    let exp = write(&d, "tiny.yaml", TINY);
    let mut child = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    wait_for_dem_entries(&d, 1, &mut child);
    Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    let code = child.wait().unwrap().code();
    assert_eq!(code, Some(130));
    let store = Store::new(d.join("results/cache"));
    assert!(maintenance::verify(&store).unwrap().corrupt.is_empty());
    assert!(!d.join("results/tiny/manifest.json").exists(), "an interrupted run publishes nothing");
    let cached_dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
    assert!((1..8).contains(&cached_dem));
    assert_eq!(run_in(&d, TINY, Versions::default(), 2).ran("dem"), 8 - cached_dem);
}

#[test]
fn two_processes_on_one_cache_do_not_corrupt_each_other() {
    let d = tmp("two");
    let exp = write(&d, "tiny.yaml", TINY);
    let spawn = || pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    let (mut a, mut b) = (spawn(), spawn());
    assert!(a.wait().unwrap().success() && b.wait().unwrap().success());
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert!(v.corrupt.is_empty() && v.ok == 1 + 8 + 8 + 4, "{v:?}");
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (0, 0, 0, 0));
}

#[test]
fn gc_keeps_what_listed_experiments_use() {
    let d = seeded("gc");
    let bigger = TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]");
    run_in(&d, &bigger, Versions::default(), 2);
    let store = Store::new(d.join("results/cache"));
    std::fs::write(d.join("results/cache/dem/.stray.tmp"), b"half").unwrap();
    // a temporary of a writer that is gone (no pid is that large), and one of
    // a writer still running (this process): only the first is stray
    let dead = d.join(format!("results/cache/dem/.k.parquet.{}.0.tmp", u32::MAX));
    let alive = d.join(format!("results/cache/dem/.k.parquet.{}.0.tmp", std::process::id()));
    std::fs::write(&dead, b"half").unwrap();
    std::fs::write(&alive, b"half").unwrap();
    let (removed, _) = maintenance::gc(&[plan(TINY)], &store, &Versions::default());
    // 4 DEM runs (meta, series, summary), 4 steady and 2 fits (meta + table), two stray files
    assert_eq!(removed.len(), 4 * 3 + 4 * 2 + 2 * 2 + 2, "{removed:?}");
    assert!(removed.contains(&dead) && !removed.contains(&alive) && alive.exists(), "{removed:?}");
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (0, 0, 0, 0));
}

#[test]
fn an_archive_is_self_describing_and_checked() {
    let d = seeded("archive");
    let out = d.join("tiny.tar");
    let n = archive::archive(&plan(TINY), &d.join("results"), &d.join("figures"), &out).unwrap();
    assert_eq!(archive::check(&out).unwrap() + 1, n);
    // tamper with one byte of a member
    let mut bytes = std::fs::read(&out).unwrap();
    let pos = bytes.windows(8).position(|w| w == b"\"points\"").unwrap();
    bytes[pos + 1] = b'P';
    let bad = d.join("bad.tar");
    std::fs::write(&bad, bytes).unwrap();
    let e = archive::check(&bad).unwrap_err().to_string();
    assert!(e.contains("manifest.json: hash mismatch"), "{e}");
    // a table changed and BLAKE3SUMS redone to match: the manifest disagrees
    let mut members: Vec<(String, Vec<u8>)> = Vec::new();
    for e in tar::Archive::new(std::fs::File::open(&out).unwrap()).entries().unwrap() {
        let mut e = e.unwrap();
        let name = e.path().unwrap().to_string_lossy().into_owned();
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut b).unwrap();
        members.push((name, b));
    }
    let frf = members.iter().position(|(n, _)| n.ends_with("results/frf.parquet")).unwrap();
    members[frf].1.push(0);
    let sums: String = members
        .iter()
        .filter(|(n, _)| !n.ends_with("BLAKE3SUMS"))
        .map(|(n, b)| format!("{}  {}\n", pdlab::experiment::canon::hash_bytes(b), n.split_once('/').unwrap().1))
        .collect();
    let resummed = d.join("resummed.tar");
    let mut tb = tar::Builder::new(std::fs::File::create(&resummed).unwrap());
    for (n, b) in &members {
        let b = if n.ends_with("BLAKE3SUMS") { sums.as_bytes() } else { b.as_slice() };
        let mut h = tar::Header::new_gnu();
        h.set_size(b.len() as u64);
        h.set_mode(0o644);
        h.set_cksum();
        tb.append_data(&mut h, n, b).unwrap();
    }
    tb.into_inner().unwrap();
    let e = archive::check(&resummed).unwrap_err().to_string();
    assert!(e.contains("results/frf.parquet: its blake3 is not the manifest's") && !e.contains("hash mismatch"), "{e}");
    // the experiment file edited since its results were published
    let edited = format!("# a comment\n{TINY}");
    let e = archive::archive(&plan(&edited), &d.join("results"), &d.join("figures"), &d.join("x.tar")).unwrap_err().to_string();
    assert!(e.contains("another version of the experiment file") && e.contains("pdlab run"), "{e}");
    // a published table changed since: refused before a bundle is written
    let fits = d.join("results/tiny/fits.parquet");
    let mut b = std::fs::read(&fits).unwrap();
    b.push(0);
    std::fs::write(&fits, b).unwrap();
    let e = archive::archive(&plan(TINY), &d.join("results"), &d.join("figures"), &d.join("y.tar")).unwrap_err().to_string();
    assert!(e.contains("fits.parquet") && e.contains("not the manifest's") && !d.join("y.tar").exists(), "{e}");
}

#[test]
fn status_says_why_entries_must_run() {
    let d = seeded("status");
    let store = Store::new(d.join("results/cache"));
    let v = Versions::default();
    let st = status::status(&plan(&TINY.replace("dt: 5.0e-7", "dt: 4.0e-7")), &store, &v, &d.join("results"));
    // the bed is shared across time steps; the runs say what changed
    assert_eq!(st.stages[0].to_run, 0, "{:?}", st.stages[0].reasons);
    assert!(st.stages[1].reasons.keys().any(|r| r.contains("params.dt: 5e-7 → 4e-7")), "{:?}", st.stages[1].reasons);
    let st = status::status(&plan(&TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]")), &store, &v, &d.join("results"));
    assert_eq!((st.stages[1].cached, st.stages[1].to_run), (8, 4));
    assert_eq!(st.stages[1].reasons.get("new point"), Some(&4));
    assert!(st.calibrated_on == 8 && st.core_seconds() > 0.0);
    // a fresh checkout: the results published, the cache empty
    let st = status::status(&plan(TINY), &Store::new(d.join("no-cache")), &v, &d.join("results"));
    // (the bed's key is known; the later stages' keys wait on its output)
    let fresh = |r: &String| r.contains("published from these inputs, but the cache is empty");
    assert!(st.stages[0].to_run == 1 && st.stages[0].reasons.keys().all(fresh), "{:?}", st.stages);
    assert!(st.stages.iter().all(|s| s.reasons.keys().all(|r| !r.contains("removed"))), "{:?}", st.stages);
    // one entry lost from a cache that holds the rest
    let (_, lost) = store.entries().unwrap().into_iter().find(|(s, _)| s == "dem").unwrap();
    store.remove("dem", &lost);
    let st = status::status(&plan(TINY), &store, &v, &d.join("results"));
    assert_eq!(st.stages[1].to_run, 1, "{:?}", st.stages[1].reasons);
    assert!(st.stages[1].reasons.keys().all(|r| r.starts_with("not in the cache (removed")), "{:?}", st.stages[1].reasons);
}

#[test]
fn status_calibrates_its_estimate_on_this_machine() {
    // an empty cache: the estimate is scaled by a calibration run here, not
    // left at the prior; with this CPU's runs cached, by those runs
    let d = tmp("status-calibration");
    let exp = write(&d, "tiny.yaml", TINY);
    let out = |d: &Path| {
        let o = pdlab(d, &["status", exp.to_str().unwrap()]).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    let empty = out(&d);
    let line = empty.lines().find(|l| l.starts_with("estimate:")).unwrap_or_else(|| panic!("{empty}"));
    assert!(line.contains("calibration run") && !line.contains("the prior,"), "{line}");
    let factor: f64 = line.split("the prior × ").nth(1).and_then(|r| r.split(',').next()).unwrap().parse().unwrap();
    assert!(factor > 0.05 && factor < 20.0, "{line}");
    let s = seeded("status-calibration-seeded");
    let seeded_exp = write(&s, "tiny.yaml", &TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"));
    let o = pdlab(&s, &["status", seeded_exp.to_str().unwrap()]).output().unwrap();
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("cached runs of this CPU") && !text.contains("calibration run"), "{text}");
}

#[test]
fn every_shipped_experiment_resolves() {
    // the experiment files (scene-*.yaml are `pdlab sim` scenes)
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments"));
    let mut names: Vec<String> = std::fs::read_dir(dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.ends_with(".yaml") && !n.starts_with("scene-")).collect();
    names.sort();
    assert_eq!(names, ["dense-check.yaml", "end-to-end.yaml", "gas-tall-c26-check.yaml", "gas-tall-check.yaml", "grid.yaml", "length-check.yaml", "linear-start.yaml", "paper.yaml", "quick.yaml", "regime-check.yaml", "resonance-check.yaml", "speed-vs-error.yaml", "split-check.yaml", "step-check.yaml", "tall-bed-check.yaml"]);
    for n in &names {
        let p = pdlab::experiment::plan::load(&dir.join(n)).unwrap_or_else(|e| panic!("{n}: {e}"));
        assert!(!p.points.is_empty(), "{n}");
    }
}

#[test]
fn the_paper_experiment_declares_the_whole_study() {
    let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments/paper.yaml"));
    // the default fidelity: a subset of the study, published as results/paper/
    let d = pdlab::experiment::plan::load(path).unwrap();
    assert_eq!((d.name.as_str(), d.fidelity.as_str()), ("paper", "fast"));
    // it spans 0.5–30 Hz; below 6 Hz the rigid box stays under 0.8 g, so those points skip the DEM
    let f: Vec<f64> = d.curves[0].points.iter().map(|&i| d.points[i].f).collect();
    assert_eq!((f[0], *f.last().unwrap()), (0.5, 30.0));
    let rigid: Vec<f64> = d.curves[0].points.iter().filter(|&&i| d.points[i].rigid.is_some()).map(|&i| d.points[i].f).collect();
    assert_eq!(rigid.len(), 12);
    assert!(rigid.iter().all(|&f| f <= 6.0));
    // regimes by (C, Lz): dense beds run 3 s at E/1000 (the tightest box
    // at C = 7.6 2 s from the linear orbit), the chaotic middle 2 s at E/10
    // (4 s at its onset), gases 2 s at E/1000 (8 s below 0.372 m at C = 7.6,
    // E/100 in the tall boxes); all but the tightest box start from rest
    let at_f = |c: f64, lz: f64, f: f64| d.points.iter().find(|p| p.scene.params.sdof.c == c && p.scene.params.geom.lz == lz && p.f == f && p.rigid.is_none()).unwrap();
    // each curve's regime as its resonance (15 Hz) runs
    let at = |c: f64, lz: f64| at_f(c, lz, 15.0);
    for (c, lz, start) in [(7.6, 0.042, Some(1.0)), (7.6, 0.057, None), (26.3, 0.042, None), (7.6, 0.087, None), (7.6, 0.372, None)] {
        assert_eq!(at(c, lz).scene.params.linear_start, start, "C = {c}, Lz = {lz}");
    }
    for (c, lz, regime, young, duration) in [
        (7.6, 0.042, "dense-tight", 2.03e8, 2.0),
        (7.6, 0.057, "dense", 2.03e8, 3.0),
        (7.6, 0.072, "dense", 2.03e8, 3.0),
        (26.3, 0.042, "dense-c26", 2.03e8, 3.0),
        // the dense setting misses the goal at 0.087 m (experiments/regime-check.yaml),
        // and 2 s runs read C_eff 5.6% high there (experiments/length-check.yaml)
        (7.6, 0.087, "chaotic-onset", 2.03e10, 4.0),
        (26.3, 0.087, "chaotic-c26", 2.03e10, 2.0),
        (7.6, 0.1225, "chaotic", 2.03e10, 2.0),
        (26.3, 0.372, "gas", 2.03e8, 2.0),
        (7.6, 0.372, "gas", 2.03e8, 2.0),
        // below 0.372 m at C = 7.6 the gas settles slowly: 8 s runs (experiments/length-check.yaml)
        (7.6, 0.185, "gas-long", 2.03e8, 8.0),
        // E/100 read C_eff 11.9% above the paper's model at 0.26 m over 8 s;
        // E/10 is within 2.8% from two beds (experiments/length-check.yaml)
        (7.6, 0.26, "gas-tall-low", 2.03e10, 8.0),
        (7.6, 0.30, "gas-tall", 2.03e9, 8.0),
        (7.6, 0.335, "gas-tall", 2.03e9, 8.0),
        (26.3, 0.222, "gas-c26", 2.03e8, 2.0),
        // at C = 26.3 the tall boxes need no gas-tall (experiments/gas-tall-c26-check.yaml)
        (26.3, 0.30, "gas-c26", 2.03e8, 2.0),
    ] {
        let p = at(c, lz);
        assert_eq!((p.regime.as_deref(), p.scene.params.material.young, p.scene.run.duration), (Some(regime), young, duration), "C = {c}, Lz = {lz}");
    }
    // in the 8 s regimes only the resonance (13-18 Hz) runs 8 s; the other
    // DEM points run 2 s with the same grains and step (experiments/split-check.yaml)
    for lz in [0.185, 0.222, 0.26, 0.30, 0.335] {
        let on = at(7.6, lz);
        for f in [8.0, 10.0, 12.0, 22.0, 30.0] {
            let off = at_f(7.6, lz, f);
            assert_eq!(off.regime.as_deref().map(|r| r.strip_suffix("-off")), Some(on.regime.as_deref()), "Lz = {lz}, f = {f}");
            assert_eq!((off.scene.run.duration, off.scene.params.material, off.scene.params.dt), (2.0, on.scene.params.material, on.scene.params.dt), "Lz = {lz}, f = {f}");
        }
        for f in [13.0, 14.0, 14.5, 15.5, 16.0, 17.0, 18.0] {
            let p = at_f(7.6, lz, f);
            assert_eq!((p.regime.as_deref(), p.scene.run.duration), (on.regime.as_deref(), 8.0), "Lz = {lz}, f = {f}");
        }
    }
    assert_eq!(d.curves.len(), 27);
    // one group: the regimes split the sweep, they make no groups
    assert!(d.curves.iter().all(|c| c.group.is_empty()));
    assert!(d.points.iter().all(|p| !p.regime.as_deref().is_some_and(|r| r.starts_with("gas-tall")) || p.scene.params.sdof.c == 7.6));
    assert_eq!(at(7.6, 0.26).scene.params.dt, 2.198e-7);
    assert_eq!(at(26.3, 0.095).regime.as_deref(), Some("chaotic-c26"));
    // the chaotic regimes at three times E/10's scaled step (experiments/step-check.yaml)
    for (c, lz) in [(7.6, 0.087), (7.6, 0.147), (26.3, 0.072), (26.3, 0.147)] {
        assert_eq!(at(c, lz).scene.params.dt, 6.594e-7, "C = {c}, Lz = {lz}");
    }
    // Fig. 6: every time series from an 8 s run of its own, at its point's fidelity, in no curve
    assert_eq!(d.timeseries.len(), 7);
    for &i in &d.timeseries {
        let (s, of) = (&d.points[i], &d.points[d.points[i].series_of.expect("a time-series run")]);
        assert_eq!((s.scene.run.duration, s.scene.params.dt, s.regime.as_deref()), (8.0, of.scene.params.dt, of.regime.as_deref()), "{}", s.label);
        assert!(d.curves.iter().all(|c| !c.points.contains(&i)));
    }
    // the study as written
    let p = pdlab::experiment::plan::load_at(path, Some("as-written")).unwrap();
    // its 13.12 s FRF runs serve Fig. 6 as they are
    assert!(p.timeseries.iter().all(|&i| p.points[i].series_of.is_none()) && p.points.iter().all(|q| q.series_of.is_none()));
    assert_eq!(p.name, "paper-as-written");
    assert_eq!(p.points[0].scene.params.dt, 8.75e-8);
    let lz: Vec<f64> = p.curves.iter().filter(|c| c.c == 7.6).map(|c| c.lz).collect();
    for need in [0.042, 0.057, 0.087, 0.1095, 0.1225, 0.147, 0.222, 0.372] {
        assert!(lz.contains(&need), "{need} missing");
    }
    assert_eq!(p.curves.len(), 2 * lz.len());
    let f: Vec<f64> = p.curves[0].points.iter().map(|&i| p.points[i].f).collect();
    assert_eq!(f.len(), 60);
    assert_eq!((f[0], f[59]), (0.5, 30.0));
    assert_eq!(p.timeseries.len(), 7);
    // a range is clean decimals
    let q = from_text("sweep:\n  drive.f: {from: 1.1, to: 1.3, step: 0.1}\n", "e.yaml").unwrap();
    let f: Vec<f64> = q.points.iter().map(|p| p.f).collect();
    assert_eq!(f, vec![1.1, 1.2, 1.3]);
}

#[test]
fn a_fidelity_preset_overlays_scene_sweep_and_windows() {
    let text = format!(
        "{TINY}fidelity:\n  presets:\n    fast:\n      scene: {{time: {{duration: 0.4}}}}\n      sweep: {{drive.f: [10.0, 14.0, 18.0]}}\n      record: {{fraction: 0.6}}\n"
    );
    let base = plan(&text);
    assert_eq!((base.name.as_str(), base.fidelity.as_str(), base.points.len()), ("tiny", "as-written", 8));
    let raw = pdlab::experiment::config::RawExperiment::parse(&text, "tiny.yaml").unwrap();
    let fast = pdlab::experiment::plan::resolve_at(raw, "tiny.yaml", &text, Some("fast")).unwrap();
    assert_eq!((fast.name.as_str(), fast.points.len()), ("tiny-fast", 6));
    let p = &fast.points[0].scene;
    assert_eq!(p.run.duration, 0.4);
    assert_eq!(p.params.n, 45, "the overlay merges, it does not replace the scene");
    assert_eq!(fast.record.fraction, 0.6);
}

#[test]
fn guards_are_checks_not_inputs() {
    // loosening a guard reruns nothing; tightening it below what a cached run
    // reached is an error naming the guard, without rerunning
    let d = seeded("guards");
    let loose = TINY.replace("output: {sample_rate: 2000}", "output: {sample_rate: 2000}\n  checks: {max_overlap: 0.5}");
    assert_eq!(counts(&run_in(&d, &loose, Versions::default(), 2)), (0, 0, 0, 0));
    let tight = TINY.replace("output: {sample_rate: 2000}", "output: {sample_rate: 2000}\n  checks: {max_overlap: 0.000001}");
    let opts = RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: d.join("results"), figures: None };
    let e = run(&plan(&tight), &Store::new(d.join("results/cache")), &opts).unwrap_err().to_string();
    assert!(e.contains("checks.max_overlap") && e.contains("cached run reached"), "{e}");
}

const COMPARE: &str = "compare:
  reference: fine
  scatter: [fine-seed4]
  settings:
    fine: {description: the reference}
    fine-seed4: {scene: {deposition: {seed: 4}}, sweep: {box.lz: [0.03]}}
    coarse: {scene: {time: {dt: 1.0e-6}}}
    fine-early: {record: {fraction: 0.5, min_periods: 2}, analysis: {window: {fraction: 0.2, skip: 0.2, min_periods: 1}}, against: coarse}
    fine-few: {sweep: {drive.f: [6.0, 10.0, 14.0]}}
    fine-few-grid: {sweep: {drive.f: [6.0, 10.0, 14.0]}, own_grid: true}
";

fn comparison_text() -> String {
    format!("{}{COMPARE}", TINY.replace("name: tiny", "name: tiny-compare"))
}

#[test]
fn a_comparisons_selection_names_its_setting_as_the_group() {
    // a comparison's settings are its groups: without `group` the first
    // setting in name order that has the point, with it the one named
    let at = |sel: &str| plan(&comparison_text().replace("timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]", &format!("timeseries: [{sel}]")));
    let chosen = |p: &Plan| p.points[p.timeseries[0]].setting.clone().unwrap();
    assert_eq!(chosen(&at("{c: 7.6, lz: 0.03, f: 14.0}")), "coarse");
    let p = at("{c: 7.6, lz: 0.03, f: 14.0, group: {setting: fine-seed4}}");
    assert_eq!((chosen(&p).as_str(), p.points[p.timeseries[0]].scene.deposition.seed), ("fine-seed4", 4));
    // fine-seed4 has no 0.04 m box
    let e = from_text(&comparison_text().replace("timeseries: [{c: 7.6, lz: 0.03, f: 14.0}]", "timeseries: [{c: 7.6, lz: 0.04, f: 14.0, group: {setting: fine-seed4}}]"), "c.yaml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("setting=coarse; setting=fine;") && !e.contains("setting=fine-seed4"), "{e}");
}

#[test]
fn a_comparison_measures_each_setting_against_the_reference() {
    use pdlab::experiment::compare::curve_errors;
    let d = tmp("compare");
    let text = comparison_text();
    let p = plan(&text);
    assert_eq!(p.points.len(), 8 + 4 + 8 + 8 + 6 + 6);
    // fine-early shares fine's runs: status counts each run once
    let st = status::status(&p, &Store::new(d.join("results/cache")), &Versions::default(), &d.join("results"));
    assert_eq!((st.stages[1].to_run, st.stages[2].to_run), (8 + 4 + 8, 40), "{:?}", st.stages);
    let r = run_in(&d, &text, Versions::default(), 2);
    // the coarse setting shares the reference's bed: deposition ignores the run's δt
    assert_eq!(r.ran("deposit"), 2, "{:?}", r.executed);
    // fine-early is another window of fine's runs and fine-few(-grid) some of them: they run once
    assert_eq!((r.ran("dem"), r.ran("steady")), (20, 28), "{:?}", r.executed);
    let dir = d.join("results/tiny-compare");
    let df = |n: &str| pdlab::io::read_parquet(&dir.join(n)).unwrap();
    let f64s = |d: &polars::prelude::DataFrame, c: &str| pdlab::io::f64_column(d, c).unwrap();
    let settings = df("comparison.parquet");
    assert_eq!(settings.height(), 6);
    let strs = |d: &polars::prelude::DataFrame, c: &str| -> Vec<String> { d.column(c).unwrap().str().unwrap().into_no_null_iter().map(str::to_string).collect() };
    assert_eq!(strs(&settings, "setting"), ["coarse", "fine", "fine-early", "fine-few", "fine-few-grid", "fine-seed4"]);
    assert_eq!(strs(&settings, "against"), ["fine", "fine", "coarse", "fine", "fine", "fine"]);
    let dm = f64s(&settings, "max_abs_dm_eff_mp");
    // the reference against itself: exactly zero; the others: a real, finite difference
    assert_eq!(dm[1], 0.0);
    assert!(dm[0].is_finite() && dm[0] > 0.0 && dm[5].is_finite() && dm[5] > 0.0, "{dm:?}");
    // a curve over other frequencies is not compared as a fit, unless the
    // setting's grid is the shortcut under test (own_grid): the same runs,
    // fitted over 3 of the reference's 4 frequencies
    assert!(dm[3].is_nan(), "{dm:?}");
    assert!(dm[4].is_finite() && dm[4] > 0.0, "{dm:?}");
    // fine-early is measured against coarse, curve by curve
    let cf = df("comparison_fits.parquet");
    let (cs, cl, cm) = (strs(&cf, "setting"), f64s(&cf, "lz"), f64s(&cf, "m_eff"));
    let m_of = |s: &str, lz: f64| (0..cs.len()).find(|&i| cs[i] == s && cl[i] == lz).map(|i| cm[i]).unwrap();
    let m_p = p.points[0].scene.params.total_particle_mass();
    let want = [0.03, 0.04].iter().map(|&l| ((m_of("fine-early", l) - m_of("coarse", l)) / m_p).abs()).fold(0.0, f64::max);
    assert!((dm[2] - want).abs() <= 1e-12 * want.max(1e-12), "{} vs {want}", dm[2]);
    assert_ne!(m_of("fine-early", 0.03), m_of("fine", 0.03));
    let want = [0.03, 0.04].iter().map(|&l| ((m_of("fine-few-grid", l) - m_of("fine", l)) / m_p).abs()).fold(0.0, f64::max);
    assert!((dm[4] - want).abs() <= 1e-12 * want, "{} vs {want}", dm[4]);
    let points = df("comparison_points.parquet");
    assert_eq!(points.height(), 40);
    let xe = f64s(&points, "x_err_rel");
    assert!(xe.iter().all(|x| x.is_finite()));
    // the scatter setting (a replica of fine) widens the goal of the curve it
    // covers, and only that one, and only for what is measured against fine:
    // fine-early, measured against coarse, which has no replica, keeps 0.05
    let fits = pdlab::experiment::runner::Fits::new();
    assert!(curve_errors(&p, &fits).is_empty());
    let cf = df("comparison_fits.parquet");
    let (names, lz, gm) = (strs(&cf, "setting"), f64s(&cf, "lz"), f64s(&cf, "goal_m_mp"));
    let scatter = dm[5];
    assert!(2.0 * scatter > 0.05, "the replica must widen the goal for this test to mean something: {scatter}");
    for ((s, l), g) in names.iter().zip(&lz).zip(&gm) {
        let want = if *l == 0.03 && s != "fine-early" { 2.0 * scatter } else { 0.05 };
        assert!((g - want).abs() <= 1e-12 * want, "{s} at lz {l}: goal {g} vs {want}");
    }
    assert!(dir.join("cost.parquet").is_file() && !dir.join("optimum.parquet").exists());
    // the figure draws from these tables
    let g = pdlab::experiment::figures_stage::groups(&p);
    let data = pdlab::figures::FigureData::load(&dir, &g, p.numerator, p.figure_curves.clone()).unwrap();
    let files = pdlab::figures::pareto::speed_error(&data, &d.join("fig")).unwrap();
    assert_eq!(files.len(), 2);
}

#[test]
fn replicas_of_the_papers_model_bound_every_goal_on_their_curve() {
    // which settings run the paper's model (its grains at its step or finer):
    // their replicas' scatter widens the goal of every setting on the curve,
    // a replica of any other setting only that of settings measured against it
    use pdlab::experiment::compare::paper_model;
    let setting = |name: &str, time: &str| format!("    {name}: {{scene: {{material: {{young: 2.03e11, gamma_n: 3660, gamma_s: 10980}}, time: {time}}}}}\n");
    let text = comparison_text() + &setting("paper", "{dt: 8.75e-8}") + &setting("paper-long", "{dt: 8.75e-8, duration: 1.0}");
    let p = plan(&text);
    assert!(paper_model(&p, "paper") && paper_model(&p, "paper-long"));
    assert!(!paper_model(&p, "fine") && !paper_model(&p, "coarse") && !paper_model(&p, "no-such-setting"));
    let coarser = comparison_text() + &setting("paper-dt2", "{dt: 1.75e-7}");
    assert!(!paper_model(&plan(&coarser), "paper-dt2"), "twice the paper's step is a shortcut");
}

#[test]
fn own_grid_belongs_to_comparison_settings_only() {
    let text = TINY.to_string() + "fidelity:\n  presets:\n    few: {sweep: {drive.f: [6.0, 10.0]}, own_grid: true}\n";
    let raw = pdlab::experiment::config::RawExperiment::parse(&text, "p.yaml").unwrap();
    let e = pdlab::experiment::plan::resolve_at(raw, "p.yaml", &text, Some("few")).unwrap_err().to_string();
    assert!(e.contains("fidelity.presets.few.own_grid") && e.contains("only comparison settings"), "{e}");
}

#[test]
fn a_comparison_names_an_unknown_reference() {
    let text = comparison_text().replace("reference: fine", "reference: fin");
    let e = from_text(&text, "c.yaml").unwrap_err().to_string();
    assert!(e.contains("compare.reference") && e.contains("did you mean `fine`"), "{e}");
}

#[test]
fn rigid_points_skip_the_dem_and_are_the_rigid_added_mass() {
    let d = seeded("rigid");
    let text = format!("{TINY}shortcuts: {{rigid_below_g: 0.8}}\n");
    let p = plan(&text);
    let rigid: Vec<f64> = p.points.iter().filter(|q| q.rigid.is_some()).map(|q| q.f).collect();
    // 6 Hz: ω²X = 0.78 g for the rigid system; 10 Hz and above exceed 0.8 g
    assert_eq!(rigid, [6.0, 6.0]);
    let r = run_in(&d, &text, Versions::default(), 2);
    // the other 6 runs are cached; the fits read the rigid points instead of the 6 Hz runs
    assert_eq!(counts(&r), (0, 0, 0, 4), "{:?}", r.executed);
    let frf = pdlab::io::read_parquet(&d.join("results/tiny/frf.parquet")).unwrap();
    let flags: Vec<bool> = frf.column("rigid").unwrap().bool().unwrap().into_no_null_iter().collect();
    let f = pdlab::io::f64_column(&frf, "f").unwrap();
    let m_add = pdlab::io::f64_column(&frf, "m_add").unwrap();
    let m_p = p.points[0].scene.params.total_particle_mass();
    for i in 0..f.len() {
        assert_eq!(flags[i], f[i] == 6.0);
        if flags[i] {
            assert_eq!(m_add[i], m_p);
        }
    }
    let bad = from_text(&TINY.replace("name: tiny", "name: tiny\nshortcuts: {rigid_below_g: 1.5}"), "r.yaml").unwrap_err().to_string();
    assert!(bad.contains("shortcuts.rigid_below_g") && bad.contains("(0, 1]"), "{bad}");
}

#[test]
fn runs_that_stop_themselves_are_analysed_over_their_own_tail() {
    let d = tmp("stop");
    let text = TINY.replace("time: {dt: 5.0e-7, duration: 0.5}", "time: {dt: 5.0e-7, duration: 0.5, steady_stop: {tolerance: 0.2, periods: 2}}");
    let r = run_in(&d, &text, Versions::default(), 2);
    assert_eq!(counts(&r), (1, 8, 8, 4));
    let frf = pdlab::io::read_parquet(&d.join("results/tiny/frf.parquet")).unwrap();
    assert_eq!(frf.height(), 8);
    // at least one run stopped before 0.5 s, and its window ends where it stopped
    let windows = pdlab::io::f64_column(&frf, "window_s").unwrap();
    assert!(windows.iter().all(|w| *w > 0.0));
    let store = Store::new(d.join("results/cache"));
    let p = plan(&text);
    let keys = pdlab::experiment::keys::plan_keys(&p, &store, &Versions::default());
    let ends: Vec<f64> = keys
        .dem
        .iter()
        .map(|k| {
            let s: serde_json::Value = serde_json::from_slice(&store.file("dem", k.as_ref().unwrap(), "summary.json").unwrap()).unwrap();
            s["t_end"].as_f64().unwrap()
        })
        .collect();
    assert!(ends.iter().any(|&t| t < 0.49), "{ends:?}");
}

#[test]
fn figures_are_redrawn_from_the_published_tables_alone() {
    // what a fresh clone has: results/<name>/ and no cache
    let d = seeded("redraw");
    let text = format!("{TINY}figures: [fig1b, fig4, fig5, fig6]\nfigure_curves: {{lz: [0.03, 0.04]}}\n");
    let exp = write(&d, "tiny.yaml", &text);
    assert_eq!(counts(&run_in(&d, &text, Versions::default(), 2)), (0, 0, 0, 0), "only publishing");
    std::fs::remove_dir_all(d.join("results/cache")).unwrap();
    let out = pdlab(&d, &["figures", exp.to_str().unwrap()]).output().unwrap();
    let say = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && say.contains("drawn"), "{say}{}", String::from_utf8_lossy(&out.stderr));
    for f in ["fig1b.png", "fig4.svg", "fig5.png", "fig6.png", "figures.json"] {
        assert!(d.join("figures/tiny").join(f).is_file(), "{f}");
    }
    let again = pdlab(&d, &["figures", exp.to_str().unwrap()]).output().unwrap();
    assert!(String::from_utf8_lossy(&again.stdout).contains("up to date"));
    let forced = pdlab(&d, &["figures", exp.to_str().unwrap(), "--force"]).output().unwrap();
    assert!(String::from_utf8_lossy(&forced.stdout).contains("drawn"));
    // a table changed after publishing, or another experiment file: refused
    let fits = d.join("results/tiny/fits.parquet");
    let good = std::fs::read(&fits).unwrap();
    std::fs::write(&fits, b"not a table").unwrap();
    let bad = pdlab(&d, &["figures", exp.to_str().unwrap(), "--force"]).output().unwrap();
    let e = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && e.contains("fits.parquet") && e.contains("not the manifest's") && e.contains("pdlab run"), "{e}");
    std::fs::write(&fits, good).unwrap();
    let other = write(&d, "tiny.yaml", &text.replace("fig1b, ", ""));
    let stale = pdlab(&d, &["figures", other.to_str().unwrap()]).output().unwrap();
    let e = String::from_utf8_lossy(&stale.stderr);
    assert!(!stale.status.success() && e.contains("another version of the experiment file"), "{e}");
    // run again without fig1b (on a root that has its cache), the figure the
    // experiment no longer lists is removed, not left to be archived
    let fresh = seeded("redraw-fresh");
    let opts = |root: &Path| RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: Some(root.join("figures")) };
    run(&plan(&text), &Store::new(fresh.join("results/cache")), &opts(&fresh)).unwrap();
    assert!(fresh.join("figures/tiny/fig1b.png").is_file());
    run(&plan(&text.replace("fig1b, ", "")), &Store::new(fresh.join("results/cache")), &opts(&fresh)).unwrap();
    assert!(!fresh.join("figures/tiny/fig1b.png").exists() && !fresh.join("figures/tiny/fig1b.svg").exists());
    assert!(fresh.join("figures/tiny/fig4.png").is_file());
}

#[test]
fn every_committed_result_is_current_with_its_experiment_file_and_figures() {
    // what the repository ships: each published experiment's tables match
    // their manifest, the manifest is from the experiment file as it is now
    // (so `pdlab archive` and `pdlab figures` accept it), and its figures
    // were drawn by this figures version from these tables
    use pdlab::experiment::figures_stage::up_to_date;
    use pdlab::experiment::publish::Published;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut checked = Vec::new();
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("experiments")).unwrap().flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "yaml") && !p.file_name().unwrap().to_string_lossy().starts_with("scene-")).collect();
    files.sort();
    for f in files {
        let p = pdlab::experiment::plan::load(&f).unwrap();
        if !root.join("results").join(&p.name).join("manifest.json").is_file() {
            continue;
        }
        let pubd = Published::find(&p, &root.join("results")).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        assert!(up_to_date(&p, &pubd, &root.join("figures")), "{}: figures/{}/ is not drawn from these tables by this figures version; run `pdlab figures {}`", f.display(), p.name, f.display());
        checked.push(p.name);
    }
    assert!(checked.len() >= 10 && checked.contains(&"paper".to_string()), "{checked:?}");
}
