//! The figures of an experiment, checked when its plan is read: each named
//! figure must be known and find its data in the experiment (the curves of
//! `figure_curves`, a published time series or snapshot, two box heights,
//! a comparison), so a figure that cannot be drawn stops `pdlab run`,
//! `pdlab status` and `--dry-run` before any stage runs, with a message that
//! names the key and what to add. The figures module draws them later from
//! the published tables ([`super::figures_stage`]).

use super::config::{ConfigError, RawExperiment};
use super::plan::{Curve, FIGURES};
use super::resolve::Ctx;
use crate::figures::data::FrfCurves;

/// The figures that draw the curves of `figure_curves`.
const FRF_FIGURES: [&str; 3] = ["fig2", "fig3", "added-mass"];

/// Lz matches a curve's within this fraction (as the figures match).
const LZ_MATCH: f64 = 5e-3;

/// At most this many curves in one FRF figure.
const MAX_CURVES: usize = 8;

/// What the figures check needs of the resolved experiment.
pub(super) struct Available<'a> {
    pub curves: &'a [Curve],
    pub timeseries: usize,
    pub snapshot: bool,
    pub compare: bool,
}

/// The figure list and the FRF curves of `raw`, checked against `have`.
pub(super) fn figures(ctx: &Ctx, raw: &RawExperiment, have: &Available) -> Result<(Vec<String>, FrfCurves), ConfigError> {
    let figures = raw.figures.clone().unwrap_or_default();
    for (i, f) in figures.iter().enumerate() {
        if !FIGURES.contains(&f.as_str()) {
            let hint = crate::suggest::nearest(f, FIGURES.iter().copied()).map(|s| format!("did you mean `{s}`? ")).unwrap_or_default();
            return Err(ctx.err(&["figures"], "figures", f, &format!("{hint}known figures: {}", FIGURES.join(", "))));
        }
        if figures[..i].contains(f) {
            return Err(ctx.err(&["figures"], "figures", f, "the figure appears twice; list it once"));
        }
    }
    let curves = frf_curves(ctx, raw)?;
    let wants = |name: &str| figures.iter().any(|f| f == name);
    let need = |name: &str, ok: bool, fix: &str| if wants(name) && !ok { Err(ctx.err(&["figures"], "figures", name, fix)) } else { Ok(()) };
    need("fig1b", have.snapshot, "Fig. 1b draws the final particles of one run; select it with publish.snapshot: {c, lz, f}, or drop fig1b")?;
    need("fig6", have.timeseries > 0, "Fig. 6 draws published time series; list runs under publish.timeseries: [{c, lz, f}, ...], or drop fig6")?;
    need("speed-error", have.compare, "the speed-against-error figure draws a comparison; add a compare section, or drop speed-error")?;
    // the first group's curves: those the figures of single curves draw
    let first: Vec<&Curve> = have.curves.iter().filter(|c| c.model.is_some() && have.curves.first().is_some_and(|f0| f0.group == c.group)).collect();
    let heights = distinct(first.iter().map(|c| c.lz));
    for name in ["fig4", "fig5"] {
        need(name, heights.len() >= 2, &format!("{name} draws fits against the box height; sweep box.lz over two or more values of a coupled drive, or drop {name}"))?;
    }
    if FRF_FIGURES.iter().any(|f| wants(f)) {
        let at: Vec<f64> = first.iter().filter(|c| c.c == curves.c).map(|c| c.lz).collect();
        let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(", ");
        if at.is_empty() {
            let dashpots = distinct(first.iter().map(|c| c.c));
            let key = if raw.figure_curves.as_ref().is_some_and(|f| f.c.is_some()) { &["figure_curves", "c"][..] } else { &["figures"][..] };
            return Err(ctx.err(
                key,
                "figure_curves.c",
                curves.c,
                &format!("Figs. 2, 3 and the added mass draw FRF curves at this dashpot, and the sweep has none; set figure_curves.c to one of {}", list(&dashpots)),
            ));
        }
        for &lz in &curves.lz {
            if !at.iter().any(|&l| (l - lz).abs() <= LZ_MATCH * lz) {
                let sorted = distinct(at.iter().copied());
                let key = if raw.figure_curves.as_ref().is_some_and(|f| f.lz.is_some()) { &["figure_curves", "lz"][..] } else { &["figures"][..] };
                let default = if key == ["figures"] { " (the paper's heights, the default)" } else { "" };
                return Err(ctx.err(
                    key,
                    "figure_curves.lz",
                    lz,
                    &format!(
                        "Figs. 2, 3 and the added mass draw the FRF at this box height{default}, and the sweep has no curve there at C = {}; add it to box.lz, or set figure_curves.lz to heights of the sweep ({})",
                        curves.c,
                        list(&sorted)
                    ),
                ));
            }
        }
    }
    Ok((figures, curves))
}

/// The distinct values, ascending.
fn distinct(v: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = v.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// `figure_curves`, validated, with the paper's defaults.
fn frf_curves(ctx: &Ctx, raw: &RawExperiment) -> Result<FrfCurves, ConfigError> {
    let d = FrfCurves::default();
    let Some(r) = &raw.figure_curves else {
        return Ok(d);
    };
    let c = r.c.unwrap_or(d.c);
    if !(c.is_finite() && c >= 0.0) {
        return Err(ctx.err(&["figure_curves", "c"], "figure_curves.c", c, "a dashpot of the sweep, N s/m (≥ 0), e.g. 7.6"));
    }
    let lz = r.lz.clone().unwrap_or(d.lz);
    if lz.is_empty() || lz.len() > MAX_CURVES {
        return Err(ctx.err(&["figure_curves", "lz"], "figure_curves.lz", format!("{} heights", lz.len()), &format!("list 1 to {MAX_CURVES} box heights of the sweep, m")));
    }
    for (i, &l) in lz.iter().enumerate() {
        if !(l.is_finite() && l > 0.0) || lz[..i].iter().any(|&o| (o - l).abs() <= LZ_MATCH * l) {
            return Err(ctx.err(&["figure_curves", "lz"], "figure_curves.lz", l, "each a distinct box height of the sweep, m (> 0)"));
        }
    }
    Ok(FrfCurves { c, lz })
}
