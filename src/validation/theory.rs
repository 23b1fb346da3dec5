//! Independent references: the dimensionless viscoelastic collision of
//! [`crate::dem::restitution`], ξ'' = −(ξ^{3/2} + D ξ' √ξ), integrated with
//! classical RK4 at a step far finer than any DEM step and refined until it
//! converges. Its exit speed is the restitution ε(D) of the
//! Hertz–Kuwabara–Kono law, with D = (γ_n/k_n)(k_n/m_eff)^{2/5} v^{1/5}
//! (Ramírez et al. 1999 for the unclamped law; Schwager & Pöschel 2008 for
//! the clamped one). It lives in the engine's crate module because the
//! scene reader inverts it (`material.restitution`); the engine's
//! collisions, integrated by velocity Verlet at the run's δt, are what the
//! validation measures against it.

pub use crate::dem::restitution::{damping_parameter, restitution};
