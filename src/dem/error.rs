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
        "box.lz = {lz} m is lower than the top of the deposited bed ({bed_top} m); \
         use box.lz > {bed_top} or fewer particles"
    )]
    LidBelowBed { lz: f64, bed_top: f64 },

    #[error(
        "time.dt = {dt:e} s is too large: the Hertz contact time at the largest expected impact speed \
         {impact_speed:.3} m/s is {contact_time:e} s, only {steps:.1} steps per contact (need at least {min_steps}); \
         use time.dt <= {suggested:e} s, or raise time.max_impact_speed only if you know impacts stay slower"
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
        "time.dt = {dt:e} s is too large for the tangential damping: its relaxation time is {tau:e} s at the \
         largest expected overlap; use time.dt <= {suggested:e} s"
    )]
    FrictionStepTooLarge { dt: f64, tau: f64, suggested: f64 },

    #[error(
        "at t = {t:.6} s particle {particle} overlaps by {overlap_rel:.4} of its radius (limit {limit}): \
         the time step is too large or the grains too soft; reduce time.dt or raise checks.max_overlap"
    )]
    OverlapTooLarge { t: f64, particle: usize, overlap_rel: f64, limit: f64 },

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

    #[error("could not place {n} spheres in a dilute arrangement after {attempts} attempts; lower deposition.fill_fraction")]
    PlacementFailed { n: usize, attempts: usize },

    #[error("the run was cancelled at t = {t} s (nothing of it was kept)")]
    Cancelled { t: f64 },
}

impl DemError {
    pub fn invalid(field: &str, value: impl std::fmt::Display, fix: &str) -> Self {
        DemError::InvalidParameter { field: field.to_string(), value: value.to_string(), fix: fix.to_string() }
    }
}
