//! The analysis on synthetic signals with known answers and on real DEM runs
//! (the empty box and a sphere riding the floor), plus the hard cases and bad
//! input of the fit. Tolerances are stated at each assertion.

use std::f64::consts::PI;

use pdlab::analysis::fit::{fit_frf, FitOptions, FrfData, Weights};
use pdlab::analysis::model::{FrfModel, Numerator};
use pdlab::analysis::steady::{steady_point, window, Amplitude, SteadyOptions, WindowSpec};
use pdlab::analysis::AnalysisError;
use pdlab::dem::record::{run_scene, RunSpec, TimeSeries};
use pdlab::dem::{Drive, Params};
use pdlab::random::Stream;

mod common;

const K: f64 = 21500.0;
const U: f64 = 0.0045;

fn model(numerator: Numerator) -> FrfModel {
    FrfModel { k: K, u: U, c_primary: 7.6, numerator }
}

fn grid() -> Vec<f64> {
    (1..=60).map(|i| 0.5 * i as f64).collect()
}

fn synthetic(m: &FrfModel, me: f64, ce: f64, f: &[f64]) -> FrfData {
    FrfData { f: f.to_vec(), x: f.iter().map(|&f| m.amplitude(2.0 * PI * f, me, ce)).collect() }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn exact_frf_is_recovered_to_1e_8() {
    for numerator in [Numerator::Effective, Numerator::Primary] {
        let m = model(numerator);
        for &(me, ce) in &[(2.6, 12.0), (2.37, 7.6), (3.1, 60.0), (2.0, 30.0)] {
            let r = fit_frf(&synthetic(&m, me, ce, &grid()), &FitOptions::new(m)).unwrap();
            assert!(r.converged, "{numerator:?} {me} {ce}: {}", r.termination);
            assert!(rel(r.m_eff, me) < 1e-8 && rel(r.c_eff, ce) < 1e-8, "{numerator:?}: {r:?}");
            assert!(r.rms_residual < 1e-10 * U);
        }
    }
}

/// How many of `draws` noisy copies (σ = 0.2 mm, seeded) of the FRF with
/// M_eff = 2.6 kg, C_eff = 12 N s/m hold the truth within ±2 SE: (M_eff, C_eff).
fn coverage(numerator: Numerator, seed: u64, draws: usize) -> (u32, u32) {
    let m = model(numerator);
    let clean = synthetic(&m, 2.6, 12.0, &grid());
    let mut rng = Stream::seeded(seed);
    let (mut hit_m, mut hit_c) = (0, 0);
    for _ in 0..draws {
        let mut d = clean.clone();
        for x in &mut d.x {
            *x = (*x + 2e-4 * rng.normal()).abs();
        }
        let r = fit_frf(&d, &FitOptions::new(m)).unwrap();
        assert!(r.converged);
        hit_m += ((r.m_eff - 2.6).abs() <= 2.0 * r.m_eff_se) as u32;
        hit_c += ((r.c_eff - 12.0).abs() <= 2.0 * r.c_eff_se) as u32;
    }
    (hit_m, hit_c)
}

#[test]
fn standard_errors_cover_the_truth_90_to_99_percent() {
    // 200 noisy draws (σ = 0.2 mm, 0.2% of the peak, 5σ below the smallest X):
    // ±2 SE should hold the truth in ~95% of draws; 90–99% is what a correct
    // SE gives with 200 draws.
    let (hit_m, hit_c) = coverage(Numerator::Effective, 11, 200);
    eprintln!("coverage of ±2 SE over 200 draws: M_eff {hit_m}, C_eff {hit_c}");
    for (name, hits) in [("M_eff", hit_m), ("C_eff", hit_c)] {
        assert!((180..=198).contains(&hits), "{name}: {hits}/200 within 2 SE");
    }
}

#[test]
fn standard_errors_cover_the_truth_over_2000_draws_for_both_numerators() {
    // The 200-draw test above reads 198/200 for M_eff, at its upper bound; its
    // band is the issue's. Over 2000 draws a correct SE gives 95.45% ± 0.47%
    // (binomial), so 93.5–97.0% (-4 σ, +3.3 σ) tells a right SE from one 10%
    // too narrow or too wide (which gives 92.5% or 97.3%), for both numerators.
    for numerator in [Numerator::Effective, Numerator::Primary] {
        let (hit_m, hit_c) = coverage(numerator, 29, 2000);
        eprintln!("{numerator:?}: coverage of ±2 SE over 2000 draws: M_eff {hit_m}, C_eff {hit_c}");
        for (name, hits) in [("M_eff", hit_m), ("C_eff", hit_c)] {
            assert!((1870..=1940).contains(&hits), "{numerator:?} {name}: {hits}/2000 within 2 SE");
        }
    }
}

#[test]
fn weighted_standard_errors_mean_what_they_say() {
    // The published fits weight points by spacing on the uneven grid: the
    // weights are not inverse variances, so the SE must be the sandwich form.
    // 400 draws of even noise (σ = 0.2 mm): ±2 SE holds the truth in 90–99%,
    // and the SE matches the draws' own scatter of the estimates within 15%
    // (the scatter of a 400-draw standard deviation is 3.5%: 4σ). The former
    // s²(JᵀWJ)⁻¹, s² = Σwr²/(n − 2), gives 1.43 (M) and 1.65 (C) here.
    let m = model(Numerator::Effective);
    let clean = synthetic(&m, 2.6, 12.0, &sparse_grid());
    let mut rng = Stream::seeded(12);
    let (mut hit_m, mut hit_c) = (0, 0);
    let (mut est_m, mut est_c, mut se_m, mut se_c) = (Vec::new(), Vec::new(), 0.0, 0.0);
    let draws = 400;
    for _ in 0..draws {
        let mut d = clean.clone();
        for x in &mut d.x {
            *x = (*x + 2e-4 * rng.normal()).abs();
        }
        let r = fit_frf(&d, &FitOptions { weights: Weights::Spacing, ..FitOptions::new(m) }).unwrap();
        assert!(r.converged, "{}", r.termination);
        hit_m += ((r.m_eff - 2.6).abs() <= 2.0 * r.m_eff_se) as u32;
        hit_c += ((r.c_eff - 12.0).abs() <= 2.0 * r.c_eff_se) as u32;
        est_m.push(r.m_eff);
        est_c.push(r.c_eff);
        se_m += r.m_eff_se / draws as f64;
        se_c += r.c_eff_se / draws as f64;
    }
    let sd = |v: &[f64]| {
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
    };
    let (ratio_m, ratio_c) = (se_m / sd(&est_m), se_c / sd(&est_c));
    eprintln!("spacing weights, {draws} draws: ±2 SE holds M_eff {hit_m}, C_eff {hit_c}; mean SE / scatter: M {ratio_m:.3}, C {ratio_c:.3}");
    for (name, hits, ratio) in [("M_eff", hit_m, ratio_m), ("C_eff", hit_c, ratio_c)] {
        assert!((360..=396).contains(&hits), "{name}: {hits}/{draws} within 2 SE");
        assert!((0.85..=1.15).contains(&ratio), "{name}: mean SE / scatter of the estimates = {ratio}");
    }
}

#[test]
fn very_light_damping_with_few_points_near_the_peak() {
    // ζ ≈ 0.001: the half-power band (0.03 Hz) falls between grid points.
    let m = model(Numerator::Effective);
    let r = fit_frf(&synthetic(&m, 2.37, 0.5, &grid()), &FitOptions::new(m)).unwrap();
    eprintln!("light damping: {} iterations, start {:?}, M_eff {:.2e} rel", r.iterations, r.start, rel(r.m_eff, 2.37));
    assert!(r.converged, "{}", r.termination);
    assert!(rel(r.m_eff, 2.37) < 1e-8 && rel(r.c_eff, 0.5) < 1e-8, "{r:?}");
}

/// |X/U| of the primary mass with a tuned absorber (m2, k2, c2) attached.
fn two_peaked(f: &[f64]) -> FrfData {
    absorber(f, 0.4, 15.0, 1.5)
}

/// X of the primary mass with an absorber of mass m2 (kg) tuned to f2 (Hz)
/// with damping c2 (N s/m): two peaks, or a shoulder when m2 is small.
fn absorber(f: &[f64], m2: f64, f2: f64, c2: f64) -> FrfData {
    let (m1, c1, k2) = (2.37, 7.6, m2 * (2.0 * PI * f2).powi(2));
    let x = f
        .iter()
        .map(|&f| {
            let w = 2.0 * PI * f;
            // [K + iwC + k2 + iwc2 − w²m1, −(k2 + iwc2); −(k2 + iwc2), k2 + iwc2 − w²m2] [Z; Y] = [(K + iwC) U; 0]
            let a = (K + k2 - w * w * m1, w * (c1 + c2));
            let b = (-k2, -w * c2);
            let d = (k2 - w * w * m2, w * c2);
            let mul = |p: (f64, f64), q: (f64, f64)| (p.0 * q.0 - p.1 * q.1, p.0 * q.1 + p.1 * q.0);
            let ad = mul(a, d);
            let bb = mul(b, b);
            let det = (ad.0 - bb.0, ad.1 - bb.1);
            let rhs = mul((K, w * c1), (U, 0.0));
            let num = mul(rhs, d);
            (num.0.hypot(num.1)) / det.0.hypot(det.1)
        })
        .collect();
    FrfData { f: f.to_vec(), x }
}

/// The default's grid (experiments/paper.yaml, preset `fast`): 0.5-6 Hz in
/// steps of 0.5, then dense only near the resonance.
fn sparse_grid() -> Vec<f64> {
    let mut f: Vec<f64> = (1..=12).map(|i| 0.5 * i as f64).collect();
    f.extend([8.0, 10.0, 12.0, 13.0, 14.0, 14.5, 15.0, 15.5, 16.0, 17.0, 18.0, 22.0, 30.0]);
    f
}

#[test]
fn spacing_weights_are_the_intervals_and_change_nothing_on_a_uniform_grid() {
    let w = Weights::Spacing.of(&[4.0, 1.0, 2.0]);
    // intervals 1, 1.5, 2 (in f order 1, 2, 4), mean 1.5
    let want = [2.0 / 1.5, 1.0 / 1.5, 1.5 / 1.5];
    assert!(w.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-15), "{w:?}");
    assert!(Weights::Spacing.of(&grid()).iter().all(|&x| (x - 1.0).abs() < 1e-12));
    // on the uniform grid the weighted fit is the paper's fit (to rounding)
    let m = model(Numerator::Effective);
    let d = two_peaked(&grid());
    let u = fit_frf(&d, &FitOptions::new(m)).unwrap();
    let s = fit_frf(&d, &FitOptions { weights: Weights::Spacing, ..FitOptions::new(m) }).unwrap();
    assert!(rel(s.m_eff, u.m_eff) < 1e-9 && rel(s.c_eff, u.c_eff) < 1e-9, "{s:?} vs {u:?}");
    assert!(rel(s.m_eff_se, u.m_eff_se) < 1e-6 && rel(s.rms_residual, u.rms_residual) < 1e-6);
    // exact data on the sparse grid: weights do not bias it
    let e = fit_frf(&synthetic(&m, 2.5, 20.0, &sparse_grid()), &FitOptions { weights: Weights::Spacing, ..FitOptions::new(m) }).unwrap();
    assert!(rel(e.m_eff, 2.5) < 1e-8 && rel(e.c_eff, 20.0) < 1e-8, "{e:?}");
}

/// On an FRF that Eq. 5 cannot follow exactly (a shoulder above the peak, as
/// the chaotic beds near the optimum give), the fit depends on the grid: the
/// spacing weights bring the sparse grid's fit close to the uniform grid's.
#[test]
fn spacing_weights_make_a_sparse_grid_fit_like_the_uniform_one() {
    let m = model(Numerator::Effective);
    for &(m2, f2, c2) in &[(0.06, 17.0, 1.0), (0.1, 16.5, 2.0), (0.08, 13.0, 1.5)] {
        let full = fit_frf(&absorber(&grid(), m2, f2, c2), &FitOptions::new(m)).unwrap();
        let d = absorber(&sparse_grid(), m2, f2, c2);
        let u = fit_frf(&d, &FitOptions::new(m)).unwrap();
        let s = fit_frf(&d, &FitOptions { weights: Weights::Spacing, ..FitOptions::new(m) }).unwrap();
        let (du, ds) = ((u.m_eff - full.m_eff).abs(), (s.m_eff - full.m_eff).abs());
        let (cu, cs) = (rel(u.c_eff, full.c_eff), rel(s.c_eff, full.c_eff));
        eprintln!("absorber ({m2}, {f2}, {c2}): ΔM unweighted {du:.5} kg, weighted {ds:.5} kg; ΔC {cu:.5}, {cs:.5}");
        // measured: the weighted ΔM is 0.50, 0.27 and 0.09 of the unweighted
        // (≤ 0.006 kg), and ΔC stays within 2.3%
        assert!(ds < 0.55 * du && ds < 0.01, "ΔM weighted {ds} vs unweighted {du}");
        assert!(cs < 0.025, "ΔC weighted {cs}");
    }
}

#[test]
fn a_two_peaked_frf_converges_with_a_larger_residual() {
    let m = model(Numerator::Effective);
    let d = two_peaked(&grid());
    let r = fit_frf(&d, &FitOptions::new(m)).unwrap();
    let peak = d.x.iter().cloned().fold(0.0, f64::max);
    assert!(r.converged, "{}", r.termination);
    assert!(r.m_eff > 0.0 && r.c_eff > 0.0 && r.m_eff_se.is_finite() && r.c_eff_se.is_finite());
    eprintln!("two-peaked: rms {:.3e} m, peak {peak:.3e} m, {} iterations", r.rms_residual, r.iterations);
    // one resonance cannot follow two peaks: a residual of several % of the peak
    assert!(r.rms_residual > 0.02 * peak, "rms {} vs peak {peak}", r.rms_residual);
}

#[test]
fn a_far_start_finds_the_same_minimum() {
    let m = model(Numerator::Effective);
    let mut d = synthetic(&m, 2.8, 20.0, &grid());
    let mut rng = Stream::seeded(5);
    for x in &mut d.x {
        *x *= 1.0 + 0.02 * rng.normal();
    }
    let good = fit_frf(&d, &FitOptions::new(m)).unwrap();
    for start in [(28.0, 0.2), (0.3, 2000.0), (2.0, 1.0)] {
        let far = fit_frf(&d, &FitOptions { start: Some(start), ..FitOptions::new(m) }).unwrap();
        eprintln!("far start {start:?}: {} iterations (good start: {})", far.iterations, good.iterations);
        assert!(far.converged, "{start:?}: {}", far.termination);
        assert!(rel(far.m_eff, good.m_eff) < 1e-7 && rel(far.c_eff, good.c_eff) < 1e-7, "{start:?}: {far:?} vs {good:?}");
    }
}

#[test]
fn bad_frf_input_is_named() {
    let m = model(Numerator::Effective);
    let fit = |f: Vec<f64>, x: Vec<f64>| fit_frf(&FrfData { f, x }, &FitOptions::new(m)).unwrap_err();
    assert!(matches!(fit(vec![1.0, 2.0], vec![0.1, 0.2]), AnalysisError::TooFewPoints { n: 2, .. }));
    assert_eq!(fit(vec![1.0, 2.0, 3.0], vec![0.0; 3]), AnalysisError::AllZero);
    assert!(matches!(fit(vec![1.0, 2.0, 3.0], vec![0.1, f64::NAN, 0.1]), AnalysisError::NonFinite { index: 1, .. }));
    assert!(matches!(fit(vec![1.0, -2.0, 3.0], vec![0.1; 3]), AnalysisError::NonPositiveFrequency { index: 1, .. }));
    let e = fit(vec![1.0, 2.0, 1.0], vec![0.1; 3]);
    assert_eq!(e, AnalysisError::DuplicateFrequency { value: 1.0, first: 0, second: 2 });
    assert!(e.to_string().contains("appears twice"));
    // every message names the input, its value and the fix
    let says = |f: Vec<f64>, x: Vec<f64>, words: &[&str]| {
        let e = fit(f, x).to_string();
        for w in words {
            assert!(e.contains(w), "`{w}` not in: {e}");
        }
    };
    says(vec![1.0, 2.0], vec![0.1, 0.2], &["2 points", "at least 3", "add frequencies"]);
    says(vec![1.0, 2.0, 3.0], vec![0.0; 3], &["all amplitudes are zero", "drive"]);
    says(vec![1.0, f64::NAN, 3.0], vec![0.1; 3], &["f[1] = NaN", "not a finite number"]);
    says(vec![1.0, 2.0, 3.0], vec![0.1, f64::INFINITY, 0.1], &["x[1] = inf", "not a finite number"]);
    says(vec![1.0, -2.0, 3.0], vec![0.1; 3], &["f[1] = -2", "> 0"]);
    says(vec![0.0, 2.0, 3.0], vec![0.1; 3], &["f[0] = 0", "> 0"]);
    says(vec![1.0, 2.0, 3.0], vec![0.1, -0.2, 0.1], &["amplitude x[1] = -0.2", "≥ 0"]);
    says(vec![1.0, 2.0, 3.0], vec![0.1, 0.2], &["3 f, 2 x", "one amplitude per frequency"]);
}

/// z = X(t) cos(ωt − φ) + z0 with X(t) = X (1 + growth t), and F_part stored as
/// interval means of −m z̈ − c ż − m g for the steady (growth 0) part.
fn series(f: f64, duration: f64, rate: f64, growth: f64, (m, c): (f64, f64)) -> TimeSeries {
    let (w, x, phi, z0) = (2.0 * PI * f, 0.004, 0.7, 1e-4);
    let d = 1.0 / rate;
    let n = (duration * rate).round() as usize;
    let mut s = TimeSeries::default();
    for k in 0..=n {
        let t = k as f64 * d;
        s.t.push(t);
        s.z.push(x * (1.0 + growth * t) * (w * t - phi).cos() + z0);
        s.zdot.push(-x * w * (w * t - phi).sin());
        s.u.push(U * (w * t).cos());
        // mean over (t − d, t] of m w² x cos(wt − φ) + c w x sin(wt − φ) − m g
        let int_cos = ((w * t - phi).sin() - (w * (t - d) - phi).sin()) / (w * d);
        let int_sin = (-(w * t - phi).cos() + (w * (t - d) - phi).cos()) / (w * d);
        s.f_part.push(m * w * w * x * int_cos + c * w * x * int_sin - m * 9.8);
        s.z_low.push(0.0);
        s.z_high.push(0.0);
        s.ke.push(0.0);
    }
    s
}

#[test]
fn steady_point_of_a_synthetic_response_is_exact() {
    let s = series(7.0, 13.12, 5000.0, 0.0, (0.227, 3.0));
    let p = steady_point(&s, 13.12, 7.0, &SteadyOptions::default()).unwrap();
    assert_eq!(p.n_periods, 9); // floor(1.312 s × 7 Hz)
    assert!(rel(p.x_h1, 0.004) < 1e-9 && (p.phase - 0.7).abs() < 1e-9, "{p:?}");
    assert!(rel(p.x_pp, 0.004) < 1e-6, "x_pp {}", p.x_pp);
    assert!(rel(p.m_add, 0.227) < 1e-8 && rel(p.c_add, 3.0) < 1e-8, "{p:?}");
    assert!(p.steady && p.spread < 1e-9);
    assert_eq!(p.x, p.x_h1);
    let pp = steady_point(&s, 13.12, 7.0, &SteadyOptions { amplitude: Amplitude::HalfPeakToPeak, ..Default::default() }).unwrap();
    assert_eq!(pp.x, pp.x_pp);
}

#[test]
fn a_growing_response_is_flagged_not_dropped() {
    // amplitude growing 2%/s: the halves of a 1.29 s window differ by ~1.3%
    let s = series(7.0, 13.12, 5000.0, 0.02, (0.0, 0.0));
    let opts = SteadyOptions { steady_tol: 0.005, ..Default::default() };
    let p = steady_point(&s, 13.12, 7.0, &opts).unwrap();
    assert!(!p.steady, "{p:?}");
    // the halves (4 periods each) are centred 5 periods apart
    let expect = 0.02 * (5.0 / 7.0) / (1.0 + 0.02 * (13.12 - 4.5 / 7.0));
    assert!(rel(p.spread, expect) < 1e-3, "spread {} vs {expect}", p.spread);
}

#[test]
fn a_one_period_window_is_flagged_not_dropped() {
    // min_periods 1 at 0.5 Hz: the paper's 1.312 s window widens to one
    // 2 s period, which has no halves to compare: spread NaN, not steady
    let s = series(0.5, 13.12, 5000.0, 0.0, (0.227, 3.0));
    let opts = SteadyOptions { window: WindowSpec { min_periods: 1, ..WindowSpec::default() }, ..Default::default() };
    let p = steady_point(&s, 13.12, 0.5, &opts).unwrap();
    assert_eq!((p.n_periods, p.widened), (1, true));
    assert!(p.spread.is_nan() && !p.steady, "{p:?}");
    assert!(rel(p.x_h1, 0.004) < 1e-9, "{p:?}");
}

#[test]
fn windows_below_two_periods_are_widened() {
    let w = window(13.12, 0.5, &WindowSpec::default()).unwrap();
    assert_eq!((w.n_periods, w.widened), (2, true));
    assert!((w.t0 - 9.12).abs() < 1e-12);
    let w = window(13.12, 30.0, &WindowSpec::default()).unwrap();
    assert_eq!((w.n_periods, w.widened), (39, false));
    let e = window(3.0, 0.5, &WindowSpec::default()).unwrap_err().to_string();
    assert!(e.contains("time.duration") && e.contains("run at least"), "{e}");
}

#[test]
fn a_skipped_tail_moves_the_window_back() {
    // 10 s at 1 Hz: 20% of the run ending 10% before its end
    let w = window(10.0, 1.0, &WindowSpec { fraction: 0.2, min_periods: 2, skip: 0.1 }).unwrap();
    assert_eq!(w.n_periods, 2);
    assert!((w.t0 - 7.0).abs() < 1e-12 && (w.t1 - 9.0).abs() < 1e-12, "{w:?}");
    // a run that spans (5, 15) s: the same window 5 s later
    let w = pdlab::analysis::steady::window_in((5.0, 15.0), 1.0, &WindowSpec { fraction: 0.2, min_periods: 2, skip: 0.1 }).unwrap();
    assert!((w.t0 - 12.0).abs() < 1e-12 && (w.t1 - 14.0).abs() < 1e-12, "{w:?}");
    let e = window(10.0, 1.0, &WindowSpec { fraction: 0.5, min_periods: 2, skip: 0.6 }).unwrap_err().to_string();
    assert!(e.contains("analysis.window.skip") && e.contains("skip + fraction ≤ 1"), "{e}");
}

#[test]
fn steady_point_input_errors_are_named() {
    let s = series(7.0, 2.0, 5000.0, 0.0, (0.0, 0.0));
    let e = steady_point(&s, 13.12, 7.0, &SteadyOptions::default()).unwrap_err();
    assert!(matches!(e, AnalysisError::WindowNotCovered { .. }), "{e}");
    let s = series(7.0, 13.12, 100.0, 0.0, (0.0, 0.0));
    let e = steady_point(&s, 13.12, 7.0, &SteadyOptions::default()).unwrap_err();
    assert!(e.to_string().contains("output.sample_rate"), "{e}");
}

fn coupled_run(p: &Params, positions: &[[f64; 3]], duration: f64, f: f64, opts: &SteadyOptions) -> pdlab::analysis::SteadyPoint {
    let w = window(duration, f, &opts.window).unwrap();
    let spec = RunSpec { duration, sample_rate: 20.0 * f.max(50.0), window: (w.t0 - 1e-3, duration), snapshot: false, steady_stop: None, keep_end: false, frames: None };
    let out = run_scene(p, positions, &spec, |_| {}).unwrap();
    steady_point(&out.series, duration, f, opts).unwrap()
}

#[test]
fn empty_box_dem_frf_fits_to_m_and_c() {
    // Real runs of the engine: the fitted system of the empty box is (M, C)
    // within 1e-4, with either numerator, and the particles add nothing.
    let c = 26.3;
    let opts = SteadyOptions { window: WindowSpec::last(0.25, 2), ..Default::default() };
    let f: Vec<f64> = (1..=14).map(|i| 2.0 * i as f64).collect();
    let mut d = FrfData::default();
    for &fi in &f {
        let mut p = Params::paper(0.1225, c, Drive::Coupled { f: fi, u: U });
        p.n = 0;
        p.dt = 1e-5;
        let s = coupled_run(&p, &[], 4.0, fi, &opts);
        assert!(s.steady && s.m_add == 0.0 && s.c_add == 0.0, "{s:?}");
        d.f.push(fi);
        d.x.push(s.x);
    }
    for numerator in [Numerator::Effective, Numerator::Primary] {
        let m = FrfModel { k: K, u: U, c_primary: c, numerator };
        let r = fit_frf(&d, &FitOptions::new(m)).unwrap();
        eprintln!("empty box DEM fit ({numerator:?}): M_eff {:.3e} rel, C_eff {:.3e} rel", rel(r.m_eff, 2.37), rel(r.c_eff, c));
        // measured 2.1e-7 (README); the bound is ten times that
        assert!(rel(r.m_eff, 2.37) < 2e-6 && rel(r.c_eff, c) < 2e-6, "{numerator:?}: {r:?}");
    }
}

#[test]
fn a_sphere_riding_the_floor_adds_its_mass() {
    // One sphere on the floor, U = 0.5 mm so that even the start-up transient
    // (K U / M = 4.5 m/s²) stays below g: it moves with the box, F_part =
    // −m (z̈ + g), and m_add = m within 2e-5, c_add ≈ 0. (At the paper's U the
    // start kicks the sphere off and, nearly elastic, it keeps bouncing.)
    let mut p = Params::paper(0.1225, 26.3, Drive::Coupled { f: 5.0, u: 5e-4 });
    p.n = 1;
    let mass = p.particle_mass();
    let r = p.radius;
    let s = coupled_run(&p, &[[0.018, 0.018, r]], 3.0, 5.0, &SteadyOptions { window: WindowSpec::last(0.3, 2), ..Default::default() });
    eprintln!("riding sphere: m_add/m - 1 = {:.3e}, c_add = {:.3e} N s/m", s.m_add / mass - 1.0, s.c_add);
    // measured 1.9e-6 (README); the bound is ten times that
    assert!(rel(s.m_add, mass) < 2e-5, "m_add {} vs {mass}", s.m_add);
    let w = 2.0 * PI * 5.0;
    assert!(s.c_add.abs() * w < 1e-3 * mass * w * w, "c_add {}", s.c_add);
}


#[test]
fn frf_and_fits_tables_round_trip_through_parquet() {
    use pdlab::io::analysis::{fits_frame, frf_curves, frf_frame, read_fits, read_frf, FitRow, FrfRow};
    let s = series(7.0, 13.12, 5000.0, 0.0, (0.227, 3.0));
    let base = steady_point(&s, 13.12, 7.0, &SteadyOptions::default()).unwrap();
    // rows out of order: the curves come back sorted by (c, lz, f)
    let rows: Vec<FrfRow> = [(26.3, 0.057, 9.0), (7.6, 0.1225, 8.0), (7.6, 0.057, 9.0), (7.6, 0.057, 7.0)]
        .iter()
        .map(|&(c, lz, f)| FrfRow { c, lz, point: pdlab::analysis::SteadyPoint { f, ..base } })
        .collect();
    let dir = common::tmp("tables");
    let path = dir.join("frf.parquet");
    pdlab::io::write_parquet(&path, &mut frf_frame(&rows).unwrap()).unwrap();
    let back = read_frf(&pdlab::io::read_parquet(&path).unwrap()).unwrap();
    assert_eq!(back, rows);
    let curves = frf_curves(&back);
    let keys: Vec<(f64, f64, Vec<f64>)> = curves.iter().map(|(c, lz, d)| (*c, *lz, d.f.clone())).collect();
    assert_eq!(keys, vec![(7.6, 0.057, vec![7.0, 9.0]), (7.6, 0.1225, vec![8.0]), (26.3, 0.057, vec![9.0])]);

    let m = model(Numerator::Primary);
    let fit = fit_frf(&synthetic(&m, 2.6, 12.0, &grid()), &FitOptions::new(m)).unwrap();
    let fits = vec![FitRow { c: 7.6, lz: 0.057, numerator: "primary".into(), fit }];
    let path = dir.join("fits.parquet");
    pdlab::io::write_parquet(&path, &mut fits_frame(&fits).unwrap()).unwrap();
    assert_eq!(read_fits(&pdlab::io::read_parquet(&path).unwrap()).unwrap(), fits);
}
