//! Cache upkeep: `pdlab verify` re-hashes every entry and removes the
//! corrupted ones (the next run recomputes them); `pdlab gc EXP…` removes
//! the entries no listed experiment uses, and stray temporaries.

use std::collections::BTreeSet;
use std::path::PathBuf;

use super::cache::{CacheError, Lookup, Store};
use super::keys::plan_keys;
use super::plan::Plan;
use super::stages::Versions;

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

/// Every (stage, key) the plans use, as far as the cache lets it be known.
pub fn live(plans: &[Plan], store: &Store, versions: &Versions) -> BTreeSet<(String, String)> {
    let mut live = BTreeSet::new();
    for plan in plans {
        let k = plan_keys(plan, store, versions);
        live.extend(k.deposit.iter().map(|k| ("deposit".to_string(), k.clone())));
        live.extend(k.dem.iter().flatten().map(|k| ("dem".to_string(), k.clone())));
        live.extend(k.steady.iter().flatten().map(|k| ("steady".to_string(), k.clone())));
        live.extend(k.fits.iter().filter_map(|f| f.key.clone()).map(|k| ("fit".to_string(), k)));
    }
    live
}

/// Removes what no plan uses; returns the removed files and their bytes.
pub fn gc(plans: &[Plan], store: &Store, versions: &Versions) -> (Vec<PathBuf>, u64) {
    let files = store.unreferenced(&live(plans, store, versions));
    let mut bytes = 0;
    for f in &files {
        bytes += std::fs::metadata(f).map(|m| m.len()).unwrap_or(0);
        let _ = std::fs::remove_file(f);
    }
    (files, bytes)
}
