//! Numerical tools of the steady-state analysis on sampled signals: the
//! first harmonic by least squares (a lock-in that stays exact for any
//! sampling), half the peak-to-peak with sub-sample peaks, and the correction
//! for signals stored as interval means. Used by [`super::steady`].

use nalgebra::{Matrix3, Vector3};

/// y(t) ≈ mean + a cos ωt + b sin ωt = mean + X cos(ωt − φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    pub mean: f64,
    /// Cosine coefficient, units of y.
    pub a: f64,
    /// Sine coefficient, units of y.
    pub b: f64,
}

impl Harmonic {
    /// Amplitude X, units of y.
    pub fn amplitude(&self) -> f64 {
        self.a.hypot(self.b)
    }
    /// Phase lag φ behind cos ωt, rad, in (−π, π].
    pub fn phase(&self) -> f64 {
        self.b.atan2(self.a)
    }
    /// The complex amplitude Y with y = Re(Y e^{iωt}): (re, im) = (a, −b).
    pub fn phasor(&self) -> (f64, f64) {
        (self.a, -self.b)
    }
}

/// Least-squares fit of mean + a cos ωt + b sin ωt to the samples (ω in
/// rad/s). Over whole periods of uniform samples this is the lock-in
/// (demodulation with the mean removed); unlike the lock-in it stays exact for
/// a pure harmonic whatever the sampling. `None` if the normal equations are
/// singular (fewer than three distinct phases).
pub fn fit_harmonic(t: &[f64], y: &[f64], omega: f64) -> Option<Harmonic> {
    let mut ata = Matrix3::zeros();
    let mut aty = Vector3::zeros();
    for (&ti, &yi) in t.iter().zip(y) {
        let (s, c) = (omega * ti).sin_cos();
        let row = Vector3::new(1.0, c, s);
        ata += row * row.transpose();
        aty += row * yi;
    }
    let sol = ata.lu().solve(&aty)?;
    if !sol.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(Harmonic { mean: sol[0], a: sol[1], b: sol[2] })
}

/// The first harmonic of a signal stored as interval means: sample k holds the
/// mean of y over (t_k − δ, t_k]. The mean of cos ωt over that interval is
/// sinc(ωδ/2) cos ω(t_k − δ/2), so the fit runs at the interval centres and
/// divides by the sinc.
pub fn fit_harmonic_interval_mean(t: &[f64], y: &[f64], omega: f64, delta: f64) -> Option<Harmonic> {
    let centres: Vec<f64> = t.iter().map(|ti| ti - 0.5 * delta).collect();
    let h = fit_harmonic(&centres, y, omega)?;
    let x = 0.5 * omega * delta;
    let sinc = if x.abs() < 1e-8 { 1.0 } else { x.sin() / x };
    Some(Harmonic { mean: h.mean, a: h.a / sinc, b: h.b / sinc })
}

/// The extremum of the parabola through three equally spaced samples around
/// sample `k` (its value; `y[k]` at the ends).
fn refined_extremum(y: &[f64], k: usize) -> f64 {
    if k == 0 || k + 1 >= y.len() {
        return y[k];
    }
    let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
    let curv = a - 2.0 * b + c;
    if curv == 0.0 {
        return b;
    }
    b - (c - a) * (c - a) / (8.0 * curv)
}

/// Half the peak-to-peak of y, with each extremum refined by the parabola
/// through its neighbours (error O(h⁴) for a smooth peak instead of O(h²)).
pub fn half_peak_to_peak(y: &[f64]) -> f64 {
    if y.is_empty() {
        return f64::NAN;
    }
    let (mut kmax, mut kmin) = (0, 0);
    for (k, &v) in y.iter().enumerate() {
        if v > y[kmax] {
            kmax = k;
        }
        if v < y[kmin] {
            kmin = k;
        }
    }
    0.5 * (refined_extremum(y, kmax) - refined_extremum(y, kmin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn harmonic_of_a_sampled_cosine_is_exact_for_any_sampling() {
        // 7.3 periods at an awkward sample rate: the LS fit is still exact.
        let w = 2.0 * PI * 3.7;
        let t: Vec<f64> = (0..500).map(|k| 0.4 + k as f64 * 0.00397).collect();
        let y: Vec<f64> = t.iter().map(|t| 0.2 + 1.5 * (w * t - 0.8).cos()).collect();
        let h = fit_harmonic(&t, &y, w).unwrap();
        assert!((h.amplitude() - 1.5).abs() < 1e-12);
        assert!((h.phase() - 0.8).abs() < 1e-12);
        assert!((h.mean - 0.2).abs() < 1e-12);
    }

    #[test]
    fn interval_means_are_corrected() {
        let w = 2.0 * PI * 40.0;
        let d = 1.0 / 500.0; // 12.5 samples per period: sinc = 0.974
        let t: Vec<f64> = (1..=400).map(|k| k as f64 * d).collect();
        // exact interval means of 2 cos(wt - 0.3)
        let y: Vec<f64> = t.iter().map(|t| 2.0 * ((w * t - 0.3).sin() - (w * (t - d) - 0.3).sin()) / (w * d)).collect();
        let h = fit_harmonic_interval_mean(&t, &y, w, d).unwrap();
        assert!((h.amplitude() - 2.0).abs() < 1e-10, "{}", h.amplitude());
        assert!((h.phase() - 0.3).abs() < 1e-10);
    }

    #[test]
    fn peak_refinement_beats_the_raw_maximum() {
        let y: Vec<f64> = (0..40).map(|k| (2.0 * PI * (k as f64 + 0.37) / 20.0).cos()).collect();
        let raw = 0.5 * (y.iter().cloned().fold(f64::MIN, f64::max) - y.iter().cloned().fold(f64::MAX, f64::min));
        let refined = half_peak_to_peak(&y);
        assert!((refined - 1.0).abs() < 2e-4, "{refined}");
        assert!((refined - 1.0).abs() < 0.1 * (raw - 1.0).abs());
    }
}
