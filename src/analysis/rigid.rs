//! The rigid-bed shortcut (issue 6): where the box's peak acceleration stays
//! below g by a margin, a bed resting on the floor cannot leave it and moves
//! with the box, so the particles act as a rigid added mass m_p and the
//! steady state is the linear response of M + m_p (paper Eq. 5 with
//! M_eff = M + m_p and the primary C, the base-excited form). The runner
//! uses [`rigid_point`] instead of a DEM run there
//! ([`crate::experiment::plan`] decides which points qualify).
//!
//! Exact up to the bed's own elasticity: its lowest internal resonance is
//! at kHz, so the error is of order (f/f_bed)² < 1e-4 below 30 Hz.

use super::steady::SteadyPoint;

/// The system a rigid point is computed for (SI units).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RigidSystem {
    /// Primary mass M and particle mass m_p, kg.
    pub m: f64,
    pub m_p: f64,
    /// Spring K, N/m; primary dashpot C, N s/m.
    pub k: f64,
    pub c: f64,
    /// Base amplitude U, m.
    pub u: f64,
}

impl RigidSystem {
    /// Complex response Z/U = (K + iCω)/(K − (M + m_p)ω² + iCω) at ω rad/s, as (re, im).
    fn response(&self, omega: f64) -> (f64, f64) {
        crate::dem::checks::base_response(self.m + self.m_p, self.c, self.k, omega)
    }

    /// Peak box acceleration ω²|Z| at `f` Hz, m/s².
    pub fn peak_acceleration(&self, f: f64) -> f64 {
        let w = 2.0 * std::f64::consts::PI * f;
        let (re, im) = self.response(w);
        w * w * self.u * re.hypot(im)
    }
}

/// The steady point of a rigid bed at `f` Hz: X = |Z|, the phase lag of z
/// behind cos ωt, F_part = −m_p z̈ (in phase with z, amplitude m_p ω² X),
/// m_add = m_p, c_add = 0; steady by construction (spread 0, no window).
pub fn rigid_point(s: &RigidSystem, f: f64) -> SteadyPoint {
    let w = 2.0 * std::f64::consts::PI * f;
    let (re, im) = s.response(w);
    let x = s.u * re.hypot(im);
    let phase = -im.atan2(re);
    SteadyPoint {
        f,
        x,
        x_pp: x,
        x_h1: x,
        phase,
        f_h1: s.m_p * w * w * x,
        f_phase: phase,
        m_add: s.m_p,
        c_add: 0.0,
        steady: true,
        spread: 0.0,
        n_periods: 0,
        window_s: 0.0,
        widened: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{FrfModel, Numerator};

    fn paper() -> RigidSystem {
        RigidSystem { m: 2.37, m_p: 0.227, k: 21500.0, c: 7.6, u: 0.0045 }
    }

    /// The amplitude equals Eq. 5 (primary numerator) at M + m_p, computed
    /// independently by the fit's model.
    #[test]
    fn amplitude_is_the_linear_response_of_m_plus_mp() {
        let s = paper();
        let model = FrfModel { k: s.k, u: s.u, c_primary: s.c, numerator: Numerator::Primary };
        for f in [0.5, 3.0, 6.0, 14.5, 30.0] {
            let x = rigid_point(&s, f).x;
            let w = 2.0 * std::f64::consts::PI * f;
            let want = model.amplitude(w, s.m + s.m_p, s.c);
            assert!((x - want).abs() <= 1e-12 * want, "f {f}: {x} vs {want}");
        }
    }

    /// Below resonance z follows u with a small lag; far above, it lags by ~π.
    #[test]
    fn phase_and_acceleration_limits() {
        let s = paper();
        let lo = rigid_point(&s, 0.5);
        assert!(lo.phase.abs() < 0.01 && (lo.x / s.u - 1.0).abs() < 0.01);
        let hi = rigid_point(&s, 30.0);
        assert!(hi.phase > 2.5, "{}", hi.phase);
        // at 0.5 Hz the box barely accelerates; at 30 Hz it exceeds g
        assert!(s.peak_acceleration(0.5) < 0.01 * 9.8 && s.peak_acceleration(30.0) > 9.8);
    }
}
