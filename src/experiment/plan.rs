//! The experiment file, stage two: the validated [`Plan`] that a
//! [`RawExperiment`] resolves into ([`super::resolve`] does the work) —
//! every sweep point as a resolved [`Scene`], the FRF curves, the recording
//! window, the analysis options and the published selections — and the
//! entry points that read a file into one. [`super::runner`] executes a
//! plan; [`super::status`] explains it.

use std::path::Path;

use super::config::{ConfigError, RawExperiment};
pub use super::chain::{ChainOrder, NeighbourStart};
pub use super::resolve::{resolve, resolve_at};
pub(super) use super::fidelity::overlay;
pub(super) use super::resolve::{cmp_coords, rigid_system, Ctx};
pub(super) use super::run_windows::set_run_length;
pub use super::sweep::{Axis, AxisValue};
use crate::analysis::{FrfModel, Numerator, SteadyOptions, SteadyPoint, WindowSpec};
use crate::dem::scene::Scene;

/// The default recorded tail (`record`): fraction of the run, at least so
/// many whole periods.
pub const DEFAULT_RECORD: (f64, u32) = (0.5, 2);

pub type Coords = Vec<(String, AxisValue)>;

/// "path=value,..." over `coords` in their order: the name of a point, a
/// curve or a group.
pub fn coords_label<'a>(coords: impl IntoIterator<Item = &'a (String, AxisValue)>) -> String {
    coords.into_iter().map(|(p, v)| format!("{p}={v}")).collect::<Vec<_>>().join(",")
}

/// One sweep point: one DEM run.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// "path=value,..." over the axes in path order: the point's name.
    pub label: String,
    pub coords: Coords,
    pub scene: Scene,
    /// Index into [`Plan::curves`].
    pub curve: usize,
    /// Drive frequency, Hz.
    pub f: f64,
    /// The `compare` setting the point belongs to (None outside a comparison).
    pub setting: Option<String>,
    /// The regime whose fidelity the point runs at (None without `regimes`).
    pub regime: Option<String>,
    /// The analysis window of this point's setting.
    pub window: WindowSpec,
    /// The steady point of a rigid bed where `shortcuts.rigid_below_g`
    /// skips the DEM (None: the point runs the DEM).
    pub rigid: Option<SteadyPoint>,
    /// The point whose end state this run continues from
    /// (`shortcuts.neighbour_start`; None: from the bed at rest).
    pub after: Option<usize>,
    /// A run for the published time series only
    /// (`publish.timeseries_duration`): the FRF point it runs again for
    /// longer. Such a point is in no curve and no FRF table; `None` for
    /// every FRF point.
    pub series_of: Option<usize>,
}

/// The points that differ only in `drive.f`.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub label: String,
    pub coords: Coords,
    /// The curve's group: its sweep coordinates other than `sdof.c` and
    /// `box.lz` ("path=value,..."; "" when the sweep has no other axes).
    /// The curves of one group and dashpot form one M_eff(Lz) and
    /// C_eff(Lz) line: the optimum table and Figs. 4 and 5 go by it.
    pub group: String,
    /// Point indices in ascending f.
    pub points: Vec<usize>,
    /// Primary dashpot, N s/m; box height, m; deposition seed.
    pub c: f64,
    pub lz: f64,
    pub seed: u64,
    /// The fixed part of Eq. 5 (the numerator is chosen per fit); `None` for
    /// a shaker, which has no base motion to fit against.
    pub model: Option<FrfModel>,
    /// The curve's runs form a chain (`shortcuts.neighbour_start`).
    pub neighbour: Option<NeighbourStart>,
    /// The regime of its points (`a+b` if it spans several; None without).
    pub regime: Option<String>,
}

/// A validated experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub name: String,
    pub file: String,
    pub source: String,
    pub description: String,
    pub axes: Vec<Axis>,
    pub points: Vec<Point>,
    pub curves: Vec<Curve>,
    /// The tail of each run the DEM stage keeps.
    pub record: WindowSpec,
    pub steady: SteadyOptions,
    /// The numerator the figures draw (both are fitted).
    pub numerator: Numerator,
    pub max_iters: u64,
    /// How the fit weights its points.
    pub weights: crate::analysis::Weights,
    /// Points whose time series are published: FRF points, or their
    /// dedicated longer runs ([`Point::series_of`]) where
    /// `publish.timeseries_duration` asks for them.
    pub timeseries: Vec<usize>,
    /// The point whose snapshot is published.
    pub snapshot: Option<usize>,
    /// Which published tables carry a `group` column.
    pub group_columns: GroupColumns,
    pub figures: Vec<String>,
    /// The FRF curves of Figs. 2, 3 and the added mass (`figure_curves`).
    pub figure_curves: crate::figures::data::FrfCurves,
    /// The fidelity preset applied ("as-written" for none).
    pub fidelity: String,
    /// The speed-against-error study, if the experiment is one.
    pub compare: Option<Compare>,
    /// The order the points run in: each chain is sequential (a run continues
    /// from the one before it), chains are independent. Every point is in
    /// exactly one; without `shortcuts.neighbour_start` each is alone.
    pub chains: Vec<Vec<usize>>,
}

/// Which of `timeseries.parquet` and `snapshot.parquet` carry a `group`
/// column: those with a selection that names its group (`publish.*.group`).
/// A selection without one takes the first group, as before groups could
/// be named, and its table keeps its columns.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GroupColumns {
    pub timeseries: bool,
    pub snapshot: bool,
}

/// A resolved `compare` section (see [`super::compare`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Compare {
    pub reference: String,
    pub scatter: Vec<String>,
    /// (name, description) of every setting, in name order.
    pub settings: Vec<(String, String)>,
    /// Settings measured against another than the reference: name → that one.
    pub against: std::collections::BTreeMap<String, String>,
    /// Settings whose fits are compared over their own frequency grid
    /// (`own_grid: true`), in name order.
    pub own_grid: Vec<String>,
}

impl Compare {
    /// The setting `s` is measured against.
    pub fn against_of<'a>(&'a self, s: &str) -> &'a str {
        self.against.get(s).map_or(self.reference.as_str(), String::as_str)
    }

    /// Whether the fits of setting `s` are compared over its own grid.
    pub fn own_grid(&self, s: &str) -> bool {
        self.own_grid.iter().any(|x| x == s)
    }
}

/// The pseudo-axis that tags each point of a comparison with its setting.
pub const SETTING: &str = "setting";

/// The sweep axes that vary within a group of curves (see [`Curve::group`]):
/// the dashpot, which Figs. 4 and 5 draw as separate lines anyway, and the
/// box height, their abscissa. Every other swept axis (a seed, the number
/// of particles, a material constant, a comparison setting) makes groups.
pub const WITHIN_GROUP: [&str; 2] = ["sdof.c", "box.lz"];

/// The figures a plan may ask for (drawn by issue 5's figures module).
pub const FIGURES: &[&str] = &["fig1b", "fig2", "fig3", "fig4", "fig5", "fig6", "added-mass", "speed-error"];

/// Reads, parses and resolves an experiment file at its default fidelity.
pub fn load(path: &Path) -> Result<Plan, ConfigError> {
    load_at(path, None)
}

/// Reads, parses and resolves an experiment file at a fidelity preset.
pub fn load_at(path: &Path, fidelity: Option<&str>) -> Result<Plan, ConfigError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Read { file: file.clone(), error: e })?;
    let raw = RawExperiment::parse(&text, &file)?;
    // every preset must resolve, not only the one asked for: a typo in
    // another is an error of the file now, not when someone picks it
    for other in raw.fidelity.presets.keys().filter(|p| Some(p.as_str()) != fidelity) {
        resolve_at(raw.clone(), &file, &text, Some(other))?;
    }
    resolve_at(raw, &file, &text, fidelity)
}

/// Every fidelity of an experiment file: "as-written" and each preset, in
/// name order (what `pdlab gc` keeps).
pub fn fidelities(path: &Path) -> Result<Vec<String>, ConfigError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Read { file: file.clone(), error: e })?;
    let raw = RawExperiment::parse(&text, &file)?;
    Ok(std::iter::once("as-written".to_string()).chain(raw.fidelity.presets.keys().cloned()).collect())
}

/// Parses and resolves experiment text (tests and tools).
pub fn from_text(text: &str, file: &str) -> Result<Plan, ConfigError> {
    resolve(RawExperiment::parse(text, file)?, file, text)
}
