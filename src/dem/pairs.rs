//! Constants of one kind of contact set apart from the mixing rules
//! (`contact.pairs`, as LAMMPS's `pair_coeff i j` sets a pair's own): the
//! friction, the normal damping (given, or derived from the pair's own
//! stated restitution by [`super::scene_pairs`]) or the shear damping of
//! the contacts between two species, or between a species and the walls.
//! [`super::species::Sizes`] and [`super::params::Params::contact_kinds`]
//! apply them over the mixed constants, so the contact loop and the
//! time-step checks see the same numbers; the stiffness always follows
//! Hertz (the two materials' E* and the pair's reduced radius).

use serde::Serialize;

use super::contact::ContactConsts;

/// The constants one kind of contact takes instead of the mixed ones; each
/// None keeps the mixed value. Values are after softening (γ × s^(−3/5)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairOverride {
    /// The first body: a species index (0 for a bed of one size).
    pub a: usize,
    /// The second: a species index (≥ `a`), or None for the walls.
    pub b: Option<usize>,
    /// Friction coefficient μ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub friction: Option<f64>,
    /// Normal damping γ_n, kg s⁻¹ m⁻¹ᐟ².
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma_n: Option<f64>,
    /// Shear damping γ_s, kg s⁻¹ m⁻¹ᐟ².
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma_s: Option<f64>,
}

impl PairOverride {
    /// Whether this is the contact of species `a` with species `b` (either
    /// order) or, `b` None, with the walls.
    pub fn is(&self, a: usize, b: Option<usize>) -> bool {
        match (b, self.b) {
            (None, None) => self.a == a,
            (Some(b), Some(sb)) => (self.a == a && sb == b) || (self.a == b && sb == a),
            _ => false,
        }
    }

    /// The human name of the contact, as the scene writes it.
    pub fn name(&self) -> String {
        match self.b {
            Some(b) => format!("[{}, {b}]", self.a),
            None => format!("[{}, wall]", self.a),
        }
    }
}

/// `c`, the mixed constants of the contact of species `a` with `b` (None:
/// the walls), with the overrides of `pairs` for that contact applied.
pub fn apply(pairs: &[PairOverride], a: usize, b: Option<usize>, c: ContactConsts) -> ContactConsts {
    match pairs.iter().find(|p| p.is(a, b)) {
        None => c,
        Some(p) => ContactConsts {
            mu: p.friction.unwrap_or(c.mu),
            gamma_n: p.gamma_n.unwrap_or(c.gamma_n),
            gamma_s: p.gamma_s.unwrap_or(c.gamma_s),
            ..c
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_override_matches_its_pair_in_either_order_and_keeps_what_it_leaves_out() {
        let c = ContactConsts { kn: 1e9, gamma_n: 100.0, gamma_s: 300.0, mu: 0.3, clamp: true };
        let p = [PairOverride { a: 0, b: Some(1), friction: Some(0.1), gamma_n: None, gamma_s: Some(5.0) }, PairOverride { a: 1, b: None, friction: None, gamma_n: Some(7.0), gamma_s: None }];
        let ab = apply(&p, 1, Some(0), c);
        assert_eq!(ab, ContactConsts { mu: 0.1, gamma_s: 5.0, ..c });
        assert_eq!(apply(&p, 0, Some(1), c), ab);
        assert_eq!(apply(&p, 1, None, c), ContactConsts { gamma_n: 7.0, ..c });
        // untouched: the others, and the walls of species 0
        assert_eq!(apply(&p, 0, None, c), c);
        assert_eq!(apply(&p, 1, Some(1), c), c);
        assert_eq!((p[0].name(), p[1].name()), ("[0, 1]".to_string(), "[1, wall]".to_string()));
    }
}
