//! The FRF fit (paper §4, Eq. 5): least squares of X(ω) for M_eff and C_eff
//! with K and U fixed, by argmin's Gauss–Newton with a backtracking (Armijo)
//! line search. This is the one module that uses argmin.
//!
//! - Parameters are solved for as θ = (ln M_eff/M_s, ln C_eff/C_s), which keeps
//!   both positive; residuals are (X_model − X)/U, unweighted as in the paper
//!   (`Weights::Uniform`), or each weighted by the frequency interval its point
//!   stands for (`Weights::Spacing`): on a grid dense only near the resonance,
//!   the fit then approximates the unweighted fit on a uniform grid (the sum
//!   of squares becomes a quadrature of ∫ r² df). On a uniform grid the two
//!   are the same fit.
//! - The start, unless given: M_eff from the peak frequency (parabola through
//!   the largest point and its neighbours), C_eff from the peak height
//!   (Eq. 5 at resonance), then the best of a coarse log grid around it.
//! - Standard errors in (M_eff, C_eff) at the optimum, the sandwich
//!   σ̂² A⁻¹BA⁻¹ with A = JᵀWJ, B = JᵀW²J and σ̂² = Σ r²/ν, ν = n − 4 +
//!   tr(A⁻¹BA⁻¹ JᵀJ); with uniform weights (all 1) this is s²(JᵀJ)⁻¹,
//!   s² = SSR/(n−2), the asymptotic form.
//!
//! Input: an [`FrfData`] curve (the `frf` table of one (C, Lz)); output: a
//! [`FitResult`], one row of the `fits` table.

use std::f64::consts::PI;

use argmin::core::{
    CostFunction, Error as ArgminError, Executor, Jacobian, LineSearch, Operator, Problem as ArgminProblem, Solver,
    State, TerminationReason, TerminationStatus, KV,
};
use argmin::solver::gaussnewton::GaussNewtonLS;
use argmin::solver::linesearch::condition::ArmijoCondition;
use argmin::solver::linesearch::BacktrackingLineSearch;
use nalgebra::{DMatrix, DVector, Matrix2, Vector2};
use serde::Serialize;

use super::error::AnalysisError;
use super::model::{FrfModel, Numerator};

/// One FRF curve: amplitudes X (m) at drive frequencies f (Hz).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FrfData {
    pub f: Vec<f64>,
    pub x: Vec<f64>,
}

/// How the residuals of the fit are weighted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Weights {
    /// Every point counts the same, as in the paper. Default.
    #[default]
    Uniform,
    /// Each point by the frequency interval it stands for: half the distance
    /// between its neighbours (the whole distance to its one neighbour at the
    /// ends of the grid), normalised to mean 1. The same as `Uniform` on a
    /// uniform grid.
    Spacing,
}

impl Weights {
    /// The weight of each point of `f` (Hz, any order, distinct, ≥ 2), mean 1.
    pub fn of(self, f: &[f64]) -> Vec<f64> {
        let n = f.len();
        if self == Weights::Uniform || n < 2 {
            return vec![1.0; n];
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| f[a].total_cmp(&f[b]));
        let mut w = vec![0.0; n];
        for k in 0..n {
            let width = if k == 0 {
                f[order[1]] - f[order[0]]
            } else if k + 1 == n {
                f[order[n - 1]] - f[order[n - 2]]
            } else {
                0.5 * (f[order[k + 1]] - f[order[k - 1]])
            };
            w[order[k]] = width;
        }
        let mean = w.iter().sum::<f64>() / n as f64;
        w.iter().map(|x| x / mean).collect()
    }
}

/// Options of the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    pub model: FrfModel,
    /// How the residuals are weighted. Default uniform (the paper).
    pub weights: Weights,
    /// A start (M_eff kg, C_eff N s/m) instead of the automatic one.
    pub start: Option<(f64, f64)>,
    /// Iteration limit of the Gauss–Newton solver. Default 200.
    pub max_iters: u64,
}

impl FitOptions {
    pub fn new(model: FrfModel) -> Self {
        FitOptions { model, weights: Weights::Uniform, start: None, max_iters: 200 }
    }
}

/// The fitted equivalent system of one FRF curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitResult {
    /// Effective mass, kg, and its asymptotic standard error (the sandwich
    /// form s² A⁻¹BA⁻¹ of weighted least squares, s²(JᵀJ)⁻¹ when uniform).
    pub m_eff: f64,
    pub m_eff_se: f64,
    /// Effective damping, N s/m, and its asymptotic standard error.
    pub c_eff: f64,
    pub c_eff_se: f64,
    /// √(Σ w r²/n), m, with the weights of mean 1 (√(SSR/n) when uniform).
    pub rms_residual: f64,
    pub n_points: usize,
    pub iterations: u64,
    /// Why the solver stopped (argmin's termination reason; "stalled: …"
    /// where argmin reported convergence at a point that is not stationary).
    pub termination: String,
    /// The solver reported convergence and the gradient is nil there.
    pub converged: bool,
    /// The start the solver was given (M kg, C N s/m).
    pub start: (f64, f64),
}

/// Checks a curve: ≥ 3 points, finite, f > 0 and distinct, x ≥ 0, not all zero.
pub fn check_data(d: &FrfData) -> Result<(), AnalysisError> {
    if d.f.len() != d.x.len() {
        return Err(AnalysisError::BadData {
            what: "the lengths of f and x".into(),
            value: format!("{} f, {} x", d.f.len(), d.x.len()),
            fix: "give one amplitude per frequency".into(),
        });
    }
    if d.f.len() < 3 {
        return Err(AnalysisError::TooFewPoints {
            what: "FRF curve".into(),
            n: d.f.len(),
            min: 3,
            fix: "two parameters need at least three frequencies; add frequencies to the sweep".into(),
        });
    }
    for (name, v) in [("f", &d.f), ("x", &d.x)] {
        if let Some(i) = v.iter().position(|v| !v.is_finite()) {
            return Err(AnalysisError::NonFinite { what: name.into(), index: i, value: v[i] });
        }
    }
    if let Some(i) = d.f.iter().position(|&f| f <= 0.0) {
        return Err(AnalysisError::NonPositiveFrequency { index: i, value: d.f[i] });
    }
    if let Some(i) = d.x.iter().position(|&x| x < 0.0) {
        return Err(AnalysisError::BadData { what: format!("amplitude x[{i}]"), value: d.x[i].to_string(), fix: "amplitudes are ≥ 0; pass |X|".into() });
    }
    if d.x.iter().all(|&x| x == 0.0) {
        return Err(AnalysisError::AllZero);
    }
    let mut order: Vec<usize> = (0..d.f.len()).collect();
    order.sort_by(|&a, &b| d.f[a].total_cmp(&d.f[b]).then(a.cmp(&b)));
    for w in order.windows(2) {
        if d.f[w[0]] == d.f[w[1]] {
            return Err(AnalysisError::DuplicateFrequency { value: d.f[w[0]], first: w[0], second: w[1] });
        }
    }
    Ok(())
}

/// The least-squares problem in θ = (ln M/M_s, ln C/C_s).
struct Problem<'a> {
    omega: Vec<f64>,
    x: &'a [f64],
    /// √ of each point's weight.
    sw: Vec<f64>,
    model: FrfModel,
    scale: (f64, f64),
}

impl Problem<'_> {
    fn params(&self, th: &DVector<f64>) -> (f64, f64) {
        (self.scale.0 * th[0].exp(), self.scale.1 * th[1].exp())
    }
    fn ssr(&self, m: f64, c: f64) -> f64 {
        self.omega.iter().zip(self.x).zip(&self.sw).map(|((&w, &x), &s)| ((self.model.amplitude(w, m, c) - x) * s).powi(2)).sum()
    }
}

impl Operator for Problem<'_> {
    type Param = DVector<f64>;
    type Output = DVector<f64>;
    fn apply(&self, th: &DVector<f64>) -> Result<DVector<f64>, ArgminError> {
        let (m, c) = self.params(th);
        Ok(DVector::from_iterator(
            self.x.len(),
            self.omega.iter().zip(self.x).zip(&self.sw).map(|((&w, &x), &s)| (self.model.amplitude(w, m, c) - x) * s / self.model.u),
        ))
    }
}

impl Jacobian for Problem<'_> {
    type Param = DVector<f64>;
    type Jacobian = DMatrix<f64>;
    fn jacobian(&self, th: &DVector<f64>) -> Result<DMatrix<f64>, ArgminError> {
        let (m, c) = self.params(th);
        let mut j = DMatrix::zeros(self.x.len(), 2);
        for (i, &w) in self.omega.iter().enumerate() {
            let (_, dm, dc) = self.model.amplitude_and_gradient(w, m, c);
            j[(i, 0)] = dm * m * self.sw[i] / self.model.u;
            j[(i, 1)] = dc * c * self.sw[i] / self.model.u;
        }
        Ok(j)
    }
}

impl CostFunction for Problem<'_> {
    type Param = DVector<f64>;
    type Output = f64;
    fn cost(&self, th: &DVector<f64>) -> Result<f64, ArgminError> {
        let (m, c) = self.params(th);
        Ok(self.ssr(m, c).sqrt() / self.model.u)
    }
}

/// A line search whose steps in θ are at most `max_step` long (a factor
/// e^max_step in either parameter): from a far start, an uncapped Gauss–Newton
/// step can leap onto a plateau (say M_eff → ∞, where X → 0 and JᵀJ is
/// singular) that the Armijo test accepts. Near the optimum the steps are
/// short and the cap does nothing, so convergence stays quadratic.
#[derive(Clone)]
struct CappedStep<L> {
    inner: L,
    max_step: f64,
}

impl<L: LineSearch<DVector<f64>, f64>> LineSearch<DVector<f64>, f64> for CappedStep<L> {
    fn search_direction(&mut self, d: DVector<f64>) {
        let n = d.norm();
        self.inner.search_direction(if n > self.max_step { d * (self.max_step / n) } else { d });
    }
    fn initial_step_length(&mut self, alpha: f64) -> Result<(), ArgminError> {
        self.inner.initial_step_length(alpha)
    }
}

impl<O, I: State, L: Solver<O, I>> Solver<O, I> for CappedStep<L> {
    fn name(&self) -> &str {
        "backtracking line search with a capped step"
    }
    fn init(&mut self, problem: &mut ArgminProblem<O>, state: I) -> Result<(I, Option<KV>), ArgminError> {
        self.inner.init(problem, state)
    }
    fn next_iter(&mut self, problem: &mut ArgminProblem<O>, state: I) -> Result<(I, Option<KV>), ArgminError> {
        self.inner.next_iter(problem, state)
    }
    fn terminate(&mut self, state: &I) -> TerminationStatus {
        self.inner.terminate(state)
    }
}

/// The automatic start: peak frequency and height, then a coarse log grid.
pub fn robust_start(d: &FrfData, model: &FrfModel) -> (f64, f64) {
    let mut order: Vec<usize> = (0..d.f.len()).collect();
    order.sort_by(|&a, &b| d.f[a].total_cmp(&d.f[b]));
    let f: Vec<f64> = order.iter().map(|&i| d.f[i]).collect();
    let x: Vec<f64> = order.iter().map(|&i| d.x[i]).collect();
    let k = (0..x.len()).fold(0, |b, i| if x[i] > x[b] { i } else { b });
    let (mut f_pk, mut x_pk) = (f[k], x[k]);
    if k > 0 && k + 1 < x.len() {
        // parabola through the three points (unequal spacing)
        let (x0, x1, x2) = (f[k - 1], f[k], f[k + 1]);
        let (y0, y1, y2) = (x[k - 1], x[k], x[k + 1]);
        let den = (x0 - x1) * (x0 - x2) * (x1 - x2);
        let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
        let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
        if a < 0.0 {
            let v = -b / (2.0 * a);
            if v > x0 && v < x2 {
                f_pk = v;
                let c = y1 - a * x1 * x1 - b * x1;
                x_pk = x_pk.max(a * v * v + b * v + c);
            }
        }
    }
    let w = 2.0 * PI * f_pk;
    let m0 = model.k / (w * w);
    let r = x_pk / model.u;
    let c0 = if r > 1.0 + 1e-6 {
        match model.numerator {
            Numerator::Effective => model.k / (w * (r * r - 1.0).sqrt()),
            Numerator::Primary => (model.k.powi(2) + (model.c_primary * w).powi(2)).sqrt() / (w * r),
        }
    } else {
        2.0 * (model.k * m0).sqrt()
    };
    // coarse grid: M × 2^(−1..1), C × 10^(−1..1)
    let omega: Vec<f64> = d.f.iter().map(|f| 2.0 * PI * f).collect();
    let p = Problem { sw: vec![1.0; omega.len()], omega, x: &d.x, model: *model, scale: (1.0, 1.0) };
    let mut best = (p.ssr(m0, c0), m0, c0);
    for i in -4..=4 {
        for j in -4..=4 {
            let (m, c) = (m0 * 2f64.powf(i as f64 / 4.0), c0 * 10f64.powf(j as f64 / 4.0));
            let s = p.ssr(m, c);
            if s < best.0 {
                best = (s, m, c);
            }
        }
    }
    (best.1, best.2)
}

/// Standard errors, the weighted SSR and stationarity at (M, C).
struct Stats {
    m_se: f64,
    c_se: f64,
    ssr_w: f64,
    stationary: bool,
}

fn statistics(omega: &[f64], x_obs: &[f64], weights: &[f64], model: &FrfModel, m: f64, c: f64) -> Stats {
    // standard errors in (M, C), residuals in metres. Weights that are not
    // inverse variances (spacing weights are quadrature weights) need the
    // sandwich covariance of weighted least squares under even noise σ²:
    // Cov = σ² A⁻¹ B A⁻¹, A = JᵀWJ, B = JᵀW²J, and σ̂² = Σr² / ν with
    // ν = E[Σr²]/σ² = n − 2 tr H + tr HᵀH = n − 4 + tr(A⁻¹BA⁻¹ G), G = JᵀJ,
    // H = JA⁻¹JᵀW. With W = I this is s²(JᵀJ)⁻¹, s² = SSR/(n − 2).
    let n = x_obs.len();
    let (mut a, mut b, mut g2) = (Matrix2::zeros(), Matrix2::zeros(), Matrix2::zeros());
    let (mut ssr_w, mut ssr) = (0.0, 0.0);
    let mut grad = Vector2::zeros();
    for ((&w, &x), &wt) in omega.iter().zip(x_obs).zip(weights) {
        let (xm, dm, dc) = model.amplitude_and_gradient(w, m, c);
        let g = Vector2::new(dm, dc);
        let gg = g * g.transpose();
        a += wt * gg;
        b += wt * wt * gg;
        g2 += gg;
        ssr_w += wt * (xm - x).powi(2);
        ssr += (xm - x).powi(2);
        grad += wt * (xm - x) * g;
    }
    let (m_se, c_se) = match a.try_inverse() {
        Some(ai) if n > 2 => {
            let cov_unit = ai * b * ai;
            let dof = n as f64 - 4.0 + (cov_unit * g2).trace();
            let s2 = ssr / dof;
            ((s2 * cov_unit[(0, 0)]).sqrt(), (s2 * cov_unit[(1, 1)]).sqrt())
        }
        Some(_) => (f64::NAN, f64::NAN),
        None => (f64::INFINITY, f64::INFINITY),
    };
    // argmin stops when the cost stops changing, which a plateau or a
    // vanishing line-search step does as well as a minimum: call it converged
    // only where the gradient of the weighted SSR is also nil relative to the
    // residual and the Jacobian, |Σ w r ∇X| ≤ 1e-6 √(Σ w r²) √(Σ w |∇X|²)
    // per parameter; residuals at the rounding level (an exact fit, whose
    // residuals are noise with no direction) count as nil
    let x_max = x_obs.iter().cloned().fold(0.0, f64::max);
    let exact = (ssr_w / n as f64).sqrt() <= 1e-12 * x_max;
    let stationary = exact || (0..2).all(|k| grad[k].abs() <= 1e-6 * ssr_w.sqrt() * a[(k, k)].sqrt());
    Stats { m_se, c_se, ssr_w, stationary }
}

/// Fits Eq. 5 to one FRF curve.
pub fn fit_frf(d: &FrfData, opts: &FitOptions) -> Result<FitResult, AnalysisError> {
    check_data(d)?;
    let model = opts.model;
    for (field, v) in [("sdof.k", model.k), ("drive.u", model.u)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(AnalysisError::option(field, v, "must be > 0"));
        }
    }
    if model.numerator == Numerator::Primary && !(model.c_primary.is_finite() && model.c_primary >= 0.0) {
        return Err(AnalysisError::option("sdof.c", model.c_primary, "the primary numerator needs C ≥ 0"));
    }
    let start = match opts.start {
        Some((m, c)) if m > 0.0 && c > 0.0 && m.is_finite() && c.is_finite() => (m, c),
        Some((m, c)) => return Err(AnalysisError::option("fit.start", format!("({m}, {c})"), "give a start with M_eff > 0 and C_eff > 0")),
        None => robust_start(d, &model),
    };
    let omega: Vec<f64> = d.f.iter().map(|f| 2.0 * PI * f).collect();
    let weights = opts.weights.of(&d.f);
    let sw: Vec<f64> = weights.iter().map(|w| w.sqrt()).collect();
    let problem = Problem { omega: omega.clone(), x: &d.x, sw, model, scale: start };
    let ls = CappedStep { inner: BacktrackingLineSearch::new(ArmijoCondition::new(1e-4).expect("valid Armijo constant")), max_step: 1.0 };
    let solver = GaussNewtonLS::new(ls).with_tolerance(1e-13).expect("valid tolerance");
    let res = Executor::new(problem, solver)
        .configure(|s| s.param(DVector::zeros(2)).max_iters(opts.max_iters))
        .run()
        .map_err(|e| AnalysisError::FitFailed { reason: e.to_string() })?;
    let state = res.state();
    let th = state.get_best_param().cloned().unwrap_or_else(|| DVector::zeros(2));
    let reason = state.get_termination_reason().cloned();
    let iterations = state.get_iter();
    let (m, c) = (start.0 * th[0].exp(), start.1 * th[1].exp());
    if !(m.is_finite() && c.is_finite()) {
        return Err(AnalysisError::FitFailed { reason: format!("the solver diverged to M_eff = {m}, C_eff = {c}") });
    }
    let n = d.x.len();
    let st = statistics(&omega, &d.x, &weights, &model, m, c);
    let (m_se, c_se, ssr_w, stationary) = (st.m_se, st.c_se, st.ssr_w, st.stationary);
    let solver_converged = matches!(reason, Some(TerminationReason::SolverConverged));
    let converged = solver_converged && stationary;
    let termination = match reason.map(|r| r.text().to_string()) {
        Some(t) if solver_converged && !stationary => format!("stalled: {t} but the gradient is not nil"),
        Some(t) => t,
        None => "unknown".into(),
    };
    Ok(FitResult {
        m_eff: m,
        m_eff_se: m_se,
        c_eff: c,
        c_eff_se: c_se,
        rms_residual: (ssr_w / n as f64).sqrt(),
        n_points: n,
        iterations,
        termination,
        converged,
        start,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Jacobian the solver uses (log parameters, √w, 1/U) against central
    /// differences of the residuals it uses, for both numerators and both
    /// weightings, on an uneven grid: within 1e-6 of the column's largest
    /// entry (differences of step 1e-5 in ln M, ln C are good to ~1e-10).
    #[test]
    fn solver_jacobian_matches_finite_differences() {
        let f: Vec<f64> = [0.5, 2.0, 5.0, 8.0, 12.0, 13.5, 14.2, 14.5, 15.0, 15.3, 16.0, 18.0, 22.0, 30.0].to_vec();
        let x: Vec<f64> = f.iter().map(|f| 1e-3 * (1.0 + (f / 7.0f64).sin().abs())).collect();
        for numerator in [Numerator::Effective, Numerator::Primary] {
            for weights in [Weights::Uniform, Weights::Spacing] {
                let model = FrfModel { k: 21500.0, u: 0.0045, c_primary: 7.6, numerator };
                let sw = weights.of(&f).iter().map(|w| w.sqrt()).collect();
                let p = Problem { omega: f.iter().map(|f| 2.0 * PI * f).collect(), x: &x, sw, model, scale: (2.5, 20.0) };
                let th = DVector::from_vec(vec![0.07, -0.3]);
                let j = p.jacobian(&th).unwrap();
                let h = 1e-5;
                for k in 0..2 {
                    let (mut tp, mut tm) = (th.clone(), th.clone());
                    tp[k] += h;
                    tm[k] -= h;
                    let fd = (p.apply(&tp).unwrap() - p.apply(&tm).unwrap()) / (2.0 * h);
                    let scale = j.column(k).amax();
                    let err = (j.column(k) - &fd).amax();
                    assert!(err <= 1e-6 * scale, "{numerator:?} {weights:?} column {k}: error {err:e} of {scale:e}");
                }
            }
        }
    }

    /// The stationarity test behind `converged`: nil at the minimum (of an
    /// exact and of a noisy curve), not nil 0.1% away from it.
    #[test]
    fn only_the_minimum_is_stationary() {
        let model = FrfModel { k: 21500.0, u: 0.0045, c_primary: 7.6, numerator: Numerator::Effective };
        let f: Vec<f64> = (1..=60).map(|i| 0.5 * i as f64).collect();
        let omega: Vec<f64> = f.iter().map(|f| 2.0 * PI * f).collect();
        let exact: Vec<f64> = omega.iter().map(|&w| model.amplitude(w, 2.6, 12.0)).collect();
        let noisy: Vec<f64> = exact.iter().enumerate().map(|(i, x)| x * (1.0 + 0.01 * ((i * 7919) % 13) as f64 / 13.0)).collect();
        for (name, x, weights) in [("exact", &exact, Weights::Uniform), ("noisy", &noisy, Weights::Spacing)] {
            let w = weights.of(&f);
            let r = fit_frf(&FrfData { f: f.clone(), x: x.clone() }, &FitOptions { weights, ..FitOptions::new(model) }).unwrap();
            assert!(r.converged && statistics(&omega, x, &w, &model, r.m_eff, r.c_eff).stationary, "{name}: {}", r.termination);
            for (m, c) in [(r.m_eff * 1.001, r.c_eff), (r.m_eff, r.c_eff * 1.001)] {
                assert!(!statistics(&omega, x, &w, &model, m, c).stationary, "{name}: ({m}, {c}) is not the minimum");
            }
        }
    }
}
