//! Comparisons: each setting measured against the reference, replicas of
//! the paper's model, and their errors.

use super::*;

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
