//! The one module that talks to polars: run outputs to Parquet tables and
//! back. Every write goes to a temporary file in the target directory and is
//! renamed into place, so a crash or kill never leaves a half-written table.
//! Tables hold only deterministic columns (no clock, no paths). The analysis
//! tables (`frf`, `fits`) are in [`analysis`].

pub mod analysis;
pub mod csv;
pub mod frames;

use std::fs::File;
use std::path::{Path, PathBuf};

use polars::prelude::*;

use crate::dem::handoff::EndState;
use crate::dem::record::{Snapshot, TimeSeries};
use crate::dem::Params;

/// Errors of reading or writing a table, with the path.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    #[error("cannot write {path}: {error}")]
    Write { path: PathBuf, error: Box<dyn std::error::Error + Send + Sync> },
    #[error("cannot read {path}: {error}")]
    Read { path: PathBuf, error: Box<dyn std::error::Error + Send + Sync> },
}

fn col(name: &str, v: &[f64]) -> Column {
    Column::new(name.into(), v)
}

/// The time series as a DataFrame (columns t, z, zdot, u, f_part, z_low, z_high, ke).
pub fn timeseries_frame(s: &TimeSeries) -> PolarsResult<DataFrame> {
    DataFrame::new(vec![
        col("t", &s.t),
        col("z", &s.z),
        col("zdot", &s.zdot),
        col("u", &s.u),
        col("f_part", &s.f_part),
        col("z_low", &s.z_low),
        col("z_high", &s.z_high),
        col("ke", &s.ke),
    ])
}

/// A run's summary as a one-row table: one column per field of
/// [`crate::dem::record::Summary`] (counts UInt64, the rest Float64), the
/// adaptive step's fields as `adaptive_*` where present, in name order,
/// except `wall_time_s`: the one clock-dependent field stays in the JSON
/// summary and on stdout, so the same run writes the same bytes.
pub fn summary_frame(s: &crate::dem::record::Summary) -> PolarsResult<DataFrame> {
    fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<Column>) {
        match v {
            serde_json::Value::Object(m) => {
                for (k, v) in m {
                    flatten(&if prefix.is_empty() { k.clone() } else { format!("{prefix}_{k}") }, v, out);
                }
            }
            serde_json::Value::Number(n) => out.push(match n.as_u64() {
                Some(u) => Column::new(prefix.into(), [u]),
                None => Column::new(prefix.into(), [n.as_f64().unwrap_or(f64::NAN)]),
            }),
            _ => {}
        }
    }
    let v = serde_json::to_value(s).map_err(|e| PolarsError::ComputeError(e.to_string().into()))?;
    let mut cols = Vec::new();
    flatten("", &v, &mut cols);
    cols.retain(|c| c.name().as_str() != "wall_time_s");
    DataFrame::new(cols)
}

/// Bed positions (columns x, y, z; box frame, m).
pub fn bed_frame(positions: &[[f64; 3]]) -> PolarsResult<DataFrame> {
    let get = |k: usize| positions.iter().map(|p| p[k]).collect::<Vec<f64>>();
    DataFrame::new(vec![col("x", &get(0)), col("y", &get(1)), col("z", &get(2))])
}

/// Reads [`bed_frame`] back.
pub fn read_bed(df: &DataFrame) -> PolarsResult<Vec<[f64; 3]>> {
    let (x, y, z) = (f64_column(df, "x")?, f64_column(df, "y")?, f64_column(df, "z")?);
    Ok((0..x.len()).map(|i| [x[i], y[i], z[i]]).collect())
}

/// Reads a time series frame back.
pub fn read_timeseries(df: &DataFrame) -> PolarsResult<TimeSeries> {
    Ok(TimeSeries {
        t: f64_column(df, "t")?,
        z: f64_column(df, "z")?,
        zdot: f64_column(df, "zdot")?,
        u: f64_column(df, "u")?,
        f_part: f64_column(df, "f_part")?,
        z_low: f64_column(df, "z_low")?,
        z_high: f64_column(df, "z_high")?,
        ke: f64_column(df, "ke")?,
    })
}

/// The snapshot as a DataFrame (one row per particle; q_* only when tracked).
pub fn snapshot_frame(s: &Snapshot) -> PolarsResult<DataFrame> {
    let ids: Vec<u32> = (0..s.x.len() as u32).collect();
    let mut cols = vec![
        Column::new("id".into(), ids),
        col("x", &s.x),
        col("y", &s.y),
        col("z", &s.z),
        col("vx", &s.vx),
        col("vy", &s.vy),
        col("vz", &s.vz),
        col("wx", &s.wx),
        col("wy", &s.wy),
        col("wz", &s.wz),
    ];
    if let Some(q) = &s.q {
        for (name, v) in ["q_w", "q_i", "q_j", "q_k"].iter().zip(q.iter()) {
            cols.push(col(name, v));
        }
    }
    DataFrame::new(cols)
}

/// The per-sphere size columns a bed of several species adds to a
/// snapshot or a frame (`species`, from 0 in the order of
/// `particles.species`, and `radius`, m); None for one size, whose tables
/// keep their columns.
pub fn size_columns(params: &Params) -> Option<(Vec<u32>, Vec<f64>)> {
    params.species.as_ref()?;
    let list = params.species_list();
    let kinds = list.iter().enumerate().flat_map(|(k, s)| std::iter::repeat_n(k as u32, s.n)).collect();
    Some((kinds, params.radii()))
}

/// [`snapshot_frame`] with the [`size_columns`] of `params` after `id`.
pub fn sized_snapshot_frame(s: &Snapshot, params: &Params) -> PolarsResult<DataFrame> {
    let mut df = snapshot_frame(s)?;
    if let Some((kinds, radii)) = size_columns(params) {
        df.insert_column(1, Column::new("species".into(), kinds))?;
        df.insert_column(2, col("radius", &radii))?;
    }
    Ok(df)
}

/// A run's end state as a DataFrame: the [`snapshot_frame`] of its
/// particles (without `id`), after the run's t, f, box_z and box_v repeated
/// on every row.
/// Needs at least one particle (a continued run carries a bed).
pub fn end_state_frame(e: &EndState) -> PolarsResult<DataFrame> {
    // columns t, f, box_z, box_v, x..wz: the layout the cached end states have
    let mut df = snapshot_frame(&e.particles)?.drop("id")?;
    let n = df.height();
    for (k, (name, v)) in [("t", e.particles.t), ("f", e.f), ("box_z", e.box_z), ("box_v", e.box_v)].into_iter().enumerate() {
        df.insert_column(k, Column::new(name.into(), vec![v; n]))?;
    }
    Ok(df)
}

/// Reads an end state frame back.
pub fn read_end_state(df: &DataFrame) -> PolarsResult<EndState> {
    let first = |name: &str| -> PolarsResult<f64> {
        f64_column(df, name)?.first().copied().ok_or_else(|| PolarsError::NoData(format!("end state without rows ({name})").into()))
    };
    let c = |name: &str| f64_column(df, name);
    let particles = Snapshot {
        t: first("t")?,
        x: c("x")?,
        y: c("y")?,
        z: c("z")?,
        vx: c("vx")?,
        vy: c("vy")?,
        vz: c("vz")?,
        wx: c("wx")?,
        wy: c("wy")?,
        wz: c("wz")?,
        q: None,
    };
    Ok(EndState { f: first("f")?, box_z: first("box_z")?, box_v: first("box_v")?, particles })
}

/// Writes `path` through `fill`, which writes a temporary file beside it;
/// the temporary is renamed into place, or removed when `fill` fails.
pub(crate) fn write_via_temp(path: &Path, fill: impl FnOnce(File) -> Result<(), Box<dyn std::error::Error + Send + Sync>>) -> Result<(), IoError> {
    let werr = |e: Box<dyn std::error::Error + Send + Sync>| IoError::Write { path: path.to_path_buf(), error: e };
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| werr(e.into()))?;
        }
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let res = File::create(&tmp).map_err(Into::into).and_then(fill).and_then(|()| std::fs::rename(&tmp, path).map_err(Into::into));
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res.map_err(werr)
}

/// Writes `bytes` to `path` atomically (temporary file, synced, then
/// renamed): a crash leaves the old file or the new one, never a part.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    write_via_temp(path, |mut f| {
        use std::io::Write;
        f.write_all(bytes)?;
        f.sync_all()?;
        Ok(())
    })
}

/// Writes `df` to `path` atomically (temporary file, then rename).
pub fn write_parquet(path: &Path, df: &mut DataFrame) -> Result<(), IoError> {
    off_pool(|| {
        write_via_temp(path, |f| {
            ParquetWriter::new(f).finish(df)?;
            Ok(())
        })
    })
}

/// Runs a polars call off the caller's rayon pool. polars runs on its own
/// rayon pool; a worker of another pool that waits for it steals work from
/// its own pool meanwhile, so a runner thread writing one run's table would
/// start the next DEM run on top of its stack. Called from a rayon worker,
/// `f` therefore runs on a plain scoped thread, and the worker simply blocks.
fn off_pool<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    if rayon::current_thread_index().is_some() {
        std::thread::scope(|s| s.spawn(f).join().expect("a polars call panicked"))
    } else {
        f()
    }
}

/// A frame as Parquet bytes (deterministic: no clock, no paths).
pub fn parquet_bytes(df: &mut DataFrame) -> PolarsResult<Vec<u8>> {
    off_pool(|| {
        let mut buf = Vec::new();
        ParquetWriter::new(&mut buf).finish(df)?;
        Ok(buf)
    })
}

/// A frame from Parquet bytes.
pub fn frame_from_bytes(bytes: &[u8]) -> PolarsResult<DataFrame> {
    off_pool(|| ParquetReader::new(std::io::Cursor::new(bytes)).finish())
}

/// Reads a Parquet table.
pub fn read_parquet(path: &Path) -> Result<DataFrame, IoError> {
    let rerr = |e: Box<dyn std::error::Error + Send + Sync>| IoError::Read { path: path.to_path_buf(), error: e };
    let f = File::open(path).map_err(|e| rerr(e.into()))?;
    off_pool(|| ParquetReader::new(f).finish()).map_err(|e| rerr(e.into()))
}

/// A float column of a frame as a vector.
pub fn f64_column(df: &DataFrame, name: &str) -> PolarsResult<Vec<f64>> {
    Ok(df.column(name)?.f64()?.into_no_null_iter().collect())
}

/// A boolean column of a frame as a vector.
pub fn bool_column(df: &DataFrame, name: &str) -> PolarsResult<Vec<bool>> {
    Ok(df.column(name)?.bool()?.into_no_null_iter().collect())
}

/// A string column of a frame as a vector.
pub fn str_column(df: &DataFrame, name: &str) -> PolarsResult<Vec<String>> {
    Ok(df.column(name)?.str()?.into_no_null_iter().map(str::to_string).collect())
}
