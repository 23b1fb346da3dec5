//! Regimes: one experiment's sweep split into parts that run at different
//! fidelity (`regimes.<name>` in the YAML, or in a preset). Each regime is an
//! overlay like a preset, applied to the experiment on its own; the plan is
//! the union of their points, each tagged with its regime. No point may lie
//! in two regimes, and a curve split across regimes by frequency must cover
//! the sweep's frequencies. [`super::plan`] expands the regimes before it
//! resolves points; the regime's name reaches [`super::publish`] (the
//! `regime` column) and nothing else: no key reads it.
//!
//! Why: a particle damper changes regime with the box height. A dense bed
//! near the lid relaxes slowly (it needs long runs) but tolerates soft
//! grains; the chaotic bed near the optimal height settles fast but its
//! M_eff is biased by soft grains; a gas tolerates both. One fidelity for the
//! whole sweep pays the worst of each (see the README, "Speed against
//! error").

use std::collections::BTreeMap;

use super::config::{ConfigError, RawExperiment, RawPreset};
use super::plan::{cmp_coords, Axis, AxisValue, Ctx, Curve, Point};

/// `raw` expanded into its regimes: (regime, the experiment with that regime
/// applied), in name order; `[(None, raw)]` if it has none.
pub(crate) fn expand(ctx: &Ctx, mut raw: RawExperiment, prefix: &str) -> Result<Vec<(Option<String>, RawExperiment)>, ConfigError> {
    let regimes: BTreeMap<String, RawPreset> = std::mem::take(&mut raw.regimes);
    if regimes.is_empty() {
        return Ok(vec![(None, raw)]);
    }
    let mut out = Vec::with_capacity(regimes.len());
    for (name, r) in regimes {
        let key = format!("{prefix}regimes.{name}");
        if r.regimes.is_some() {
            return Err(ctx.err(&["regimes", &name, "regimes"], &format!("{key}.regimes"), "(set)", "regimes do not nest; move these regimes up a level"));
        }
        if let Some(a) = &r.against {
            return Err(ctx.err(&["regimes", &name, "against"], &format!("{key}.against"), a, "only comparison settings are measured against another; remove it"));
        }
        if let Some(g) = r.own_grid {
            return Err(ctx.err(&["regimes", &name, "own_grid"], &format!("{key}.own_grid"), g, "only comparison settings compare fits across grids; set it on the setting"));
        }
        if r.sweep.is_empty() {
            return Err(ctx.err(
                &["regimes", &name],
                &format!("{key}.sweep"),
                "(empty)",
                "give each regime the part of the sweep it covers (for example `sweep: {box.lz: [0.042, 0.057]}`); without it the regime repeats the whole sweep",
            ));
        }
        let mut e = raw.clone();
        super::plan::overlay(&mut e, r);
        out.push((Some(name), e));
    }
    Ok(out)
}

/// Checks that no two points of one setting share their coordinates (a point
/// in two regimes).
pub(crate) fn check_disjoint(ctx: &Ctx, points: &[Point]) -> Result<(), ConfigError> {
    let mut seen: BTreeMap<(&Option<String>, &str), &Option<String>> = BTreeMap::new();
    for p in points {
        if let Some(other) = seen.insert((&p.setting, p.label.as_str()), &p.regime) {
            let name = |r: &Option<String>| r.clone().unwrap_or_else(|| "(none)".into());
            return Err(ctx.err(
                &["regimes"],
                "regimes",
                &p.label,
                &format!("this point is in regimes `{}` and `{}`; make their sweeps disjoint", name(other), name(&p.regime)),
            ));
        }
    }
    Ok(())
}

/// The axes of the whole plan from each regime's (regime, axes): every
/// regime must sweep the same parameters; per path, the union of their
/// values in ascending order.
pub(crate) fn union_axes(ctx: &Ctx, all: Vec<(Option<String>, Vec<Axis>)>) -> Result<Vec<Axis>, ConfigError> {
    let paths = |axes: &[Axis]| axes.iter().map(|x| x.path.clone()).collect::<Vec<_>>();
    let first = all.first().map(|(_, a)| paths(a)).unwrap_or_default();
    if let Some((regime, axes)) = all.iter().find(|(_, a)| paths(a) != first) {
        return Err(ctx.err(
            &["regimes"],
            &format!("regimes.{}.sweep", regime.as_deref().unwrap_or("")),
            paths(axes).join(", "),
            &format!("every regime must sweep the same parameters ({}); give each the same axes", first.join(", ")),
        ));
    }
    let mut by_path: BTreeMap<String, Vec<AxisValue>> = BTreeMap::new();
    for (_, axes) in all {
        for a in axes {
            let v = by_path.entry(a.path).or_default();
            for x in a.values {
                if !v.contains(&x) {
                    v.push(x);
                }
            }
        }
    }
    Ok(by_path
        .into_iter()
        .map(|(path, mut values)| {
            values.sort_by(|a, b| a.cmp(b));
            Axis { path, values }
        })
        .collect())
}

/// The frequencies of one variant's sweep before its regimes split it: what
/// a curve split across regimes must cover.
pub(crate) struct SplitFrom {
    setting: Option<String>,
    /// Where the regimes are written (`""`, `fidelity.presets.<name>.`,
    /// `compare.settings.<name>.`), and that key's path in the YAML.
    prefix: String,
    at: Vec<String>,
    /// The sweep's `drive.f` values, Hz (None: it sweeps no frequency).
    f: Option<Vec<f64>>,
}

impl SplitFrom {
    pub(crate) fn of(ctx: &Ctx, setting: Option<String>, prefix: &str, at: Vec<String>, raw: &RawExperiment) -> Result<Self, ConfigError> {
        let f = match raw.sweep.get("drive.f") {
            Some(v) => Some(super::sweep::axis_values(ctx, "drive.f", v)?.iter().filter_map(|a| match a {
                AxisValue::Num(x) => Some(*x),
                _ => None,
            }).collect()),
            None => None,
        };
        Ok(SplitFrom { setting, prefix: prefix.to_string(), at, f })
    }
}

/// Checks that a curve split across regimes (by frequency: `a+b`) has every
/// frequency of the sweep it was split from, and no other. A frequency in
/// none of its regimes would drop out of its fit unseen: adding 19 Hz to a
/// preset's `drive.f` while two regimes list their own halves of the grid.
/// A curve inside one regime that sets its own `drive.f` is that regime's
/// choice and is not checked.
pub(crate) fn check_split_curves(ctx: &Ctx, from: &[SplitFrom], points: &[Point], curves: &[Curve]) -> Result<(), ConfigError> {
    let show = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(", ");
    for c in curves {
        let Some(regime) = c.regime.as_deref().filter(|r| r.contains('+')) else { continue };
        let Some(&first) = c.points.first() else { continue };
        let Some(s) = from.iter().find(|s| s.setting == points[first].setting) else { continue };
        let Some(want) = &s.f else { continue };
        let have: Vec<f64> = c.points.iter().map(|&i| points[i].f).collect();
        let missing: Vec<f64> = want.iter().copied().filter(|x| !have.contains(x)).collect();
        let extra: Vec<f64> = have.iter().copied().filter(|x| !want.contains(x)).collect();
        if missing.is_empty() && extra.is_empty() {
            continue;
        }
        let names = regime.replace('+', "`, `");
        let fix = if !missing.is_empty() {
            format!(
                "this curve is split across the regimes `{names}`, and the sweep's drive.f = {} Hz is in none of them; add each to the drive.f of one of these regimes, or remove it from the sweep",
                show(&missing)
            )
        } else {
            format!("this curve is split across the regimes `{names}`, which run drive.f = {} Hz that the sweep does not list; add it to the sweep or remove it from the regime", show(&extra))
        };
        let at: Vec<&str> = s.at.iter().map(String::as_str).chain(["regimes"]).collect();
        return Err(ctx.err(&at, &format!("{}regimes", s.prefix), &c.label, &fix));
    }
    Ok(())
}

/// The regime of a curve: that of its points, or their names joined by `+`
/// when a curve spans regimes (a split by frequency).
pub(crate) fn of_curve(points: &[Point], members: &[usize]) -> Option<String> {
    let mut names: Vec<&str> = Vec::new();
    for &i in members {
        if let Some(r) = points[i].regime.as_deref() {
            if !names.contains(&r) {
                names.push(r);
            }
        }
    }
    (!names.is_empty()).then(|| names.join("+"))
}

/// Puts the points of a plan with regimes in the order they would have
/// without them (setting, then coordinates), and the curves in the order of
/// their first point, so that published tables do not depend on how the
/// sweep is split.
pub(crate) fn reorder(points: &mut Vec<Point>, curves: &mut Vec<Curve>) {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| points[a].setting.cmp(&points[b].setting).then_with(|| cmp_coords(&points[a].coords, &points[b].coords)));
    let mut new_of = vec![0; points.len()];
    for (new, &old) in order.iter().enumerate() {
        new_of[old] = new;
    }
    let mut corder: Vec<usize> = (0..curves.len()).collect();
    corder.sort_by_key(|&c| curves[c].points.iter().map(|&i| new_of[i]).min().unwrap_or(usize::MAX));
    let mut cnew_of = vec![0; curves.len()];
    for (new, &old) in corder.iter().enumerate() {
        cnew_of[old] = new;
    }
    let mut p: Vec<Point> = order.iter().map(|&i| points[i].clone()).collect();
    for x in &mut p {
        x.curve = cnew_of[x.curve];
    }
    let mut c: Vec<Curve> = corder.iter().map(|&i| curves[i].clone()).collect();
    for x in &mut c {
        for i in &mut x.points {
            *i = new_of[*i];
        }
    }
    *points = p;
    *curves = c;
}
