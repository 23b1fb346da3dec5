//! The figures stage: draws the plan's figures from its published tables
//! into `<figures>/<name>/`. Its key is blake3 over the figures version, the
//! published tables' hashes, the figure list, the numerator drawn and each
//! group's name and system constants; `<figures>/<name>/figures.json`
//! records it, so an unchanged experiment draws nothing. `pdlab figures`
//! draws from the tables an experiment published earlier
//! ([`Published::find`]: `results/<name>/` alone, with no cache, as on a
//! fresh clone).

use std::path::Path;

use serde::Serialize;

use super::canon;
use super::plan::Plan;
use super::publish::Published;
use crate::figures::data::{Constants, FrfCurves, Groups};
use crate::figures::{draw, FigureData, FigureError};

/// Bump when the drawing code changes what a figure shows (2: labels of the
/// speed-against-error figure placed clear of each other; 3: leader lines to
/// far labels there, and Fig. 6's tick labels without "-0.000"; 4: SVG text
/// as outlines, hollow rigid and crossed unsteady points, M and M + m_p told
/// apart, Fig. 6 key and steadiness, Fig. 1b at one scale; 5: Fig. 6 draws
/// every published run, lettered in the order listed, not only the paper's
/// seven under the paper's letters; 6: Fig. 6's arrows over the legend of
/// its last panel; 7: Fig. 6's titles name each run's group where the sweep
/// makes groups, and runs at one height share one arrow; Figs. 4 and 5 with
/// several groups put their legend above the data, and draw a fit that did
/// not converge hollow, without its error bar, and its Fig. 2 curve dashed).
/// Groups of curves and `figure_curves`
/// enter the key only where an experiment has them (`group`, `others`,
/// `frf_curves`), so the key of one without them did not change for them.
/// 8 (2026-12-20): unsteady points crossed in white inside their marker;
/// Fig. 6's bed band between the particles' surfaces; Figs. 4, 5 and the
/// Pareto figure titled at the caption size; Fig. 1b's title gives f and
/// its colours; the added-mass figure's key names its fitted lines; the Lz
/// ticks of Figs. 4 and 5 with one number of decimals.
/// 9 (2026-12-24): each legend box where it hides the fewest drawn points,
/// its former place tried first (`figures::legend`).
pub const FIGURES_VERSION: u32 = 9;

#[derive(Serialize)]
struct FiguresInput<'a> {
    version: u32,
    tables: Vec<&'a (String, String)>,
    figures: &'a [String],
    numerator: &'a str,
    /// The first group's system.
    constants: [f64; 7],
    /// The first group's name (left out where it is "").
    #[serde(skip_serializing_if = "str::is_empty")]
    group: &'a str,
    /// (name, system) of every other group (left out where there is none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    others: Vec<(&'a str, [f64; 7])>,
    /// The curves of Figs. 2, 3 and the added mass (left out where they are
    /// the paper's, or no figure draws them).
    #[serde(skip_serializing_if = "Option::is_none")]
    frf_curves: Option<&'a FrfCurves>,
    /// Fig. 1b of a bed of several species, coloured by species since
    /// 2026-12-24 ([`SPECIES_COLOURS`]; left out for a bed of one species,
    /// so no other key changed).
    #[serde(skip_serializing_if = "Option::is_none")]
    species_colours: Option<u32>,
}

/// The version of Fig. 1b's colouring by species, in the key of the figures
/// of a bed of several species that draw Fig. 1b (1: a colour per species,
/// lighter with height, and a legend).
const SPECIES_COLOURS: u32 = 1;

fn numbers(k: &Constants) -> [f64; 7] {
    [k.m, k.k, k.u, k.mp, k.radius, k.lx, k.ly]
}

/// The system constants of a scene.
fn constants_of(p: &crate::dem::Params) -> Constants {
    let u = match p.drive {
        crate::dem::Drive::Coupled { u, .. } => u,
        _ => 0.0,
    };
    Constants { m: p.sdof.m, k: p.sdof.k, u, mp: p.total_particle_mass(), radius: p.radius, lx: p.geom.lx, ly: p.geom.ly }
}

/// The groups of a plan's curves in the order of their first curve, each
/// with the system of its first curve's first point (the plan's first
/// point's where it has no curves).
pub fn groups(plan: &Plan) -> Groups {
    let mut g = Groups { names: Vec::new(), consts: Vec::new(), of_curve: Default::default() };
    for c in &plan.curves {
        let i = match g.names.iter().position(|n| *n == c.group) {
            Some(i) => i,
            None => {
                g.names.push(c.group.clone());
                g.consts.push(constants_of(&plan.points[c.points[0]].scene.params));
                g.names.len() - 1
            }
        };
        g.of_curve.insert(c.label.clone(), i);
    }
    if g.names.is_empty() {
        return Groups::one(constants_of(&plan.points[0].scene.params));
    }
    g
}

/// The figures stage's key for `plan` drawn from `published`, and the input
/// it hashes (recorded in `figures.json`).
fn key_of(plan: &Plan, published: &Published, g: &Groups) -> (String, serde_json::Value) {
    let draws_curves = plan.figures.iter().any(|f| f != "speed-error");
    let input = FiguresInput {
        version: FIGURES_VERSION,
        tables: published.files.iter().filter(|(n, _)| n != "manifest.json").collect(),
        figures: &plan.figures,
        numerator: plan.numerator.name(),
        constants: numbers(&g.consts[0]),
        // the speed-against-error figure reads no group (a comparison's
        // settings are its groups)
        group: if draws_curves { &g.names[0] } else { "" },
        others: g.names.iter().zip(&g.consts).skip(1).filter(|_| draws_curves).map(|(n, k)| (n.as_str(), numbers(k))).collect(),
        frf_curves: Some(&plan.figure_curves).filter(|c| draws_curves && **c != FrfCurves::default()),
        species_colours: Some(SPECIES_COLOURS).filter(|_| plan.figures.iter().any(|f| f == "fig1b") && plan.points.iter().any(|p| p.scene.params.species.is_some())),
    };
    let value = canon::value(&input);
    (canon::hash_bytes(canon::text(&value).as_bytes()), value)
}

/// Whether `<figures_root>/<name>/` holds the figures of `plan` drawn from
/// `published`: its `figures.json` has the key, and every file it lists is
/// there.
pub fn up_to_date(plan: &Plan, published: &Published, figures_root: &Path) -> bool {
    recorded(&figures_root.join(&plan.name), &key_of(plan, published, &groups(plan)).0)
}

/// Whether `out/figures.json` records `key` and every file it lists is in `out`.
fn recorded(out: &Path, key: &str) -> bool {
    std::fs::read_to_string(out.join("figures.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|v| v["key"] == key && v["files"].as_array().is_some_and(|f| f.iter().all(|n| out.join(n.as_str().unwrap_or("")).is_file())))
}

/// Draws the figures unless they are up to date; returns whether it drew.
pub fn figures(plan: &Plan, published: &Published, figures_root: &Path) -> Result<bool, FigureError> {
    let out = figures_root.join(&plan.name);
    let g = groups(plan);
    let (key, input) = key_of(plan, published, &g);
    if recorded(&out, &key) {
        return Ok(false);
    }
    let data = FigureData::load(&published.dir, &g, plan.numerator, plan.figure_curves.clone())?;
    let files = draw(&plan.figures, &data, &out)?;
    let names: Vec<String> = files.iter().filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned())).collect();
    // a figure an earlier version of the experiment drew and this one does
    // not would be archived as if current: remove it
    for stale in super::plan::FIGURES.iter().flat_map(|f| [format!("{f}.png"), format!("{f}.svg")]).filter(|n| !names.contains(n)) {
        let path = out.join(&stale);
        if path.is_file() {
            std::fs::remove_file(&path).map_err(|e| FigureError::Draw { figure: stale.clone(), message: format!("removing the stale {}: {e}", path.display()) })?;
        }
    }
    let text = serde_json::to_string_pretty(&serde_json::json!({"key": key, "inputs": input, "files": names})).expect("json");
    super::cache::write_atomic(&out.join("figures.json"), text.as_bytes()).map_err(|e| FigureError::Draw { figure: "figures.json".into(), message: e.to_string() })?;
    Ok(true)
}
