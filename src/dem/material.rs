//! Grain and wall materials (paper Table 1) and the rules that mix two of
//! them into the constants of one contact. [`Material`] is what a scene
//! declares (`material`, the walls' and every species' default, and a
//! species' own `particles.species[k].material`); [`mix`] is what
//! [`super::species::Sizes`] and the time-step checks of
//! [`super::params::Params::contact_kinds`] take per pair of bodies.
//!
//! Mixing follows LAMMPS's `pair granular` (its "Mixing" section): the
//! elastic moduli combine as Hertz's two-body law does,
//! 1/E* = (1−ν_a²)/E_a + (1−ν_b²)/E_b, and the friction coefficient and
//! the two damping coefficients by their geometric mean. Two bodies of one
//! material take that material's values as they are, so a bed of one
//! material gets exactly the arithmetic it had before species could have
//! their own (no bit of a one-material run changes).

use serde::Serialize;

/// A material (paper Table 1); the walls are of the scene's `material`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Material {
    /// Young's modulus E, Pa.
    pub young: f64,
    /// Poisson's ratio ν, dimensionless, in (−1, 0.5).
    pub poisson: f64,
    /// Dynamic friction coefficient μ_d (Eq. 2).
    pub friction: f64,
    /// Normal damping γ_n, kg s⁻¹ m⁻¹ᐟ² (Eq. 1).
    pub gamma_n: f64,
    /// Shear damping γ_s, kg s⁻¹ m⁻¹ᐟ² (Eq. 2).
    pub gamma_s: f64,
}

impl Material {
    /// The paper's steel (Table 1).
    pub fn paper() -> Self {
        Material { young: 2.03e11, poisson: 0.28, friction: 0.3, gamma_n: 3.660e3, gamma_s: 1.098e4 }
    }

    /// The plane-strain modulus E/(1−ν²), Pa: Hertz's k_n of two bodies of
    /// this material is (2/3) of it times √R_eff (paper Eq. 1).
    pub fn plane_modulus(&self) -> f64 {
        self.young / (1.0 - self.poisson.powi(2))
    }

    /// The softening shortcut (`material.softening`, factor `s`): E/s, with
    /// γ_n and γ_s × `damping` (= s^(−3/5), computed once by the caller), so
    /// that every binary collision keeps its restitution.
    pub fn softened(&self, s: f64, damping: f64) -> Material {
        Material { young: self.young / s, gamma_n: self.gamma_n * damping, gamma_s: self.gamma_s * damping, ..*self }
    }
}

/// The material constants of one contact between bodies of materials `a`
/// and `b`, before the geometry (the reduced radius) enters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mixed {
    /// The pair's plane modulus, Pa: E/(1−ν²) for one material, 2E* =
    /// 2/((1−ν_a²)/E_a + (1−ν_b²)/E_b) for two (the harmonic mean of their
    /// plane moduli), so k_n = (2/3) of it × √R_eff in both cases.
    pub plane_modulus: f64,
    /// Friction coefficient μ: √(μ_a μ_b).
    pub friction: f64,
    /// Normal damping γ_n, kg s⁻¹ m⁻¹ᐟ²: √(γ_n,a γ_n,b).
    pub gamma_n: f64,
    /// Shear damping γ_s, kg s⁻¹ m⁻¹ᐟ²: √(γ_s,a γ_s,b).
    pub gamma_s: f64,
}

/// Mixes two materials (module docs); one material is its own mix, exactly.
pub fn mix(a: &Material, b: &Material) -> Mixed {
    if a == b {
        return Mixed { plane_modulus: a.plane_modulus(), friction: a.friction, gamma_n: a.gamma_n, gamma_s: a.gamma_s };
    }
    Mixed {
        plane_modulus: 2.0 / (1.0 / a.plane_modulus() + 1.0 / b.plane_modulus()),
        friction: (a.friction * b.friction).sqrt(),
        gamma_n: (a.gamma_n * b.gamma_n).sqrt(),
        gamma_s: (a.gamma_s * b.gamma_s).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn glass() -> Material {
        Material { young: 6.3e10, poisson: 0.23, friction: 0.5, gamma_n: 1000.0, gamma_s: 3000.0 }
    }

    #[test]
    fn one_material_is_its_own_mix_bit_for_bit() {
        let s = Material::paper();
        let m = mix(&s, &s);
        assert_eq!(m.plane_modulus, s.young / (1.0 - s.poisson.powi(2)));
        assert_eq!((m.friction, m.gamma_n, m.gamma_s), (s.friction, s.gamma_n, s.gamma_s));
    }

    #[test]
    fn two_materials_mix_as_hertz_and_lammps_do() {
        let (s, g) = (Material::paper(), glass());
        let m = mix(&s, &g);
        assert_eq!(m, mix(&g, &s));
        // Hertz's effective modulus of two bodies, written out
        let e_star = 1.0 / ((1.0 - 0.28f64 * 0.28) / 2.03e11 + (1.0 - 0.23f64 * 0.23) / 6.3e10);
        assert!((m.plane_modulus / (2.0 * e_star) - 1.0).abs() < 1e-14);
        // between the two plane moduli, nearer the softer
        assert!(m.plane_modulus > g.plane_modulus() && m.plane_modulus < 0.5 * (s.plane_modulus() + g.plane_modulus()));
        assert!((m.friction - 0.15f64.sqrt()).abs() < 1e-15);
        assert!((m.gamma_n - (3660.0f64 * 1000.0).sqrt()).abs() < 1e-9);
        assert!((m.gamma_s - (10980.0f64 * 3000.0).sqrt()).abs() < 1e-9);
        // a frictionless body makes a frictionless contact
        assert_eq!(mix(&s, &Material { friction: 0.0, ..g }).friction, 0.0);
    }

    #[test]
    fn softening_keeps_poisson_and_friction() {
        let s = Material::paper().softened(1000.0, 1000f64.powf(-0.6));
        assert_eq!(s.young, 2.03e11 / 1000.0);
        assert_eq!((s.poisson, s.friction), (0.28, 0.3));
        assert!((s.gamma_n / 3660.0 - 1000f64.powf(-0.6)).abs() < 1e-15);
    }
}
