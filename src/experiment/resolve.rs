//! The experiment file, stage two, the work itself: a [`RawExperiment`]
//! resolved into the validated [`Plan`] of [`super::plan`]. It applies the
//! chosen fidelity preset (`fidelity.rs`), expands the sweep into points (each a resolved
//! [`Scene`](crate::dem::scene::Scene) with its run length and windows), groups them into FRF curves,
//! marks the rigid points, lays the neighbour-start chains and resolves the
//! published selections (`selection.rs`); every error names the key, its line and column, the
//! value and the fix.

use std::path::Path;

use super::chain::chain_points;
use super::fidelity::apply_fidelity;
use super::selection::select;
use super::config::{locate, ConfigError, RawExperiment};
use super::plan::*;
use super::point_scene::scene_of;
use super::run_windows::{check_window, judge_the_analysis_window, set_run_length};
use super::sweep::axis_values;
use crate::analysis::rigid::{rigid_point, RigidSystem};
use crate::analysis::{FrfModel, Numerator, SteadyOptions, WindowSpec};
use crate::dem::Drive;

/// Where an error points: the file's name and text.
pub(crate) struct Ctx<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Ctx<'_> {
    pub(crate) fn err(&self, path: &[&str], key: &str, value: impl std::fmt::Display, fix: &str) -> ConfigError {
        ConfigError::Invalid {
            file: self.file.into(),
            location: locate(self.text, path),
            key: key.into(),
            value: value.to_string(),
            fix: fix.into(),
        }
    }
}

/// The box of a coupled scene with its bed as a rigid added mass (None for
/// the other drives): what `shortcuts.rigid_below_g` and the status's cost
/// prior judge the bed's rest by.
pub(super) fn rigid_system(p: &crate::dem::Params) -> Option<RigidSystem> {
    let Drive::Coupled { u, .. } = p.drive else { return None };
    Some(RigidSystem { m: p.sdof.m, m_p: p.total_particle_mass(), k: p.sdof.k, c: p.sdof.c, u })
}

fn drive_f(d: &Drive) -> Option<f64> {
    match *d {
        Drive::Coupled { f, .. } | Drive::Shaker { f, .. } => Some(f),
        Drive::Fixed => None,
    }
}

pub(super) fn cmp_coords(a: &Coords, b: &Coords) -> std::cmp::Ordering {
    for ((_, x), (_, y)) in a.iter().zip(b) {
        let o = x.cmp(y);
        if o.is_ne() {
            return o;
        }
    }
    std::cmp::Ordering::Equal
}

/// Resolves a parsed experiment at its default fidelity. `file` names it in
/// messages, `text` is its source (kept for the archive and used to locate keys).
pub fn resolve(raw: RawExperiment, file: &str, text: &str) -> Result<Plan, ConfigError> {
    resolve_at(raw, file, text, None)
}

/// Resolves a parsed experiment at the fidelity preset `fidelity` (None: its default).
pub fn resolve_at(mut raw: RawExperiment, file: &str, text: &str, fidelity: Option<&str>) -> Result<Plan, ConfigError> {
    let ctx = Ctx { file, text };
    let fidelity = apply_fidelity(&ctx, &mut raw, fidelity)?;
    let base_name = raw.name.clone().unwrap_or_else(|| Path::new(file).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "experiment".into()));
    let is_default = Some(&fidelity) == raw.fidelity.default.as_ref() || (raw.fidelity.default.is_none() && fidelity == "as-written");
    let name = if is_default { base_name } else { format!("{base_name}-{fidelity}") };
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        return Err(ctx.err(&["name"], "name", &name, "use letters, digits, - and _ only (it names results/<name>/)"));
    }
    let a = &raw.analysis;
    let ds = SteadyOptions::default();
    let steady_base = SteadyOptions {
        window: WindowSpec::default(),
        amplitude: a.amplitude.unwrap_or(ds.amplitude),
        steady_tol: a.steady_tol.unwrap_or(ds.steady_tol),
        min_samples_per_period: a.min_samples_per_period.unwrap_or(ds.min_samples_per_period),
    };
    if !(steady_base.steady_tol > 0.0) {
        return Err(ctx.err(&["analysis", "steady_tol"], "analysis.steady_tol", steady_base.steady_tol, "use a fraction > 0, e.g. 0.02"));
    }
    // a comparison is the union of its settings, each an overlay on the experiment
    let (variants, compare) = match raw.compare.clone() {
        None => (vec![(None, raw.clone())], None),
        Some(c) => {
            let known: Vec<&str> = c.settings.keys().map(String::as_str).collect();
            let againsts: Vec<(String, &String)> = c.settings.iter().filter_map(|(n, s)| s.against.as_ref().map(|a| (format!("compare.settings.{n}.against"), a))).collect();
            for (key, name) in std::iter::once(("compare.reference".to_string(), &c.reference))
                .chain(c.scatter.iter().map(|s| ("compare.scatter".to_string(), s)))
                .chain(againsts.iter().cloned())
            {
                let key = key.as_str();
                if !c.settings.contains_key(name) {
                    let hint = crate::suggest::nearest(name, known.iter().copied()).map(|s| format!("did you mean `{s}`? ")).unwrap_or_default();
                    return Err(ctx.err(&["compare"], key, name, &format!("{hint}settings: {}", known.join(", "))));
                }
            }
            let variants = c
                .settings
                .iter()
                .map(|(n, s)| {
                    let mut r = raw.clone();
                    overlay(&mut r, s.clone());
                    (Some(n.clone()), r)
                })
                .collect::<Vec<_>>();
            let settings = c.settings.iter().map(|(n, s)| (n.clone(), s.description.clone().unwrap_or_default())).collect();
            let against = c.settings.iter().filter_map(|(n, s)| s.against.clone().map(|a| (n.clone(), a))).collect();
            let own_grid = c.settings.iter().filter(|(_, s)| s.own_grid == Some(true)).map(|(n, _)| n.clone()).collect();
            (variants, Some(Compare { reference: c.reference, scatter: c.scatter, settings, against, own_grid }))
        }
    };
    // each variant split into its regimes
    let mut parts = Vec::new();
    let mut split_from = Vec::new();
    for (setting, r) in variants {
        // where this variant's regimes are written: the key prefix and its YAML path
        let (prefix, at): (String, Vec<String>) = match &setting {
            Some(n) => (format!("compare.settings.{n}."), vec!["compare".into(), "settings".into(), n.clone()]),
            None if fidelity != "as-written" => (format!("fidelity.presets.{fidelity}."), vec!["fidelity".into(), "presets".into(), fidelity.clone()]),
            None => (String::new(), Vec::new()),
        };
        split_from.push(super::regimes::SplitFrom::of(&ctx, setting.clone(), &prefix, at, &r)?);
        for (regime, e) in super::regimes::expand(&ctx, r, &prefix)? {
            parts.push((setting.clone(), regime, e));
        }
    }
    let has_regimes = parts.iter().any(|p| p.1.is_some());
    let mut points = Vec::new();
    let mut curves: Vec<Curve> = Vec::new();
    let mut first: Option<(WindowSpec, WindowSpec)> = None;
    let mut all_axes = Vec::new();
    for (setting, regime, r) in &parts {
        let (axes, record, window) = points_of(&ctx, r, setting.as_deref(), regime.as_deref(), &mut points, &mut curves)?;
        all_axes.push((regime.clone(), axes));
        first.get_or_insert((record, window));
    }
    let (record, window) = first.expect("at least one variant");
    let axes = if has_regimes { super::regimes::union_axes(&ctx, all_axes)? } else { all_axes.swap_remove(0).1 };
    let steady = SteadyOptions { window, ..steady_base };
    if has_regimes {
        super::regimes::check_disjoint(&ctx, &points)?;
        super::regimes::reorder(&mut points, &mut curves);
    }
    for c in &mut curves {
        c.points.sort_by(|&a, &b| points[a].f.total_cmp(&points[b].f));
        c.regime = super::regimes::of_curve(&points, &c.points);
    }
    if has_regimes {
        super::regimes::check_split_curves(&ctx, &split_from, &points, &curves)?;
    }
    let mut chains = chain_points(&ctx, &mut points, &curves)?;
    let mut timeseries =
        raw.publish.timeseries.iter().enumerate().map(|(i, s)| select(&ctx, &points, &curves, s, &format!("publish.timeseries[{i}]"))).collect::<Result<Vec<_>, _>>()?;
    if let Some((i, j)) = (0..timeseries.len()).flat_map(|j| (0..j).map(move |i| (i, j))).find(|&(i, j)| timeseries[i] == timeseries[j]) {
        let s = &raw.publish.timeseries[j];
        let fix = format!("it selects the run publish.timeseries[{i}] selects; list each run once (where the sweep makes groups, name each run's with group: {{...}})");
        return Err(ctx.err(&["publish", "timeseries"], &format!("publish.timeseries[{j}]"), s.describe(), &fix));
    }
    let snapshot = raw.publish.snapshot.as_ref().map(|s| select(&ctx, &points, &curves, s, "publish.snapshot")).transpose()?;
    let group_columns = GroupColumns { timeseries: raw.publish.timeseries.iter().any(|s| s.group.is_some()), snapshot: raw.publish.snapshot.as_ref().is_some_and(|s| s.group.is_some()) };
    if let Some(i) = snapshot {
        points[i].scene.run.snapshot = true;
    }
    if let Some(d) = raw.publish.timeseries_duration {
        if compare.is_some() {
            return Err(ctx.err(&["publish", "timeseries_duration"], "publish.timeseries_duration", d, "a speed-against-error study compares its own runs only; remove the key"));
        }
        super::series::add_series_runs(&ctx, &mut points, &mut chains, &mut timeseries, &record, d)?;
    }
    let have = super::figure_plan::Available { curves: &curves, timeseries: timeseries.len(), snapshot: snapshot.is_some(), compare: compare.is_some() };
    let (figures, figure_curves) = super::figure_plan::figures(&ctx, &raw, &have)?;
    Ok(Plan {
        name,
        file: file.into(),
        source: text.into(),
        description: raw.description.unwrap_or_default(),
        axes,
        points,
        curves,
        record,
        steady,
        numerator: a.numerator.unwrap_or(Numerator::Effective),
        max_iters: a.max_iters.unwrap_or(200),
        weights: a.weights.unwrap_or_default(),
        timeseries,
        snapshot,
        group_columns,
        figures,
        figure_curves,
        fidelity,
        compare,
        chains,
    })
}

/// The points and curves of one experiment (one comparison setting, tagged
/// `setting`; one regime, tagged `regime`), appended to `points` and
/// `curves`; returns its axes and its record and analysis windows.
fn points_of(
    ctx: &Ctx,
    raw: &RawExperiment,
    setting: Option<&str>,
    regime: Option<&str>,
    points: &mut Vec<Point>,
    curves: &mut Vec<Curve>,
) -> Result<(Vec<Axis>, WindowSpec, WindowSpec), ConfigError> {
    // axes in path order: the file's key order plays no part
    let mut axes = Vec::new();
    for (path, v) in &raw.sweep {
        axes.push(Axis { path: path.clone(), values: axis_values(ctx, path, v)? });
    }
    if axes.is_empty() {
        return Err(ctx.err(
            &["sweep"],
            "sweep",
            "{}",
            "an experiment without sweep axes runs one point and fits nothing; give at least `drive.f` (e.g. `sweep: {drive.f: {from: 0.5, to: 30, step: 0.5}}`), or run one scene with `pdlab sim`",
        ));
    }
    // the product, each point resolved
    let mut coords_list: Vec<Coords> = vec![Vec::new()];
    for a in &axes {
        coords_list = coords_list
            .into_iter()
            .flat_map(|c| a.values.iter().map(move |v| {
                let mut c = c.clone();
                c.push((a.path.clone(), v.clone()));
                c
            }))
            .collect();
    }
    if let Some(s) = setting {
        for c in &mut coords_list {
            let at = c.iter().position(|(p, _)| p.as_str() > SETTING).unwrap_or(c.len());
            c.insert(at, (SETTING.to_string(), AxisValue::Text(s.to_string())));
        }
    }
    coords_list.sort_by(cmp_coords);
    let an = &raw.analysis;
    let dw = WindowSpec::default();
    let window = WindowSpec {
        fraction: an.window.fraction.unwrap_or(dw.fraction),
        min_periods: an.window.min_periods.unwrap_or(dw.min_periods),
        skip: an.window.skip.unwrap_or(0.0),
    };
    check_window(ctx, &["analysis", "window"], &window)?;
    // the recorded tail is part of every DEM key: by default the last half
    // of the run (two periods at least), or more where the analysis window
    // needs more, so an analysis change reruns DEM only when the runs do
    // not hold the data it asks for. A window with a skip (a window-to-window
    // study of one long run) gets the whole run: the tail is trimmed to whole
    // periods back from the run's end and the window back from the skip, so
    // a tail of fraction + skip can start up to a period after the window
    // (until 2026-12-24 that default was refused at such points)
    let default_fraction = if window.skip > 0.0 { 1.0 } else { window.fraction.max(DEFAULT_RECORD.0) };
    let record = WindowSpec::last(
        raw.record.fraction.unwrap_or(default_fraction),
        raw.record.min_periods.unwrap_or(window.min_periods.max(DEFAULT_RECORD.1)),
    );
    check_window(ctx, &["record"], &record)?;
    if record.fraction < window.fraction + window.skip || record.min_periods < window.min_periods {
        return Err(ctx.err(
            &["record"],
            "record",
            format!("{{fraction: {}, min_periods: {}}}", record.fraction, record.min_periods),
            &format!(
                "the runs must record at least the analysis window ({{fraction: {}, min_periods: {}, skip: {}}}); raise record.fraction/min_periods",
                window.fraction, window.min_periods, window.skip
            ),
        ));
    }
    let below = raw.shortcuts.rigid_below_g;
    if let Some(b) = below {
        if !(b.is_finite() && b > 0.0 && b <= 1.0) {
            return Err(ctx.err(&["shortcuts", "rigid_below_g"], "shortcuts.rigid_below_g", b, "use a fraction of g in (0, 1], e.g. 0.8, or remove it"));
        }
    }
    let neighbour = match raw.shortcuts.neighbour_start {
        None => None,
        Some(nb) => {
            let key = "shortcuts.neighbour_start.duration";
            if !(nb.duration.is_finite() && nb.duration > 0.0) {
                return Err(ctx.err(&["shortcuts", "neighbour_start", "duration"], key, nb.duration, "the length of a continued run must be > 0 s, e.g. 1.0"));
            }
            Some(NeighbourStart { duration: nb.duration, order: nb.order.unwrap_or_default(), record })
        }
    };
    let mut worst_step: Option<(f64, String, crate::dem::DemError, f64)> = None;
    let mut steps_too_large = 0;
    for coords in coords_list {
        let mut scene = scene_of(ctx, &raw.scene, &coords)?;
        if neighbour.is_some() && scene.run.steady_stop.is_some() {
            return Err(ctx.err(
                &["shortcuts", "neighbour_start"],
                "shortcuts.neighbour_start",
                "(set)",
                "a continued run has a fixed length; remove time.steady_stop or the neighbour start",
            ));
        }
        judge_the_analysis_window(ctx, &mut scene, &window)?;
        let label = coords_label(&coords);
        let Some(f) = drive_f(&scene.params.drive) else {
            return Err(ctx.err(&["scene", "drive"], "drive.mode", "fixed", "an experiment analyses driven runs; use coupled, empty or shaker"));
        };
        let rigid = below.and_then(|b| {
            let p = &scene.params;
            let s = rigid_system(p)?;
            (p.n > 0 && s.u > 0.0 && s.peak_acceleration(f) < b * p.gravity).then(|| rigid_point(&s, f))
        });
        // a rigid point has no run, so no window to fit in it
        if rigid.is_none() {
            let d = scene.run.duration;
            set_run_length(ctx, &mut scene, f, &record, &window, d, &label)?;
            // the engine's own check before a run, here so that `status` and
            // `run --dry-run` refuse a step too large for the contacts
            // before any deposition or run is spent
            if let Err(e) = crate::dem::checks::check_time_step(&scene.params, 0.0) {
                use crate::dem::DemError::{FrictionStepTooLarge, TimeStepTooLarge};
                let (TimeStepTooLarge { suggested, .. } | FrictionStepTooLarge { suggested, .. }) = e else {
                    return Err(ctx.err(&["scene", "time", "dt"], "time.dt", format!("{:e} s", scene.params.dt), &format!("at {label}: {e}")));
                };
                // the point that needs the smallest step, so that its
                // suggestion serves every point
                steps_too_large += 1;
                if worst_step.as_ref().is_none_or(|(s, ..)| suggested < *s) {
                    worst_step = Some((suggested, label.clone(), e, scene.params.dt));
                }
            }
        }
        let curve_coords: Coords = coords.iter().filter(|(p, _)| p != "drive.f").cloned().collect();
        let ci = match curves.iter().position(|c| c.coords == curve_coords) {
            Some(i) => i,
            None => {
                let p = &scene.params;
                let model = match p.drive {
                    Drive::Coupled { u, .. } if u > 0.0 => Some(FrfModel { k: p.sdof.k, u, c_primary: p.sdof.c, numerator: Numerator::Effective }),
                    _ => None,
                };
                curves.push(Curve {
                    label: coords_label(&curve_coords),
                    group: coords_label(curve_coords.iter().filter(|(p, _)| !WITHIN_GROUP.contains(&p.as_str()))),
                    coords: curve_coords,
                    points: Vec::new(),
                    c: p.sdof.c,
                    lz: p.geom.lz,
                    seed: scene.deposition.seed,
                    model,
                    neighbour: neighbour.filter(|_| p.n > 0),
                    regime: None,
                });
                curves.len() - 1
            }
        };
        curves[ci].points.push(points.len());
        points.push(Point { label, coords, scene, curve: ci, f, setting: setting.map(str::to_string), regime: regime.map(str::to_string), window, rigid, after: None, series_of: None });
    }
    if let Some((_, label, e, dt)) = worst_step {
        let of = if steps_too_large > 1 { format!(" (the most demanding of {steps_too_large} points whose step is too large)") } else { String::new() };
        return Err(ctx.err(&["scene", "time", "dt"], "time.dt", format!("{dt:e} s"), &format!("at {label}{of}: {e}")));
    }
    Ok((axes, record, window))
}
