//! The optimal box height (paper §5 and conclusions) from the fitted
//! M_eff(Lz) and C_eff(Lz) of one C: the Lz of largest C_eff, and the Lz where
//! M_eff falls through M (the paper proposes the crossing as the better
//! estimator, since C_eff is flat near its maximum). Uncertainties propagate
//! the fits' standard errors linearly; they do not include the spacing of the
//! Lz grid, which a user narrows by adding heights near the estimate.

use serde::Serialize;

use super::error::AnalysisError;

/// One fitted value at one box height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    /// Box height, m.
    pub lz: f64,
    pub value: f64,
    /// Standard error of `value`.
    pub se: f64,
}

/// An estimated box height with its standard uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LzEstimate {
    /// Box height, m.
    pub lz: f64,
    /// Standard uncertainty, m.
    pub se: f64,
}

fn sorted(points: &[CurvePoint], what: &str) -> Result<Vec<CurvePoint>, AnalysisError> {
    if points.len() < 3 {
        return Err(AnalysisError::TooFewPoints { what: what.into(), n: points.len(), min: 3, fix: "fit at least three box heights".into() });
    }
    for (i, p) in points.iter().enumerate() {
        for v in [p.lz, p.value, p.se] {
            if !v.is_finite() {
                return Err(AnalysisError::NonFinite { what: format!("{what} (Lz, value, se)"), index: i, value: v });
            }
        }
    }
    let mut s = points.to_vec();
    s.sort_by(|a, b| a.lz.total_cmp(&b.lz));
    if let Some(w) = s.windows(2).find(|w| w[0].lz == w[1].lz) {
        return Err(AnalysisError::option("box.lz", w[0].lz, "appears twice in one curve; keep one fit per box height"));
    }
    Ok(s)
}

/// Abscissa of the vertex of the parabola through three points.
fn vertex(x: [f64; 3], y: [f64; 3]) -> f64 {
    let (a, b) = ((x[1] - x[0]) * (y[1] - y[2]), (x[1] - x[2]) * (y[1] - y[0]));
    x[1] - 0.5 * ((x[1] - x[0]) * a - (x[1] - x[2]) * b) / (a - b)
}

/// The Lz of largest value: the vertex of the parabola through the largest
/// point and its two neighbours, clamped to their span. An error when the
/// largest point is at either end of the sweep (the maximum is not bracketed).
pub fn lz_of_maximum(points: &[CurvePoint]) -> Result<LzEstimate, AnalysisError> {
    let s = sorted(points, "C_eff(Lz)")?;
    let k = (0..s.len()).fold(0, |b, i| if s[i].value > s[b].value { i } else { b });
    if k == 0 || k + 1 == s.len() {
        return Err(AnalysisError::option(
            "box.lz",
            s[k].lz,
            "the largest C_eff is at the end of the sweep, so its maximum is not bracketed; extend the Lz range",
        ));
    }
    let x = [s[k - 1].lz, s[k].lz, s[k + 1].lz];
    let y = [s[k - 1].value, s[k].value, s[k + 1].value];
    let v = vertex(x, y).clamp(x[0], x[2]);
    let mut var = 0.0;
    for i in 0..3 {
        let h = 1e-6 * (y[i].abs() + s[k - 1 + i].se).max(1e-300);
        let (mut yp, mut ym) = (y, y);
        yp[i] += h;
        ym[i] -= h;
        let g = (vertex(x, yp).clamp(x[0], x[2]) - vertex(x, ym).clamp(x[0], x[2])) / (2.0 * h);
        var += (g * s[k - 1 + i].se).powi(2);
    }
    Ok(LzEstimate { lz: v, se: var.sqrt() })
}

/// Where the curve falls through `level` (M for M_eff(Lz)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Crossing {
    /// The first downward crossing, linearly interpolated.
    pub at: LzEstimate,
    /// Sign changes of value − level along the sweep (1 for a clean crossing).
    pub n_crossings: usize,
}

/// The first Lz where the curve passes from above `level` to at or below it.
/// `Ok(None)` if it never does.
pub fn lz_of_crossing(points: &[CurvePoint], level: f64) -> Result<Option<Crossing>, AnalysisError> {
    let s = sorted(points, "M_eff(Lz)")?;
    let d: Vec<f64> = s.iter().map(|p| p.value - level).collect();
    let n_crossings = d.windows(2).filter(|w| (w[0] > 0.0) != (w[1] > 0.0)).count();
    let Some(i) = (0..s.len() - 1).find(|&i| d[i] > 0.0 && d[i + 1] <= 0.0) else {
        return Ok(None);
    };
    let (x1, x2, d1, d2) = (s[i].lz, s[i + 1].lz, d[i], d[i + 1]);
    let dx = x2 - x1;
    let den = (d1 - d2).powi(2);
    let (g1, g2) = (-dx * d2 / den, dx * d1 / den);
    let se = ((g1 * s[i].se).powi(2) + (g2 * s[i + 1].se).powi(2)).sqrt();
    Ok(Some(Crossing { at: LzEstimate { lz: x1 + dx * d1 / (d1 - d2), se }, n_crossings }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(f: impl Fn(f64) -> f64, se: f64) -> Vec<CurvePoint> {
        [0.042, 0.057, 0.072, 0.087, 0.1095, 0.1225, 0.147, 0.222, 0.372]
            .iter()
            .map(|&lz| CurvePoint { lz, value: f(lz), se })
            .collect()
    }

    #[test]
    fn vertex_of_an_exact_parabola() {
        let p = pts(|lz| 30.0 - 2000.0 * (lz - 0.1) * (lz - 0.1), 0.1);
        let e = lz_of_maximum(&p).unwrap();
        assert!((e.lz - 0.1).abs() < 1e-12, "{}", e.lz);
        assert!(e.se > 0.0 && e.se < 0.01);
    }

    #[test]
    fn the_maximums_uncertainty_matches_a_monte_carlo() {
        // The linear propagation against the scatter of the vertex over
        // 20000 draws of the three values with their standard errors: small
        // errors (the vertex is nearly linear in them) so the two agree within
        // 3% (the scatter of a 20000-draw standard deviation is 0.5%).
        let p = pts(|lz| 30.0 - 2000.0 * (lz - 0.1) * (lz - 0.1), 0.01);
        let e = lz_of_maximum(&p).unwrap();
        let mut rng = crate::random::Stream::seeded(5);
        let n = 20_000;
        let draws: Vec<f64> = (0..n)
            .map(|_| {
                let q: Vec<CurvePoint> = p.iter().map(|c| CurvePoint { value: c.value + c.se * rng.normal(), ..*c }).collect();
                lz_of_maximum(&q).unwrap().lz
            })
            .collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        let sd = (draws.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        assert!((e.se / sd - 1.0).abs() < 0.03, "linear {} vs Monte Carlo {sd}", e.se);
        assert!((mean - e.lz).abs() < 0.1 * sd, "bias {} of sd {sd}", mean - e.lz);
    }

    #[test]
    fn crossing_of_a_line_and_its_uncertainty() {
        let p = pts(|lz| 2.8 - 4.0 * lz, 0.01);
        let c = lz_of_crossing(&p, 2.37).unwrap().unwrap();
        assert!((c.at.lz - 0.43 / 4.0).abs() < 1e-12);
        assert_eq!(c.n_crossings, 1);
        // σ of the root of a line through two points of σ = 0.01, slope 4
        let (x1, x2) = (0.087, 0.1095); // the bracketing heights
        let t = (c.at.lz - x1) / (x2 - x1);
        let expect = 0.01 / 4.0 * ((1.0 - t).powi(2) + t * t).sqrt();
        assert!((c.at.se - expect).abs() < 1e-9 * expect.max(1e-12) + 1e-12, "{} vs {expect}", c.at.se);
        assert!(lz_of_crossing(&p, 0.0).unwrap().is_none());
    }

    #[test]
    fn an_unbracketed_maximum_is_an_error() {
        let p = pts(|lz| lz, 0.1);
        let e = lz_of_maximum(&p).unwrap_err().to_string();
        assert!(e.contains("extend the Lz range"), "{e}");
    }
}
