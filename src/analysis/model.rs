//! The equivalent mass–spring–dashpot (paper Eq. 5) and its analytic
//! Jacobian: the model [`super::fit`] fits to the FRF.
//!
//! X(ω) = U [(K² + (C_n ω)²) / ((K − M_eff ω²)² + (C_eff ω)²)]^{1/2}
//!
//! The paper writes C_n = C_eff. For a base-excited system the dashpot that
//! carries the base motion into the mass is the primary C, so the physically
//! consistent form has C_n = C (M_eff z̈ + C_eff ż + K z = C u̇ + K u). Both are
//! offered; the paper's is the default of the reproduction.

use serde::{Deserialize, Serialize};

/// Which damping stands in the numerator of Eq. 5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Numerator {
    /// C_eff, as printed in the paper (default).
    Effective,
    /// The primary dashpot C.
    Primary,
}

impl Numerator {
    pub fn name(self) -> &'static str {
        match self {
            Numerator::Effective => "effective",
            Numerator::Primary => "primary",
        }
    }
}

/// The fixed part of Eq. 5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrfModel {
    /// Spring, N/m.
    pub k: f64,
    /// Base amplitude, m.
    pub u: f64,
    /// Primary dashpot, N s/m (used by [`Numerator::Primary`]).
    pub c_primary: f64,
    pub numerator: Numerator,
}

impl FrfModel {
    /// X(ω) in m for M_eff = `m` kg and C_eff = `c` N s/m, ω in rad/s.
    pub fn amplitude(&self, omega: f64, m: f64, c: f64) -> f64 {
        let (n, d) = self.parts(omega, m, c);
        self.u * (n / d).sqrt()
    }

    /// X and its derivatives (∂X/∂M, ∂X/∂C).
    pub fn amplitude_and_gradient(&self, omega: f64, m: f64, c: f64) -> (f64, f64, f64) {
        let (n, d) = self.parts(omega, m, c);
        let x = self.u * (n / d).sqrt();
        let w2 = omega * omega;
        let dx_dm = x * (self.k - m * w2) * w2 / d;
        let dn_dc_over_n = match self.numerator {
            Numerator::Effective => c * w2 / n,
            Numerator::Primary => 0.0,
        };
        let dx_dc = x * (dn_dc_over_n - c * w2 / d);
        (x, dx_dm, dx_dc)
    }

    fn parts(&self, omega: f64, m: f64, c: f64) -> (f64, f64) {
        let cn = match self.numerator {
            Numerator::Effective => c,
            Numerator::Primary => self.c_primary,
        };
        let n = self.k * self.k + (cn * omega).powi(2);
        let d = (self.k - m * omega * omega).powi(2) + (c * omega).powi(2);
        (n, d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_matches_central_differences() {
        for numerator in [Numerator::Effective, Numerator::Primary] {
            let model = FrfModel { k: 21500.0, u: 0.0045, c_primary: 7.6, numerator };
            for &(f, m, c) in &[(2.0, 2.6, 12.0), (14.5, 2.6, 12.0), (15.2, 2.37, 3.0), (29.0, 3.1, 40.0)] {
                let w = 2.0 * std::f64::consts::PI * f;
                let (_, dm, dc) = model.amplitude_and_gradient(w, m, c);
                let (hm, hc) = (1e-6 * m, 1e-6 * c);
                let fdm = (model.amplitude(w, m + hm, c) - model.amplitude(w, m - hm, c)) / (2.0 * hm);
                let fdc = (model.amplitude(w, m, c + hc) - model.amplitude(w, m, c - hc)) / (2.0 * hc);
                let scale = model.amplitude(w, m, c);
                assert!((dm - fdm).abs() <= 1e-6 * (fdm.abs() + scale), "{numerator:?} f={f}: dX/dM {dm} vs {fdm}");
                assert!((dc - fdc).abs() <= 1e-6 * (fdc.abs() + scale / c), "{numerator:?} f={f}: dX/dC {dc} vs {fdc}");
            }
        }
    }

    #[test]
    fn forms_agree_when_the_effective_damping_is_the_primary() {
        let w = 2.0 * std::f64::consts::PI * 13.0;
        let e = FrfModel { k: 21500.0, u: 0.0045, c_primary: 7.6, numerator: Numerator::Effective };
        let p = FrfModel { numerator: Numerator::Primary, ..e };
        assert_eq!(e.amplitude(w, 2.37, 7.6), p.amplitude(w, 2.37, 7.6));
        assert!((e.amplitude(w, 2.37, 20.0) - p.amplitude(w, 2.37, 20.0)).abs() > 1e-6);
    }
}
