//! Polars adapters of the analysis tables: `frf` (one row per point) and
//! `fits` (one row per curve), written by the experiment stages and read by
//! the figures. Column names and meanings are in the README; these stay:
//! frf — c, lz, f, x, x_pp, x_h1, phase, m_add, c_add, steady, spread;
//! fits — c, lz, m_eff, m_eff_se, c_eff, c_eff_se, rms_residual, n_points,
//! iterations, termination.

use polars::prelude::*;

use crate::analysis::fit::{FitResult, FrfData};
use crate::analysis::steady::SteadyPoint;
use crate::io::str_column;

/// One row of `frf`: a steady point of the curve (C, Lz).
#[derive(Debug, Clone, PartialEq)]
pub struct FrfRow {
    /// Primary dashpot, N s/m.
    pub c: f64,
    /// Box height, m.
    pub lz: f64,
    pub point: SteadyPoint,
}

/// One row of `fits`.
#[derive(Debug, Clone, PartialEq)]
pub struct FitRow {
    pub c: f64,
    pub lz: f64,
    /// "effective" or "primary" (the Eq. 5 numerator).
    pub numerator: String,
    pub fit: FitResult,
}

fn f64s<T>(rows: &[T], name: &str, get: impl Fn(&T) -> f64) -> Column {
    Column::new(name.into(), rows.iter().map(get).collect::<Vec<f64>>())
}

/// The `frf` table.
pub fn frf_frame(rows: &[FrfRow]) -> PolarsResult<DataFrame> {
    DataFrame::new(vec![
        f64s(rows, "c", |r| r.c),
        f64s(rows, "lz", |r| r.lz),
        f64s(rows, "f", |r| r.point.f),
        f64s(rows, "x", |r| r.point.x),
        f64s(rows, "x_pp", |r| r.point.x_pp),
        f64s(rows, "x_h1", |r| r.point.x_h1),
        f64s(rows, "phase", |r| r.point.phase),
        f64s(rows, "f_h1", |r| r.point.f_h1),
        f64s(rows, "f_phase", |r| r.point.f_phase),
        f64s(rows, "m_add", |r| r.point.m_add),
        f64s(rows, "c_add", |r| r.point.c_add),
        Column::new("steady".into(), rows.iter().map(|r| r.point.steady).collect::<Vec<bool>>()),
        f64s(rows, "spread", |r| r.point.spread),
        Column::new("n_periods".into(), rows.iter().map(|r| r.point.n_periods).collect::<Vec<u32>>()),
        f64s(rows, "window_s", |r| r.point.window_s),
        Column::new("widened".into(), rows.iter().map(|r| r.point.widened).collect::<Vec<bool>>()),
    ])
}

/// The `fits` table.
pub fn fits_frame(rows: &[FitRow]) -> PolarsResult<DataFrame> {
    DataFrame::new(vec![
        f64s(rows, "c", |r| r.c),
        f64s(rows, "lz", |r| r.lz),
        Column::new("numerator".into(), rows.iter().map(|r| r.numerator.as_str()).collect::<Vec<&str>>()),
        f64s(rows, "m_eff", |r| r.fit.m_eff),
        f64s(rows, "m_eff_se", |r| r.fit.m_eff_se),
        f64s(rows, "c_eff", |r| r.fit.c_eff),
        f64s(rows, "c_eff_se", |r| r.fit.c_eff_se),
        f64s(rows, "rms_residual", |r| r.fit.rms_residual),
        Column::new("n_points".into(), rows.iter().map(|r| r.fit.n_points as u32).collect::<Vec<u32>>()),
        Column::new("iterations".into(), rows.iter().map(|r| r.fit.iterations).collect::<Vec<u64>>()),
        Column::new("termination".into(), rows.iter().map(|r| r.fit.termination.as_str()).collect::<Vec<&str>>()),
        Column::new("converged".into(), rows.iter().map(|r| r.fit.converged).collect::<Vec<bool>>()),
        f64s(rows, "m_start", |r| r.fit.start.0),
        f64s(rows, "c_start", |r| r.fit.start.1),
    ])
}

fn f(df: &DataFrame, name: &str) -> PolarsResult<Vec<f64>> {
    super::f64_column(df, name)
}
fn b(df: &DataFrame, name: &str) -> PolarsResult<Vec<bool>> {
    super::bool_column(df, name)
}

/// Reads the `frf` table back.
pub fn read_frf(df: &DataFrame) -> PolarsResult<Vec<FrfRow>> {
    let cols: Vec<Vec<f64>> = ["c", "lz", "f", "x", "x_pp", "x_h1", "phase", "f_h1", "f_phase", "m_add", "c_add", "spread", "window_s"]
        .iter()
        .map(|n| f(df, n))
        .collect::<PolarsResult<_>>()?;
    let steady = b(df, "steady")?;
    let widened = b(df, "widened")?;
    let n_periods: Vec<u32> = df.column("n_periods")?.u32()?.into_no_null_iter().collect();
    Ok((0..df.height())
        .map(|i| FrfRow {
            c: cols[0][i],
            lz: cols[1][i],
            point: SteadyPoint {
                f: cols[2][i],
                x: cols[3][i],
                x_pp: cols[4][i],
                x_h1: cols[5][i],
                phase: cols[6][i],
                f_h1: cols[7][i],
                f_phase: cols[8][i],
                m_add: cols[9][i],
                c_add: cols[10][i],
                steady: steady[i],
                spread: cols[11][i],
                n_periods: n_periods[i],
                window_s: cols[12][i],
                widened: widened[i],
            },
        })
        .collect())
}

/// Reads the `fits` table back.
pub fn read_fits(df: &DataFrame) -> PolarsResult<Vec<FitRow>> {
    let cols: Vec<Vec<f64>> = ["c", "lz", "m_eff", "m_eff_se", "c_eff", "c_eff_se", "rms_residual", "m_start", "c_start"]
        .iter()
        .map(|n| f(df, n))
        .collect::<PolarsResult<_>>()?;
    let numerator = str_column(df, "numerator")?;
    let termination = str_column(df, "termination")?;
    let converged = b(df, "converged")?;
    let n_points: Vec<u32> = df.column("n_points")?.u32()?.into_no_null_iter().collect();
    let iterations: Vec<u64> = df.column("iterations")?.u64()?.into_no_null_iter().collect();
    Ok((0..df.height())
        .map(|i| FitRow {
            c: cols[0][i],
            lz: cols[1][i],
            numerator: numerator[i].clone(),
            fit: FitResult {
                m_eff: cols[2][i],
                m_eff_se: cols[3][i],
                c_eff: cols[4][i],
                c_eff_se: cols[5][i],
                rms_residual: cols[6][i],
                n_points: n_points[i] as usize,
                iterations: iterations[i],
                termination: termination[i].clone(),
                converged: converged[i],
                start: (cols[7][i], cols[8][i]),
            },
        })
        .collect())
}

/// The FRF curves of a set of rows, one per (C, Lz), in ascending (C, Lz)
/// and, within a curve, ascending f — an order independent of the rows'.
pub fn frf_curves(rows: &[FrfRow]) -> Vec<(f64, f64, FrfData)> {
    let mut sorted: Vec<&FrfRow> = rows.iter().collect();
    sorted.sort_by(|a, b| a.c.total_cmp(&b.c).then(a.lz.total_cmp(&b.lz)).then(a.point.f.total_cmp(&b.point.f)));
    let mut out: Vec<(f64, f64, FrfData)> = Vec::new();
    for r in sorted {
        match out.last_mut() {
            Some((c, lz, d)) if *c == r.c && *lz == r.lz => {
                d.f.push(r.point.f);
                d.x.push(r.point.x);
            }
            _ => out.push((r.c, r.lz, FrfData { f: vec![r.point.f], x: vec![r.point.x] })),
        }
    }
    out
}

/// Steady points alone (the cached output of the steady stage): the `frf`
/// columns without `c` and `lz`.
pub fn steady_frame(points: &[SteadyPoint]) -> PolarsResult<DataFrame> {
    let rows: Vec<FrfRow> = points.iter().map(|p| FrfRow { c: f64::NAN, lz: f64::NAN, point: *p }).collect();
    let mut df = frf_frame(&rows)?;
    df.drop_in_place("c")?;
    df.drop_in_place("lz")?;
    Ok(df)
}

/// Reads [`steady_frame`] back.
pub fn read_steady(df: &DataFrame) -> PolarsResult<Vec<SteadyPoint>> {
    let mut df = df.clone();
    let n = df.height();
    df.with_column(Column::new("c".into(), vec![f64::NAN; n]))?;
    df.with_column(Column::new("lz".into(), vec![f64::NAN; n]))?;
    Ok(read_frf(&df)?.into_iter().map(|r| r.point).collect())
}

/// Fit results alone (the cached output of the fit stage): the `fits`
/// columns without `c`, `lz` and `numerator`.
pub fn fit_frame(fits: &[FitResult]) -> PolarsResult<DataFrame> {
    let rows: Vec<FitRow> = fits.iter().map(|f| FitRow { c: f64::NAN, lz: f64::NAN, numerator: String::new(), fit: f.clone() }).collect();
    let mut df = fits_frame(&rows)?;
    for c in ["c", "lz", "numerator"] {
        df.drop_in_place(c)?;
    }
    Ok(df)
}

/// Reads [`fit_frame`] back.
pub fn read_fit(df: &DataFrame) -> PolarsResult<Vec<FitResult>> {
    let mut df = df.clone();
    let n = df.height();
    df.with_column(Column::new("c".into(), vec![f64::NAN; n]))?;
    df.with_column(Column::new("lz".into(), vec![f64::NAN; n]))?;
    df.with_column(Column::new("numerator".into(), vec![""; n]))?;
    Ok(read_fits(&df)?.into_iter().map(|r| r.fit).collect())
}
