//! Dedicated runs for the published time series
//! (`publish.timeseries_duration`): the paper's Fig. 6 shows a few periods
//! "in the steady state regime", and near resonance a short FRF run (2–4 s
//! at the default fidelity) may end before its response has settled. Each
//! selected point is then run again for the longer duration, started as
//! its FRF run is (its bed, and `time.linear_start` where the point has it)
//! but never continuing a neighbour's run, at its own fidelity and drive;
//! [`super::resolve`] appends these runs to the plan's points (each alone
//! in its chain, in no curve), the runner caches them like any DEM run,
//! [`super::publish`] writes their tails to
//! `timeseries.parquet` with their own steadiness, and no FRF table or fit
//! reads them.

use super::plan::{set_run_length, Ctx, Point};
use super::config::ConfigError;
use crate::analysis::WindowSpec;

/// Appends to `points` a run of `duration` s, started as the FRF run is,
/// for each published point of `timeseries` (indices into `points`) whose
/// FRF run is shorter, continues another's or stops itself once steady
/// (its length is known only once it has run), pushes each as its own chain
/// and makes `timeseries` point at the new runs. An FRF run not continued
/// from a neighbour, of a fixed length and at least `duration` long serves
/// as it is (the preset `as-written` of the paper: 13.12 s).
pub(super) fn add_series_runs(
    ctx: &Ctx,
    points: &mut Vec<Point>,
    chains: &mut Vec<Vec<usize>>,
    timeseries: &mut [usize],
    record: &WindowSpec,
    duration: f64,
) -> Result<(), ConfigError> {
    const KEY: &str = "publish.timeseries_duration";
    if !(duration.is_finite() && duration > 0.0) {
        return Err(ctx.err(&["publish", "timeseries_duration"], KEY, duration, "use a run length in seconds > 0, e.g. 8.0, or remove the key"));
    }
    for slot in timeseries.iter_mut() {
        let i = *slot;
        let run = &points[i].scene.run;
        if run.duration >= duration && points[i].after.is_none() && run.steady_stop.is_none() {
            continue; // the FRF run is this long already, from its own start
        }
        let mut q = points[i].clone();
        q.label = format!("{} [time series, {duration} s]", points[i].label);
        q.series_of = Some(i);
        // from its bed (or its linear orbit), for the whole duration: no chain, no end state kept
        q.after = None;
        q.scene.run.keep_end = false;
        q.scene.run.steady_stop = None;
        let (f, window, label) = (q.f, q.window, q.label.clone());
        set_run_length(ctx, &mut q.scene, f, record, &window, duration, &label)?;
        *slot = points.len();
        chains.push(vec![points.len()]);
        points.push(q);
    }
    Ok(())
}
