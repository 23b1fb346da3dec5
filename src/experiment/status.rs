//! `pdlab status` and `run --dry-run`: per stage, how many entries are
//! cached and how many must run, why (compared with the keys the last
//! published manifest recorded, and the inputs in their cache metadata), and
//! an estimate of the DEM compute the missing runs need.

use std::collections::BTreeMap;
use std::path::Path;

use serde_json::Value;

use super::cache::Store;
use super::canon::{self, Hash};
use super::keys::{fit_input, plan_keys, steady_input};
use super::plan::Plan;
use super::stages::{DemInput, DepositInput, Versions};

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
    /// Seconds per step used for the estimate, and how many cached runs calibrated it.
    pub s_per_step: f64,
    pub calibrated_on: usize,
    /// Points that skip the DEM (rigid bed, `shortcuts.rigid_below_g`).
    pub rigid: usize,
}

impl Status {
    /// Estimated core-seconds of the missing DEM runs.
    pub fn core_seconds(&self) -> f64 {
        self.steps as f64 * self.s_per_step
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
/// manifest recorded for the same point.
fn why(store: &Store, stage: &str, new_key: &str, new_input: &Value, old: Option<&String>, version: u32) -> String {
    let Some(old) = old.filter(|k| !k.is_empty()) else { return "new point".into() };
    if old == new_key {
        return "not in the cache (removed, corrupted, or never finished)".into();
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
    let mk = |stage: &'static str| StageStatus { stage, cached: 0, to_run: 0, reasons: BTreeMap::new() };
    let (mut dep, mut dem, mut st, mut fit) = (mk("deposit"), mk("dem"), mk("steady"), mk("fit"));
    let mut seen_dep: BTreeMap<&Hash, ()> = BTreeMap::new();
    let mut seen_dem: std::collections::BTreeSet<Hash> = std::collections::BTreeSet::new();
    let mut steps = 0u64;
    let mut rigid = 0;
    for (i, p) in plan.points.iter().enumerate() {
        if p.rigid.is_some() {
            rigid += 1;
            continue;
        }
        let old = old_pts.get(&p.label);
        let dk = &keys.deposit[i];
        if seen_dep.insert(dk, ()).is_none() {
            let r = (!store.has("deposit", dk)).then(|| why(store, "deposit", dk, &canon::value(&DepositInput::of(&p.scene)), old.and_then(|o| o.first()), v.deposit));
            tally(&mut dep, r);
        }
        let dem_input = DemInput::of(&p.scene);
        // a run shared by several points (settings that differ only in their
        // analysis) is counted once
        // (before the bed exists, a run from rest is known by its input and its bed's key)
        let id = match (&keys.dem[i], p.after) {
            (Some(k), _) => Some(k.clone()),
            (None, None) => Some(super::stages::key(v, "dem", &dem_input, &[dk])),
            (None, Some(_)) => None,
        };
        let first = id.map_or(true, |k| seen_dem.insert(k));
        let r = match &keys.dem[i] {
            None if p.after.is_some() && store.has("deposit", dk) => Some("waits on the run before it in its chain".to_string()),
            None => Some("waits on its deposition".to_string()),
            Some(k) if !store.has("dem", k) => Some(why(store, "dem", k, &canon::value(&dem_input), old.and_then(|o| o.get(1)), v.dem)),
            Some(_) => None,
        };
        if first {
            if r.is_some() {
                steps += dem_input.steps();
            }
            tally(&mut dem, r);
        }
        let r = match &keys.steady[i] {
            None => Some("waits on its DEM run".to_string()),
            Some(k) if !store.has("steady", k) => Some(why(store, "steady", k, &canon::value(&steady_input(plan, i)), old.and_then(|o| o.get(2)), v.steady)),
            Some(_) => None,
        };
        tally(&mut st, r);
    }
    for f in &keys.fits {
        let label = format!("{} ({})", plan.curves[f.curve].label, f.numerator.name());
        let r = match &f.key {
            None => Some("waits on its steady points".to_string()),
            Some(k) if !store.has("fit", k) => {
                Some(why(store, "fit", k, &canon::value(&fit_input(plan, f.curve, f.numerator).expect("fittable")), old_fits.get(&label), v.fit))
            }
            Some(_) => None,
        };
        tally(&mut fit, r);
    }
    // calibrate seconds per step on the cached runs of this plan
    let mut rates: Vec<f64> = keys
        .dem
        .iter()
        .flatten()
        .filter_map(|k| store.meta("dem", k))
        .filter(|m| m.work > 0.0 && m.wall_s > 0.0)
        .map(|m| m.wall_s / m.work)
        .collect();
    rates.sort_by(f64::total_cmp);
    let calibrated_on = rates.len();
    let s_per_step = if rates.is_empty() {
        // uncalibrated: the benchmark's figures (3.6 µs in flight, 36 µs at rest, for 250 spheres)
        let n = plan.points.first().map_or(250, |p| p.scene.params.n) as f64;
        1e-5 * (n / 250.0).max(0.05)
    } else {
        rates[rates.len() / 2]
    };
    Status { stages: vec![dep, dem, st, fit], steps, s_per_step, calibrated_on, rigid }
}
