//! pdlab: a particle-damper DEM and reproducible experiment runner.
//!
//! The crate reproduces Sánchez & Pugnaloni, *Effective mass overshoot in single
//! degree of freedom mechanical systems with a particle damper* (J. Sound Vib.).
//! The module tree follows the pipeline:
//! - [`dem`]: the discrete element model — scene, contact law, neighbour lists,
//!   integrator, deposition, recording. Its output (time series, snapshot,
//!   summary) goes to [`io`] and, later, to the analysis stages.
//! - [`io`]: the one place that talks to polars/Parquet.
//! - [`validation`]: physics checks against analytic or independent results,
//!   shared by `cargo test` and `pdlab validate`.
//! - [`mod@bench`]: the speed benchmark behind `pdlab bench` / `make bench`.
//! - [`machine`]: which CPU and build a timing was measured on.
//! - [`random`]: seeded random streams (the one module that uses rand).
//! - [`calibration`]: this machine's DEM speed against the one the cost
//!   prior of `pdlab status` was fitted on, measured in about half a second.

// Deliberate patterns the default clippy set flags:
// - `!(x > 0.0)` rejects NaN with the value, which `x <= 0.0` would let pass;
// - `map_or(true, …)` and `x % n == 0` stay for toolchains older than the
//   `is_none_or` (1.82) and `is_multiple_of` (1.87) that clippy suggests;
// - the runner's result tuples are spelled out where they are built.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::unnecessary_map_or, clippy::manual_is_multiple_of, clippy::type_complexity)]

pub mod analysis;
pub mod bench;
pub mod calibration;
pub mod dem;
pub mod experiment;
pub mod figures;
pub mod io;
pub mod keydoc;
pub mod machine;
pub mod random;
pub mod suggest;
pub mod validation;

/// The code version written into caches, manifests and archives: the crate
/// version and the git commit it was built from (`-dirty` with local changes).
pub const CODE_VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), "+", env!("PDLAB_GIT"));
