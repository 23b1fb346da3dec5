//! The paper's figures, drawn with plotters from the published tables of an
//! experiment (`results/<name>/`) into `figures/<name>/` as PNG and SVG.
//!
//! - [`data`] reads the tables into [`data::FigureData`];
//! - [`style`] holds the one style (embedded DejaVu Sans, colours, sizes) and
//!   renders a drawing into both formats;
//! - [`frf`]: Fig. 2, Fig. 3 and the frequency-by-frequency added mass;
//! - [`lz`]: Fig. 4, Fig. 5 and Fig. 6(h);
//! - [`trajectories`]: Fig. 6 (a)–(g);
//! - [`snapshot`]: Fig. 1b;
//! - [`pareto`]: the speed-against-error figure of a comparison.
//!
//! Text uses a font compiled into the binary (no system font lookup), so the
//! PNGs are the same on any machine.

pub mod data;
pub mod frf;
pub mod labels;
pub mod legend;
pub mod lz;
pub mod pareto;
pub mod snapshot;
pub mod style;
pub mod svg_text;
pub mod trajectories;

use std::path::{Path, PathBuf};

pub use data::FigureData;

/// A figure that could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("figure {figure}: {message}")]
    Draw { figure: String, message: String },
    #[error("figure {figure} needs {what}; {fix}")]
    MissingData { figure: String, what: String, fix: String },
    #[error("cannot read the published tables in {dir}: {error}")]
    Tables { dir: PathBuf, error: String },
}

/// Draws the named figures (see [`crate::experiment::plan::FIGURES`]) into
/// `out`, returning the files written. A figure whose data the experiment
/// does not hold is an error that says which data to add.
pub fn draw(names: &[String], d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let mut files = Vec::new();
    for name in names {
        let f = match name.as_str() {
            "fig1b" => snapshot::fig1b(d, out)?,
            "fig2" => frf::fig2(d, out)?,
            "fig3" => frf::fig3(d, out)?,
            "fig4" => lz::fig4(d, out)?,
            "fig5" => lz::fig5(d, out)?,
            "fig6" => trajectories::fig6(d, out)?,
            "added-mass" => frf::added_mass(d, out)?,
            "speed-error" => pareto::speed_error(d, out)?,
            other => {
                return Err(FigureError::MissingData {
                    figure: other.into(),
                    what: "a known name".into(),
                    fix: format!("use one of {}", crate::experiment::plan::FIGURES.join(", ")),
                })
            }
        };
        files.extend(f);
    }
    Ok(files)
}
