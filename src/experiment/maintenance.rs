//! Cache upkeep: `pdlab verify` re-hashes every entry and removes the
//! corrupted ones (the next run recomputes them); `pdlab gc EXP…` removes
//! the entries no listed experiment uses, and stray temporaries.

use std::collections::BTreeSet;
use std::path::PathBuf;

use super::cache::{CacheError, Lookup, Store};
use super::keys::plan_keys;
use super::plan::Plan;
use super::stages::{DemInput, Versions};

#[derive(Debug, Default, Clone, PartialEq)]
pub struct Verified {
    pub ok: usize,
    /// "stage/key: why", removed.
    pub corrupt: Vec<String>,
}

/// Re-hashes every entry; removes and reports the corrupted ones.
pub fn verify(store: &Store) -> Result<Verified, CacheError> {
    let mut v = Verified::default();
    for (stage, key) in store.entries()? {
        match store.load(&stage, &key) {
            Ok(_) => v.ok += 1,
            Err(Lookup::Corrupt(why)) => {
                store.remove(&stage, &key);
                v.corrupt.push(format!("{stage}/{key}: {why}"));
            }
            Err(Lookup::Missing) => {}
        }
    }
    Ok(v)
}

/// What the plans use, as far as the cache lets it be known. A key hashes
/// its inputs' content, so where an input entry is missing or corrupt the
/// keys after it are unknown until it is recomputed (which, runs being
/// deterministic, gives the same entry and the same keys).
#[derive(Debug, Default)]
pub struct Live {
    /// The (stage, key) of every entry the plans use.
    pub keys: BTreeSet<(String, String)>,
    /// The stages with keys that cannot be known yet and no way to tell their
    /// entries apart: gc leaves them whole.
    pub unknown: BTreeSet<&'static str>,
    /// The inputs (`DemInput`, as the entries' metadata records them) of the
    /// DEM runs whose bed is missing: a DEM entry with these inputs may be
    /// one a rerun reuses, so gc keeps it.
    pub pending_dem: Vec<serde_json::Value>,
}

/// What `plans` use of `store`, and what they may use once their missing
/// inputs are recomputed ([`Live`]).
pub fn live(plans: &[Plan], store: &Store, versions: &Versions) -> Live {
    let mut l = Live::default();
    for plan in plans {
        let k = plan_keys(plan, store, versions);
        l.keys.extend(k.deposit.iter().map(|k| ("deposit".to_string(), k.clone())));
        l.keys.extend(k.dem.iter().flatten().map(|k| ("dem".to_string(), k.clone())));
        l.keys.extend(k.steady.iter().flatten().map(|k| ("steady".to_string(), k.clone())));
        l.keys.extend(k.fits.iter().filter_map(|f| f.key.clone()).map(|k| ("fit".to_string(), k)));
        for (i, p) in plan.points.iter().enumerate() {
            if k.dem[i].is_none() && p.rigid.is_none() {
                match p.after {
                    // from rest: its inputs are known, only its bed is not
                    None => l.pending_dem.push(serde_json::to_value(DemInput::of(&p.scene)).expect("inputs serialise")),
                    // from a neighbour's end state that is not there yet
                    Some(_) => {
                        l.unknown.insert("dem");
                    }
                }
            }
        }
        // steady points and fits are small: where any key is unknown, keep the stage
        if k.steady.iter().zip(&plan.points).any(|(s, p)| s.is_none() && p.rigid.is_none()) {
            l.unknown.insert("steady");
        }
        if k.fits.iter().any(|f| f.key.is_none()) {
            l.unknown.insert("fit");
        }
    }
    l
}

/// What [`gc`] did.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Collected {
    /// The files removed.
    pub removed: Vec<PathBuf>,
    /// Their size, bytes.
    pub bytes: u64,
    /// The stages gc left whole because some of the plans' keys there are
    /// unknown (an input entry is missing).
    pub kept_unknown: Vec<&'static str>,
    /// DEM entries kept because their inputs are those of a run whose bed is
    /// missing (a rerun may reuse them).
    pub kept_pending: usize,
}

/// Removes what no plan uses, and stray temporaries; keeps what the plans
/// may use once a missing input is recomputed ([`Live`]): run the
/// experiments first, then gc removes the rest.
pub fn gc(plans: &[Plan], store: &Store, versions: &Versions) -> Collected {
    let l = live(plans, store, versions);
    let mut kept_pending = std::collections::BTreeSet::new();
    let files: Vec<PathBuf> = store
        .unreferenced(&l.keys)
        .into_iter()
        .filter(|f| {
            let name = f.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            if name.starts_with('.') {
                return true; // a stray temporary
            }
            let stage = f.parent().and_then(|d| d.file_name()).map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            if l.unknown.contains(stage.as_str()) {
                return false;
            }
            if stage == "dem" && !l.pending_dem.is_empty() {
                let key = name.split('.').next().unwrap_or("");
                if store.meta("dem", key).is_some_and(|m| l.pending_dem.contains(&m.inputs)) {
                    kept_pending.insert(key.to_string());
                    return false;
                }
            }
            true
        })
        .collect();
    let mut bytes = 0;
    for f in &files {
        bytes += std::fs::metadata(f).map(|m| m.len()).unwrap_or(0);
        let _ = std::fs::remove_file(f);
    }
    Collected { removed: files, bytes, kept_unknown: l.unknown.into_iter().collect(), kept_pending: kept_pending.len() }
}
