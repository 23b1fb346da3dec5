//! Fidelity overlays: a preset (`fidelity.presets`), a comparison setting or
//! a regime laid over the raw experiment before it is resolved
//! ([`super::resolve`] applies the chosen preset, [`super::regimes`] and
//! [`super::compare`] their own overlays through [`overlay`]).

use serde_yaml::{Mapping, Value};

use super::config::{ConfigError, RawExperiment};
use super::resolve::Ctx;

fn merge(base: &mut Mapping, over: &Mapping) {
    for (k, v) in over {
        match (base.get_mut(k), v) {
            (Some(Value::Mapping(b)), Value::Mapping(o)) => merge(b, o),
            _ => {
                base.insert(k.clone(), v.clone());
            }
        }
    }
}

/// Applies the fidelity preset `choice` (or the file's default) to `raw`;
/// returns the preset's name.
pub(super) fn apply_fidelity(ctx: &Ctx, raw: &mut RawExperiment, choice: Option<&str>) -> Result<String, ConfigError> {
    let name = choice.map(str::to_string).or_else(|| raw.fidelity.default.clone()).unwrap_or_else(|| "as-written".into());
    if name == "as-written" {
        return Ok(name);
    }
    let Some(p) = raw.fidelity.presets.get(&name).cloned() else {
        let known: Vec<&str> = raw.fidelity.presets.keys().map(String::as_str).chain(["as-written"]).collect();
        let hint = crate::suggest::nearest(&name, known.iter().copied()).map(|s| format!("did you mean `{s}`? ")).unwrap_or_default();
        // a name from the command line has no line in the file
        let (from, at): (&str, &[&str]) = if choice.is_some() { ("--fidelity", &[]) } else { ("fidelity.default", &["fidelity", "default"]) };
        return Err(ctx.err(
            at,
            from,
            &name,
            &format!("no such preset; {hint}this experiment's presets: {} (`as-written` runs the file as it stands)", known.join(", ")),
        ));
    };
    if let Some(a) = &p.against {
        return Err(ctx.err(&["fidelity", "presets", &name, "against"], &format!("fidelity.presets.{name}.against"), a, "only comparison settings are measured against another; remove it"));
    }
    if let Some(g) = p.own_grid {
        return Err(ctx.err(&["fidelity", "presets", &name, "own_grid"], &format!("fidelity.presets.{name}.own_grid"), g, "only comparison settings compare fits across grids; remove it"));
    }
    overlay(raw, p);
    Ok(name)
}

/// Applies a preset, a comparison setting or a regime: scene keys merged in;
/// sweep axes, the record and analysis windows, the shortcuts and the
/// regimes replaced.
pub(super) fn overlay(raw: &mut RawExperiment, p: super::config::RawPreset) {
    merge(&mut raw.scene, &p.scene);
    if let Some(r) = p.regimes {
        raw.regimes = r;
    }
    for (k, v) in p.sweep {
        raw.sweep.insert(k, v);
    }
    if let Some(r) = p.record {
        raw.record = r;
    }
    if let Some(a) = p.analysis {
        raw.analysis.window = a.window;
    }
    if let Some(s) = p.shortcuts {
        raw.shortcuts = s;
    }
}
