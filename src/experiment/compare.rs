//! The speed-against-error tables of a comparison experiment (`compare` in
//! the YAML; issue 6). Every setting ran the same checked points; each is
//! measured against the reference setting, point by point (X) and curve by
//! curve (M_eff, C_eff), and judged against the scatter of what it is
//! measured against and of the paper's model (the `scatter` settings repeat
//! a setting from another bed or window; a replica of any other setting
//! widens no goal). Called by
//! [`super::publish`]; the figure `speed-error` draws the tables.
//!
//! Tables (all but `cost.parquet` are deterministic functions of the cache):
//! - `comparison_points.parquet`: setting, c, lz, f, x, x_ref, x_err_rel,
//!   spread (the steady-state check's half-window spread), steady, steps,
//!   max_overlap_rel.
//! - `comparison_fits.parquet`: setting, c, lz, m_eff, m_eff_se, c_eff,
//!   c_eff_se, dm_eff_mp = (M_eff − M_eff,ref)/m_p, dc_eff_rel =
//!   (C_eff − C_eff,ref)/C_eff,ref, goal_m_mp, goal_c_rel (the tolerances that
//!   curve is judged by), within (both inside).
//! - `comparison.parquet`: per setting, its role, what it is measured
//!   against (the reference, or its `against`), runs, whether it covers
//!   every curve of the reference (`all_curves`), mean steps per run,
//!   the largest and median |x_err_rel|, the largest |dm_eff_mp| and
//!   |dc_eff_rel|, whether every checked curve is within its goal, and the
//!   error score max(|ΔM|/goal_M, |ΔC|/goal_C) over curves (≤ 1: the goal holds).
//! - `cost.parquet`: per setting, measured core-seconds (from the cache's
//!   metadata of the runs: a timing, not deterministic), µs per step, and the
//!   paper study's cost at this setting (2640 runs × the mean core-seconds).

use polars::prelude::*;

use super::cache::Store;
use super::canon::Hash;
use super::keys::PlanKeys;
use super::plan::{Compare, Plan};
use super::runner::Fits;
use crate::analysis::{FitResult, SteadyPoint};
use crate::dem::{Drive, Params};

/// The goals: |ΔM_eff| ≤ 0.05 m_p and |ΔC_eff|/C_eff ≤ 5%, or twice
/// the reference's scatter where that is larger.
pub const GOAL_M_MP: f64 = 0.05;
pub const GOAL_C_REL: f64 = 0.05;
/// Runs in the paper's whole study (2 C × 22 Lz × 60 frequencies).
pub const PAPER_STUDY_RUNS: f64 = 2640.0;

/// One curve of one setting against the reference.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveError {
    pub setting: String,
    pub c: f64,
    pub lz: f64,
    pub fit: FitResult,
    pub dm_eff_mp: f64,
    pub dc_eff_rel: f64,
    pub goal_m_mp: f64,
    pub goal_c_rel: f64,
}

impl CurveError {
    pub fn within(&self) -> bool {
        self.dm_eff_mp.abs() <= self.goal_m_mp && self.dc_eff_rel.abs() <= self.goal_c_rel
    }
    /// max(|ΔM|/goal_M, |ΔC|/goal_C): ≤ 1 where the goal holds.
    pub fn score(&self) -> f64 {
        (self.dm_eff_mp.abs() / self.goal_m_mp).max(self.dc_eff_rel.abs() / self.goal_c_rel)
    }
}

fn role(cmp: &Compare, s: &str) -> &'static str {
    // a setting measured against itself is a reference for others (e.g. the
    // paper's model at another dashpot, which the main reference lacks)
    if s == cmp.reference || cmp.against_of(s) == s {
        "reference"
    } else if cmp.scatter.iter().any(|x| x == s) {
        "scatter"
    } else {
        "shortcut"
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.filter(|x| x.is_finite()).map(f64::abs).fold(f64::NAN, f64::max)
}

/// Whether setting `s` runs the paper's model on every DEM point: its grains
/// (Table 1, unsoftened) at its time step or finer, no adaptive steps. The
/// run length and the bed may differ: its replicas measure the scatter of
/// the paper's model.
pub fn paper_model(plan: &Plan, s: &str) -> bool {
    let paper = Params::paper(0.0, 0.0, Drive::Fixed);
    let mut runs = plan.points.iter().filter(|p| p.setting.as_deref() == Some(s) && p.rigid.is_none()).peekable();
    runs.peek().is_some()
        && runs.all(|p| {
            let q = &p.scene.params;
            q.material == paper.material && q.dt <= paper.dt && q.adaptive.is_none()
        })
}

/// The fitted curves of each setting against the reference's, with the goal
/// each is judged by: twice the scatter of what it is measured against (the
/// `scatter` settings that repeat that setting, where they cover the curve)
/// or of the paper's model (those that repeat a setting of the paper's
/// model, [`paper_model`]), where that is larger than the goal.
/// Curves are compared only over the same frequencies (else ΔM and ΔC are
/// NaN), except for a setting with `own_grid`, whose grid is the shortcut.
pub fn curve_errors(plan: &Plan, fits: &Fits) -> Vec<CurveError> {
    let Some(cmp) = &plan.compare else { return Vec::new() };
    let num = plan.numerator.name();
    let m_p = plan.points[0].scene.params.total_particle_mass();
    let setting_of = |ci: usize| plan.points[plan.curves[ci].points[0]].setting.as_deref().unwrap_or_default();
    let freqs = |ci: usize| -> Vec<f64> { plan.curves[ci].points.iter().map(|&i| plan.points[i].f).collect() };
    // the curve of setting `s` at (c, lz) over the same frequencies as curve
    // `like`: fits over other frequencies are not compared
    // (a setting with `own_grid` is compared over whatever frequencies each has)
    let find_like = |s: &str, c: f64, lz: f64, like: usize| -> Option<&FitResult> {
        let any_grid = cmp.own_grid(setting_of(like));
        fits.iter()
            .find(|(&(ci, n), _)| {
                n == num && setting_of(ci) == s && plan.curves[ci].c == c && plan.curves[ci].lz == lz && (any_grid || freqs(ci) == freqs(like))
            })
            .map(|(_, r)| r)
    };
    let delta = |r: &FitResult, refr: &FitResult| ((r.m_eff - refr.m_eff) / m_p, (r.c_eff - refr.c_eff) / refr.c_eff);
    // the replicas of the paper's model, whose scatter bounds every setting's goal
    let of_paper: Vec<bool> = cmp.scatter.iter().map(|rep| paper_model(plan, cmp.against_of(rep))).collect();
    let mut out = Vec::new();
    for (&(ci, _), r) in fits.iter().filter(|(&(_, n), _)| n == num) {
        let s = setting_of(ci).to_string();
        let (c, lz) = (plan.curves[ci].c, plan.curves[ci].lz);
        let find = |s: &str, c: f64, lz: f64| find_like(s, c, lz, ci);
        let refr = find(cmp.against_of(&s), c, lz);
        let (dm, dc) = refr.map_or((f64::NAN, f64::NAN), |rr| delta(r, rr));
        // the scatter that sets this curve's goal: the largest deviation of a
        // replica from what it repeats, for the replicas of what this curve
        // is measured against and those of the paper's model (the issue's
        // paper-fidelity scatter, which bounds every setting on the curve);
        // a replica of a shortcut, say from another bed, widens no other
        // comparison's goal
        let mut sm: f64 = 0.0;
        let mut sc: f64 = 0.0;
        let counted = cmp.scatter.iter().zip(&of_paper).filter(|&(rep, &paper)| paper || cmp.against_of(rep) == cmp.against_of(&s));
        for (rep, _) in counted {
            // each replica against what it repeats, over the replica's own frequencies
            let Some(rc) = fits.keys().map(|&(ci, _)| ci).find(|&ci| setting_of(ci) == rep.as_str() && plan.curves[ci].c == c && plan.curves[ci].lz == lz) else {
                continue;
            };
            if let (Some(x), Some(rr)) = (find_like(rep, c, lz, rc), find_like(cmp.against_of(rep), c, lz, rc)) {
                let (a, b) = delta(x, rr);
                sm = sm.max(a.abs());
                sc = sc.max(b.abs());
            }
        }
        out.push(CurveError {
            setting: s,
            c,
            lz,
            fit: r.clone(),
            dm_eff_mp: dm,
            dc_eff_rel: dc,
            goal_m_mp: GOAL_M_MP.max(2.0 * sm),
            goal_c_rel: GOAL_C_REL.max(2.0 * sc),
        });
    }
    out.sort_by(|a, b| a.setting.cmp(&b.setting).then(a.c.total_cmp(&b.c)).then(a.lz.total_cmp(&b.lz)));
    out
}

struct RunInfo {
    steps: f64,
    max_overlap: f64,
    wall_s: f64,
}

fn run_info(plan: &Plan, store: &Store, keys: &PlanKeys, i: usize) -> RunInfo {
    if plan.points[i].rigid.is_some() {
        // the rigid shortcut: no run
        return RunInfo { steps: 0.0, max_overlap: 0.0, wall_s: 0.0 };
    }
    let k = keys.dem[i].as_ref();
    let summary: serde_json::Value =
        k.and_then(|k| store.file("dem", k, "summary.json")).and_then(|b| serde_json::from_slice(&b).ok()).unwrap_or_default();
    RunInfo {
        steps: summary["steps"].as_f64().unwrap_or(f64::NAN),
        max_overlap: summary["max_overlap_rel"].as_f64().unwrap_or(f64::NAN),
        wall_s: k.and_then(|k| store.meta("dem", k)).map_or(f64::NAN, |m| m.wall_s),
    }
}

/// The four comparison tables, as (file name, frame).
pub fn tables(plan: &Plan, store: &Store, keys: &PlanKeys, steady: &[(Hash, SteadyPoint)], fits: &Fits) -> PolarsResult<Vec<(&'static str, DataFrame)>> {
    let Some(cmp) = &plan.compare else { return Ok(Vec::new()) };
    let info: Vec<RunInfo> = (0..plan.points.len()).map(|i| run_info(plan, store, keys, i)).collect();
    let setting = |i: usize| plan.points[i].setting.as_deref().unwrap_or_default();
    let cz = |i: usize| (plan.points[i].scene.params.sdof.c, plan.points[i].scene.params.geom.lz, plan.points[i].f);
    let reference_x = |i: usize| {
        let against = cmp.against_of(setting(i));
        (0..plan.points.len()).find(|&j| setting(j) == against && cz(j) == cz(i)).map_or(f64::NAN, |j| steady[j].1.x)
    };
    // points
    let n = plan.points.len();
    let x: Vec<f64> = (0..n).map(|i| steady[i].1.x).collect();
    let xr: Vec<f64> = (0..n).map(reference_x).collect();
    let xe: Vec<f64> = x.iter().zip(&xr).map(|(a, b)| (a - b) / b).collect();
    let points = DataFrame::new(vec![
        Column::new("setting".into(), (0..n).map(setting).collect::<Vec<_>>()),
        Column::new("c".into(), (0..n).map(|i| cz(i).0).collect::<Vec<_>>()),
        Column::new("lz".into(), (0..n).map(|i| cz(i).1).collect::<Vec<_>>()),
        Column::new("f".into(), (0..n).map(|i| cz(i).2).collect::<Vec<_>>()),
        Column::new("x".into(), x),
        Column::new("x_ref".into(), xr),
        Column::new("x_err_rel".into(), xe.clone()),
        Column::new("spread".into(), (0..n).map(|i| steady[i].1.spread).collect::<Vec<_>>()),
        Column::new("steady".into(), (0..n).map(|i| steady[i].1.steady).collect::<Vec<_>>()),
        Column::new("steps".into(), info.iter().map(|r| r.steps).collect::<Vec<_>>()),
        Column::new("max_overlap_rel".into(), info.iter().map(|r| r.max_overlap).collect::<Vec<_>>()),
    ])?;
    // curves
    let ce = curve_errors(plan, fits);
    let curves = DataFrame::new(vec![
        Column::new("setting".into(), ce.iter().map(|e| e.setting.clone()).collect::<Vec<_>>()),
        Column::new("c".into(), ce.iter().map(|e| e.c).collect::<Vec<_>>()),
        Column::new("lz".into(), ce.iter().map(|e| e.lz).collect::<Vec<_>>()),
        Column::new("m_eff".into(), ce.iter().map(|e| e.fit.m_eff).collect::<Vec<_>>()),
        Column::new("m_eff_se".into(), ce.iter().map(|e| e.fit.m_eff_se).collect::<Vec<_>>()),
        Column::new("c_eff".into(), ce.iter().map(|e| e.fit.c_eff).collect::<Vec<_>>()),
        Column::new("c_eff_se".into(), ce.iter().map(|e| e.fit.c_eff_se).collect::<Vec<_>>()),
        Column::new("dm_eff_mp".into(), ce.iter().map(|e| e.dm_eff_mp).collect::<Vec<_>>()),
        Column::new("dc_eff_rel".into(), ce.iter().map(|e| e.dc_eff_rel).collect::<Vec<_>>()),
        Column::new("goal_m_mp".into(), ce.iter().map(|e| e.goal_m_mp).collect::<Vec<_>>()),
        Column::new("goal_c_rel".into(), ce.iter().map(|e| e.goal_c_rel).collect::<Vec<_>>()),
        Column::new("within".into(), ce.iter().map(|e| e.within()).collect::<Vec<_>>()),
    ])?;
    // settings
    let names: Vec<String> = cmp.settings.iter().map(|(s, _)| s.clone()).collect();
    let of = |s: &str| -> Vec<usize> { (0..n).filter(|&i| setting(i) == s).collect() };
    let curves_of = |s: &str| ce.iter().filter(|e| e.setting == s).count();
    let mut full = vec![];
    let (mut role_c, mut desc, mut runs, mut steps, mut xmax, mut xmed, mut dm, mut dc, mut within, mut score) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    let (mut core_s, mut per_run, mut us, mut study_h) = (vec![], vec![], vec![], vec![]);
    for (s, d) in &cmp.settings {
        let pts = of(s);
        let cs: Vec<&CurveError> = ce.iter().filter(|e| &e.setting == s).collect();
        role_c.push(role(cmp, s).to_string());
        full.push(cs.len() == curves_of(cmp.against_of(s)));
        desc.push(d.clone());
        runs.push(pts.len() as u32);
        let st: f64 = pts.iter().map(|&i| info[i].steps).sum();
        steps.push(st / pts.len().max(1) as f64);
        xmax.push(max_abs(pts.iter().map(|&i| xe[i])));
        xmed.push(median(pts.iter().map(|&i| xe[i].abs()).collect()));
        dm.push(max_abs(cs.iter().map(|e| e.dm_eff_mp)));
        dc.push(max_abs(cs.iter().map(|e| e.dc_eff_rel)));
        within.push(!cs.is_empty() && cs.iter().all(|e| e.within()));
        score.push(cs.iter().map(|e| e.score()).fold(f64::NAN, f64::max));
        let wall: f64 = pts.iter().map(|&i| info[i].wall_s).sum();
        core_s.push(wall);
        per_run.push(wall / pts.len().max(1) as f64);
        us.push(wall / st * 1e6);
        study_h.push(wall / pts.len().max(1) as f64 * PAPER_STUDY_RUNS / 3600.0);
    }
    let settings = DataFrame::new(vec![
        Column::new("setting".into(), names.clone()),
        Column::new("role".into(), role_c),
        Column::new("against".into(), cmp.settings.iter().map(|(s, _)| cmp.against_of(s).to_string()).collect::<Vec<_>>()),
        Column::new("description".into(), desc),
        Column::new("runs".into(), runs),
        Column::new("all_curves".into(), full),
        Column::new("steps_per_run".into(), steps),
        Column::new("max_abs_x_err_rel".into(), xmax),
        Column::new("median_abs_x_err_rel".into(), xmed),
        Column::new("max_abs_dm_eff_mp".into(), dm),
        Column::new("max_abs_dc_eff_rel".into(), dc),
        Column::new("within_goal".into(), within),
        Column::new("score".into(), score),
    ])?;
    let cost = DataFrame::new(vec![
        Column::new("setting".into(), names),
        Column::new("core_s".into(), core_s),
        Column::new("core_s_per_run".into(), per_run),
        Column::new("us_per_step".into(), us),
        Column::new("paper_study_core_h".into(), study_h),
    ])?;
    Ok(vec![
        ("comparison_points.parquet", points),
        ("comparison_fits.parquet", curves),
        ("comparison.parquet", settings),
        ("cost.parquet", cost),
    ])
}

/// The settings on the Pareto front of (cost, score): none is both cheaper
/// and more accurate. `items` are (cost, score); returns a flag per item.
pub fn pareto(items: &[(f64, f64)]) -> Vec<bool> {
    items
        .iter()
        .map(|&(c, s)| {
            c.is_finite()
                && s.is_finite()
                && !items.iter().any(|&(c2, s2)| c2.is_finite() && s2.is_finite() && c2 <= c && s2 <= s && (c2 < c || s2 < s))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_front_keeps_the_undominated() {
        let items = [(1.0, 5.0), (2.0, 3.0), (3.0, 4.0), (4.0, 1.0), (f64::NAN, 0.0)];
        assert_eq!(pareto(&items), vec![true, true, false, true, false]);
    }

    #[test]
    fn median_ignores_nan() {
        assert_eq!(median(vec![3.0, f64::NAN, 1.0, 2.0]), 2.0);
        assert!(median(vec![]).is_nan());
    }

    #[test]
    fn a_setting_measured_against_itself_is_a_reference() {
        let cmp = Compare {
            reference: "paper".into(),
            scatter: vec!["seed2".into()],
            settings: ["paper", "paper-c26", "seed2", "soft"].iter().map(|s| (s.to_string(), String::new())).collect(),
            against: [("paper-c26".to_string(), "paper-c26".to_string()), ("soft".to_string(), "paper-c26".to_string())].into_iter().collect(),
            own_grid: vec![],
        };
        let roles: Vec<&str> = ["paper", "paper-c26", "seed2", "soft"].iter().map(|s| role(&cmp, s)).collect();
        assert_eq!(roles, ["reference", "reference", "scatter", "shortcut"]);
    }
}
