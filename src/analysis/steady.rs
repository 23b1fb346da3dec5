//! The steady state of one run (paper §4): the analysis window, the response
//! amplitude X (half peak-to-peak and first harmonic), the first harmonic of
//! F_part, the frequency-by-frequency added mass and damping, and a steadiness
//! flag. Input: a recorded [`TimeSeries`]; output: one [`SteadyPoint`], a row
//! of the `frf` table ([`crate::io::analysis`]) that [`super::fit`] consumes.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::error::AnalysisError;
use super::harmonic::{fit_harmonic, fit_harmonic_interval_mean, half_peak_to_peak, Harmonic};
use crate::dem::record::TimeSeries;

/// Which amplitude feeds the FRF fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Amplitude {
    /// The first harmonic of z against the drive (default). Eq. 5 is the
    /// first-harmonic response of a linear system, and the equivalent linear
    /// system of a nonlinear one (its describing function) is defined by the
    /// first harmonic; it is the amplitude the added-mass estimator uses, and
    /// it is insensitive to impact spikes and to the sampling.
    FirstHarmonic,
    /// Half the peak-to-peak of z over the window: what a time-domain reading
    /// of "the amplitude" gives. Larger than the first harmonic when the
    /// response is not sinusoidal.
    HalfPeakToPeak,
}

/// Where the steady window lies. The paper: the final 10% of 13.12 s, which
/// holds less than one period below 0.77 Hz (and less than two below 1.53 Hz).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindowSpec {
    /// Fraction of the run at its end, in (0, 1]. Default 0.1 (the paper).
    pub fraction: f64,
    /// Fewest whole periods in the window. Default 2: the window is widened
    /// backwards to two periods where the fraction holds fewer, so that the
    /// steadiness check (first half against second half) is always possible.
    /// At the paper's lowest frequencies (0.5–1.5 Hz) the primary system's
    /// transient (2M/C ≤ 0.62 s) has long died out by then.
    pub min_periods: u32,
    /// Fraction of the run, at its end, left out: the window ends at
    /// (1 − skip) × duration. Default 0. Windows at several `skip` of one
    /// long run measure the window-to-window scatter. Not serialised when 0,
    /// so keys of windows without it are unchanged.
    #[serde(skip_serializing_if = "is_zero")]
    pub skip: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Default for WindowSpec {
    fn default() -> Self {
        WindowSpec { fraction: 0.1, min_periods: 2, skip: 0.0 }
    }
}

impl WindowSpec {
    /// The first field that is out of range, as (its name, its value, the
    /// fix), or None: the one rule for `analysis.window` here and for the
    /// experiment's `record` and `analysis.window` keys.
    pub fn invalid_field(&self) -> Option<(&'static str, String, String)> {
        if !(self.fraction > 0.0 && self.fraction <= 1.0) {
            return Some(("fraction", self.fraction.to_string(), "use a fraction of the run in (0, 1], e.g. 0.1".into()));
        }
        if self.min_periods == 0 {
            return Some(("min_periods", "0".into(), "use at least 1 (2 allows the steadiness check)".into()));
        }
        if !(self.skip >= 0.0 && self.skip + self.fraction <= 1.0 + 1e-12) {
            return Some(("skip", self.skip.to_string(), format!("use a fraction ≥ 0 with skip + fraction ≤ 1 (fraction is {})", self.fraction)));
        }
        None
    }
}

impl WindowSpec {
    /// The last `fraction` of a run, at least `min_periods` periods.
    pub fn last(fraction: f64, min_periods: u32) -> Self {
        WindowSpec { fraction, min_periods, skip: 0.0 }
    }
}

/// The window of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Start and end, s.
    pub t0: f64,
    pub t1: f64,
    /// Whole drive periods in it.
    pub n_periods: u32,
    /// True where the fraction held fewer than `min_periods` periods.
    pub widened: bool,
}

/// The steady window of a run of `duration` s driven at `f` Hz: `fraction`
/// of the run trimmed to a whole number of periods (at least `min_periods`),
/// ending at the end of the run, or `skip` × duration before it.
pub fn window(duration: f64, f: f64, spec: &WindowSpec) -> Result<Window, AnalysisError> {
    window_in((0.0, duration), f, spec)
}

/// [`window`] of a run that spans `(start, end)`, s: a run continued from a
/// neighbour's end state starts at its own time origin.
pub fn window_in(span: (f64, f64), f: f64, spec: &WindowSpec) -> Result<Window, AnalysisError> {
    let duration = span.1 - span.0;
    if let Some((field, value, fix)) = spec.invalid_field() {
        return Err(AnalysisError::option(&format!("analysis.window.{field}"), value, &fix));
    }
    if !(f.is_finite() && f > 0.0) {
        return Err(AnalysisError::option("drive.f", f, "the drive frequency must be > 0 Hz"));
    }
    if !(duration.is_finite() && duration > 0.0) {
        return Err(AnalysisError::option("time.duration", duration, "must be > 0 s"));
    }
    let end = span.1 - duration * spec.skip;
    let period = 1.0 / f;
    let mut n = (spec.fraction * duration / period * (1.0 + 1e-12)).floor() as u32;
    let widened = n < spec.min_periods;
    n = n.max(spec.min_periods);
    if n as f64 * period > (end - span.0) * (1.0 + 1e-12) {
        return Err(AnalysisError::option(
            "time.duration",
            duration,
            &format!("the steady window needs {n} periods of {period} s at {f} Hz; run at least {} s", 2.0 * n as f64 * period),
        ));
    }
    Ok(Window { t0: end - n as f64 * period, t1: end, n_periods: n, widened })
}

/// Options of the steady-state analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SteadyOptions {
    pub window: WindowSpec,
    /// The amplitude reported as `x` (and fitted).
    pub amplitude: Amplitude,
    /// A point is steady when X over the first and second halves of the window
    /// differ by at most this fraction of X. Default 0.02.
    pub steady_tol: f64,
    /// Fewest samples per drive period. Default 20.
    pub min_samples_per_period: f64,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        SteadyOptions { window: WindowSpec::default(), amplitude: Amplitude::FirstHarmonic, steady_tol: 0.02, min_samples_per_period: 20.0 }
    }
}

/// The steady state of one run at one drive frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SteadyPoint {
    /// Drive frequency, Hz.
    pub f: f64,
    /// The amplitude chosen by [`SteadyOptions::amplitude`], m.
    pub x: f64,
    /// Half the peak-to-peak of z, m.
    pub x_pp: f64,
    /// First-harmonic amplitude of z, m.
    pub x_h1: f64,
    /// Phase lag of z behind the drive's cos ωt, rad.
    pub phase: f64,
    /// First-harmonic amplitude of F_part, N.
    pub f_h1: f64,
    /// Phase lag of F_part behind cos ωt, rad.
    pub f_phase: f64,
    /// Added mass of the particles at this frequency, kg: F_part,1 = −m_add z̈₁ − c_add ż₁.
    pub m_add: f64,
    /// Added damping of the particles at this frequency, N s/m.
    pub c_add: f64,
    /// |X(first half) − X(second half)| ≤ steady_tol · X.
    pub steady: bool,
    /// |X(first half) − X(second half)| / X (NaN for a one-period window).
    pub spread: f64,
    /// Whole periods in the window.
    pub n_periods: u32,
    /// Window length, s.
    pub window_s: f64,
    /// The window was widened to `min_periods`.
    pub widened: bool,
}

/// Samples with t in [t0, t1) (the half-open range keeps whole periods whole).
fn slice(s: &TimeSeries, t0: f64, t1: f64, tol: f64) -> std::ops::Range<usize> {
    let lo = s.t.partition_point(|&t| t < t0 - tol);
    let hi = s.t.partition_point(|&t| t < t1 - tol);
    lo..hi
}

struct Parts {
    z: Harmonic,
    x_pp: f64,
}

fn parts(s: &TimeSeries, r: std::ops::Range<usize>, omega: f64) -> Result<Parts, AnalysisError> {
    let z = fit_harmonic(&s.t[r.clone()], &s.z[r.clone()], omega)
        .ok_or_else(|| AnalysisError::FitFailed { reason: "singular harmonic fit of z".into() })?;
    Ok(Parts { z, x_pp: half_peak_to_peak(&s.z[r]) })
}

/// The steady state of a run of `duration` s driven at `f` Hz. The series
/// must be uniformly sampled and cover the window.
pub fn steady_point(series: &TimeSeries, duration: f64, f: f64, opts: &SteadyOptions) -> Result<SteadyPoint, AnalysisError> {
    steady_point_in(series, (0.0, duration), f, opts)
}

/// [`steady_point`] of a run that spans `(start, end)`, s.
pub fn steady_point_in(series: &TimeSeries, span: (f64, f64), f: f64, opts: &SteadyOptions) -> Result<SteadyPoint, AnalysisError> {
    if !(opts.steady_tol.is_finite() && opts.steady_tol > 0.0) {
        return Err(AnalysisError::option("analysis.steady_tol", opts.steady_tol, "use a fraction > 0, e.g. 0.02"));
    }
    let w = window_in(span, f, &opts.window)?;
    let t = &series.t;
    if t.len() < 3 {
        return Err(AnalysisError::TooFewPoints { what: "time series".into(), n: t.len(), min: 3, fix: "record the steady window".into() });
    }
    let delta = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    for k in 1..t.len() {
        let d = t[k] - t[k - 1];
        if (d - delta).abs() > 1e-6 * delta {
            return Err(AnalysisError::NonUniformSampling { t: t[k], dt: d, expected: delta });
        }
    }
    if t[0] > w.t0 + delta * (1.0 + 1e-6) || t[t.len() - 1] < w.t1 - 1.5 * delta {
        return Err(AnalysisError::WindowNotCovered { t_start: t[0], t_end: t[t.len() - 1], w_start: w.t0, w_end: w.t1 });
    }
    let per_period = 1.0 / (f * delta);
    if per_period < opts.min_samples_per_period {
        return Err(AnalysisError::Undersampled {
            what: format!("the series at {f} Hz"),
            per_period,
            min: opts.min_samples_per_period,
            suggested: (opts.min_samples_per_period * f).ceil(),
        });
    }
    for (name, v) in [("z", &series.z), ("f_part", &series.f_part)] {
        let r = slice(series, w.t0, w.t1, 0.5 * delta);
        if let Some(k) = r.clone().find(|&k| !v[k].is_finite()) {
            return Err(AnalysisError::NonFinite { what: name.into(), index: k, value: v[k] });
        }
    }
    let omega = 2.0 * PI * f;
    let all = slice(series, w.t0, w.t1, 0.5 * delta);
    let p = parts(series, all.clone(), omega)?;
    let fh = fit_harmonic_interval_mean(&series.t[all.clone()], &series.f_part[all], omega, delta)
        .ok_or_else(|| AnalysisError::FitFailed { reason: "singular harmonic fit of f_part".into() })?;
    let x_h1 = p.z.amplitude();
    if !(x_h1 > 0.0) {
        return Err(AnalysisError::NoResponse { f, x: x_h1 });
    }
    // F/Z = m_add ω² − i ω c_add for F = −m_add z̈ − c_add ż.
    let (zr, zi) = p.z.phasor();
    let (fr, fi) = fh.phasor();
    let den = zr * zr + zi * zi;
    let (hr, hi) = ((fr * zr + fi * zi) / den, (fi * zr - fr * zi) / den);
    let choose = |q: &Parts| match opts.amplitude {
        Amplitude::FirstHarmonic => q.z.amplitude(),
        Amplitude::HalfPeakToPeak => q.x_pp,
    };
    let x = choose(&p);
    let spread = if w.n_periods >= 2 {
        let half = (w.n_periods / 2) as f64 / f;
        let a = parts(series, slice(series, w.t0, w.t0 + half, 0.5 * delta), omega)?;
        let b = parts(series, slice(series, w.t1 - half, w.t1, 0.5 * delta), omega)?;
        (choose(&a) - choose(&b)).abs() / x
    } else {
        f64::NAN
    };
    Ok(SteadyPoint {
        f,
        x,
        x_pp: p.x_pp,
        x_h1,
        phase: p.z.phase(),
        f_h1: fh.amplitude(),
        f_phase: fh.phase(),
        m_add: hr / (omega * omega),
        c_add: -hi / omega,
        steady: spread <= opts.steady_tol,
        spread,
        n_periods: w.n_periods,
        window_s: w.t1 - w.t0,
        widened: w.widened,
    })
}
