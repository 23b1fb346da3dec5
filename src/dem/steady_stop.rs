//! The automatic steady-state stop of a run (`time.steady_stop`, issue 6):
//! the rule ([`SteadyStop`], [`StopRule`]) and the watch that applies it to
//! the box's motion sample by sample ([`StopWatch`], fed by
//! [`super::record::run_from`]). The run then ends at the first drive period
//! where the rule holds, `time.duration` staying the upper limit; the
//! steady analysis measures its window back from that end.
//!
//! Two rules:
//! - `blocks` (the first, kept for its cached runs): the mean of the last
//!   `periods` per-period half peak-to-peak amplitudes is within `tolerance`
//!   of the mean of the `periods` before them. It cannot see a transient
//!   that beats against the drive (near resonance the free oscillation at
//!   the natural frequency makes the per-period amplitude rise and fall), nor
//!   one that decays slowly, and stops early on both: on the paper's dense bed
//!   at 2% over 5 periods it missed C_eff by 33% (docs/speed-vs-error.md).
//! - `transient`: estimates how far the analysis window's first harmonic
//!   still is from the steady state. Per cycle j of `cycle` drive periods
//!   ([`DEFAULT_CYCLE`]) the first harmonic of the box motion, Z_j
//!   (z ≈ m + Re Z_j e^(iωt), least squares over the cycle's samples),
//!   follows Z_j = Z∞ + B r^j for a linear system started anywhere: the free
//!   oscillation, sampled once a cycle, decays and turns by the same
//!   complex factor r every cycle. Over the window (the last `window`
//!   fraction of the cycles so far, as the analysis takes it) r is
//!   estimated from successive differences, Z∞ and B by least squares; the
//!   transient's share of the window mean, |B Σr^j|/n, plus two standard
//!   errors of the window mean from the residual scatter (the chaotic bed's
//!   cycle-to-cycle spread), must be within `tolerance` of |Z∞| at
//!   [`CONFIRM`] successive period ends. A growing or undamped transient
//!   (|r| ≥ 1) never passes.

use nalgebra::{Complex, Matrix3, Vector3};
use serde::Serialize;

/// Successive cycle ends at which the `transient` rule must hold before the
/// run stops: one pass can be a coincidence of the residual scatter.
pub const CONFIRM: u32 = 3;

/// Drive periods per harmonic of the `transient` rule: 2, so that a bed that
/// hits the box every other period (period doubling, common in particle
/// dampers: at Lz = 0.087 m and 10 Hz the per-period harmonic alternates in
/// phase by ±0.15 rad) averages out within each harmonic, where one period
/// per harmonic reads the alternation as a transient that never decays.
pub const DEFAULT_CYCLE: u32 = 2;

/// The `transient` rule's window where nothing sets it: the last half, the
/// window of the experiments' 2–8 s runs.
pub const DEFAULT_WINDOW: f64 = 0.5;

/// The automatic steady-state stop (`time.steady_stop`). `duration` stays
/// the upper limit. The recorded tail keeps the length of the planned window
/// [start, duration], ending at the stop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SteadyStop {
    /// Relative tolerance on the amplitude.
    pub tolerance: f64,
    /// `blocks`: periods in each of the two compared blocks; `transient`:
    /// the fewest periods the judged window may hold.
    pub periods: u32,
    /// Earliest stop, s.
    pub min_time: f64,
    /// How steadiness is judged. Not serialised for `blocks`, so runs of the
    /// first rule keep their cache keys.
    #[serde(skip_serializing_if = "StopRule::is_blocks")]
    pub rule: StopRule,
}

/// How [`SteadyStop`] judges steadiness (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopRule {
    /// Two blocks of per-period amplitudes agree.
    Blocks,
    /// The window's remaining transient and scatter are within tolerance.
    Transient {
        /// The judged window: this fraction of the cycles run so far. In an
        /// experiment, the analysis window's `fraction` (set there when
        /// unset); alone (`pdlab sim`), [`DEFAULT_WINDOW`] when unset.
        window: Option<f64>,
        /// Drive periods per harmonic Z_j ([`DEFAULT_CYCLE`]).
        cycle: u32,
    },
}

impl StopRule {
    pub fn is_blocks(&self) -> bool {
        matches!(self, StopRule::Blocks)
    }
}

/// What the `transient` rule makes of a window of per-cycle harmonics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransientEstimate {
    /// The steady first harmonic Z∞ (complex amplitude, m).
    pub steady: Complex<f64>,
    /// The transient's share of the window mean, |B Σ r^j| / n, m.
    pub transient: f64,
    /// Standard error of the window mean from the residual scatter, m.
    pub std_error: f64,
    /// The per-cycle factor r of the transient.
    pub ratio: Complex<f64>,
}

impl TransientEstimate {
    /// (|transient| + 2 SE) / |Z∞|: the rule's measure, to compare with the
    /// tolerance.
    pub fn relative_error(&self) -> f64 {
        (self.transient + 2.0 * self.std_error) / self.steady.norm()
    }
}

/// Fits Z_j = Z∞ + B r^j to a window of per-cycle harmonics `z` (at least
/// four). None where the transient does not decay (|r| ≥ 1 − 1e-3) or the
/// window is too short.
pub fn transient_estimate(z: &[Complex<f64>]) -> Option<TransientEstimate> {
    let n = z.len();
    if n < 4 {
        return None;
    }
    let d: Vec<Complex<f64>> = z.windows(2).map(|w| w[1] - w[0]).collect();
    let den: f64 = d[..d.len() - 1].iter().map(|x| x.norm_sqr()).sum();
    let r = if den > 0.0 { d.windows(2).map(|w| w[0].conj() * w[1]).sum::<Complex<f64>>() / den } else { Complex::new(0.0, 0.0) };
    if r.norm() >= 1.0 - 1e-3 {
        return None;
    }
    // least squares for (Z∞, B) given r: the 2×2 normal equations
    let (mut sp, mut spp, mut sz, mut spz) = (Complex::new(0.0, 0.0), 0.0, Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
    let mut p = Complex::new(1.0, 0.0);
    for &zj in z {
        sp += p;
        spp += p.norm_sqr();
        sz += zj;
        spz += p.conj() * zj;
        p *= r;
    }
    let nf = n as f64;
    let det = nf * spp - sp.norm_sqr();
    if !(det > 0.0) {
        return None;
    }
    let a = (sz * spp - sp * spz) / det;
    let b = (spz * nf - sp.conj() * sz) / det;
    let mut ssr = 0.0;
    let mut p = Complex::new(1.0, 0.0);
    for &zj in z {
        ssr += (zj - a - b * p).norm_sqr();
        p *= r;
    }
    let sigma2 = ssr / (nf - 3.0);
    Some(TransientEstimate { steady: a, transient: (b * sp).norm() / nf, std_error: (sigma2 / nf).sqrt(), ratio: r })
}

/// Per-period amplitudes and harmonics of the box, and the stop test of
/// [`SteadyStop`]. Serialised into checkpoints without its rule, which the
/// resumed run's spec gives back ([`StopWatch::with_rule`]).
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct StopWatch {
    #[serde(skip, default = "unset_rule")]
    rule: SteadyStop,
    omega: f64,
    period: f64,
    next: f64,
    lo: f64,
    hi: f64,
    /// `blocks`: the per-period half peak-to-peak amplitudes.
    amps: Vec<f64>,
    /// `transient`: drive periods per harmonic (0 for `blocks`, which fits
    /// none), the periods of the current cycle so far, and the cycle's
    /// least-squares sums for z = m + a cos ωt + b sin ωt (the normal matrix
    /// of (1, cos, sin) and its right-hand side).
    cycle: u32,
    in_cycle: u32,
    normal: Matrix3<f64>,
    rhs: Vector3<f64>,
    harmonics: Vec<Complex<f64>>,
    passes: u32,
}

/// The rule of a watch read from a checkpoint, until [`StopWatch::with_rule`].
fn unset_rule() -> SteadyStop {
    SteadyStop { tolerance: f64::NAN, periods: 0, min_time: f64::NAN, rule: StopRule::Blocks }
}

impl StopWatch {
    /// The watch with `rule` (that of the run a checkpoint resumes).
    pub fn with_rule(self, rule: SteadyStop) -> Self {
        StopWatch { rule, ..self }
    }

    /// A watch for a drive of `f` Hz.
    pub fn new(rule: SteadyStop, f: f64) -> Self {
        let cycle = match rule.rule {
            StopRule::Transient { cycle, .. } => cycle.max(1),
            StopRule::Blocks => 0,
        };
        StopWatch {
            rule,
            omega: 2.0 * std::f64::consts::PI * f,
            period: 1.0 / f,
            next: 1.0 / f,
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            amps: Vec::new(),
            cycle,
            in_cycle: 0,
            normal: Matrix3::zeros(),
            rhs: Vector3::zeros(),
            harmonics: Vec::new(),
            passes: 0,
        }
    }

    /// Feeds the box position z (m) at time t (s, from the run's start);
    /// true when the run may stop.
    pub fn feed(&mut self, t: f64, z: f64) -> bool {
        if self.cycle == 0 {
            self.lo = self.lo.min(z);
            self.hi = self.hi.max(z);
        } else {
            let (s, c) = (self.omega * t).sin_cos();
            let v = Vector3::new(1.0, c, s);
            self.normal += v * v.transpose();
            self.rhs += v * z;
        }
        if t + 1e-12 < self.next {
            return false;
        }
        self.next += self.period;
        if self.cycle == 0 {
            self.amps.push(0.5 * (self.hi - self.lo));
            (self.lo, self.hi) = (z, z);
            t >= self.rule.min_time && self.blocks_agree()
        } else {
            self.in_cycle += 1;
            if self.in_cycle < self.cycle {
                return false;
            }
            // a cycle holds a whole number of samples only by chance: the
            // least-squares sinusoid, unlike a lock-in sum, does not leak the
            // mean or the e^(+iωt) part into the harmonic where it does not
            let h = self.normal.lu().solve(&self.rhs).map_or(Complex::new(f64::NAN, f64::NAN), |x| Complex::new(x[1], -x[2]));
            self.harmonics.push(h);
            (self.in_cycle, self.normal, self.rhs) = (0, Matrix3::zeros(), Vector3::zeros());
            if t < self.rule.min_time {
                return false;
            }
            self.passes = if self.transient_within() { self.passes + 1 } else { 0 };
            self.passes >= CONFIRM
        }
    }

    /// `blocks`: the last `periods` amplitudes' mean within `tolerance` of
    /// the mean of the `periods` before.
    fn blocks_agree(&self) -> bool {
        let (p, n) = (self.rule.periods as usize, self.amps.len());
        if n < 2 * p {
            return false;
        }
        let last = self.amps[n - p..].iter().sum::<f64>() / p as f64;
        let before = self.amps[n - 2 * p..n - p].iter().sum::<f64>() / p as f64;
        (last - before).abs() <= self.rule.tolerance * last
    }

    /// `transient`: the window of harmonics holds at least four and
    /// `periods` periods, and its estimate is within `tolerance`.
    fn transient_within(&self) -> bool {
        let StopRule::Transient { window, .. } = self.rule.rule else { return false };
        let k = self.harmonics.len();
        let n = ((window.unwrap_or(DEFAULT_WINDOW) * k as f64 + 1e-9).floor() as usize).max(1);
        n >= 4
            && n * self.cycle as usize >= self.rule.periods as usize
            && transient_estimate(&self.harmonics[k - n..]).is_some_and(|e| e.relative_error() <= self.rule.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex<f64> {
        Complex::new(re, im)
    }

    /// An exact decaying transient Z_j = Z∞ + B r^j: Z∞, r and the window
    /// mean's transient share come back to rounding, the scatter to zero.
    #[test]
    fn a_geometric_transient_is_recovered_exactly() {
        let (zinf, b, r) = (c(1.0e-3, -2.0e-3), c(5.0e-4, 3.0e-4), Complex::from_polar(0.93, 0.4));
        let z: Vec<_> = (0..20).map(|j| zinf + b * r.powi(j)).collect();
        let e = transient_estimate(&z).unwrap();
        assert!((e.steady - zinf).norm() < 1e-15, "{:?}", e.steady);
        assert!((e.ratio - r).norm() < 1e-12, "{:?}", e.ratio);
        let want = (0..20).map(|j| b * r.powi(j)).sum::<Complex<f64>>().norm() / 20.0;
        assert!((e.transient / want - 1.0).abs() < 1e-9, "{} vs {want}", e.transient);
        assert!(e.std_error < 1e-15 * zinf.norm(), "{}", e.std_error);
        // a transient that grows, or does not decay, never passes
        let grow: Vec<_> = (0..20).map(|j| zinf + b * (r * 1.2).powi(j)).collect();
        assert!(transient_estimate(&grow).is_none());
        assert!(transient_estimate(&z[..3]).is_none(), "three periods are too few");
    }

    /// Steady harmonics with independent Gaussian scatter σ per component:
    /// the standard error of the window mean is σ√2/√n within 10% (800
    /// periods), and the transient's share is of the order of σ/n, not more.
    #[test]
    fn scatter_sets_the_standard_error() {
        let mut rng = crate::random::Stream::seeded(7);
        let (zinf, sigma, n) = (c(2.0e-3, 1.0e-3), 1.0e-5, 800);
        let z: Vec<_> = (0..n).map(|_| zinf + c(sigma * rng.normal(), sigma * rng.normal())).collect();
        let e = transient_estimate(&z).unwrap();
        let want = sigma * 2f64.sqrt() / (n as f64).sqrt();
        assert!((e.std_error / want - 1.0).abs() < 0.1, "SE {} vs {want}", e.std_error);
        assert!(e.transient < 10.0 * sigma / n as f64 * 10.0, "{}", e.transient);
        assert!((e.steady - zinf).norm() < 4.0 * want, "{:?}", e.steady);
    }

    /// The watch's per-period lock-in of a sampled z = z0 + Re(Z e^(iωt)),
    /// with an offset (the box's sag): exact, though a period is not a whole
    /// number of samples.
    #[test]
    fn the_watch_locks_in_on_each_period() {
        let (f, rate, zh) = (7.3, 4000.0, c(1.0e-3, -4.0e-4));
        let rule = SteadyStop { tolerance: 1e-6, periods: 5, min_time: 0.0, rule: StopRule::Transient { window: Some(0.5), cycle: 1 } };
        let mut w = StopWatch::new(rule, f);
        let om = 2.0 * std::f64::consts::PI * f;
        let mut stopped_at = None;
        for i in 1..(rate as usize * 4) {
            let t = i as f64 / rate;
            let z = -1.2e-3 + (zh * Complex::from_polar(1.0, om * t)).re;
            if w.feed(t, z) {
                stopped_at = Some(t);
                break;
            }
        }
        for h in &w.harmonics {
            assert!((h - zh).norm() < 1e-12 * zh.norm(), "{h} vs {zh}");
        }
        // steady from the start: stops once the window holds `periods` and
        // the rule has held CONFIRM times (10 periods + 2)
        let t = stopped_at.expect("a steady signal stops the run");
        assert!((t * f - 12.0).abs() < 0.01, "stopped at {t} s ({} periods)", t * f);
    }

    /// A bed that hits the box every other period adds a subharmonic (ω/2)
    /// to z: one period per harmonic reads it as an alternation that never
    /// decays (r ≈ −1) and never stops; two (the default cycle) average it
    /// out and stop on the steady state.
    #[test]
    fn a_period_doubled_motion_stops_with_two_periods_a_cycle() {
        let (f, rate) = (10.0, 4000.0);
        let om = 2.0 * std::f64::consts::PI * f;
        let stop_time = |cycle: u32| {
            let rule = SteadyStop { tolerance: 0.01, periods: 10, min_time: 0.0, rule: StopRule::Transient { window: Some(0.5), cycle } };
            let mut w = StopWatch::new(rule, f);
            (1..(rate as usize * 8)).map(|i| i as f64 / rate).find(|&t| w.feed(t, 1.0e-3 * (om * t).cos() + 3.0e-4 * (0.5 * om * t + 0.3).sin()))
        };
        assert_eq!(stop_time(1), None);
        let t = stop_time(2).expect("stops");
        // 10 periods in the window = 5 cycles, 10 cycles run, then CONFIRM
        assert!((t * f - 24.0).abs() < 0.01, "stopped after {} periods", t * f);
    }
}
