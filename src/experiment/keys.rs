//! The keys of a plan against a store, as far as they can be known without
//! computing: a stage's key needs the content hashes of its inputs, so the
//! keys downstream of a missing entry are unknown. Shared by
//! [`super::runner`] (progress totals), [`super::status`] and `gc`.

use super::cache::Store;
use super::canon::Hash;
use super::plan::Plan;
use super::stages::{key, DemInput, DepositInput, FitInput, SteadyInput, Versions};
use crate::analysis::{Numerator, SteadyOptions};

/// Both numerators are fitted and published.
pub const NUMERATORS: [Numerator; 2] = [Numerator::Effective, Numerator::Primary];

/// One fit of the plan: a curve and a numerator.
#[derive(Debug, Clone, PartialEq)]
pub struct FitKey {
    pub curve: usize,
    pub numerator: Numerator,
    pub key: Option<Hash>,
}

/// Keys per point (deposit, dem, steady) and per fit; `None` where an input
/// is not cached yet.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanKeys {
    pub deposit: Vec<Hash>,
    pub dem: Vec<Option<Hash>>,
    pub steady: Vec<Option<Hash>>,
    /// What each fit reads for a point: its steady entry's content hash, or
    /// the rigid hash of a point that skips the DEM.
    pub point: Vec<Option<Hash>>,
    pub fits: Vec<FitKey>,
}

impl PlanKeys {
    /// The identity of point `i`'s DEM run, for counting a run shared by
    /// several points (settings that differ only in their analysis) once:
    /// its key, or, before its bed exists, the key a run from rest will have
    /// (its input and its bed's key); None for a run that starts from its
    /// neighbour's end state, which is known only once that has run.
    pub fn run_id(&self, plan: &Plan, v: &Versions, i: usize) -> Option<Hash> {
        match (&self.dem[i], plan.points[i].after) {
            (Some(k), _) => Some(k.clone()),
            (None, None) => Some(key(v, "dem", &DemInput::of(&plan.points[i].scene), &[&self.deposit[i]])),
            (None, Some(_)) => None,
        }
    }
}

/// Version of the rigid shortcut (bump when `analysis::rigid` changes).
pub const RIGID_VERSION: u32 = 1;

/// The hash that stands for a rigid point's steady entry: blake3 over the
/// stage name, its version and the point's values (None for a DEM point).
pub fn rigid_hash(plan: &Plan, i: usize) -> Option<Hash> {
    let sp = plan.points[i].rigid.as_ref()?;
    Some(super::canon::stage_key("rigid", &[("rigid", RIGID_VERSION)], &super::canon::value(sp), &[]))
}

/// The key of a point's DEM run from its bed's content hash and, for a
/// continued run, the content hash of its neighbour's end state.
pub fn dem_key(v: &Versions, p: &super::plan::Point, bed: &str, end: Option<&str>) -> Hash {
    let input = DemInput::of(&p.scene);
    match end {
        None => key(v, "dem", &input, &[bed]),
        Some(e) => key(v, "dem", &input, &[bed, e]),
    }
}

/// Curves that can be fitted: a base-driven model and at least 3 points.
pub fn fittable(plan: &Plan, curve: usize) -> bool {
    let c = &plan.curves[curve];
    c.model.is_some() && c.points.len() >= 3
}

pub fn steady_input(plan: &Plan, i: usize) -> SteadyInput {
    let p = &plan.points[i];
    SteadyInput {
        f: p.f,
        duration: p.scene.run.duration,
        options: SteadyOptions { window: p.window, ..plan.steady },
        stops_itself: p.scene.run.steady_stop.is_some(),
        continued: p.after.is_some(),
    }
}

pub fn fit_input(plan: &Plan, curve: usize, numerator: Numerator) -> Option<FitInput> {
    plan.curves[curve].model.map(|m| FitInput::new(m, numerator, plan.max_iters, plan.weights))
}

/// The keys knowable from the store's metadata (files are not verified).
pub fn plan_keys(plan: &Plan, store: &Store, v: &Versions) -> PlanKeys {
    let content = |stage: &str, k: &Hash| store.meta(stage, k).map(|m| m.content_hash);
    let deposit: Vec<Hash> = plan.points.iter().map(|p| key(v, "deposit", &DepositInput::of(&p.scene), &[])).collect();
    // in chain order: a continued run's key needs its neighbour's end state
    let mut dem: Vec<Option<Hash>> = vec![None; plan.points.len()];
    for chain in &plan.chains {
        for &i in chain {
            let p = &plan.points[i];
            if p.rigid.is_some() {
                continue;
            }
            let Some(bed) = content("deposit", &deposit[i]) else { continue };
            dem[i] = match p.after {
                None => Some(dem_key(v, p, &bed, None)),
                Some(j) => {
                    let end = dem[j].as_ref().and_then(|k| store.meta("dem", k)).and_then(|m| super::stages::end_hash(&m));
                    end.map(|e| dem_key(v, p, &bed, Some(&e)))
                }
            };
        }
    }
    let steady: Vec<Option<Hash>> = (0..plan.points.len())
        .map(|i| {
            let series = dem[i].as_ref().and_then(|k| store.meta("dem", k)).and_then(|m| super::stages::series_hash(&m));
            series.map(|h| key(v, "steady", &steady_input(plan, i), &[&h]))
        })
        .collect();
    let point: Vec<Option<Hash>> = (0..plan.points.len()).map(|i| rigid_hash(plan, i).or_else(|| steady[i].as_ref().and_then(|k| content("steady", k)))).collect();
    let mut fits = Vec::new();
    for ci in (0..plan.curves.len()).filter(|&c| fittable(plan, c)) {
        for numerator in NUMERATORS {
            let hashes: Option<Vec<Hash>> = plan.curves[ci].points.iter().map(|&i| point[i].clone()).collect();
            let k = hashes.map(|h| {
                let refs: Vec<&str> = h.iter().map(String::as_str).collect();
                key(v, "fit", &fit_input(plan, ci, numerator).expect("fittable"), &refs)
            });
            fits.push(FitKey { curve: ci, numerator, key: k });
        }
    }
    PlanKeys { deposit, dem, steady, point, fits }
}
