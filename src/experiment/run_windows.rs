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
