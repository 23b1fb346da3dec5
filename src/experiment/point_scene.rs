//! The resolved scene of one sweep point: the experiment's base scene with
//! the point's swept values set, read as a [`Scene`]. Its errors point at
//! the culprit, the base scene's own key (line and column read from the
//! file's text) or the swept value that fails on the base alone. Called by
//! [`super::resolve`] for every point; the scene goes on into the plan.

use serde_yaml::{Mapping, Value};

use super::config::ConfigError;
use super::plan::{Coords, SETTING};
use super::resolve::Ctx;
use super::sweep::set_path;
use crate::dem::scene::{RawScene, Scene};

/// The name in serde's "unknown field `name`" message.
fn unknown_field(msg: &str) -> Option<&str> {
    let rest = &msg[msg.find("unknown field `")? + "unknown field `".len()..];
    Some(&rest[..rest.find('`')?])
}

/// The path of the first key named `name` in `m`, depth first in key order.
fn key_path(m: &Mapping, name: &str) -> Option<Vec<String>> {
    for (k, v) in m {
        let Some(k) = k.as_str() else { continue };
        if k == name {
            return Some(vec![k.to_string()]);
        }
        if let Value::Mapping(sub) = v {
            if let Some(mut p) = key_path(sub, name) {
                p.insert(0, k.to_string());
                return Some(p);
            }
        }
    }
    None
}

pub(super) fn scene_of(ctx: &Ctx, base: &Mapping, coords: &Coords) -> Result<Scene, ConfigError> {
    let mut m = base.clone();
    for (path, v) in coords.iter().filter(|(p, _)| p != SETTING) {
        set_path(&mut m, path, v.to_yaml()).map_err(|e| ctx.err(&["sweep", path], &format!("sweep.{path}"), v, &e))?;
    }
    let label = super::plan::coords_label(coords);
    let raw: RawScene = serde_yaml::from_value(Value::Mapping(m)).map_err(|e| {
        let msg = crate::suggest::improve(&e.to_string());
        // the culprit: the base scene itself, else the first swept value
        // that fails on the base alone
        let base_ok = serde_yaml::from_value::<RawScene>(Value::Mapping(base.clone())).is_ok();
        let swept = coords.iter().filter(|_| base_ok).find(|(p, v)| {
            let mut one = base.clone();
            set_path(&mut one, p, v.to_yaml()).is_err() || serde_yaml::from_value::<RawScene>(Value::Mapping(one)).is_err()
        });
        match swept {
            Some((p, v)) => ctx.err(&["sweep", p], &format!("sweep.{p}"), v, &format!("not a scene parameter or a bad value: {msg}")),
            None => {
                if let Some(e) = base_scene_error(ctx) {
                    return e;
                }
                // an unknown key of the scene: point at it (its line and column)
                let at = unknown_field(&msg).and_then(|k| key_path(base, k)).unwrap_or_default();
                let mut path = vec!["scene"];
                path.extend(at.iter().map(String::as_str));
                let key = std::iter::once("scene").chain(at.iter().map(String::as_str)).collect::<Vec<_>>().join(".");
                ctx.err(&path, &key, where_(&label), &msg)
            }
        }
    })?;
    if raw.output.window.is_some() || raw.output.snapshot.is_some() {
        return Err(ctx.err(&["scene", "output"], "scene.output", "window/snapshot", "in an experiment these are set by `record` and `publish.snapshot`; remove them"));
    }
    if raw.output.frames.is_some() {
        return Err(ctx.err(
            &["scene", "output", "frames"],
            "scene.output.frames",
            "(given)",
            "particle frames are for `pdlab sim`; an experiment publishes the bed's extent in timeseries.parquet (publish.timeseries) and the final particles in snapshot.parquet (publish.snapshot); remove frames, or run the point's scene with `pdlab sim`",
        ));
    }
    if raw.particles.positions.is_some() {
        return Err(ctx.err(&["scene", "particles"], "scene.particles.positions", "(given)", "experiments deposit their beds; remove positions"));
    }
    raw.resolve().map_err(|e| {
        // point at the named field when there is one
        let field = match &e {
            crate::dem::scene::SceneError::Invalid(crate::dem::DemError::InvalidParameter { field, .. }) => Some(field.clone()),
            _ => None,
        };
        let swept = field.as_ref().and_then(|f| coords.iter().find(|(p, _)| *p == super::sweep::dotted(f)));
        match (swept, &field) {
            (Some((p, v)), _) => ctx.err(&["sweep", p], &format!("sweep.{p}"), v, &e.to_string()),
            (None, Some(f)) => {
                let mut path = vec!["scene"];
                path.extend(f.split('.'));
                ctx.err(&path, &format!("scene.{f}"), where_(&label), &e.to_string())
            }
            (None, None) => ctx.err(&["scene"], "scene", where_(&label), &e.to_string()),
        }
    })
}

/// The base scene's own error, read straight from the file's text: serde
/// then gives the path, line and column of a wrongly typed value or an
/// unknown key, which the merged mapping of a sweep point has lost. None
/// when the base alone is a valid scene, or lacks a key only the sweep sets.
fn base_scene_error(ctx: &Ctx) -> Option<ConfigError> {
    #[derive(serde::Deserialize)]
    struct SceneOnly {
        #[allow(dead_code)]
        scene: RawScene,
    }
    let e = serde_yaml::from_str::<SceneOnly>(ctx.text).err()?;
    let msg = e.to_string();
    if msg.contains("missing field") {
        return None;
    }
    let location = e.location().map(|l| (l.line(), l.column()));
    let msg = msg.rsplit_once(" at line ").map_or(msg.as_str(), |(m, _)| m);
    let (key, what) = msg.split_once(": ").filter(|(k, _)| k.starts_with("scene.")).unwrap_or(("scene", msg));
    let key = match unknown_field(what) {
        Some(name) => format!("{key}.{name}"),
        None => key.to_string(),
    };
    Some(ConfigError::Invalid {
        file: ctx.file.into(),
        location,
        key,
        value: where_(""),
        fix: crate::suggest::improve(what),
    })
}

/// The "value" slot of an error about the scene as a whole: which point it is.
fn where_(label: &str) -> String {
    if label.is_empty() {
        "(the base scene)".into()
    } else {
        format!("(at the sweep point {label})")
    }
}
