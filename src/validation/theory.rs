//! Independent references: the dimensionless viscoelastic collision
//! ξ'' = −(ξ^{3/2} + D ξ' √ξ), ξ(0) = 0, ξ'(0) = 1, integrated with classical
//! RK4 at a step far finer than any DEM step and refined until it converges.
//! Its exit speed is the restitution ε(D) of the Hertz–Kuwabara–Kono law, with
//! D = (γ_n/k_n)(k_n/m_eff)^{2/5} v^{1/5} (Ramírez et al. 1999 for the
//! unclamped law; Schwager & Pöschel 2008 for the clamped one, where the
//! contact ends when the force vanishes and the spheres then fly apart).

/// The dissipation parameter D of a collision at impact speed `v`, m/s.
pub fn damping_parameter(gamma_n: f64, kn: f64, m_eff: f64, v: f64) -> f64 {
    gamma_n / kn * (kn / m_eff).powf(0.4) * v.powf(0.2)
}

fn accel(x: f64, v: f64, d: f64, clamp: bool) -> f64 {
    let x = x.max(0.0);
    let s = x.sqrt();
    let f = x * s + d * v * s;
    if clamp {
        -f.max(0.0)
    } else {
        -f
    }
}

fn integrate(d: f64, clamp: bool, h: f64) -> f64 {
    let (mut x, mut v) = (0.0f64, 1.0f64);
    let mut t = 0.0;
    loop {
        let (k1x, k1v) = (v, accel(x, v, d, clamp));
        let (k2x, k2v) = (v + 0.5 * h * k1v, accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v, d, clamp));
        let (k3x, k3v) = (v + 0.5 * h * k2v, accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v, d, clamp));
        let (k4x, k4v) = (v + h * k3v, accel(x + h * k3x, v + h * k3v, d, clamp));
        let xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += h;
        if xn <= 0.0 && t > h {
            // linear interpolation of the exit speed at ξ = 0
            let w = x / (x - xn);
            return -(v + w * (vn - v));
        }
        x = xn;
        v = vn;
        if t > 100.0 {
            return f64::NAN;
        }
    }
}

/// Restitution ε(D), converged to about 1e-9 (step halved until two
/// successive results agree).
pub fn restitution(d: f64, clamp: bool) -> f64 {
    let mut h = 1e-3;
    let mut prev = integrate(d, clamp, h);
    for _ in 0..8 {
        h *= 0.5;
        let e = integrate(d, clamp, h);
        if (e - prev).abs() < 1e-9 {
            return e;
        }
        prev = e;
    }
    prev
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elastic_limit_and_small_d_expansion() {
        assert!((restitution(0.0, true) - 1.0).abs() < 1e-8);
        // Schwager & Pöschel 2008 leading terms: ε ≈ 1 − 1.153 D + 0.798 D²
        let d = 0.01;
        let e = restitution(d, true);
        assert!((e - (1.0 - 1.153 * d + 0.798 * d * d)).abs() < 2e-5, "{e}");
        // the unclamped law dissipates more (attraction at the end)
        assert!(restitution(0.1, false) < restitution(0.1, true));
    }
}
