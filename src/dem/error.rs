//! Errors of the DEM: every variant names the offending field or quantity, the
//! value, and what to change. Produced by [`super::params`] validation, the
//! pre-run checks in [`super::checks`] and the run-time guards in
//! [`super::engine`].

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum DemError {
    #[error("invalid parameter `{field}` = {value}: {fix}")]
    InvalidParameter { field: String, value: String, fix: String },

    #[error(
        "particles.n = {n} spheres of radius {radius} m do not fit in the {what} ({capacity} fit at random \
         close packing); lower particles.n or particles.radius, or enlarge box.lx, box.ly (or box.lz)"
    )]
    TooManyParticles { n: usize, radius: f64, capacity: usize, what: String },

    #[error(
        "box.lz = {lz} m is lower than the top of the bed (the deposited bed or the given particles.positions: {bed_top} m); \
         use box.lz > {bed_top} or fewer particles"
    )]
    LidBelowBed { lz: f64, bed_top: f64 },

    #[error(
        "time.dt = {dt:e} s is too large: the Hertz contact time at the largest expected impact speed \
         {impact_speed:.3} m/s is {contact_time:.4e} s, only {steps:.1} steps per contact (need at least {min_steps}); \
         use time.dt <= {} s, or raise time.max_impact_speed only if you know impacts stay slower",
        below3(*suggested)
    )]
    TimeStepTooLarge {
        dt: f64,
        contact_time: f64,
        impact_speed: f64,
        steps: f64,
        min_steps: f64,
        suggested: f64,
    },

    #[error(
        "time.dt = {dt:e} s is too large for the tangential damping: its relaxation time is {tau:.4e} s at the \
         largest expected overlap; use time.dt <= {} s", below3(*suggested)
    )]
    FrictionStepTooLarge { dt: f64, tau: f64, suggested: f64 },

    #[error(
        "at t = {t:.6} s particle {particle} overlaps by {overlap_rel:.4} of R = {radius} m (limit {limit}; with \
         particles.species R is the smallest radius): the time step is too large or the grains too soft; reduce \
         time.dt or raise checks.max_overlap"
    )]
    /// `radius`: the R that `checks.max_overlap` is a fraction of, m.
    OverlapTooLarge { t: f64, particle: usize, overlap_rel: f64, limit: f64, radius: f64 },

    #[error("at t = {t:.6} s {what} became non-finite: the integration is unstable; reduce time.dt")]
    NonFinite { t: f64, what: String },

    #[error(
        "at t = {t:.6} s particle {particle} left the box (position {position:?} m in the box frame); \
         the time step is too large for the impact speeds; reduce time.dt"
    )]
    ParticleEscaped { t: f64, particle: usize, position: [f64; 3] },

    #[error(
        "initial positions of particles {i} and {j} overlap by {overlap:e} m; \
         give non-overlapping positions (centre distance >= 2 radius; `particles.positions` \
         may overlap by at most the static overlap of the bed's weight)"
    )]
    OverlappingPositions { i: usize, j: usize, overlap: f64 },

    #[error(
        "initial position of particle {i} {position:?} m is outside the box or cuts a wall; \
         keep every centre at least one radius inside the box"
    )]
    PositionOutsideBox { i: usize, position: [f64; 3] },

    #[error(
        "deposition did not come to rest within deposition.max_time = {max_time} s (largest speed {max_speed:e} m/s, \
         criterion {v_rest:e} m/s); raise deposition.max_time or deposition.v_rest"
    )]
    NotSettled { max_time: f64, max_speed: f64, v_rest: f64 },

    #[error("could not place {n} spheres in a dilute arrangement: random addition stalled after {attempts} attempts, and the jittered lattice of the fill's height has only {capacity} sites; lower deposition.fill_fraction")]
    PlacementFailed { n: usize, attempts: usize, capacity: usize },

    #[error("the run was cancelled at t = {t} s (nothing of it was kept)")]
    Cancelled { t: f64 },

    #[error("checkpoint {path}: {reason}")]
    Checkpoint { path: String, reason: String },
}

impl DemError {
    pub fn invalid(field: &str, value: impl std::fmt::Display, fix: &str) -> Self {
        DemError::InvalidParameter { field: field.to_string(), value: value.to_string(), fix: fix.to_string() }
    }
}

/// `x` > 0 rounded down to three significant digits, in scientific
/// notation: a suggested limit that, copied into a file, still holds.
fn below3(x: f64) -> String {
    if !(x.is_finite() && x > 0.0) {
        return format!("{x:e}");
    }
    let e = x.log10().floor() as i32;
    let m = (x / 10f64.powi(e) * 100.0 * (1.0 + 1e-12)).floor() / 100.0;
    // the mantissa can reach 10.00 only by rounding; it stays below x
    let v = m * 10f64.powi(e);
    if v > x { format!("{:.2e}", (m - 0.01) * 10f64.powi(e)) } else { format!("{v:.2e}") }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_suggested_limit_is_rounded_down() {
        assert_eq!(super::below3(8.145076019682193e-6), "8.14e-6");
        assert_eq!(super::below3(2.774e-6), "2.77e-6");
        assert_eq!(super::below3(1e-4), "1.00e-4");
        for x in [1.999999e-7, 3.33333e-5, 9.9999e-3, 1.2345e2] {
            let s = super::below3(x);
            assert!(s.parse::<f64>().unwrap() <= x, "{s} > {x}");
        }
    }
}
