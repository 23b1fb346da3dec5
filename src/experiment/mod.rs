//! The reproducible experiment runner: a declarative YAML experiment graph
//! (sweep → deposit → DEM runs → steady window → FRF fit → figures) whose
//! stages are cached by content hash.
//!
//! Data flow: [`config`] reads the raw YAML, [`plan`] resolves it into points
//! and curves (`fidelity` lays the chosen preset over it, `selection` finds the
//! published runs, [`regimes`] splits a sweep into parts at different fidelity,
//! [`chain`] the chains of runs that start from their neighbour, `series`
//! the longer runs of published time series), [`stages`] defines each stage as a pure function of its keyed
//! input (keys from [`canon`]), [`runner`] executes the missing ones into the
//! [`cache`] and [`publish`] writes `results/<name>/` ([`compare`] adds the
//! speed-against-error tables of a comparison). [`status`] explains a
//! plan against the cache; [`archive`] bundles the published results.

pub mod archive;
pub mod cache;
pub mod chain;
pub mod compare;
pub mod canon;
pub mod config;
pub mod config_keys;
pub mod estimate;
mod fidelity;
mod figure_plan;
pub mod figures_stage;
pub mod keys;
pub mod lid;
pub mod maintenance;
pub mod plan;
mod point_scene;
pub mod publish;
pub mod regimes;
pub mod resolve;
pub mod runner;
mod run_windows;
mod selection;
mod series;
pub mod stages;
pub mod status;
pub mod sweep;
