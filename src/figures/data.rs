//! What the figures read: the published `frf`, `fits`, `timeseries` and
//! `snapshot` tables of one experiment, and the constants of its system
//! (M, K, U, m_p, R, the box). Built by [`FigureData::load`] from
//! `results/<name>/`, or directly (tests, tools).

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
}

/// The final particles of one run (Fig. 1b), box frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Particles {
    pub lz: f64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FigureData {
    pub consts: Constants,
    pub frf: Vec<FrfRow>,
    /// Fits of the numerator the figures draw.
    pub fits: Vec<FitRow>,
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
    /// Reads the published tables in `dir`; `numerator` picks the fits drawn.
    pub fn load(dir: &Path, consts: Constants, numerator: Numerator) -> Result<Self, FigureError> {
        let e = terr(dir);
        let frf = read_frf(&read_parquet(&dir.join("frf.parquet")).map_err(|x| e(x.to_string()))?).map_err(|x| e(x.to_string()))?;
        let fits = read_fits(&read_parquet(&dir.join("fits.parquet")).map_err(|x| e(x.to_string()))?).map_err(|x| e(x.to_string()))?;
        let fits = fits.into_iter().filter(|f| f.numerator == numerator.name()).collect();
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
            for i in 0..t.len() {
                let new = series.last().map_or(true, |s: &Series| (s.c, s.lz, s.f) != (c[i], lz[i], f[i]));
                if new {
                    series.push(Series {
                        c: c[i],
                        lz: lz[i],
                        f: f[i],
                        steady: steady.as_ref().map(|(s, sp)| (s[i], sp[i])),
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
            Some(Particles { lz: col("lz")?.first().copied().unwrap_or(f64::NAN), x: col("x")?, y: col("y")?, z: col("z")? })
        } else {
            None
        };
        let comparison = super::pareto::load(dir)?;
        Ok(FigureData { consts, frf, fits, numerator, series, snapshot, comparison })
    }

    /// The distinct primary dashpots, ascending.
    pub fn dashpots(&self) -> Vec<f64> {
        let mut c: Vec<f64> = self.fits.iter().map(|f| f.c).chain(self.frf.iter().map(|r| r.c)).collect();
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

    /// The fits of one dashpot in ascending Lz.
    pub fn fits_of(&self, c: f64) -> Vec<&FitRow> {
        let mut v: Vec<&FitRow> = self.fits.iter().filter(|f| f.c == c).collect();
        v.sort_by(|a, b| a.lz.total_cmp(&b.lz));
        v
    }
}
