//! The published selections of an experiment file (`publish.timeseries`,
//! `publish.snapshot`) resolved to sweep points while the plan is built
//! ([`super::resolve`]); the runner then publishes those points' time series
//! and snapshot ([`super::publish`]).

use serde_yaml::Mapping;

use super::config::{ConfigError, RawSelect};
use super::plan::*;

/// The sweep point `s` selects (`publish.timeseries[i]`, `publish.snapshot`:
/// `key`): the FRF point at its (c, lz, f) in the group it names, else in
/// the first group in the plan's order that has one.
pub(super) fn select(ctx: &Ctx, points: &[Point], curves: &[Curve], s: &RawSelect, key: &str) -> Result<usize, ConfigError> {
    let what = s.describe();
    let found: Vec<usize> = (0..points.len())
        .filter(|&i| {
            let p = &points[i];
            p.scene.params.sdof.c == s.c && p.scene.params.geom.lz == s.lz && p.f == s.f
        })
        .collect();
    if found.is_empty() {
        return Err(ctx.err(&["publish"], key, &what, "no sweep point has this (c, lz, f); add it to the sweep or fix the selection"));
    }
    let i = match &s.group {
        Some(group) => in_group(ctx, points, curves, group, found, key, &what)?,
        None => found[0],
    };
    if points[i].rigid.is_some() {
        return Err(ctx.err(&["publish"], key, &what, "this point skips the DEM (shortcuts.rigid_below_g), so it has no run to publish; select another"));
    }
    Ok(i)
}

/// The one point of `found` whose curve is in `group` (path → value over
/// the axes that make groups), or an error that lists the groups.
fn in_group(ctx: &Ctx, points: &[Point], curves: &[Curve], group: &Mapping, found: Vec<usize>, key: &str, what: &str) -> Result<usize, ConfigError> {
    let grouping: Vec<&str> = {
        let mut v: Vec<&str> = curves.iter().flat_map(|c| c.coords.iter().map(|(p, _)| p.as_str())).filter(|p| !WITHIN_GROUP.contains(p)).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    if grouping.is_empty() {
        return Err(ctx.err(&["publish"], key, what, "the sweep makes no groups (it sweeps no axis but sdof.c, box.lz and drive.f); remove group"));
    }
    let mut want = Vec::new();
    for (k, v) in group {
        let path = k.as_str().unwrap_or_default();
        if !grouping.contains(&path) {
            let hint = crate::suggest::nearest(path, grouping.iter().copied()).map(|s| format!(" — did you mean `{s}`?")).unwrap_or_default();
            return Err(ctx.err(&["publish"], key, what, &format!("`{path}` is not a swept axis that makes groups{hint}; the sweep's are: {}", grouping.join(", "))));
        }
        let Some(value) = AxisValue::from_yaml(v) else {
            return Err(ctx.err(&["publish"], key, what, &format!("the value of `{path}` is a number, a boolean or a string, as in the sweep")));
        };
        want.push((path, value));
    }
    let of = |i: usize| &curves[points[i].curve];
    let (inside, outside): (Vec<usize>, Vec<usize>) =
        found.into_iter().partition(|&i| want.iter().all(|(path, v)| of(i).coords.iter().any(|(p, x)| p == path && x == v)));
    match inside.len() {
        1 => Ok(inside[0]),
        0 => {
            let there: Vec<&str> = outside.iter().map(|&i| of(i).group.as_str()).collect();
            Err(ctx.err(&["publish"], key, what, &format!("no run at this (c, lz, f) is in that group; the groups that have one: {}", there.join("; "))))
        }
        n => {
            let missing: Vec<&str> = grouping.iter().copied().filter(|a| !want.iter().any(|(p, _)| p == a)).collect();
            Err(ctx.err(&["publish"], key, what, &format!("{n} runs at this (c, lz, f) are in that group; name a value for {} too", missing.join(", "))))
        }
    }
}
