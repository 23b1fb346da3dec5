//! Stage keys: blake3 over a canonical encoding of what a stage reads. The
//! encoding is independent of field order, YAML formatting and comments:
//! objects are written with sorted keys, floats exactly (Rust's shortest
//! round-trip decimal), nothing else. Used by [`super::stages`]; the keys name
//! the entries of [`super::cache`].

use serde::Serialize;
use serde_json::Value;

/// A 256-bit blake3 digest as 64 lowercase hex digits.
pub type Hash = String;

/// The canonical JSON value of a stage input.
pub fn value(v: &impl Serialize) -> Value {
    serde_json::to_value(v).expect("stage inputs serialise to JSON")
}

/// Writes `v` canonically: sorted object keys, exact floats, no whitespace.
pub fn encode(v: &Value, out: &mut String) {
    match v {
        Value::Null => out.push_str("null"),
        Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                out.push_str(&i.to_string());
            } else if let Some(u) = n.as_u64() {
                out.push_str(&u.to_string());
            } else {
                let f = n.as_f64().expect("a JSON number");
                // `{:?}` is the shortest decimal that reads back to the same bits
                out.push_str(&format!("{f:?}"));
            }
        }
        Value::String(s) => out.push_str(&serde_json::to_string(s).expect("a string")),
        Value::Array(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                encode(x, out);
            }
            out.push(']');
        }
        Value::Object(m) => {
            let mut keys: Vec<&String> = m.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&serde_json::to_string(k).expect("a key"));
                out.push(':');
                encode(&m[k.as_str()], out);
            }
            out.push('}');
        }
    }
}

/// The canonical text of `v`.
pub fn text(v: &Value) -> String {
    let mut s = String::new();
    encode(v, &mut s);
    s
}

/// blake3 of bytes, hex.
pub fn hash_bytes(b: &[u8]) -> Hash {
    blake3::hash(b).to_hex().to_string()
}

/// A stage key: blake3 over the stage name, the versions of the stage and of
/// every stage upstream of it, the canonical input and the content hashes of
/// the entries it reads.
pub fn stage_key(stage: &str, versions: &[(&str, u32)], input: &Value, deps: &[&str]) -> Hash {
    let doc = serde_json::json!({
        "stage": stage,
        "versions": versions.iter().map(|(s, v)| serde_json::json!([s, v])).collect::<Vec<_>>(),
        "input": input,
        "deps": deps,
    });
    hash_bytes(text(&doc).as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_order_does_not_matter_and_floats_are_exact() {
        let a: Value = serde_json::from_str(r#"{"b": 0.1, "a": [1, 2.5e-7]}"#).unwrap();
        let b: Value = serde_json::from_str(r#"{"a": [1, 2.5e-7], "b": 0.1}"#).unwrap();
        assert_eq!(text(&a), text(&b));
        assert_eq!(text(&a), r#"{"a":[1,2.5e-7],"b":0.1}"#);
        let c = value(&(0.1f64 + 0.2f64));
        assert_eq!(text(&c), "0.30000000000000004");
        assert_ne!(stage_key("dem", &[("dem", 1)], &a, &[]), stage_key("dem", &[("dem", 2)], &a, &[]));
    }

    /// Metadata and manifests are read back to explain a rerun (`pdlab
    /// status`) and to check archives: a float must come back as the same
    /// bits. serde_json's default parser can be one ulp off (it printed
    /// "changed gamma_n: 58.00709084407677 → 58.007090844076764" for an
    /// unchanged value); the `float_roundtrip` feature makes it exact.
    #[test]
    fn floats_read_back_bit_exact() {
        let x = 3660.0 * 1000f64.powf(-0.6);
        let back: f64 = serde_json::from_str(&serde_json::to_string(&x).unwrap()).unwrap();
        assert_eq!(back.to_bits(), x.to_bits(), "{x:?} read back as {back:?}");
        let mut u = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..20_000 {
            u ^= u << 13;
            u ^= u >> 7;
            u ^= u << 17;
            let x = f64::from_bits(u);
            if !x.is_finite() {
                continue;
            }
            let t = text(&value(&x));
            let back: Value = serde_json::from_str(&t).unwrap();
            assert_eq!(back.as_f64().unwrap().to_bits(), x.to_bits(), "{t}");
        }
    }
}
