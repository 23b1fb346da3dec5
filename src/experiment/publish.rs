//! The published results of an experiment, `results/<name>/`:
//! - `frf.parquet`: one row per point (the `frf` table plus `curve`, the
//!   curve's sweep coordinates, `seed`, `rigid` and `regime`);
//! - `fits.parquet`: one row per curve and numerator (plus `curve` and
//!   `regime`);
//! - `timeseries.parquet`: the recorded tails of `publish.timeseries`
//!   (the time-series columns plus `c`, `lz`, `f` and the run's `young`,
//!   `dt`, `duration` and deposition `seed`, and `group` where a selection
//!   names its group);
//! - `snapshot.parquet`: the final particles of `publish.snapshot` (plus
//!   `c`, `lz`, `f`, and `group` where the selection names it);
//! - `optimum.parquet`: per dashpot, group of curves (`group`: the sweep
//!   coordinates other than `sdof.c` and `box.lz`, "" without) and
//!   numerator, the Lz of largest C_eff and the Lz where M_eff crosses M,
//!   with uncertainties;
//! - for a comparison (`compare`), the tables of [`super::compare`] instead
//!   of `optimum.parquet`; `cost.parquet` among them holds measured timings,
//!   the one published table that is not deterministic;
//! - `manifest.json`: the code version, stage versions, the resolved plan,
//!   every entry's key and content hash, and each table's blake3.
//!
//! Everything here is a deterministic function of the plan and the cache
//! (no clock, host or path), so `-j 1` and `-j 2` publish identical bytes.

use std::path::{Path, PathBuf};

use polars::prelude::*;
use serde::Serialize;

use super::cache::{write_atomic, Store};
use super::canon::{hash_bytes, Hash};
use super::keys::plan_keys;
use super::plan::Plan;
use super::runner::Fits;
use super::stages::Versions;
use crate::analysis::SteadyPoint;
use crate::io;
use crate::io::analysis::{fits_frame, frf_frame, FitRow, FrfRow};

/// What was published: the directory and each file with its blake3.
#[derive(Debug, Clone, PartialEq)]
pub struct Published {
    pub dir: PathBuf,
    pub files: Vec<(String, Hash)>,
}

/// Why an experiment's published tables cannot be used (drawn, archived).
#[derive(Debug, thiserror::Error)]
pub enum PublishedError {
    #[error("{dir} has no manifest.json: experiment {name} is not published there; run `pdlab run` on it first")]
    NotPublished { name: String, dir: PathBuf },
    #[error("{dir}/manifest.json was published from another version of the experiment file (its blake3 {published}, the file's now {now}); run `pdlab run` on it first (cached stages make that quick)")]
    Stale { dir: PathBuf, published: String, now: String },
    #[error("{path}: {why}; run `pdlab run` on the experiment to publish it again")]
    Table { path: PathBuf, why: String },
}

impl Published {
    /// The tables `plan` published under `results` (`<results>/<name>/`),
    /// each checked against the blake3 its manifest records, from the
    /// experiment file as it is now.
    pub fn find(plan: &Plan, results: &Path) -> Result<Published, PublishedError> {
        let dir = results.join(&plan.name);
        let mpath = dir.join("manifest.json");
        let Ok(bytes) = std::fs::read(&mpath) else {
            return Err(PublishedError::NotPublished { name: plan.name.clone(), dir });
        };
        let bad = |why: String| PublishedError::Table { path: mpath.clone(), why };
        let m: serde_json::Value = serde_json::from_slice(&bytes).map_err(|e| bad(format!("not JSON ({e})")))?;
        let now = hash_bytes(plan.source.as_bytes());
        let was = m["experiment_blake3"].as_str().unwrap_or("");
        if was != now {
            return Err(PublishedError::Stale { dir, published: was.into(), now });
        }
        let tables = m["tables"].as_array().ok_or_else(|| bad("no `tables` list".into()))?;
        let mut files = Vec::new();
        for t in tables {
            let (Some(name), Some(hash)) = (t[0].as_str(), t[1].as_str()) else {
                return Err(bad(format!("a `tables` entry is not [name, blake3]: {t}")));
            };
            let path = dir.join(name);
            let b = std::fs::read(&path).map_err(|e| PublishedError::Table { path: path.clone(), why: format!("cannot be read ({e})") })?;
            let h = hash_bytes(&b);
            if h != hash {
                return Err(PublishedError::Table { path, why: format!("its blake3 {h} is not the manifest's {hash}: it changed after it was published") });
            }
            files.push((name.to_string(), h));
        }
        files.push(("manifest.json".into(), hash_bytes(&bytes)));
        Ok(Published { dir, files })
    }
}

#[derive(Debug, thiserror::Error)]
pub enum PublishError {
    /// polars' message, kept as a field, not a source, so that an error
    /// chain prints it once
    #[error("table: {error}")]
    Table { error: PolarsError },
    #[error("{path}: {error}")]
    Io { path: PathBuf, error: std::io::Error },
    #[error("the cached {stage} entry {key} is missing; run the experiment again")]
    Missing { stage: String, key: String },
    #[error("the cached {stage} entry {key} was corrupt ({why}) and has been removed; run the experiment again to recompute it")]
    Corrupt { stage: String, key: String, why: String },
}

impl From<PolarsError> for PublishError {
    fn from(error: PolarsError) -> Self {
        PublishError::Table { error }
    }
}

#[derive(Serialize)]
struct PointRecord<'a> {
    label: &'a str,
    coords: serde_json::Value,
    /// The fidelity regime the point ran at (null without `regimes`).
    regime: Option<&'a str>,
    /// Whether the DEM was skipped (`shortcuts.rigid_below_g`).
    rigid: bool,
    /// The point's whole resolved scene: model parameters, run and
    /// deposition, exactly as its stage keys hash them.
    scene: serde_json::Value,
    keys: [&'a str; 3],
    content: [String; 3],
    /// For a dedicated time-series run (`publish.timeseries_duration`): the
    /// label of the FRF point it runs again for longer; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    series_of: Option<&'a str>,
}

#[derive(Serialize)]
struct FitRecord<'a> {
    curve: &'a str,
    numerator: &'a str,
    key: &'a str,
    content: String,
}

#[derive(Serialize)]
struct Manifest<'a> {
    name: &'a str,
    description: &'a str,
    fidelity: &'a str,
    code_version: &'a str,
    experiment_blake3: Hash,
    stage_order: [&'a str; 4],
    versions: &'a Versions,
    resolved: serde_json::Value,
    points: Vec<PointRecord<'a>>,
    fits: Vec<FitRecord<'a>>,
    tables: Vec<(String, Hash)>,
}

fn with_str(mut df: DataFrame, name: &str, v: Vec<String>) -> PolarsResult<DataFrame> {
    df.with_column(Column::new(name.into(), v))?;
    Ok(df)
}

fn tagged(df: DataFrame, c: f64, lz: f64, f: f64) -> PolarsResult<DataFrame> {
    let n = df.height();
    let mut df = df;
    for (name, v) in [("c", c), ("lz", lz), ("f", f)] {
        df.with_column(Column::new(name.into(), vec![v; n]))?;
    }
    Ok(df)
}

/// A recorded tail tagged with its point and with what sets its fidelity,
/// so that a dataset that mixes settings says which run each row is:
/// `young` (Pa, after any softening; the scene's material, the walls'),
/// `dt` (s), `duration` (s, the run's
/// length) and `seed` (the deposition's); and with the steadiness of its
/// own analysis window (`steady`, `spread`, as in the frf table: this run's,
/// a dedicated longer one where `publish.timeseries_duration` asks).
fn tagged_run(df: DataFrame, p: &super::plan::Point, sp: &SteadyPoint) -> PolarsResult<DataFrame> {
    let s = &p.scene;
    let mut df = tagged(df, s.params.sdof.c, s.params.geom.lz, p.f)?;
    let n = df.height();
    for (name, v) in [("young", s.params.material.young), ("dt", s.params.dt), ("duration", s.run.duration), ("spread", sp.spread)] {
        df.with_column(Column::new(name.into(), vec![v; n]))?;
    }
    df.with_column(Column::new("seed".into(), vec![s.deposition.seed; n]))?;
    df.with_column(Column::new("steady".into(), vec![sp.steady; n]))?;
    Ok(df)
}

/// Adds the run's group ("path=value,...", as in `optimum.parquet`) as a
/// column (`publish.*.group`: a table that may hold one (c, lz, f) twice).
fn with_group(df: &mut DataFrame, group: &str) -> PolarsResult<()> {
    let n = df.height();
    df.with_column(Column::new("group".into(), vec![group; n]))?;
    Ok(())
}

/// Every table `publish` may write into `results/<name>/`.
const PUBLISHED: [&str; 9] = [
    "frf.parquet",
    "fits.parquet",
    "optimum.parquet",
    "timeseries.parquet",
    "snapshot.parquet",
    "comparison.parquet",
    "comparison_fits.parquet",
    "comparison_points.parquet",
    "cost.parquet",
];

fn dem_file(store: &Store, key: &str, suffix: &str) -> Result<Vec<u8>, PublishError> {
    let e = store.load("dem", key).map_err(|_| PublishError::Missing { stage: "dem".into(), key: key.into() })?;
    let i = e.meta.files.iter().position(|f| f.0 == suffix).ok_or_else(|| PublishError::Missing { stage: "dem".into(), key: format!("{key} ({suffix})") })?;
    Ok(e.files[i].clone())
}

/// Per (C, group, numerator): the Lz of largest C_eff and the Lz where
/// M_eff falls through M (the group's M, where the sweep varies it), each
/// with its standard uncertainty (NaN, with a note, where the sweep does not
/// bracket it).
fn optimum_frame(plan: &Plan, fits: &Fits) -> PolarsResult<DataFrame> {
    use crate::analysis::optimum::{lz_of_crossing, lz_of_maximum, CurvePoint};
    let curve = |ci: usize| &plan.curves[ci];
    let mut keys: Vec<(f64, &str, &str)> = fits.keys().map(|&(ci, n)| (curve(ci).c, curve(ci).group.as_str(), n)).collect();
    keys.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(b.1)).then(a.2.cmp(b.2)));
    keys.dedup();
    let (mut c, mut group, mut num, mut lmax, mut lmax_se, mut lx, mut lx_se, mut ncross, mut note) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (cv, g, n) in keys {
        let members: Vec<usize> = fits.keys().filter(|&&(ci, nn)| curve(ci).c == cv && curve(ci).group == g && nn == n).map(|&(ci, _)| ci).collect();
        let m = plan.points[curve(members[0]).points[0]].scene.params.sdof.m;
        let pts: Vec<(f64, &crate::analysis::FitResult)> = members.iter().map(|&ci| (curve(ci).lz, &fits[&(ci, n)])).collect();
        let damping: Vec<CurvePoint> = pts.iter().map(|(lz, r)| CurvePoint { lz: *lz, value: r.c_eff, se: r.c_eff_se }).collect();
        let mass: Vec<CurvePoint> = pts.iter().map(|(lz, r)| CurvePoint { lz: *lz, value: r.m_eff, se: r.m_eff_se }).collect();
        let mut notes = Vec::new();
        let (a, a_se) = match lz_of_maximum(&damping) {
            Ok(e) => (e.lz, e.se),
            Err(e) => {
                notes.push(format!("max C_eff: {e}"));
                (f64::NAN, f64::NAN)
            }
        };
        let (b, b_se, k) = match lz_of_crossing(&mass, m) {
            Ok(Some(x)) => (x.at.lz, x.at.se, x.n_crossings as u32),
            Ok(None) => {
                notes.push("M_eff never falls through M in the sweep".to_string());
                (f64::NAN, f64::NAN, 0)
            }
            Err(e) => {
                notes.push(format!("crossing: {e}"));
                (f64::NAN, f64::NAN, 0)
            }
        };
        c.push(cv);
        group.push(g.to_string());
        num.push(n.to_string());
        lmax.push(a);
        lmax_se.push(a_se);
        lx.push(b);
        lx_se.push(b_se);
        ncross.push(k);
        note.push(notes.join("; "));
    }
    DataFrame::new(vec![
        Column::new("c".into(), c),
        Column::new("group".into(), group),
        Column::new("numerator".into(), num),
        Column::new("lz_max_damping".into(), lmax),
        Column::new("lz_max_damping_se".into(), lmax_se),
        Column::new("lz_m_eff_equals_m".into(), lx),
        Column::new("lz_m_eff_equals_m_se".into(), lx_se),
        Column::new("n_crossings".into(), ncross),
        Column::new("note".into(), note),
    ])
}

/// A resolved scene as the manifest records it: model parameters, run and
/// deposition.
fn scene_json(scene: &crate::dem::scene::Scene) -> serde_json::Value {
    serde_json::json!({"params": &scene.params, "run": scene.run, "deposition": scene.deposition})
}

/// Per regime (name order), its first point's resolved parameters, run and
/// deposition, and how many points it holds.
fn regime_points(plan: &Plan) -> serde_json::Value {
    let mut by: std::collections::BTreeMap<&str, (usize, &super::plan::Point)> = std::collections::BTreeMap::new();
    for p in &plan.points {
        if let Some(n) = p.regime.as_deref() {
            by.entry(n).or_insert((0, p)).0 += 1;
        }
    }
    by.into_iter()
        .map(|(n, (count, p))| {
            let mut v = scene_json(&p.scene);
            v["points"] = count.into();
            (n.to_string(), v)
        })
        .collect()
}

pub fn publish(plan: &Plan, store: &Store, versions: &Versions, root: &Path, steady: &[(Hash, SteadyPoint)], fits: &Fits) -> Result<Published, PublishError> {
    let dir = root.join(&plan.name);
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    // frf: the FRF points (not the dedicated time-series runs)
    let (frf_points, rows): (Vec<&super::plan::Point>, Vec<FrfRow>) = plan
        .points
        .iter()
        .zip(steady)
        .filter(|(p, _)| p.series_of.is_none())
        .map(|(p, (_, sp))| (p, FrfRow { c: p.scene.params.sdof.c, lz: p.scene.params.geom.lz, point: *sp }))
        .unzip();
    let mut frf = frf_frame(&rows)?;
    frf = with_str(frf, "curve", frf_points.iter().map(|p| plan.curves[p.curve].label.clone()).collect())?;
    frf.with_column(Column::new("seed".into(), frf_points.iter().map(|p| p.scene.deposition.seed).collect::<Vec<u64>>()))?;
    // true where the point is the rigid added mass (shortcuts.rigid_below_g), not a DEM run
    frf.with_column(Column::new("rigid".into(), frf_points.iter().map(|p| p.rigid.is_some()).collect::<Vec<bool>>()))?;
    // the fidelity regime the point ran at ("" without `regimes`)
    frf = with_str(frf, "regime", frf_points.iter().map(|p| p.regime.clone().unwrap_or_default()).collect())?;
    files.push(("frf.parquet".into(), io::parquet_bytes(&mut frf)?));
    // fits
    let fit_rows: Vec<FitRow> = fits
        .iter()
        .map(|(&(ci, num), r)| FitRow { c: plan.curves[ci].c, lz: plan.curves[ci].lz, numerator: num.into(), fit: r.clone() })
        .collect();
    let mut ft = with_str(fits_frame(&fit_rows)?, "curve", fits.keys().map(|&(ci, _)| plan.curves[ci].label.clone()).collect())?;
    ft = with_str(ft, "regime", fits.keys().map(|&(ci, _)| plan.curves[ci].regime.clone().unwrap_or_default()).collect())?;
    // how many of the curve's fitted points were flagged not steady (they
    // are fitted all the same: never dropped silently), and the weighting
    let mut unsteady = vec![0u32; plan.curves.len()];
    for (p, r) in frf_points.iter().zip(&rows) {
        unsteady[p.curve] += u32::from(!r.point.steady);
    }
    ft.with_column(Column::new("n_unsteady".into(), fits.keys().map(|&(ci, _)| unsteady[ci]).collect::<Vec<u32>>()))?;
    let weights = serde_json::to_value(plan.weights).ok().and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default();
    ft = with_str(ft, "weights", vec![weights; fits.len()])?;
    files.push(("fits.parquet".into(), io::parquet_bytes(&mut ft)?));
    let keys = plan_keys(plan, store, versions);
    if plan.compare.is_some() {
        // a speed-against-error study: its tables instead of the optimum
        for (name, mut df) in super::compare::tables(plan, store, &keys, steady, fits)? {
            files.push((name.into(), io::parquet_bytes(&mut df)?));
        }
    } else {
        // the optimal box height per dashpot and numerator (paper §5)
        files.push(("optimum.parquet".into(), io::parquet_bytes(&mut optimum_frame(plan, fits)?)?));
    }
    // time series and snapshot
    let dem_key = |i: usize| keys.dem[i].clone().ok_or_else(|| PublishError::Missing { stage: "dem".into(), key: plan.points[i].label.clone() });
    // every run whose files are published is verified first; the corrupt
    // ones are all removed (the runner reuses DEM entries by their
    // metadata), so that one rerun recomputes them
    let mut corrupt = Vec::new();
    for i in plan.timeseries.iter().copied().chain(plan.snapshot) {
        let k = dem_key(i)?;
        if let Err(super::cache::Lookup::Corrupt(why)) = store.load("dem", &k) {
            store.remove("dem", &k);
            corrupt.push((k, why));
        }
    }
    if let Some((k, why)) = corrupt.first() {
        let key = if corrupt.len() > 1 { format!("{k} (and {} more)", corrupt.len() - 1) } else { k.clone() };
        return Err(PublishError::Corrupt { stage: "dem".into(), key, why: why.clone() });
    }
    if !plan.timeseries.is_empty() {
        let mut all: Option<DataFrame> = None;
        for &i in &plan.timeseries {
            let p = &plan.points[i];
            let mut df = tagged_run(io::frame_from_bytes(&dem_file(store, &dem_key(i)?, "series.parquet")?)?, p, &steady[i].1)?;
            if plan.group_columns.timeseries {
                with_group(&mut df, &plan.curves[p.curve].group)?;
            }
            all = Some(match all {
                None => df,
                Some(mut a) => {
                    a.vstack_mut(&df)?;
                    a
                }
            });
        }
        let mut df = all.expect("at least one series");
        files.push(("timeseries.parquet".into(), io::parquet_bytes(&mut df)?));
    }
    if let Some(i) = plan.snapshot {
        let p = &plan.points[i];
        let mut df = tagged(io::frame_from_bytes(&dem_file(store, &dem_key(i)?, "snapshot.parquet")?)?, p.scene.params.sdof.c, p.scene.params.geom.lz, p.f)?;
        if plan.group_columns.snapshot {
            with_group(&mut df, &plan.curves[p.curve].group)?;
        }
        files.push(("snapshot.parquet".into(), io::parquet_bytes(&mut df)?));
    }
    // manifest
    let content = |stage: &str, k: &Option<Hash>| k.as_ref().and_then(|k| store.meta(stage, k)).map(|m| m.content_hash).unwrap_or_default();
    let points = plan
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| PointRecord {
            label: &p.label,
            coords: serde_json::Value::Object(p.coords.iter().map(|(k, v)| (k.clone(), serde_json::to_value(v).expect("a value"))).collect()),
            regime: p.regime.as_deref(),
            rigid: p.rigid.is_some(),
            scene: scene_json(&p.scene),
            keys: [keys.deposit[i].as_str(), keys.dem[i].as_deref().unwrap_or(""), keys.steady[i].as_deref().unwrap_or("")],
            content: [content("deposit", &Some(keys.deposit[i].clone())), content("dem", &keys.dem[i]), content("steady", &keys.steady[i])],
            series_of: p.series_of.map(|j| plan.points[j].label.as_str()),
        })
        .collect();
    let fit_records = keys
        .fits
        .iter()
        .map(|f| FitRecord { curve: &plan.curves[f.curve].label, numerator: f.numerator.name(), key: f.key.as_deref().unwrap_or(""), content: content("fit", &f.key) })
        .collect();
    let tables: Vec<(String, Hash)> = files.iter().map(|(n, b)| (n.clone(), hash_bytes(b))).collect();
    let resolved = serde_json::json!({
        "axes": plan.axes,
        "record": plan.record,
        "analysis": {"steady": plan.steady, "numerator": plan.numerator, "max_iters": plan.max_iters, "weights": plan.weights},
        "figures": plan.figures,
        "base_point": plan.points.first().map(|p| scene_json(&p.scene)),
        // with `regimes`: the first point of each regime, as base_point is for the plan
        "regimes": regime_points(plan),
    });
    let manifest = Manifest {
        name: &plan.name,
        description: &plan.description,
        fidelity: &plan.fidelity,
        code_version: crate::CODE_VERSION,
        experiment_blake3: hash_bytes(plan.source.as_bytes()),
        stage_order: ["deposit", "dem", "steady", "fit"],
        versions,
        resolved,
        points,
        fits: fit_records,
        tables: tables.clone(),
    };
    files.push(("manifest.json".into(), serde_json::to_vec_pretty(&manifest).expect("manifest serialises")));
    // each file is renamed into place whole, the manifest last; the old
    // manifest goes first, so that a publish cut off between two tables
    // (killed, a full disk) leaves the directory plainly unpublished
    // ("run `pdlab run`"), never an old manifest over new tables, which
    // would read as tables changed after they were published
    let mpath = dir.join("manifest.json");
    if mpath.exists() && files.iter().any(|(n, b)| n != "manifest.json" && std::fs::read(dir.join(n)).map_or(true, |old| old != *b)) {
        std::fs::remove_file(&mpath).map_err(|e| PublishError::Io { path: mpath.clone(), error: e })?;
    }
    for (name, bytes) in &files {
        let path = dir.join(name);
        write_atomic(&path, bytes).map_err(|e| PublishError::Io { path, error: e })?;
    }
    // a table an earlier version of the experiment published and this one
    // does not (say, a time series no longer listed) would be drawn and
    // archived as if current: remove it
    for stale in PUBLISHED.iter().filter(|n| !files.iter().any(|(f, _)| f == *n)) {
        let path = dir.join(stale);
        if path.exists() {
            std::fs::remove_file(&path).map_err(|e| PublishError::Io { path, error: e })?;
        }
    }
    Ok(Published { dir, files: files.iter().map(|(n, b)| (n.clone(), hash_bytes(b))).collect() })
}
