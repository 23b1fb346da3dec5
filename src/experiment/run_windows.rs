//! The windows of a point's run, checked and laid: `record` (the tail every
//! run stores, part of its DEM key) and `analysis.window` (the steady-state
//! window the analysis reads, inside the record). Called by
//! [`super::resolve`]; the run spec goes on into the point's scene.

use super::config::ConfigError;
use super::resolve::Ctx;
use crate::analysis::WindowSpec;
use crate::dem::record::RunSpec;
use crate::dem::scene::Scene;

/// Each field of a window (`analysis.window` or `record`) on its own, so an
/// error names the field that is wrong and points at its line; the rule is
/// [`WindowSpec::invalid_field`], the analysis's own.
pub(super) fn check_window(ctx: &Ctx, at: &[&str], w: &WindowSpec) -> Result<(), ConfigError> {
    match w.invalid_field() {
        Some((field, value, fix)) => Err(ctx.err(&[at, &[field]].concat(), &format!("{}.{field}", at.join(".")), value, &fix)),
        None => Ok(()),
    }
}

/// Sets `scene.run` to a run of `duration` s that records the tail `record`,
/// which must hold the analysis window `analysis`.
pub(super) fn set_run_length(ctx: &Ctx, scene: &mut Scene, f: f64, record: &WindowSpec, analysis: &WindowSpec, duration: f64, label: &str) -> Result<(), ConfigError> {
    let w = crate::analysis::steady::window(duration, f, record)
        .map_err(|e| ctx.err(&["scene", "time"], "time.duration", duration, &format!("at {label}: {e}")))?;
    let a = crate::analysis::steady::window(duration, f, analysis)
        .map_err(|e| ctx.err(&["analysis", "window"], "analysis.window", duration, &format!("at {label}: {e}")))?;
    if a.t0 < w.t0 - 1e-9 {
        return Err(ctx.err(
            &["record"],
            "record.fraction",
            record.fraction,
            &format!(
                "at {label} the analysis window ({:.4}–{:.4} s, {} periods) starts before the recorded tail ({:.4} s); raise record.fraction or lower analysis.window.min_periods/skip",
                a.t0, a.t1, a.n_periods, w.t0
            ),
        ));
    }
    // two samples early, so the first sample of the window is recorded whatever the phase of the sampling
    let t0 = (w.t0 - 2.0 / scene.run.sample_rate).max(0.0);
    scene.run = RunSpec { duration, window: (t0, duration), snapshot: false, ..scene.run };
    Ok(())
}

/// A run that stops itself by the `transient` rule judges the window the
/// analysis reads: the rule's `window` is `analysis.window.fraction`, set
/// here where the scene leaves it unset, and refused where it differs or the
/// analysis skips the run's end (the rule judges the last periods).
pub(super) fn judge_the_analysis_window(ctx: &Ctx, scene: &mut Scene, analysis: &WindowSpec) -> Result<(), ConfigError> {
    use crate::dem::record::StopRule;
    let Some(stop) = scene.run.steady_stop.as_mut() else { return Ok(()) };
    let StopRule::Transient { window, .. } = &mut stop.rule else { return Ok(()) };
    let at = ["scene", "time", "steady_stop", "window"];
    if analysis.skip > 0.0 {
        return Err(ctx.err(&["analysis", "window", "skip"], "analysis.window.skip", analysis.skip, "the transient stop judges the run's last periods; remove the skip or the stop"));
    }
    match *window {
        Some(w) if w != analysis.fraction => Err(ctx.err(
            &at,
            "time.steady_stop.window",
            w,
            &format!("the stop must judge the analysis window, analysis.window.fraction = {}; remove time.steady_stop.window", analysis.fraction),
        )),
        _ => {
            *window = Some(analysis.fraction);
            Ok(())
        }
    }
}
