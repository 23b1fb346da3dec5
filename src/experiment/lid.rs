//! Lid-free runs: a DEM run of a box stands, bit for bit, for every lower box
//! whose lid its bed never came within reach of
//! ([`crate::dem::neighbor::lid_never_within_reach`]). Off resonance and in
//! tall boxes the bed often never rises near the lid (in the paper study 37
//! of 312 runs were byte-identical to a taller box's); those runs need not
//! be simulated again.
//!
//! `families` groups the points whose DEM inputs differ only in `box.lz`;
//! [`super::runner`] runs each family's tallest box first and then
//! `copy_if_lid_free` stores its files under each lower box's own key where
//! the criterion holds, after the lower box's own pre-run checks. Such an
//! entry is what running it would have written (`tests/lid_free.rs` runs both
//! and compares the bytes); its metadata names the run it came from
//! (`same_as`) and records no compute time, so cost estimates skip it.

use std::collections::BTreeMap;

use super::cache::{Extent, Meta, Store};
use super::canon::Hash;
use super::plan::Plan;
use super::stages::{key, DemInput, DepositInput, Output, StageError, Versions, END_FILE};
use crate::dem::neighbor::lid_never_within_reach;
use crate::dem::{Params, Simulation};

/// The families of points that run the same unless the bed reaches the lid:
/// DEM inputs equal but for `box.lz`, the same bed, keeping no end state (so
/// alone in its chain: [`super::chain`] keeps the end of every chained run)
/// and at a fixed time step (`time.adaptive` looks at the gap to the lid). Each family
/// has at least two box heights and is listed tallest first (ties in index
/// order); families in the order of their first point.
pub(super) fn families(plan: &Plan, v: &Versions) -> Vec<Vec<usize>> {
    let mut by: BTreeMap<Hash, Vec<usize>> = BTreeMap::new();
    for (i, p) in plan.points.iter().enumerate() {
        let s = &p.scene;
        if p.rigid.is_some() || s.run.keep_end || s.params.adaptive.is_some() {
            continue;
        }
        let mut input = DemInput::of(s);
        input.params.geom.lz = 0.0;
        let bed = key(v, "deposit", &DepositInput::of(s), &[]);
        by.entry(key(v, "dem", &input, &[&bed])).or_default().push(i);
    }
    let lz = |i: usize| plan.points[i].scene.params.geom.lz;
    let mut out: Vec<Vec<usize>> = by
        .into_values()
        .filter(|m| m.iter().any(|&i| lz(i) != lz(m[0])))
        .map(|mut m| {
            m.sort_by(|&a, &b| lz(b).total_cmp(&lz(a)).then(a.cmp(&b)));
            m
        })
        .collect();
    out.sort_by_key(|m| *m.iter().min().expect("a family has members"));
    out
}

/// The files of the taller box's entry `tall` (key), as an [`Output`] for the
/// lower box of `params` whose bed is `bed`, when its bed never came within
/// reach of this lid; `Ok(None)` when it did, or the taller entry records no
/// reach (written before it was recorded) or cannot be read. The lower box's
/// own pre-run checks run first, and fail as its run would.
pub(super) fn copy_if_lid_free(
    store: &Store,
    tall: &str,
    params: &Params,
    bed: &[[f64; 3]],
    label: &str,
) -> Result<Option<Output>, StageError> {
    let Some(meta) = store.meta("dem", tall) else { return Ok(None) };
    let Some(top) = meta.extent.top_at_builds else { return Ok(None) };
    if !reach_spares(top, params) {
        return Ok(None);
    }
    // what the run would check before its first step: parameters (the time
    // step against the impact speed this box height allows), the bed in this box
    let positions: &[[f64; 3]] = if params.n == 0 { &[] } else { bed };
    Simulation::new(params.clone(), positions).map_err(|e| StageError::Dem { stage: "dem", label: label.into(), error: e })?;
    let Ok(entry) = store.load("dem", tall) else { return Ok(None) };
    let Some(files) = static_names(&entry.meta) else { return Ok(None) };
    let files = files.into_iter().zip(entry.files).collect();
    Ok(Some(Output { files, work: meta.work, extent: Extent { top_at_builds: Some(top), same_as: Some(tall.to_string()) } }))
}

/// Whether a taller box's run whose highest sphere centre at any list build
/// was `top` (m above the floor) stands for the box of `params`: its bed
/// never came within reach of this lid. The runner copies, and `pdlab
/// status` foresees a copy, exactly where this holds.
pub(super) fn reach_spares(top: f64, params: &Params) -> bool {
    lid_never_within_reach(params.geom.lz, top, params.radius, params.skin * params.radius)
}

/// The DEM stage's file names of an entry, in its order (None for a name
/// the stage does not write).
fn static_names(meta: &Meta) -> Option<Vec<&'static str>> {
    meta.files
        .iter()
        .map(|(name, _, _)| match name.as_str() {
            "series.parquet" => Some("series.parquet"),
            "summary.json" => Some("summary.json"),
            "snapshot.parquet" => Some("snapshot.parquet"),
            n if n == END_FILE => Some(END_FILE),
            _ => None,
        })
        .collect()
}

/// What this module will do with each missing run of a lid family, by
/// point index: `true` stored from the tallest box's cached run, `false`
/// may be stored once the tallest box (not cached) has run. Points absent
/// run as usual.
pub(super) fn outlook(plan: &Plan, families: &[Vec<usize>], store: &Store, dem_keys: &[Option<Hash>]) -> BTreeMap<usize, bool> {
    let mut out = BTreeMap::new();
    for fam in families {
        let tall = fam[0];
        let top = dem_keys[tall].as_ref().and_then(|k| store.meta("dem", k)).map(|m| m.extent.top_at_builds);
        for &i in &fam[1..] {
            if dem_keys[i].as_ref().is_some_and(|k| store.has("dem", k)) {
                continue;
            }
            let p = &plan.points[i].scene.params;
            match top {
                // cached: the runner copies exactly where this holds
                Some(Some(t)) => {
                    if reach_spares(t, p) {
                        out.insert(i, true);
                    }
                }
                // cached without a recorded reach: never copied
                Some(None) => {}
                None => {
                    out.insert(i, false);
                }
            }
        }
    }
    out
}
