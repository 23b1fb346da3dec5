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
/// error names the field that is wrong and points at its line.
pub(super) fn check_window(ctx: &Ctx, at: &[&str], w: &WindowSpec) -> Result<(), ConfigError> {
    let name = at.join(".");
    let field = |f: &'static str| [at, &[f]].concat();
    if !(w.fraction > 0.0 && w.fraction <= 1.0) {
        return Err(ctx.err(&field("fraction"), &format!("{name}.fraction"), w.fraction, "use a fraction of the run in (0, 1], e.g. 0.1"));
    }
    if w.min_periods == 0 {
        return Err(ctx.err(&field("min_periods"), &format!("{name}.min_periods"), 0, "use at least 1 (2 allows the steadiness check)"));
    }
    if !(w.skip >= 0.0 && w.skip + w.fraction <= 1.0) {
        return Err(ctx.err(
            &field("skip"),
            &format!("{name}.skip"),
            w.skip,
            &format!("use a fraction ≥ 0 with skip + fraction ≤ 1 (fraction is {})", w.fraction),
        ));
    }
    Ok(())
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
