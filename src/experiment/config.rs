//! The experiment file, stage one: [`RawExperiment`] mirrors the YAML with
//! serde, unknown keys rejected (with the nearest valid key suggested) and
//! line and column in every error. [`super::plan`] resolves it into a
//! validated plan.
//!
//! Every key, with its unit, default and reason, is in
//! [`super::config_keys`] (printed by `pdlab keys`, and `docs/keys.md`);
//! `tests/keys.rs` checks that table against [`RawExperiment`], so a key
//! added here must be added there.

use std::collections::BTreeMap;

use serde::Deserialize;

/// Experiment-file errors: YAML syntax, types and unknown keys (with line,
/// column and a suggestion), or a validation error naming the key.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("{file}: {message}")]
    Yaml { file: String, message: String },
    #[error("{file}{}: `{key}` = {value}: {fix}", location.map(|(l, c)| format!(" line {l} column {c}")).unwrap_or_default())]
    Invalid { file: String, location: Option<(usize, usize)>, key: String, value: String, fix: String },
    #[error("cannot read the experiment file {file}: {error}")]
    Read { file: String, error: std::io::Error },
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExperiment {
    pub name: Option<String>,
    pub description: Option<String>,
    #[serde(default)]
    pub scene: serde_yaml::Mapping,
    #[serde(default, deserialize_with = "unique_keys")]
    pub sweep: BTreeMap<String, serde_yaml::Value>,
    #[serde(default)]
    pub record: RawRecord,
    #[serde(default)]
    pub analysis: RawAnalysis,
    #[serde(default)]
    pub publish: RawPublish,
    pub figures: Option<Vec<String>>,
    /// The FRF curves of Figs. 2, 3 and the added mass (see the module doc).
    pub figure_curves: Option<RawFigureCurves>,
    #[serde(default)]
    pub fidelity: RawFidelity,
    pub compare: Option<RawCompare>,
    #[serde(default)]
    pub shortcuts: RawShortcuts,
    /// The sweep split into parts at different fidelity (see the module doc).
    #[serde(default, deserialize_with = "unique_keys")]
    pub regimes: BTreeMap<String, RawPreset>,
}

/// Shortcuts of the experiment runner (the scene's own are in the scene).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShortcuts {
    /// Skip the DEM where the rigid system's peak box acceleration is below
    /// this fraction of g (the bed cannot leave the floor): the point is the
    /// rigid added mass, exactly. Unset: every point runs the DEM.
    pub rigid_below_g: Option<f64>,
    /// Start each run of a curve from the end state of the previous one.
    pub neighbour_start: Option<RawNeighbourStart>,
}

/// `shortcuts.neighbour_start`: each FRF curve's DEM runs form a chain in
/// frequency order; the first runs from the bed at rest for `time.duration`,
/// every other continues from its neighbour's end state for `duration`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNeighbourStart {
    /// Length of a continued run, s.
    pub duration: f64,
    /// `ascending` (default) or `descending` frequency.
    pub order: Option<crate::experiment::plan::ChainOrder>,
}

/// A speed-against-error study: settings measured against a reference.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCompare {
    pub reference: String,
    #[serde(default)]
    pub scatter: Vec<String>,
    #[serde(deserialize_with = "unique_keys")]
    pub settings: BTreeMap<String, RawPreset>,
}

/// Named fidelity presets: overlays on the experiment (scene keys merged in,
/// sweep axes and the record window replaced). `default` names the preset a
/// plain `pdlab run` uses; the experiment as written is the preset `as-written`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFidelity {
    pub default: Option<String>,
    #[serde(default, deserialize_with = "unique_keys")]
    pub presets: BTreeMap<String, RawPreset>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPreset {
    pub description: Option<String>,
    #[serde(default)]
    pub scene: serde_yaml::Mapping,
    #[serde(default, deserialize_with = "unique_keys")]
    pub sweep: BTreeMap<String, serde_yaml::Value>,
    pub record: Option<RawRecord>,
    pub analysis: Option<RawWindowOnly>,
    pub shortcuts: Option<RawShortcuts>,
    /// Comparison settings only: the setting this one is measured against
    /// (default: `compare.reference`).
    pub against: Option<String>,
    /// Comparison settings only (default false): this setting's frequency
    /// grid is the shortcut under test, so its fits are compared with those of
    /// the setting it is measured against over whatever frequencies each has
    /// (else fits are compared only over the same frequencies).
    pub own_grid: Option<bool>,
    /// Presets and settings only: the regimes that replace the experiment's.
    #[serde(default, deserialize_with = "unique_keys_opt")]
    pub regimes: Option<BTreeMap<String, RawPreset>>,
}

/// The analysis window of a preset (the only analysis key a preset sets).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWindowOnly {
    pub window: RawWindow,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRecord {
    pub fraction: Option<f64>,
    pub min_periods: Option<u32>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWindow {
    pub fraction: Option<f64>,
    pub min_periods: Option<u32>,
    pub skip: Option<f64>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAnalysis {
    #[serde(default)]
    pub window: RawWindow,
    pub amplitude: Option<crate::analysis::Amplitude>,
    pub steady_tol: Option<f64>,
    pub min_samples_per_period: Option<f64>,
    pub numerator: Option<crate::analysis::Numerator>,
    pub max_iters: Option<u64>,
    pub weights: Option<crate::analysis::Weights>,
}

/// A sweep point chosen by its (C, Lz, f) and, where the sweep makes
/// groups of curves, its group.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RawSelect {
    pub c: f64,
    pub lz: f64,
    pub f: f64,
    /// The run's group, as a value for each swept axis that makes groups
    /// (`{deposition.seed: 4}`; see `plan::Curve::group`). Unset: the
    /// first group in the plan's order that has the point. Naming it adds
    /// a `group` column to the published table.
    pub group: Option<serde_yaml::Mapping>,
}

impl RawSelect {
    /// `{c: …, lz: …, f: …[, group: {…}]}`, for messages.
    pub fn describe(&self) -> String {
        let group = self.group.as_ref().map_or(String::new(), |g| {
            let kv: Vec<String> = g.iter().map(|(k, v)| format!("{}: {}", yaml_scalar(k), yaml_scalar(v))).collect();
            format!(", group: {{{}}}", kv.join(", "))
        });
        format!("{{c: {}, lz: {}, f: {}{group}}}", self.c, self.lz, self.f)
    }
}

/// A YAML scalar as it was written (numbers, booleans, text); other values
/// in YAML's own flow form.
fn yaml_scalar(v: &serde_yaml::Value) -> String {
    match v {
        serde_yaml::Value::String(s) => s.clone(),
        serde_yaml::Value::Number(n) => n.to_string(),
        serde_yaml::Value::Bool(b) => b.to_string(),
        other => serde_yaml::to_string(other).unwrap_or_default().trim().to_string(),
    }
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPublish {
    #[serde(default)]
    pub timeseries: Vec<RawSelect>,
    /// The shortest run, s, a published time series comes from: a selected
    /// point whose FRF run is shorter (or continues a neighbour's) is run
    /// again for this long, started as its FRF run is but never from a
    /// neighbour's end state (the paper's Fig. 6 shows steady
    /// periods, which a short FRF run near resonance may not reach). Unset:
    /// the time series are the FRF runs' own tails.
    pub timeseries_duration: Option<f64>,
    pub snapshot: Option<RawSelect>,
}

/// `figure_curves`: a dashpot, N s/m, and box heights, m; each defaults to
/// the paper's (7.6; 0.057, 0.1225, 0.372).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFigureCurves {
    pub c: Option<f64>,
    pub lz: Option<Vec<f64>>,
}

impl RawExperiment {
    /// Parses the text of `file` (the name is only for messages).
    pub fn parse(text: &str, file: &str) -> Result<Self, ConfigError> {
        serde_yaml::from_str(text).map_err(|e| {
            let mut message = crate::suggest::improve(&plain_types(&e.to_string()));
            // serde reports a top-level key given twice without a place: find
            // its second occurrence at the start of a line
            if !message.contains(" at line ") {
                if let Some(k) = message.strip_prefix("duplicate field `").and_then(|r| r.split('`').next()).map(str::to_string) {
                    let key = format!("{k}:");
                    if let Some(line) = text.lines().enumerate().filter(|(_, l)| l.starts_with(&key)).nth(1).map(|(i, _)| i + 1) {
                        message = format!("{message} at line {line} column 1; keep one `{k}`");
                    }
                }
            }
            ConfigError::Yaml { file: file.into(), message }
        })
    }
}

/// serde's names of the Rust types in a message, as a user reads the YAML:
/// `struct RawExperiment` is the experiment file's top level, any other
/// `struct Raw…` a section (a mapping), `f64` a number.
fn plain_types(msg: &str) -> String {
    let mut out = msg.replace("expected struct RawExperiment", "expected an experiment: a mapping of sections (name, scene, sweep, …)");
    while let Some(i) = out.find("struct Raw") {
        let end = out[i + 10..].find(|c: char| !c.is_alphanumeric()).map_or(out.len(), |j| i + 10 + j);
        out.replace_range(i..end, "a mapping (a section of keys)");
    }
    out.replace("expected f64", "expected a number").replace("expected u64", "expected a whole number ≥ 0").replace("expected u32", "expected a whole number ≥ 0")
}

/// Line and column (1-based) of a dotted key in YAML text, found by
/// following its components in order; `None` if not found. A heuristic for
/// messages about keys that are valid YAML but invalid values.
pub fn locate(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    let mut from = 0;
    let mut found = None;
    for comp in path {
        let hay = &text[from..];
        let mut pos = None;
        let mut search = 0;
        while let Some(i) = hay[search..].find(comp) {
            let at = search + i;
            let before = hay[..at].chars().last();
            let after = hay[at + comp.len()..].trim_start_matches([' ', '"', '\'']).chars().next();
            let boundary = before.map_or(true, |c| !(c.is_alphanumeric() || c == '_' || c == '.'));
            if boundary && after == Some(':') {
                pos = Some(at);
                break;
            }
            search = at + comp.len();
        }
        // a key the file does not spell out (a default): point at its parent
        let Some(pos) = pos else { break };
        let at = from + pos;
        found = Some(at);
        from = at + comp.len();
    }
    let at = found?;
    let line = text[..at].matches('\n').count() + 1;
    let col = at - text[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    Some((line, col))
}

/// A name → value map that rejects a key given twice (a sweep axis, a
/// regime, a preset, a setting): a plain `BTreeMap` would keep the last one
/// silently, so `drive.f: [1, 2]` followed by `drive.f: [3]` would sweep 3
/// alone. serde_yaml's own mappings (`scene`) reject duplicates already.
fn unique_keys<'de, D, V>(d: D) -> Result<BTreeMap<String, V>, D::Error>
where
    D: serde::Deserializer<'de>,
    V: Deserialize<'de>,
{
    struct Unique<V>(std::marker::PhantomData<V>);
    impl<'de, V: Deserialize<'de>> serde::de::Visitor<'de> for Unique<V> {
        type Value = BTreeMap<String, V>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a mapping of names to values")
        }
        fn visit_map<A: serde::de::MapAccess<'de>>(self, mut a: A) -> Result<Self::Value, A::Error> {
            let mut out = BTreeMap::new();
            while let Some(k) = a.next_key::<String>()? {
                if out.contains_key(&k) {
                    return Err(serde::de::Error::custom(format!(
                        "`{k}` is given twice; keep one entry (merge the lists of a sweep axis into one)"
                    )));
                }
                let v = a.next_value()?;
                out.insert(k, v);
            }
            Ok(out)
        }
    }
    d.deserialize_map(Unique(std::marker::PhantomData))
}

/// [`unique_keys`] for an optional map.
fn unique_keys_opt<'de, D, V>(d: D) -> Result<Option<BTreeMap<String, V>>, D::Error>
where
    D: serde::Deserializer<'de>,
    V: Deserialize<'de>,
{
    unique_keys(d).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_keys_get_line_column_and_a_suggestion() {
        let e = RawExperiment::parse("name: x\nanalysis:\n  amplitud: first-harmonic\n", "e.yaml").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("did you mean `amplitude`"), "{e}");
        let e = RawExperiment::parse("sweeps: {}\n", "e.yaml").unwrap_err().to_string();
        assert!(e.contains("did you mean `sweep`"), "{e}");
    }

    #[test]
    fn locate_follows_the_path() {
        let t = "scene:\n  box: {lz: 0.1}\nsweep:\n  box.lz: []\n";
        assert_eq!(locate(t, &["sweep", "box.lz"]), Some((4, 3)));
        assert_eq!(locate(t, &["scene", "box"]), Some((2, 3)));
        assert_eq!(locate(t, &["nothing"]), None);
    }
}
