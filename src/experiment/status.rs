//! `pdlab status` and `run --dry-run`: per stage, how many entries are
//! cached and how many must run, why (compared with the keys the last
//! published manifest recorded, and the inputs in their cache metadata), and
//! an estimate of the DEM compute the missing runs need (each run's cost
//! from [`super::estimate`]).

use std::collections::BTreeMap;
use std::path::Path;

use serde_json::Value;

use super::cache::Store;
use super::canon::{self, Hash};
use super::keys::{fit_input, plan_keys, steady_input};
use super::plan::Plan;
use super::stages::{DemInput, DepositInput, Versions};

use super::estimate::calibrate;
pub use super::estimate::{cost_class, length_class, plan_calibration, prior_s_per_step};

/// The state of one stage.
#[derive(Debug, Clone, PartialEq)]
pub struct StageStatus {
    pub stage: &'static str,
    pub cached: usize,
    pub to_run: usize,
    /// Reason → number of entries.
    pub reasons: BTreeMap<String, usize>,
}

/// The state of a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    pub stages: Vec<StageStatus>,
    /// Steps of the DEM runs to do.
    pub steps: u64,
    /// Mean seconds per step of the estimate (its core-seconds / `steps`).
    pub s_per_step: f64,
    /// The cached runs whose measured cost scaled the prior (0: the prior alone).
    pub calibrated_on: usize,
    /// Whether those runs were measured on this machine's CPU (their metadata
    /// records it): the cache may hold runs of another machine, which are
    /// used only when it holds none of this one.
    pub calibrated_here: bool,
    /// The factor on [`prior_s_per_step`] over the runs to do: each run's
    /// own, measured ÷ prior seconds per step of the cached runs of its
    /// [`cost_class`] ([`super::estimate::Calibration::factor`]), weighted
    /// by the runs' prior cost (1 uncalibrated).
    pub scale: f64,
    /// How many of the runs to do were estimated from their own class's
    /// cached runs (the rest from the median over all cached runs).
    pub by_class: usize,
    /// Points that skip the DEM (rigid bed, `shortcuts.rigid_below_g`).
    pub rigid: usize,
    /// Missing DEM runs that will be stored from their family's tallest
    /// box's cached run ([`super::lid`]): its bed never came within reach of
    /// their lid. Counted in the dem stage's `to_run`, not in `steps`.
    pub lid_free: usize,
    /// Missing DEM runs that may be stored so once their family's tallest
    /// box has run (it is not cached yet, so whether its bed reaches their
    /// lid is not known): counted in `steps`, as runs.
    pub lid_free_maybe: usize,
    /// The steps of those `lid_free_maybe` runs (part of `steps`).
    pub maybe_steps: u64,
    /// Their share of the estimated cost (0 to 1): how much the estimate
    /// may overstate.
    pub maybe_share: f64,
    /// Missing DEM runs that will resume from the checkpoint of a cut-off
    /// run (`<cache>/dem/<key>.checkpoint`); `steps` counts only what is
    /// left of them.
    pub resuming: usize,
    /// The steps those checkpoints hold done (not in `steps`).
    pub resumed_steps: u64,
    /// Missing DEM runs that stop themselves once steady
    /// (`time.steady_stop`).
    pub self_stopping: usize,
    /// Those of them counted in `steps` at the length cached runs of their
    /// [`length_class`] stopped at ([`super::estimate::ClassRuns::pick`]);
    /// the rest count at their full duration.
    pub stopping_known: usize,
    /// The share of the estimated cost (0 to 1) of the self-stopping runs
    /// counted at their full duration: how much it may overstate.
    pub stopping_share: f64,
    /// The prior cost, s of one core, of the longest job of the runner's
    /// pool (a run, a chain or a family of box heights; scaled as the rest
    /// of the estimate): no `-j` finishes the run sooner.
    pub longest_prior_s: f64,
}

impl Status {
    /// Estimated core-seconds of the missing DEM runs.
    pub fn core_seconds(&self) -> f64 {
        self.steps as f64 * self.s_per_step
    }

    /// Mean seconds per step with the prior scaled by `scale` instead of
    /// [`Status::scale`] (a machine factor measured elsewhere).
    pub fn s_per_step_at(&self, scale: f64) -> f64 {
        self.s_per_step / self.scale * scale
    }
}

/// The keys of the last published manifest: label → [deposit, dem, steady],
/// and "curve (numerator)" → fit key.
fn old_keys(root: &Path, name: &str) -> (BTreeMap<String, Vec<String>>, BTreeMap<String, String>) {
    let mut pts = BTreeMap::new();
    let mut fits = BTreeMap::new();
    let Ok(text) = std::fs::read_to_string(root.join(name).join("manifest.json")) else { return (pts, fits) };
    let Ok(m) = serde_json::from_str::<Value>(&text) else { return (pts, fits) };
    for p in m["points"].as_array().into_iter().flatten() {
        let keys = p["keys"].as_array().map(|a| a.iter().map(|k| k.as_str().unwrap_or("").to_string()).collect()).unwrap_or_default();
        pts.insert(p["label"].as_str().unwrap_or("").to_string(), keys);
    }
    for f in m["fits"].as_array().into_iter().flatten() {
        fits.insert(format!("{} ({})", f["curve"].as_str().unwrap_or(""), f["numerator"].as_str().unwrap_or("")), f["key"].as_str().unwrap_or("").to_string());
    }
    (pts, fits)
}

/// Paths whose values differ between two canonical inputs, "path: old → new".
fn diff(a: &Value, b: &Value, path: &str, out: &mut Vec<String>) {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let p = if path.is_empty() { k.clone() } else { format!("{path}.{k}") };
                diff(x.get(k).unwrap_or(&Value::Null), y.get(k).unwrap_or(&Value::Null), &p, out);
            }
        }
        _ if a != b => out.push(format!("{path}: {} → {}", canon::text(a), canon::text(b))),
        _ => {}
    }
}

/// Why the entry `new_key` of `stage` must run, given the key the last
/// manifest recorded for the same point; `fresh`: the store holds nothing.
fn why(store: &Store, fresh: bool, stage: &str, new_key: &str, new_input: &Value, old: Option<&String>, version: u32) -> String {
    let Some(old) = old.filter(|k| !k.is_empty()) else { return "new point".into() };
    if old == new_key {
        return if fresh {
            "published from these inputs, but the cache is empty (a fresh checkout or a cleared cache)".into()
        } else {
            "not in the cache (removed, corrupted, or never finished)".into()
        };
    }
    let Some(meta) = store.meta(stage, old) else { return "its inputs changed since the last run".into() };
    if meta.version != version {
        return format!("{stage} version {} → {version}", meta.version);
    }
    let mut d = Vec::new();
    diff(&meta.inputs, new_input, "", &mut d);
    if d.is_empty() {
        "an upstream stage's output or version changed".into()
    } else {
        let more = if d.len() > 3 { format!(" (+{} more)", d.len() - 3) } else { String::new() };
        format!("changed {}{more}", d[..d.len().min(3)].join(", "))
    }
}

fn tally(s: &mut StageStatus, reason: Option<String>) {
    match reason {
        None => s.cached += 1,
        Some(r) => {
            s.to_run += 1;
            *s.reasons.entry(r).or_default() += 1;
        }
    }
}

/// The status of `plan` against `store`; `root` holds the published results.
pub fn status(plan: &Plan, store: &Store, v: &Versions, root: &Path) -> Status {
    let keys = plan_keys(plan, store, v);
    let (old_pts, old_fits) = old_keys(root, &plan.name);
    let fresh = store.is_empty();
    let mk = |stage: &'static str| StageStatus { stage, cached: 0, to_run: 0, reasons: BTreeMap::new() };
    let (mut dep, mut dem, mut st, mut fit) = (mk("deposit"), mk("dem"), mk("steady"), mk("fit"));
    let mut seen_dep: BTreeMap<&Hash, ()> = BTreeMap::new();
    let mut seen_dem: std::collections::BTreeSet<Hash> = std::collections::BTreeSet::new();
    let mut steps = 0u64;
    // the missing runs' steps weighted by their prior cost, s
    let mut prior = 0.0;
    let mut rigid = 0;
    let families = super::lid::families(plan, v);
    let outlook = super::lid::outlook(plan, &families, store, &keys.dem);
    let (mut lid_free, mut lid_free_maybe, mut maybe_steps, mut maybe_prior) = (0, 0, 0u64, 0.0);
    let (mut resuming, mut resumed_steps) = (0, 0u64);
    let (mut self_stopping, mut stopping_known, mut stopping_prior) = (0, 0, 0.0);
    let cal = calibrate(plan, store, &keys.dem);
    // the missing runs' steps weighted by their calibrated cost, s
    let (mut est, mut by_class) = (0.0, 0);
    for (i, p) in plan.points.iter().enumerate() {
        if p.rigid.is_some() {
            rigid += 1;
            continue;
        }
        let old = old_pts.get(&p.label);
        let dk = &keys.deposit[i];
        if seen_dep.insert(dk, ()).is_none() {
            let r = (!store.has("deposit", dk)).then(|| why(store, fresh, "deposit", dk, &canon::value(&DepositInput::of(&p.scene)), old.and_then(|o| o.first()), v.deposit));
            tally(&mut dep, r);
        }
        let dem_input = DemInput::of(&p.scene);
        // a run shared by several points (settings that differ only in their
        // analysis) is counted once
        let first = keys.run_id(plan, v, i).map_or(true, |k| seen_dem.insert(k));
        let copied = outlook.get(&i).copied();
        let r = match &keys.dem[i] {
            _ if copied == Some(true) => Some("stored from the tallest box's cached run: its bed never came within reach of this lid (no compute)".to_string()),
            None if p.after.is_some() && store.has("deposit", dk) => Some("waits on the run before it in its chain".to_string()),
            None => Some("waits on its deposition".to_string()),
            Some(k) if !store.has("dem", k) => Some(why(store, fresh, "dem", k, &canon::value(&dem_input), old.and_then(|o| o.get(1)), v.dem)),
            Some(_) => None,
        };
        if first {
            if copied == Some(true) {
                lid_free += 1;
            } else if r.is_some() {
                let mut c = super::estimate::run_cost(&cal, p);
                if c.own_class {
                    by_class += 1;
                }
                let mut calibrated = c.seconds();
                if let Some(k) = keys.dem[i].as_ref().and_then(|k| {
                    let params = crate::dem::Params { guards: p.scene.params.guards, ..dem_input.params.clone() };
                    super::stages::resumable(&store.checkpoint_path(k), k, &params, &dem_input.run)
                }) {
                    let done = k.steps_done().min(c.steps);
                    resuming += 1;
                    resumed_steps += done;
                    calibrated *= (c.steps - done) as f64 / c.steps.max(1) as f64;
                    c.steps -= done;
                }
                if copied == Some(false) {
                    lid_free_maybe += 1;
                    maybe_steps += c.steps;
                    maybe_prior += calibrated;
                }
                steps += c.steps;
                prior += c.steps as f64 * c.prior_s_per_step;
                est += calibrated;
                if let Some(known) = c.stop_length_known {
                    self_stopping += 1;
                    if known {
                        stopping_known += 1;
                    } else {
                        stopping_prior += calibrated;
                    }
                }
            }
            tally(&mut dem, r);
        }
        let r = match &keys.steady[i] {
            None => Some("waits on its DEM run".to_string()),
            Some(k) if !store.has("steady", k) => Some(why(store, fresh, "steady", k, &canon::value(&steady_input(plan, i)), old.and_then(|o| o.get(2)), v.steady)),
            Some(_) => None,
        };
        tally(&mut st, r);
    }
    for f in &keys.fits {
        let label = format!("{} ({})", plan.curves[f.curve].label, f.numerator.name());
        let r = match &f.key {
            None => Some("waits on its steady points".to_string()),
            Some(k) if !store.has("fit", k) => {
                Some(why(store, fresh, "fit", k, &canon::value(&fit_input(plan, f.curve, f.numerator).expect("fittable")), old_fits.get(&label), v.fit))
            }
            Some(_) => None,
        };
        tally(&mut fit, r);
    }
    // the mean factor on the prior over the runs to do (the global one with none)
    let scale = if prior > 0.0 { est / prior } else { cal.global };
    let s_per_step = if steps > 0 { est / steps as f64 } else { plan.points.first().map_or(0.0, |p| cal.global * prior_s_per_step(&p.scene.params)) };
    let jobs = super::runner::jobs_of(plan, &families);
    // a family's lower boxes may be stored from its tallest's run: counted,
    // an upper bound; in units of the prior × the mean factor, as the CLI
    // scales it
    let per_step = |i: usize| {
        let q = &plan.points[i];
        prior_s_per_step(&q.scene.params) * cal.factor(&cost_class(q), q.f, q.scene.params.geom.lz) / scale
    };
    let longest_prior_s = if steps > 0 { super::runner::job_costs(&jobs, plan, store, &keys, v, &per_step).into_iter().fold(0.0, f64::max) } else { 0.0 };
    let (calibrated_on, calibrated_here) = (cal.used, cal.here);
    Status {
        stages: vec![dep, dem, st, fit],
        steps,
        s_per_step,
        calibrated_on,
        calibrated_here,
        scale,
        by_class,
        rigid,
        lid_free,
        lid_free_maybe,
        resuming,
        resumed_steps,
        maybe_steps,
        maybe_share: if est > 0.0 { maybe_prior / est } else { 0.0 },
        self_stopping,
        stopping_known,
        stopping_share: if est > 0.0 { stopping_prior / est } else { 0.0 },
        longest_prior_s,
    }
}
