//! The restitution of the Hertz–Kuwabara–Kono law (paper Eq. 1) and its
//! inverse: the normal damping γ_n that gives a stated coefficient of
//! restitution at a stated impact speed (`material.restitution`, read by
//! [`super::scene_material`]; the derived γ_n goes into the scene's
//! [`super::material::Material`] like a given one).
//!
//! A head-on collision of reduced mass m_eff and stiffness k_n at speed v,
//! in units of its own time and overlap scales, is the dimensionless
//! ξ'' = −(ξ^{3/2} + D ξ' √ξ), ξ(0) = 0, ξ'(0) = 1, with
//! D = (γ_n/k_n)(k_n/m_eff)^{2/5} v^{1/5} (Ramírez, Pöschel, Brilliantov &
//! Schwager 1999 for the unclamped law; Schwager & Pöschel 2008 for the
//! clamped one, where the contact ends when the force vanishes). Its exit
//! speed is ε(D): one curve for every material, size and speed. It is
//! integrated here with classical RK4, refined until it converges, and
//! inverted by regula falsi; [`crate::validation`] uses the same curve as the
//! reference the engine's own collisions are measured against.

use std::collections::BTreeMap;
use std::sync::{Mutex, OnceLock};

/// The dissipation parameter D of a collision at impact speed `v`, m/s,
/// damping `gamma_n` (kg s⁻¹ m⁻¹ᐟ²), stiffness `kn` (N m⁻³ᐟ²) and reduced
/// mass `m_eff` (kg).
pub fn damping_parameter(gamma_n: f64, kn: f64, m_eff: f64, v: f64) -> f64 {
    gamma_n / kn * (kn / m_eff).powf(0.4) * v.powf(0.2)
}

/// The γ_n, kg s⁻¹ m⁻¹ᐟ², whose collision of `kn`, `m_eff` at `v` has the
/// dissipation parameter `d`: D's definition solved for γ_n.
pub fn gamma_n_of(d: f64, kn: f64, m_eff: f64, v: f64) -> f64 {
    d * kn / ((kn / m_eff).powf(0.4) * v.powf(0.2))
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
/// successive results agree); `clamp`: the normal force clamped at zero.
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

/// The smallest restitution [`damping_for`] inverts: below it the collision
/// lasts so long (D large) that the reference integration is no longer
/// trusted, and a bed of such grains is a paste, not a granular damper.
pub const MIN_RESTITUTION: f64 = 0.05;

/// The D whose restitution ε(D) is `e` (in [[`MIN_RESTITUTION`], 1]):
/// ε(D) within 1e-11 of `e` (the curve itself is converged to about 1e-9),
/// by regula falsi on the decreasing curve. Each
/// answer is kept for the process (it depends on `e` and `clamp` alone),
/// so an experiment of many points inverts each restitution once; the
/// answer is a pure function of its inputs, the same on every call.
pub fn damping_for(e: f64, clamp: bool) -> f64 {
    assert!((MIN_RESTITUTION..=1.0).contains(&e), "restitution {e} outside [{MIN_RESTITUTION}, 1]: the scene reader checks it");
    if e == 1.0 {
        return 0.0;
    }
    static MEMO: OnceLock<Mutex<BTreeMap<(u64, bool), f64>>> = OnceLock::new();
    let memo = MEMO.get_or_init(|| Mutex::new(BTreeMap::new()));
    if let Some(d) = memo.lock().map(|m| m.get(&(e.to_bits(), clamp)).copied()).unwrap_or(None) {
        return d;
    }
    // bracket, then regula falsi with the Illinois rule: ε(D) is smooth and
    // decreasing, so it converges in a few evaluations of the curve
    let f = |d: f64| restitution(d, clamp) - e;
    let (mut lo, mut hi) = (0.0f64, 0.1f64);
    let (mut f_lo, mut f_hi) = (1.0 - e, f(hi));
    while f_hi > 0.0 {
        (lo, f_lo) = (hi, f_hi);
        hi *= 2.0;
        f_hi = f(hi);
    }
    let mut d = hi;
    let mut side = 0i8;
    for _ in 0..200 {
        d = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        let fd = f(d);
        if fd.abs() < 1e-11 || hi - lo < 1e-12 * hi {
            break;
        }
        if fd > 0.0 {
            (lo, f_lo) = (d, fd);
            if side == 1 {
                f_hi *= 0.5;
            }
            side = 1;
        } else {
            (hi, f_hi) = (d, fd);
            if side == -1 {
                f_lo *= 0.5;
            }
            side = -1;
        }
    }
    if let Ok(mut m) = memo.lock() {
        m.insert((e.to_bits(), clamp), d);
    }
    d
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

    #[test]
    fn the_inverse_returns_the_restitution_it_was_given() {
        for clamp in [true, false] {
            for e in [MIN_RESTITUTION, 0.3, 0.6, 0.9, 0.99, 0.999] {
                let d = damping_for(e, clamp);
                assert!(d > 0.0 && (restitution(d, clamp) - e).abs() < 1e-8, "e {e} clamp {clamp}: D {d} gives {}", restitution(d, clamp));
                assert_eq!(damping_for(e, clamp).to_bits(), d.to_bits(), "the kept answer is the computed one");
            }
        }
        assert_eq!(damping_for(1.0, true), 0.0);
        // the clamped law needs more damping for the same restitution
        assert!(damping_for(0.7, true) > damping_for(0.7, false));
    }

    #[test]
    fn gamma_n_of_inverts_the_damping_parameter() {
        let (kn, m, v) = (1.0e10, 1.0e-3, 0.7);
        let d = damping_parameter(3660.0, kn, m, v);
        assert!((gamma_n_of(d, kn, m, v) / 3660.0 - 1.0).abs() < 1e-14);
    }
}
