//! The contact law of the paper, composed of small pure sub-models in the
//! manner of LAMMPS's GRANULAR package: [`normal_elastic`] (Hertz, Eq. 1 first
//! term), [`normal_damping`] (Kuwabara–Kono, Eq. 1 second term) and
//! [`tangential`] (capped viscous friction, Eq. 2). [`evaluate`] combines them
//! for both sphere–sphere and sphere–wall contacts: a wall is the
//! infinite-radius, infinite-mass limit, which only changes the constants in
//! [`ContactConsts`]. Forces come back split into elastic and dissipative parts
//! so the integrator can account energy with its own numbers. Called by
//! [`super::forces`] for every candidate pair in the neighbour lists.

use nalgebra::Vector3;

/// Constants of one kind of contact (sphere–sphere or sphere–wall).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactConsts {
    /// Hertz stiffness k_n, N m⁻³ᐟ².
    pub kn: f64,
    /// Normal damping γ_n, kg s⁻¹ m⁻¹ᐟ².
    pub gamma_n: f64,
    /// Shear damping γ_s, kg s⁻¹ m⁻¹ᐟ².
    pub gamma_s: f64,
    /// Friction coefficient μ_d.
    pub mu: f64,
    /// Clamp the normal force at zero (never attractive).
    pub clamp: bool,
}

/// The force on body i from body j (or a wall) at one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForce {
    /// Elastic normal force magnitude along n, N (≥ 0).
    pub fn_elastic: f64,
    /// Dissipative normal force along n, N (negative while clamped to cancel
    /// the elastic part).
    pub fn_dissipative: f64,
    /// Tangential (friction) force on i, N.
    pub ft: Vector3<f64>,
    /// Power dissipated at the contact, W (≥ 0): F_nd α̇ − F_t·v_t.
    pub dissipation: f64,
    /// Approach speed α̇ = −v_n, m/s (positive while closing).
    pub alpha_dot: f64,
}

impl ContactForce {
    /// Total normal force along n, N.
    #[inline(always)]
    pub fn fn_total(&self) -> f64 {
        self.fn_elastic + self.fn_dissipative
    }
}

/// Hertz elastic force k_n α^{3/2}, N (Eq. 1). `sqrt_alpha` = √α.
#[inline(always)]
pub fn normal_elastic(kn: f64, alpha: f64, sqrt_alpha: f64) -> f64 {
    kn * alpha * sqrt_alpha
}

/// Elastic energy stored at overlap α, J: (2/5) k_n α^{5/2}.
#[inline(always)]
pub fn elastic_energy(kn: f64, alpha: f64) -> f64 {
    0.4 * kn * alpha * alpha * alpha.sqrt()
}

/// Kuwabara–Kono dissipative force γ_n α̇ √α, N (Eq. 1), with α̇ = dα/dt the
/// approach speed (−v_n in the paper's sign).
#[inline(always)]
pub fn normal_damping(gamma_n: f64, alpha_dot: f64, sqrt_alpha: f64) -> f64 {
    gamma_n * alpha_dot * sqrt_alpha
}

/// Capped viscous friction (Eq. 2): −min(γ_s |v_t| √α, μ |F_n|) v̂_t, N.
/// Smooth through v_t = 0 (the viscous branch needs no division).
#[inline(always)]
pub fn tangential(gamma_s: f64, mu: f64, sqrt_alpha: f64, vt: Vector3<f64>, fn_abs: f64) -> Vector3<f64> {
    let c = gamma_s * sqrt_alpha;
    let cap = mu * fn_abs;
    let viscous2 = c * c * vt.norm_squared();
    if viscous2 <= cap * cap {
        -c * vt
    } else {
        -(cap / viscous2.sqrt()) * c * vt
    }
}

/// The full contact law at overlap `alpha` > 0, unit normal `n` pointing from
/// j (or the wall) into i, and relative velocity `vc` of i with respect to j at
/// the contact point, m/s.
#[inline(always)]
pub fn evaluate(c: &ContactConsts, alpha: f64, n: Vector3<f64>, vc: Vector3<f64>) -> ContactForce {
    let sa = alpha.sqrt();
    let vn = vc.dot(&n);
    let alpha_dot = -vn;
    let fe = normal_elastic(c.kn, alpha, sa);
    let mut fd = normal_damping(c.gamma_n, alpha_dot, sa);
    if c.clamp && fe + fd < 0.0 {
        fd = -fe;
    }
    let vt = vc - vn * n;
    let ft = tangential(c.gamma_s, c.mu, sa, vt, (fe + fd).abs());
    ContactForce { fn_elastic: fe, fn_dissipative: fd, ft, dissipation: fd * alpha_dot - ft.dot(&vt), alpha_dot }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn consts() -> ContactConsts {
        ContactConsts { kn: 5.0e9, gamma_n: 3.66e3, gamma_s: 1.098e4, mu: 0.3, clamp: true }
    }

    #[test]
    fn clamped_force_is_never_attractive() {
        let c = consts();
        // separating fast at small overlap: KK damping would pull
        let f = evaluate(&c, 1e-9, Vector3::z(), Vector3::new(0.0, 0.0, 5.0));
        assert!(f.fn_total().abs() < 1e-12 * f.fn_elastic.max(1.0));
        let mut u = c;
        u.clamp = false;
        let g = evaluate(&u, 1e-9, Vector3::z(), Vector3::new(0.0, 0.0, 5.0));
        assert!(g.fn_total() < 0.0);
    }

    #[test]
    fn friction_is_capped_and_opposes_slip() {
        let c = consts();
        let alpha = 1e-6;
        let vc = Vector3::new(3.0, 0.0, -0.1);
        let f = evaluate(&c, alpha, Vector3::z(), vc);
        let cap = c.mu * f.fn_total();
        assert!((f.ft.norm() - cap).abs() <= 1e-12 * cap);
        assert!(f.ft.x < 0.0 && f.ft.y == 0.0 && f.ft.z == 0.0);
        // slow slip: viscous branch γ_s √α v_t
        let f2 = evaluate(&c, alpha, Vector3::z(), Vector3::new(1e-7, 0.0, -0.1));
        assert!((f2.ft.x + c.gamma_s * alpha.sqrt() * 1e-7).abs() < 1e-18);
        assert!(f.dissipation > 0.0 && f2.dissipation > 0.0);
    }
}
