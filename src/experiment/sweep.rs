//! Sweep axes: their values (numbers, booleans, text, with a total order),
//! ranges `{from, to, step}`, and setting a dotted scene path in a YAML
//! mapping. Used by [`super::plan`] to build the product of the axes.

use serde::Serialize;
use serde_yaml::{Mapping, Value};

use super::config::ConfigError;
use super::plan::Ctx;

/// One value of a sweep axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum AxisValue {
    Num(f64),
    Bool(bool),
    Text(String),
}

impl AxisValue {
    pub(crate) fn from_yaml(v: &Value) -> Option<Self> {
        match v {
            Value::Number(n) => n.as_f64().map(AxisValue::Num),
            Value::Bool(b) => Some(AxisValue::Bool(*b)),
            Value::String(s) => Some(AxisValue::Text(s.clone())),
            _ => None,
        }
    }
    pub(crate) fn to_yaml(&self) -> Value {
        match self {
            // whole numbers as integers, so that integer parameters
            // (deposition.seed, particles.n) can be swept; float fields read
            // them exactly
            AxisValue::Num(x) if x.fract() == 0.0 && x.abs() < 9.0e15 => Value::Number((*x as i64).into()),
            AxisValue::Num(x) => Value::Number((*x).into()),
            AxisValue::Bool(b) => Value::Bool(*b),
            AxisValue::Text(s) => Value::String(s.clone()),
        }
    }
    /// A total order: numbers, then booleans, then text. (Not `Ord`: the
    /// numbers are f64, ordered here by `total_cmp`.)
    #[allow(clippy::should_implement_trait)]
    pub fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        use AxisValue::*;
        match (self, o) {
            (Num(a), Num(b)) => a.total_cmp(b),
            (Bool(a), Bool(b)) => a.cmp(b),
            (Text(a), Text(b)) => a.cmp(b),
            _ => self.rank().cmp(&o.rank()),
        }
    }
    fn rank(&self) -> u8 {
        match self {
            AxisValue::Num(_) => 0,
            AxisValue::Bool(_) => 1,
            AxisValue::Text(_) => 2,
        }
    }
}

impl std::fmt::Display for AxisValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AxisValue::Num(x) => write!(f, "{x}"),
            AxisValue::Bool(b) => write!(f, "{b}"),
            AxisValue::Text(s) => write!(f, "{s}"),
        }
    }
}

/// A sweep axis: a scene path and its values, in the order given.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    pub path: String,
    pub values: Vec<AxisValue>,
}

/// Sets the value at a dotted scene path, making the sections it names. A
/// part after a list is an index into it from 0 (`particles.species.1.radius`:
/// the second species' radius), which must name an entry the list has.
pub(crate) fn set_path(map: &mut Mapping, path: &str, v: Value) -> Result<(), String> {
    let parts: Vec<&str> = path.split('.').collect();
    let mut cur = map;
    let mut i = 0;
    while i < parts.len() {
        let k = Value::String(parts[i].to_string());
        if i + 1 == parts.len() {
            cur.insert(k, v);
            return Ok(());
        }
        let mut next = cur.entry(k).or_insert_with(|| Value::Mapping(Mapping::new()));
        if let Value::Sequence(list) = next {
            // the next part picks an entry
            let n = list.len();
            let at = parts[..=i].join(".");
            let idx = parts[i + 1].parse::<usize>().ok().filter(|&j| j < n).ok_or_else(|| {
                format!("`{at}` is a list of {n} entries: name one by its index from 0 (`{at}.0.{}`)", parts.get(i + 2).unwrap_or(&"…"))
            })?;
            i += 1;
            if i + 1 == parts.len() {
                list[idx] = v;
                return Ok(());
            }
            next = &mut list[idx];
        }
        cur = match next {
            Value::Mapping(m) => m,
            _ => return Err(format!("`{}` is a value, not a section", parts[..=i].join("."))),
        };
        i += 1;
    }
    Ok(())
}

/// A field as a scene error names it (`particles.species[1].radius`) in the
/// dotted form of a sweep path (`particles.species.1.radius`).
pub(crate) fn dotted(field: &str) -> String {
    field.replace('[', ".").replace(']', "")
}

/// Cleans a computed range value to 12 significant digits (so 0.1 + 2 × 0.1
/// is 0.3, the value a user would type).
pub(crate) fn clean(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

pub(crate) fn axis_values(ctx: &Ctx, path: &str, v: &Value) -> Result<Vec<AxisValue>, ConfigError> {
    let at = ["sweep", path];
    let key = format!("sweep.{path}");
    let vals = match v {
        Value::Sequence(s) => s
            .iter()
            .map(|x| AxisValue::from_yaml(x).ok_or_else(|| ctx.err(&at, &key, format!("{x:?}"), "sweep values are numbers, booleans or strings")))
            .collect::<Result<Vec<_>, _>>()?,
        Value::Mapping(m) => {
            let get = |k: &str| m.get(Value::String(k.into())).and_then(Value::as_f64);
            let keys: Vec<String> = m.keys().filter_map(|k| k.as_str().map(str::to_string)).collect();
            if let Some(bad) = keys.iter().find(|k| !["from", "to", "step"].contains(&k.as_str())) {
                let hint = crate::suggest::nearest(bad, ["from", "to", "step"]).map(|s| format!(" — did you mean `{s}`?")).unwrap_or_default();
                return Err(ctx.err(&at, &key, bad, &format!("a range has the keys from, to, step{hint}")));
            }
            let (Some(from), Some(to), Some(step)) = (get("from"), get("to"), get("step")) else {
                return Err(ctx.err(&at, &key, format!("{keys:?}"), "a range needs numbers for from, to and step"));
            };
            if !(step > 0.0 && to >= from && from.is_finite() && to.is_finite()) {
                return Err(ctx.err(&at, &key, format!("{{from: {from}, to: {to}, step: {step}}}"), "use step > 0 and to >= from"));
            }
            let n = ((to - from) / step * (1.0 + 1e-9)).floor() as usize + 1;
            if n > 100_000 {
                return Err(ctx.err(&at, &key, n, "a range of more than 100000 values is surely a mistake; raise step"));
            }
            (0..n).map(|i| AxisValue::Num(clean(from + i as f64 * step))).collect()
        }
        other => return Err(ctx.err(&at, &key, format!("{other:?}"), "give a list [a, b, ...] or a range {from, to, step}")),
    };
    if vals.is_empty() {
        return Err(ctx.err(&at, &key, "[]", "an empty sweep runs nothing; give at least one value or remove the axis"));
    }
    for (i, a) in vals.iter().enumerate() {
        if vals[..i].iter().any(|b| b == a) {
            return Err(ctx.err(&at, &key, a, "appears twice; list each value once"));
        }
    }
    Ok(vals)
}

