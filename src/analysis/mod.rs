//! The analysis that turns DEM time series into the paper's results (§4,
//! §5.1). Data flow: a run's [`crate::dem::record::TimeSeries`] →
//! [`steady::steady_point`] (window, amplitudes, first harmonics, added mass
//! and damping, steadiness) → one row of the `frf` table; the rows of one
//! (C, Lz) → [`fit::fit_frf`] (Eq. 5 by argmin) → one row of the `fits` table;
//! the fits of one C → [`optimum`] (the optimal box height). The tables'
//! polars adapters are in [`crate::io::analysis`]. Everything here is a pure
//! function of plain slices and structs.

pub mod error;
pub mod fit;
pub mod harmonic;
pub mod model;
pub mod optimum;
pub mod rigid;
pub mod steady;

pub use error::AnalysisError;
pub use fit::{fit_frf, FitOptions, FitResult, FrfData, Weights};
pub use model::{FrfModel, Numerator};
pub use steady::{steady_point, Amplitude, SteadyOptions, SteadyPoint, WindowSpec};
