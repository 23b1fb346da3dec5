//! What reruns after which change, from the log of executed stages;
//! determinism across thread counts; published series and groups; rigid
//! points and runs that stop themselves.

use super::*;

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
fn one_two_and_three_threads_publish_identical_bytes() {
    // -j 3 on two cores: more workers than cores, the runs finishing in
    // yet another order
    let b = seeded("j2");
    for j in [1, 3] {
        let a = tmp(&format!("j{j}"));
        run_in(&a, TINY, Versions::default(), j);
        for f in ["frf.parquet", "fits.parquet", "optimum.parquet", "timeseries.parquet", "snapshot.parquet", "manifest.json"] {
            let x = std::fs::read(a.join("results/tiny").join(f)).unwrap();
            let y = std::fs::read(b.join("results/tiny").join(f)).unwrap();
            assert!(x == y, "{f} differs between -j {j} and -j 2");
        }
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
    let removed = maintenance::gc(&[plan(&longer)], &Store::new(d.join("results/cache")), &Versions::default()).removed;
    assert!(removed.is_empty(), "{removed:?}");
    assert_eq!(counts(&run_in(&d, &longer, Versions::default(), 2)), (0, 0, 0, 0));
    // an FRF run that stops itself has no length to serve by, however long
    // its limit: the series runs its whole duration apart, without the stop
    let stops = same.replace("duration: 0.5}", "duration: 0.5, steady_stop: {rule: transient}}");
    let p = plan(&stops);
    assert_eq!(p.points.len(), 9);
    assert_eq!((p.points[8].scene.run.duration, p.points[8].scene.run.steady_stop), (0.5, None));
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
    // a number from a cached run's summary
    let summary = |k: &Option<pdlab::experiment::canon::Hash>, field: &str| -> f64 {
        let s: serde_json::Value = serde_json::from_slice(&store.file("dem", k.as_ref().unwrap(), "summary.json").unwrap()).unwrap();
        s[field].as_f64().unwrap()
    };
    let ends: Vec<f64> = keys.dem.iter().map(|k| summary(k, "t_end")).collect();
    assert!(ends.iter().any(|&t| t < 0.49), "{ends:?}");
    // the status counts a new box height's runs at the length the cached
    // run of their class at their frequency nearest in box height (0.04 m)
    // stopped at
    let more = plan(&text.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"));
    let v = Versions::default();
    let st = status::status(&more, &store, &v, &d.join("results"));
    assert_eq!((st.self_stopping, st.stopping_known, st.stopping_share), (4, 4, 0.0), "{st:?}");
    let cal = status::plan_calibration(&more, &store, &v);
    let full = pdlab::experiment::stages::DemInput::of(&more.points[0].scene).steps();
    let mut want = 0;
    for q in more.points.iter().filter(|q| q.scene.params.geom.lz == 0.05) {
        let (k, _) = keys.dem.iter().zip(&p.points).find(|(_, t)| t.f == q.f && t.scene.params.geom.lz == 0.04).unwrap();
        let ran = summary(k, "steps") / full as f64;
        assert_eq!(cal.length(&status::length_class(q), q.f, 0.05), Some(ran), "{} Hz", q.f);
        want += (full as f64 * ran).round() as u64;
    }
    assert_eq!(st.steps, want);
    // a frequency no cached run has: the median of its class's six (three
    // frequencies where the bed flies, two boxes each)
    let mut lengths: Vec<f64> = keys.dem.iter().zip(&p.points).filter(|(_, q)| q.f != 6.0).map(|(k, _)| summary(k, "steps") / full as f64).collect();
    lengths.sort_by(f64::total_cmp);
    let flies = more.points.iter().find(|q| q.f == 14.0).unwrap();
    assert_eq!(cal.length(&status::length_class(flies), 15.0, 0.05), Some(lengths[3]), "{lengths:?}");
    assert_eq!(cal.length(&status::length_class(&more.points[0]), 7.0, 0.05), None, "where the bed rests: two runs, neither at 7 Hz");
}

/// The progress starts from the status's estimate of the runs to do and
/// ends with nothing left, the compute spent never going back: here runs
/// that stop themselves, first with nothing cached (the prior, full
/// lengths), then a new box height calibrated on the cached runs (stopped
/// lengths and all). How the account recalibrates: `runner::progress`.
#[test]
fn the_progress_starts_at_the_estimate_and_ends_with_nothing_left() {
    use pdlab::experiment::estimate::{calibration, run_cost};
    let d = tmp("progress");
    let text = TINY.replace("time: {dt: 5.0e-7, duration: 0.5}", "time: {dt: 5.0e-7, duration: 0.5, steady_stop: {tolerance: 0.2, periods: 2}}");
    let p = plan(&text);
    let (r, e) = common::run_recorded(&d, &text, "tiny.yaml");
    assert_eq!(counts(&r), (1, 8, 8, 4));
    let prior = calibration(&[]);
    let want: f64 = p.points.iter().map(|q| run_cost(&prior, q).seconds()).sum();
    assert_eq!((e.starts, e.runs, e.finished), (1, 8, true), "{e:?}");
    assert!((e.left - want).abs() <= 1e-12 * want, "{e:?} vs {want}");
    let ends = |e: &common::Events| {
        let last = *e.updates.last().expect("updates");
        assert!(e.updates.windows(2).all(|w| w[1].0 >= w[0].0), "done never goes back: {e:?}");
        assert!(e.updates.iter().all(|u| u.0 >= 0.0 && u.1 >= 0.0), "{e:?}");
        last
    };
    let (done, left) = ends(&e);
    assert!(done > 0.0 && left == 0.0, "{e:?}");
    assert!(e.open.windows(2).all(|w| w[1] <= w[0]) && e.open.first() <= Some(&8) && e.open.last() == Some(&0), "{:?}", e.open);
    // all cached: nothing to count
    let (_, again) = common::run_recorded(&d, &text, "tiny.yaml");
    assert_eq!((again.runs, again.left), (0, 0.0), "{again:?}");
    assert!(again.updates.iter().all(|&u| u == (0.0, 0.0)), "{again:?}");
    // a new box height: its runs at the status's estimate
    let more_text = text.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]");
    let store = Store::new(d.join("results/cache"));
    let st = status::status(&plan(&more_text), &store, &Versions::default(), &d.join("results"));
    let (_, more) = common::run_recorded(&d, &more_text, "tiny.yaml");
    let est = st.steps as f64 * st.s_per_step;
    assert_eq!(more.runs, 4);
    assert!((more.left - est).abs() <= 1e-9 * est, "{} vs the status's {est}", more.left);
    let (done, left) = ends(&more);
    assert!(done > 0.0 && left == 0.0, "{more:?}");
}

/// The `transient` stop in an experiment judges the analysis window: its
/// `window` is set from `analysis.window.fraction`, enters the DEM key (so
/// the rule's runs are not the `blocks` rule's), and a window that differs,
/// or an analysis that skips the run's end, is refused naming the key.
#[test]
fn the_transient_stop_judges_the_analysis_window() {
    let with = |stop: &str| TINY.replace("time: {dt: 5.0e-7, duration: 0.5}", &format!("time: {{dt: 5.0e-7, duration: 0.5, steady_stop: {stop}}}"));
    let p = plan(&with("{rule: transient, tolerance: 0.05}"));
    for pt in &p.points {
        let stop = pt.scene.run.steady_stop.unwrap();
        assert_eq!(stop.rule, pdlab::dem::record::StopRule::Transient { window: Some(0.5), cycle: 2 }, "{}", pt.label);
    }
    let store = Store::new(tmp("transient-keys").join("cache"));
    // the runs' identities (their keys once the bed is in the store)
    let dem = |text: &str| {
        let (p, v) = (plan(text), Versions::default());
        let k = pdlab::experiment::keys::plan_keys(&p, &store, &v);
        (0..p.points.len()).map(|i| k.run_id(&p, &v, i).unwrap()).collect::<Vec<_>>()
    };
    let (transient, blocks) = (dem(&with("{rule: transient, tolerance: 0.05}")), dem(&with("{tolerance: 0.05}")));
    assert!(transient.iter().zip(&blocks).all(|(a, b)| a != b));
    // the `blocks` rule written out keeps the key of the rule left implicit
    assert_eq!(blocks, dem(&with("{rule: blocks, tolerance: 0.05}")));
    let e = from_text(&with("{rule: transient, window: 0.25}"), "tiny.yaml").unwrap_err().to_string();
    assert!(e.contains("time.steady_stop.window") && e.contains("analysis.window.fraction = 0.5") && e.contains("tiny.yaml line 6"), "{e}");
    let skip = with("{rule: transient}").replace("window: {fraction: 0.5}", "window: {fraction: 0.25, skip: 0.25}");
    let e = from_text(&skip, "tiny.yaml").unwrap_err().to_string();
    assert!(e.contains("analysis.window.skip"), "{e}");
}
