//! Pre-run checks and the closed-form Hertz results they rest on: the
//! contact time and peak overlap of an elastic Hertz collision (also the
//! references of the validation suite) and the check of δt against them at
//! the largest expected impact speed. Called by [`super::engine::Simulation::new`].

use super::error::DemError;
use super::params::{Drive, Params};

/// Hertz contact time of an elastic head-on collision, s:
/// t_c = 3.21807 (m_eff² / (k_n² v))^{1/5}.
pub fn hertz_contact_time(m_eff: f64, kn: f64, v: f64) -> f64 {
    3.21807 * (m_eff * m_eff / (kn * kn * v)).powf(0.2)
}

/// Peak overlap of an elastic Hertz collision, m: (5 m_eff v² / (4 k_n))^{2/5}.
pub fn hertz_peak_overlap(m_eff: f64, kn: f64, v: f64) -> f64 {
    (5.0 * m_eff * v * v / (4.0 * kn)).powf(0.4)
}

/// Complex steady response Z/U = (k + iωc)/(k − mω² + iωc) of a
/// base-excited mass–spring–dashpot (paper Eq. 3 without particles) to
/// u = U cos ωt, as (re, im); `m` kg, `c` N s/m, `k` N/m, `omega` rad/s.
/// The rigid added mass ([`crate::analysis::rigid`]) and the linear start
/// ([`super::start::linear_orbit`]) both read it.
pub fn base_response(m: f64, c: f64, k: f64, omega: f64) -> (f64, f64) {
    let (nr, ni) = (k, c * omega);
    let (dr, di) = (k - m * omega * omega, c * omega);
    let d2 = dr * dr + di * di;
    ((nr * dr + ni * di) / d2, (ni * dr - nr * di) / d2)
}

/// Steady amplitude ratio X/U of a base-excited mass–spring–dashpot (paper Eq. 5).
pub fn sdof_transmissibility(m: f64, k: f64, c: f64, omega: f64) -> f64 {
    let cw = c * omega;
    ((k * k + cw * cw) / ((k - m * omega * omega).powi(2) + cw * cw)).sqrt()
}

/// Largest impact speed to expect, m/s: twice the largest box speed (the
/// empty-box response at M or M + m_p, whichever is larger), plus free fall
/// over the box height, plus twice the fastest initial particle speed.
pub fn expected_impact_speed(p: &Params, initial_particle_speed: f64) -> f64 {
    if let Some(v) = p.guards.max_impact_speed {
        return v;
    }
    let w = p.drive.omega();
    let v_box = match p.drive {
        Drive::Coupled { u, .. } if u > 0.0 => {
            let mp = p.total_particle_mass();
            let a = sdof_transmissibility(p.sdof.m, p.sdof.k, p.sdof.c, w);
            let b = sdof_transmissibility(p.sdof.m + mp, p.sdof.k, p.sdof.c, w);
            w * u * a.max(b)
        }
        Drive::Shaker { a, .. } => a * w,
        _ => 0.0,
    };
    2.0 * v_box + (2.0 * p.gravity * p.geom.lz).sqrt() + 2.0 * initial_particle_speed
}

/// The shortest Hertz contact time and tangential relaxation time at impact
/// speed `v` over sphere–sphere and sphere–wall contacts (of every species,
/// [`Params::contact_kinds`]), s.
pub fn contact_times(p: &Params, v: f64) -> (f64, f64) {
    let mut tc = f64::INFINITY;
    let mut tau = f64::INFINITY;
    // with species, every pair of them and each against a wall
    for k in p.contact_kinds() {
        let (m_eff, kn) = (k.m_eff, k.consts.kn);
        tc = tc.min(hertz_contact_time(m_eff, kn, v));
        let gs = k.consts.gamma_s * hertz_peak_overlap(m_eff, kn, v).sqrt();
        if gs > 0.0 {
            // tangential relaxation of a sphere (rolling-coupled mass 2/7 m_eff)
            tau = tau.min(2.0 / 7.0 * m_eff / gs);
        }
    }
    (tc, tau)
}

/// The Hertz contact time at the expected impact speed, s: what
/// `time.steps_per_contact` divides (see [`expected_impact_speed`]).
pub fn contact_time(p: &Params, initial_particle_speed: f64) -> Result<f64, DemError> {
    let v = expected_impact_speed(p, initial_particle_speed);
    if !(v.is_finite() && v > 0.0) {
        return Err(DemError::invalid(
            "time.max_impact_speed",
            v,
            "time.steps_per_contact needs a finite impact speed: set time.max_impact_speed",
        ));
    }
    Ok(contact_times(p, v).0)
}

/// Checks δt against the Hertz contact time and the tangential damping time
/// at the expected impact speed (sphere–sphere and sphere–wall, the shorter).
pub fn check_time_step(p: &Params, initial_particle_speed: f64) -> Result<(), DemError> {
    if p.n == 0 {
        // Only the primary mass: resolve its period.
        let w0 = (p.sdof.k / p.sdof.m).sqrt().max(p.drive.omega());
        if p.dt * w0 > 0.05 {
            return Err(DemError::invalid(
                "time.dt",
                p.dt,
                &format!("resolve the oscillation: use time.dt <= {:e} s", 0.05 / w0),
            ));
        }
        return Ok(());
    }
    let v = expected_impact_speed(p, initial_particle_speed);
    if !v.is_finite() {
        return Err(DemError::invalid(
            "time.max_impact_speed",
            v,
            "the undamped resonance gives no bound on the impact speed: set time.max_impact_speed",
        ));
    }
    if v <= 0.0 {
        return Ok(());
    }
    let (tc, tau) = contact_times(p, v);
    let steps = tc / p.dt;
    if steps < p.guards.min_steps_per_contact {
        return Err(DemError::TimeStepTooLarge {
            dt: p.dt,
            contact_time: tc,
            impact_speed: v,
            steps,
            min_steps: p.guards.min_steps_per_contact,
            suggested: tc / p.guards.min_steps_per_contact,
        });
    }
    if p.dt > tau {
        return Err(DemError::FrictionStepTooLarge { dt: p.dt, tau, suggested: tau });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_time_step_passes_and_large_one_fails() {
        let p = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
        check_time_step(&p, 0.0).unwrap();
        let mut q = p.clone();
        q.dt = 2e-6;
        let e = check_time_step(&q, 0.0).unwrap_err();
        assert!(matches!(e, DemError::TimeStepTooLarge { .. }), "{e}");
        assert!(e.to_string().contains("time.dt"));
    }
}
