//! What the figures read: the published `frf`, `fits`, `timeseries` and
//! `snapshot` tables of one experiment, and the constants of its system
//! (M, K, U, m_p, R, the box) for each group of its curves. Built by
//! [`FigureData::load`] from `results/<name>/`, or directly (tests, tools).
//!
//! Groups: a sweep over an axis other than the dashpot, the box height and
//! the frequency (a seed, the number of particles, a material constant)
//! splits the curves into groups (`experiment::plan::Curve::group`). Figs. 4
//! and 5 draw a line per group and dashpot; the figures of single curves
//! (Figs. 1b, 2, 3, 6 and the added mass) draw the first group, whose points
//! are also the ones `publish.timeseries` and `publish.snapshot` select.

use std::collections::BTreeMap;
use std::path::Path;

use crate::analysis::{FrfModel, Numerator};
use crate::io::analysis::{read_fits, read_frf, FitRow, FrfRow};
use crate::io::{bool_column, f64_column, read_parquet};

use super::FigureError;

/// The primary system and the particles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constants {
    /// Primary mass, kg; spring, N/m; base amplitude, m.
    pub m: f64,
    pub k: f64,
    pub u: f64,
    /// Total particle mass, kg.
    pub mp: f64,
    /// Particle radius, m; box cross-section, m.
    pub radius: f64,
    pub lx: f64,
    pub ly: f64,
}

impl Constants {
    /// The FRF model of Eq. 5 for a primary dashpot `c`.
    pub fn model(&self, c: f64, numerator: Numerator) -> FrfModel {
        FrfModel { k: self.k, u: self.u, c_primary: c, numerator }
    }
}

/// The FRF curves that Figs. 2, 3 and the added mass draw: one dashpot and
/// some box heights (the experiment's `figure_curves`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrfCurves {
    /// Primary dashpot, N s/m.
    pub c: f64,
    /// Box heights, m (matched within 0.5%).
    pub lz: Vec<f64>,
}

impl Default for FrfCurves {
    /// The paper's: Lz = 0.057, 0.1225 and 0.372 m at C = 7.6 N s/m (its
    /// Figs. 2 and 3).
    fn default() -> Self {
        FrfCurves { c: 7.6, lz: vec![0.057, 0.1225, 0.372] }
    }
}

/// The groups of an experiment's curves, first group first: each one's
/// name ("path=value,..."; "" for an experiment without groups) and system,
/// and which group each curve (the tables' `curve` label) belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct Groups {
    pub names: Vec<String>,
    pub consts: Vec<Constants>,
    pub of_curve: BTreeMap<String, usize>,
}

impl Groups {
    /// One group: every curve on the system `consts`.
    pub fn one(consts: Constants) -> Self {
        Groups { names: vec![String::new()], consts: vec![consts], of_curve: BTreeMap::new() }
    }

    /// The group of a table row's `curve` label (the first group for a
    /// label it does not know, or a table without the column).
    fn of(&self, curve: Option<&String>) -> usize {
        curve.and_then(|c| self.of_curve.get(c)).copied().unwrap_or(0)
    }
}

/// The fits of one group after the first (Figs. 4 and 5).
#[derive(Debug, Clone, PartialEq)]
pub struct GroupFits {
    pub name: String,
    pub consts: Constants,
    pub fits: Vec<FitRow>,
}

/// The recorded tail of one run (Fig. 6).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    pub c: f64,
    pub lz: f64,
    pub f: f64,
    pub t: Vec<f64>,
    pub z: Vec<f64>,
    pub z_low: Vec<f64>,
    pub z_high: Vec<f64>,
    pub f_part: Vec<f64>,
    /// The steadiness of the run's own analysis window (steady, spread),
    /// where the table records it (`None` in a table written before
    /// 2026-12-14, whose panels take the FRF point's).
    pub steady: Option<(bool, f64)>,
    /// The run's group, where the table names it (`publish.timeseries`
    /// with `group`); `None` otherwise.
    pub group: Option<String>,
}

/// The final particles of one run (Fig. 1b), box frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Particles {
    /// Box height, m.
    pub lz: f64,
    /// Drive frequency of the run, Hz (NaN where the table has none).
    pub f: f64,
    /// The run's group, where the table names it (`publish.snapshot` with
    /// `group`).
    pub group: Option<String>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// Each sphere's radius, m, where the table has the column (a bed of
    /// several species); None: all of the system's radius.
    pub radius: Option<Vec<f64>>,
    /// Each sphere's species (from 0), where the table has the column (a
    /// bed of several species, sizes or materials); None: one species.
    pub species: Option<Vec<u32>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FigureData {
    /// The first group's system, FRF points and fits (of the numerator the
    /// figures draw).
    pub consts: Constants,
    pub frf: Vec<FrfRow>,
    pub fits: Vec<FitRow>,
    /// The first group's name ("" without groups).
    pub group: String,
    /// The fits of every other group (empty without groups).
    pub others: Vec<GroupFits>,
    /// The curves of Figs. 2, 3 and the added mass.
    pub frf_curves: FrfCurves,
    pub numerator: Numerator,
    pub series: Vec<Series>,
    pub snapshot: Option<Particles>,
    /// The settings of a comparison experiment (speed-error figure).
    pub comparison: Option<Vec<super::pareto::SettingPoint>>,
}

fn terr(dir: &Path) -> impl Fn(String) -> FigureError + '_ {
    move |e| FigureError::Tables { dir: dir.to_path_buf(), error: e }
}

impl FigureData {
    /// Reads the published tables in `dir`, each row into its group of
    /// `groups`; `numerator` picks the fits drawn, `frf_curves` the curves
    /// of Figs. 2, 3 and the added mass.
    pub fn load(dir: &Path, groups: &Groups, numerator: Numerator, frf_curves: FrfCurves) -> Result<Self, FigureError> {
        let e = terr(dir);
        let frf_df = read_parquet(&dir.join("frf.parquet")).map_err(|x| e(x.to_string()))?;
        let fits_df = read_parquet(&dir.join("fits.parquet")).map_err(|x| e(x.to_string()))?;
        let group_of = |df: &polars::prelude::DataFrame| -> Result<Vec<usize>, FigureError> {
            let labels = match df.column("curve") {
                Ok(_) => Some(crate::io::str_column(df, "curve").map_err(|x| e(x.to_string()))?),
                Err(_) => None,
            };
            Ok((0..df.height()).map(|i| groups.of(labels.as_ref().map(|l| &l[i]))).collect())
        };
        let (frf_group, fits_group) = (group_of(&frf_df)?, group_of(&fits_df)?);
        let frf = read_frf(&frf_df).map_err(|x| e(x.to_string()))?;
        let fits = read_fits(&fits_df).map_err(|x| e(x.to_string()))?;
        let frf = frf.into_iter().zip(frf_group).filter(|(_, g)| *g == 0).map(|(r, _)| r).collect();
        let mut by_group: Vec<Vec<FitRow>> = vec![Vec::new(); groups.names.len()];
        for (f, g) in fits.into_iter().zip(fits_group) {
            if f.numerator == numerator.name() {
                by_group[g].push(f);
            }
        }
        let mut by_group = by_group.into_iter();
        let fits = by_group.next().unwrap_or_default();
        let others = by_group
            .zip(groups.names.iter().zip(&groups.consts).skip(1))
            .map(|(fits, (name, consts))| GroupFits { name: name.clone(), consts: *consts, fits })
            .collect();
        let consts = groups.consts[0];
        let mut series = Vec::new();
        let ts = dir.join("timeseries.parquet");
        if ts.is_file() {
            let df = read_parquet(&ts).map_err(|x| e(x.to_string()))?;
            let col = |n: &str| f64_column(&df, n).map_err(|x| e(x.to_string()));
            let (c, lz, f, t, z, lo, hi, fp) = (col("c")?, col("lz")?, col("f")?, col("t")?, col("z")?, col("z_low")?, col("z_high")?, col("f_part")?);
            let has = |n: &str| df.column(n).is_ok();
            let steady = if has("steady") && has("spread") {
                Some((bool_column(&df, "steady").map_err(|x| e(x.to_string()))?, col("spread")?))
            } else {
                None
            };
            let group = if has("group") { Some(crate::io::str_column(&df, "group").map_err(|x| e(x.to_string()))?) } else { None };
            let group_of = |i: usize| group.as_ref().map(|g| g[i].clone());
            for i in 0..t.len() {
                let new = series.last().map_or(true, |s: &Series| (s.c, s.lz, s.f) != (c[i], lz[i], f[i]) || s.group != group_of(i));
                if new {
                    series.push(Series {
                        c: c[i],
                        lz: lz[i],
                        f: f[i],
                        steady: steady.as_ref().map(|(s, sp)| (s[i], sp[i])),
                        group: group_of(i),
                        ..Default::default()
                    });
                }
                let s = series.last_mut().expect("a series");
                s.t.push(t[i]);
                s.z.push(z[i]);
                s.z_low.push(lo[i]);
                s.z_high.push(hi[i]);
                s.f_part.push(fp[i]);
            }
        }
        let sn = dir.join("snapshot.parquet");
        let snapshot = if sn.is_file() {
            let df = read_parquet(&sn).map_err(|x| e(x.to_string()))?;
            let col = |n: &str| f64_column(&df, n).map_err(|x| e(x.to_string()));
            let group = match df.column("group") {
                Ok(_) => crate::io::str_column(&df, "group").map_err(|x| e(x.to_string()))?.into_iter().next(),
                Err(_) => None,
            };
            let first = |n: &str| df.column(n).ok().and_then(|_| col(n).ok()).and_then(|v| v.first().copied()).unwrap_or(f64::NAN);
            let radius = match df.column("radius") {
                Ok(_) => Some(col("radius")?),
                Err(_) => None,
            };
            let species = match df.column("species") {
                Ok(c) => Some(c.u32().map_err(|x| e(x.to_string()))?.into_no_null_iter().collect()),
                Err(_) => None,
            };
            Some(Particles { lz: col("lz")?.first().copied().unwrap_or(f64::NAN), f: first("f"), group, x: col("x")?, y: col("y")?, z: col("z")?, radius, species })
        } else {
            None
        };
        let comparison = super::pareto::load(dir)?;
        Ok(FigureData { consts, frf, fits, group: groups.names[0].clone(), others, frf_curves, numerator, series, snapshot, comparison })
    }

    /// The group to name in a single run's title: the run's own where its
    /// table names it, else the first group's where the sweep makes groups,
    /// else "" (Figs. 1b and 6).
    pub fn run_group<'a>(&'a self, own: Option<&'a str>) -> &'a str {
        match own {
            Some(g) => g,
            None if self.others.is_empty() => "",
            None => &self.group,
        }
    }

    /// The system of the group named `group` (the first group's where it is
    /// `None` or names none of them).
    pub fn consts_of(&self, group: Option<&str>) -> &Constants {
        group.and_then(|g| self.others.iter().find(|o| o.name == g)).map_or(&self.consts, |o| &o.consts)
    }

    /// Every group's (name, system, fits), the first group first.
    pub fn groups(&self) -> Vec<(&str, &Constants, &[FitRow])> {
        std::iter::once((self.group.as_str(), &self.consts, self.fits.as_slice()))
            .chain(self.others.iter().map(|g| (g.name.as_str(), &g.consts, g.fits.as_slice())))
            .collect()
    }

    /// " (group)" after the title of a figure of the first group's curves,
    /// where the experiment has several groups; "" otherwise.
    pub fn group_note(&self) -> String {
        if self.others.is_empty() || self.group.is_empty() {
            String::new()
        } else {
            format!(" ({})", self.group)
        }
    }

    /// The distinct primary dashpots, ascending (of every group).
    pub fn dashpots(&self) -> Vec<f64> {
        let others = self.others.iter().flat_map(|g| g.fits.iter().map(|f| f.c));
        let mut c: Vec<f64> = self.fits.iter().map(|f| f.c).chain(self.frf.iter().map(|r| r.c)).chain(others).collect();
        c.sort_by(f64::total_cmp);
        c.dedup();
        c
    }

    /// The FRF points of (c, lz) in ascending f; lz matches within 0.5%.
    pub fn curve(&self, c: f64, lz: f64) -> Vec<&FrfRow> {
        let mut v: Vec<&FrfRow> = self.frf.iter().filter(|r| r.c == c && (r.lz - lz).abs() <= 5e-3 * lz).collect();
        v.sort_by(|a, b| a.point.f.total_cmp(&b.point.f));
        v
    }

    /// The fit of (c, lz).
    pub fn fit(&self, c: f64, lz: f64) -> Option<&FitRow> {
        self.fits.iter().find(|f| f.c == c && (f.lz - lz).abs() <= 5e-3 * lz)
    }

    /// The first group's fits of one dashpot in ascending Lz.
    pub fn fits_of(&self, c: f64) -> Vec<&FitRow> {
        fits_of(&self.fits, c)
    }
}

/// The fits of one dashpot in ascending Lz.
pub fn fits_of(fits: &[FitRow], c: f64) -> Vec<&FitRow> {
    let mut v: Vec<&FitRow> = fits.iter().filter(|f| f.c == c).collect();
    v.sort_by(|a, b| a.lz.total_cmp(&b.lz));
    v
}
