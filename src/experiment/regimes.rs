//! Regimes: one experiment's sweep split into parts that run at different
//! fidelity (`regimes.<name>` in the YAML, or in a preset). Each regime is an
//! overlay like a preset, applied to the experiment on its own; the plan is
//! the union of their points, each tagged with its regime. A point must lie
//! in exactly one regime. [`super::plan`] expands the regimes before it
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
