//! The discrete element model of the seed paper (§2–3).
//!
//! Data flow: a YAML [`scene`] is read raw and resolved into validated
//! [`params`]; [`deposit`] builds a settled bed (reusable by any box at least as
//! tall as it); [`engine::Simulation`] integrates spheres and the primary mass
//! together with velocity Verlet, its [`forces`] evaluating the [`contact`]
//! law over [`neighbor`] lists; [`handoff`] carries a run's end state to the next
//! frequency; [`record`] samples the time series and the summary that
//! [`crate::io`] writes as Parquet, and [`steady_stop`] may end a run once it
//! is steady.

pub mod checks;
pub mod checkpoint;
pub mod adaptive;
pub mod contact;
pub mod deposit;
pub mod diagnostics;
pub mod engine;
pub mod forces;
pub mod frames;
pub mod error;
pub mod handoff;
pub mod material;
pub mod neighbor;
pub mod pairs;
pub mod params;
pub mod record;
pub mod restitution;
pub mod run;
pub mod scene;
pub mod scene_material;
pub mod scene_pairs;
pub mod scene_keys;
pub mod species;
pub mod start;
pub mod state;
pub mod steady_stop;

pub use diagnostics::{Energy, Velocities};
pub use engine::Simulation;
pub use error::DemError;
pub use params::{ContactLaw, Drive, Material, Params, StiffnessModel};
