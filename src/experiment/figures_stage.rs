//! The figures stage: draws the plan's figures from its published tables
//! into `<figures>/<name>/`. Its key is blake3 over the figures version, the
//! published tables' hashes, the figure list, the numerator drawn and the
//! system constants; `<figures>/<name>/figures.json` records it, so an
//! unchanged experiment draws nothing.

use std::path::Path;

use serde::Serialize;

use super::canon;
use super::plan::Plan;
use super::publish::Published;
use crate::figures::data::Constants;
use crate::figures::{draw, FigureData, FigureError};

/// Bump when the drawing code changes what a figure shows (2: labels of the
/// speed-against-error figure placed clear of each other; 3: leader lines to
/// far labels there, and Fig. 6's tick labels without "-0.000"; 4: SVG text
/// as outlines, hollow rigid and crossed unsteady points, M and M + m_p told
/// apart, Fig. 6 key and steadiness, Fig. 1b at one scale).
pub const FIGURES_VERSION: u32 = 4;

#[derive(Serialize)]
struct FiguresInput<'a> {
    version: u32,
    tables: Vec<&'a (String, String)>,
    figures: &'a [String],
    numerator: &'a str,
    constants: [f64; 7],
}

/// The system constants of a plan (from its first point).
pub fn constants(plan: &Plan) -> Constants {
    let p = &plan.points[0].scene.params;
    let u = match p.drive {
        crate::dem::Drive::Coupled { u, .. } => u,
        _ => 0.0,
    };
    Constants { m: p.sdof.m, k: p.sdof.k, u, mp: p.total_particle_mass(), radius: p.radius, lx: p.geom.lx, ly: p.geom.ly }
}

/// Draws the figures unless they are up to date; returns whether it drew.
pub fn figures(plan: &Plan, published: &Published, figures_root: &Path) -> Result<bool, FigureError> {
    let out = figures_root.join(&plan.name);
    let k = constants(plan);
    let input = FiguresInput {
        version: FIGURES_VERSION,
        tables: published.files.iter().filter(|(n, _)| n != "manifest.json").collect(),
        figures: &plan.figures,
        numerator: plan.numerator.name(),
        constants: [k.m, k.k, k.u, k.mp, k.radius, k.lx, k.ly],
    };
    let key = canon::hash_bytes(canon::text(&canon::value(&input)).as_bytes());
    let record = out.join("figures.json");
    let up_to_date = std::fs::read_to_string(&record)
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|v| v["key"] == key.as_str() && v["files"].as_array().is_some_and(|f| f.iter().all(|n| out.join(n.as_str().unwrap_or("")).is_file())));
    if up_to_date {
        return Ok(false);
    }
    let data = FigureData::load(&published.dir, k, plan.numerator)?;
    let files = draw(&plan.figures, &data, &out)?;
    let names: Vec<String> = files.iter().filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned())).collect();
    let text = serde_json::to_string_pretty(&serde_json::json!({"key": key, "inputs": canon::value(&input), "files": names})).expect("json");
    super::cache::write_atomic(&record, text.as_bytes()).map_err(|e| FigureError::Draw { figure: "figures.json".into(), message: e.to_string() })?;
    Ok(true)
}
