//! Chains of runs (`shortcuts.neighbour_start`, issue 6): the DEM points of
//! an FRF curve in frequency order, each after the first continuing from the
//! end state of the one before it (`dem::handoff`). [`super::plan`] resolves
//! them into [`super::plan::Plan::chains`] and each point's `after`;
//! [`super::runner`] runs a chain's points in order and chains in parallel;
//! [`super::keys`] puts the previous run's end-state hash in a continued
//! run's key.

use super::config::ConfigError;
use super::plan::{set_run_length, Ctx, Curve, Point};
use crate::analysis::WindowSpec;

/// The frequency order of a chain of runs (`shortcuts.neighbour_start.order`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ChainOrder {
    #[default]
    Ascending,
    Descending,
}

/// A resolved `shortcuts.neighbour_start` of one curve, with the record
/// window its continued runs need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeighbourStart {
    /// Length of a continued run, s.
    pub duration: f64,
    pub order: ChainOrder,
    pub record: WindowSpec,
}

/// The chains of runs: per curve with `neighbour_start`, its DEM points in
/// frequency order, each after the first continuing from the one before it
/// for the continued duration; every other point alone.
pub(super) fn chain_points(ctx: &Ctx, points: &mut [Point], curves: &[Curve]) -> Result<Vec<Vec<usize>>, ConfigError> {
    let mut chained = vec![false; points.len()];
    let mut chains = Vec::new();
    for c in curves {
        let Some(nb) = c.neighbour else { continue };
        let mut dem: Vec<usize> = c.points.iter().copied().filter(|&i| points[i].rigid.is_none()).collect();
        if nb.order == ChainOrder::Descending {
            dem.reverse();
        }
        for (k, &i) in dem.iter().enumerate() {
            points[i].scene.run.keep_end = true;
            chained[i] = true;
            if k > 0 {
                let (f, label) = (points[i].f, points[i].label.clone());
                let window = points[i].window;
                set_run_length(ctx, &mut points[i].scene, f, &nb.record, &window, nb.duration, &label)?;
                points[i].scene.run.keep_end = true;
                points[i].after = Some(dem[k - 1]);
            }
        }
        chains.push(dem);
    }
    chains.extend((0..points.len()).filter(|&i| !chained[i]).map(|i| vec![i]));
    // the most expensive first would be better balanced, but cost is unknown here:
    // chains go in index order
    chains.sort_by_key(|c| c[0]);
    Ok(chains)
}

