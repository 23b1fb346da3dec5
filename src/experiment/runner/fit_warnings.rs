//! Warnings about fits that did not converge, printed by `pdlab run` after
//! the fit stage: the fits table records every fit as it came out
//! (`termination`, `converged`), and this says in words which curves'
//! numbers are not to be trusted and, where the damping was driven to zero
//! (no point near enough the resonance to bound it), which frequencies to
//! add. Nothing here is written or hashed.

use super::Fits;
use crate::experiment::plan::Plan;

/// C_eff below this share of the primary dashpot (or of 1 N s/m without
/// one) is taken as driven to zero: the log-parameterised fit walks C_eff
/// towards 0 when a smaller damping always fits the points better.
const C_TO_ZERO: f64 = 1e-3;

/// One line per curve with a fit that did not converge, in curve order.
pub(super) fn fit_warnings(plan: &Plan, fitted: &Fits) -> Vec<String> {
    let mut out = Vec::new();
    for (ci, curve) in plan.curves.iter().enumerate() {
        let bad: Vec<(&str, &crate::analysis::FitResult)> = fitted.range((ci, "")..).take_while(|((c, _), _)| *c == ci).filter(|(_, r)| !r.converged).map(|((_, n), r)| (*n, r)).collect();
        // a fitted curve has base motion, so a model
        let (Some(&(_, r)), Some(model)) = (bad.first(), curve.model) else { continue };
        let numerators: Vec<&str> = bad.iter().map(|(n, _)| *n).collect();
        let mut line = format!(
            "{}: the fit ({}) did not converge ({}); its M_eff = {:.4} kg and C_eff = {:.3e} N s/m and their errors are not to be trusted",
            curve.label,
            if numerators.len() > 1 { format!("{} numerators", numerators.join(" and ")) } else { format!("{} numerator", numerators[0]) },
            r.termination,
            r.m_eff,
            r.c_eff
        );
        // an undamped primary measures C_eff against 1 N s/m
        let c_ref = if model.c_primary > 0.0 { model.c_primary } else { 1.0 };
        if r.c_eff < C_TO_ZERO * c_ref {
            let f_res = (model.k / r.m_eff).sqrt() / (2.0 * std::f64::consts::PI);
            let f: Vec<f64> = curve.points.iter().map(|&i| plan.points[i].f).collect();
            let below = f.iter().copied().filter(|&x| x <= f_res).fold(f64::NAN, f64::max);
            let above = f.iter().copied().filter(|&x| x > f_res).fold(f64::NAN, f64::min);
            let around = match (below.is_nan(), above.is_nan()) {
                (false, false) => format!("between {below} and {above} Hz"),
                (false, true) => format!("above {below} Hz, the highest"),
                (true, false) => format!("below {above} Hz, the lowest"),
                (true, true) => "where the curve has no point".into(),
            };
            line += &format!(
                ": C_eff went to zero, so the points do not bound the damping; the resonance, near {f_res:.1} Hz, lies {around}: add frequencies there (drive.f)"
            );
        }
        out.push(line);
    }
    out
}
