//! "Did you mean": the nearest valid key for an unknown one, added to serde's
//! `unknown field `x`, expected one of ...` messages. Used by the scene and
//! experiment readers.

/// Edit distance (Levenshtein) between two keys.
pub fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + (ca != *cb) as usize).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The nearest candidate within a distance of half the key's length (at least 2).
pub fn nearest<'a>(key: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = (key.chars().count() / 2).max(2);
    candidates.into_iter().map(|c| (distance(key, c), c)).filter(|(d, _)| *d <= limit).min().map(|(_, c)| c)
}

/// Adds "did you mean `y`?" to a serde unknown-field or unknown-variant message.
pub fn improve(msg: &str) -> String {
    let Some(start) = msg.find("unknown field `").or_else(|| msg.find("unknown variant `")) else {
        return msg.to_string();
    };
    let rest = &msg[start..];
    let open = rest.find('`').map(|i| i + 1).unwrap_or(0);
    let Some(len) = rest[open..].find('`') else { return msg.to_string() };
    let key = &rest[open..open + len];
    let expected: Vec<&str> = rest.split('`').skip(3).step_by(2).collect();
    match nearest(key, expected.iter().copied()) {
        Some(best) => format!("{msg} — did you mean `{best}`?"),
        None => msg.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_the_nearest_key() {
        assert_eq!(distance("lzz", "lz"), 1);
        let m = "box: unknown field `lzz`, expected one of `lx`, `ly`, `lz` at line 3 column 3";
        assert!(improve(m).ends_with("did you mean `lz`?"), "{}", improve(m));
        let m = "unknown field `banana`, expected one of `lx`, `ly`, `lz`";
        assert_eq!(improve(m), m);
    }
}
