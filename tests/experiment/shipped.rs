//! The shipped experiments: every file resolves, the paper's declares the
//! whole study, presets and guards; figures redrawn from published tables;
//! every committed result current with its experiment file.

use super::*;

#[test]
fn every_shipped_experiment_resolves() {
    // the experiment files (scene-*.yaml are `pdlab sim` scenes)
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments"));
    let mut names: Vec<String> = std::fs::read_dir(dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n.ends_with(".yaml") && !n.starts_with("scene-")).collect();
    names.sort();
    assert_eq!(names, ["dense-check.yaml", "end-to-end.yaml", "gas-tall-c26-check.yaml", "gas-tall-check.yaml", "grid.yaml", "length-check.yaml", "linear-start.yaml", "mixture-check.yaml", "mixture.yaml", "own-damper.yaml", "paper.yaml", "quick.yaml", "regime-check.yaml", "resonance-check.yaml", "restitution-check.yaml", "restitution.yaml", "speed-vs-error.yaml", "split-check.yaml", "steel-glass-check.yaml", "steel-glass.yaml", "step-check.yaml", "tall-bed-check.yaml"]);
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
        // at most 8 s: the dense regimes' runs stop themselves once steady
        // (the transient rule at 1%; experiments/dense-check.yaml, stop-1pct
        // and stop-1pct-c26)
        (7.6, 0.057, "dense", 2.03e8, 8.0),
        (7.6, 0.072, "dense", 2.03e8, 8.0),
        (26.3, 0.042, "dense-c26", 2.03e8, 8.0),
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
        let stop = p.scene.run.steady_stop.map(|s| (s.rule, s.tolerance));
        let want = matches!(regime, "dense" | "dense-c26").then_some((pdlab::dem::record::StopRule::Transient { window: Some(0.5), cycle: 2 }, 0.01));
        assert_eq!(stop, want, "C = {c}, Lz = {lz}");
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
    let opts = RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: d.join("results"), figures: None, checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
    let e = run(&plan(&tight), &Store::new(d.join("results/cache")), &opts).unwrap_err().to_string();
    assert!(e.contains("checks.max_overlap") && e.contains("cached run reached"), "{e}");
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
    let opts = |root: &Path| RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: Some(root.join("figures")), checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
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
        // every fidelity that has published results (paper-all-heights too)
        for fid in pdlab::experiment::plan::fidelities(&f).unwrap() {
            let p = pdlab::experiment::plan::load_at(&f, Some(&fid)).unwrap();
            if checked.contains(&p.name) || !root.join("results").join(&p.name).join("manifest.json").is_file() {
                continue;
            }
            let pubd = Published::find(&p, &root.join("results")).unwrap_or_else(|e| panic!("{} ({fid}): {e}", f.display()));
            assert!(up_to_date(&p, &pubd, &root.join("figures")), "{} ({fid}): figures/{}/ is not drawn from these tables by this figures version; run `pdlab figures {}`", f.display(), p.name, f.display());
            checked.push(p.name);
        }
    }
    assert!(checked.len() >= 11 && checked.contains(&"paper".to_string()) && checked.contains(&"paper-all-heights".to_string()), "{checked:?}");
}

#[test]
fn a_presets_published_results_are_archived_and_checked() {
    // `pdlab archive --fidelity`: the committed paper-all-heights dataset
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let d = tmp("archive-preset");
    let tar = d.join("ah.tar");
    let run = |args: &[&str]| Command::new(BIN).args(args).current_dir(root).output().unwrap();
    let o = run(&["archive", "experiments/paper.yaml", "--fidelity", "all-heights", "-o", tar.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(&["archive", "--check", tar.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let names: Vec<String> = tar::Archive::new(std::fs::File::open(&tar).unwrap()).entries().unwrap().map(|e| e.unwrap().path().unwrap().to_string_lossy().into_owned()).collect();
    assert!(names.iter().any(|n| n.ends_with("results/fits.parquet")) && names.iter().any(|n| n.ends_with("figures/fig5.png")), "{names:?}");
    // the key reference travels with the YAML it describes
    let keys = tar::Archive::new(std::fs::File::open(&tar).unwrap())
        .entries()
        .unwrap()
        .map(|e| e.unwrap())
        .find(|e| e.path().unwrap().ends_with("KEYS.md"))
        .map(|mut e| {
            let mut s = String::new();
            std::io::Read::read_to_string(&mut e, &mut s).unwrap();
            s
        })
        .expect("KEYS.md in the bundle");
    assert_eq!(keys, pdlab::keydoc::markdown(&pdlab::keydoc::tables()));
    let m = String::from_utf8_lossy(&std::fs::read(root.join("results/paper-all-heights/manifest.json")).unwrap()).into_owned();
    assert!(m.contains("all-heights"), "the manifest names its preset");
}
