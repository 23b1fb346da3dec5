//! The frames of a run (`output.frames`) as files: [`frames_frame`] is the
//! Parquet table `run.frames.parquet` (one row per sphere and frame) and
//! [`write_dump`] the LAMMPS text dump `run.lammpstrj` (the `dump custom`
//! layout, which OVITO, VMD, ParaView and LAMMPS's `read_dump` read).
//! Both come from [`Frames`] (`crate::dem::frames`); `pdlab sim` writes them.

use std::io::Write;
use std::path::Path;

use polars::prelude::*;

use super::{col, sized_snapshot_frame, size_columns, write_via_temp, IoError};
use crate::dem::Params;
use crate::dem::frames::Frames;

/// The frames as one table: `frame`, `step`, `t` (s), `box_z` (m, the floor
/// in the lab frame), then the columns of `snapshot.parquet` (`id`, x…wz in
/// the box frame, `species` and `radius` for a bed of several species,
/// `q_*` when orientations are tracked), frame after frame.
pub fn frames_frame(f: &Frames, params: &Params) -> PolarsResult<DataFrame> {
    let mut out: Option<DataFrame> = None;
    for (k, s) in f.snaps.iter().enumerate() {
        let mut df = sized_snapshot_frame(s, params)?;
        let n = df.height();
        let head = [
            Column::new("frame".into(), vec![k as u32; n]),
            Column::new("step".into(), vec![f.step[k]; n]),
            col("t", &vec![s.t; n]),
            col("box_z", &vec![f.box_z[k]; n]),
        ];
        for (i, c) in head.into_iter().enumerate() {
            df.insert_column(i, c)?;
        }
        match out.as_mut() {
            Some(o) => {
                o.vstack_mut(&df)?;
            }
            None => out = Some(df),
        }
    }
    match out {
        Some(mut o) => {
            o.align_chunks();
            Ok(o)
        }
        None => {
            // no frame in the window: the columns, no rows
            let empty: Vec<f64> = Vec::new();
            DataFrame::new(vec![
                Column::new("frame".into(), Vec::<u32>::new()),
                Column::new("step".into(), Vec::<u64>::new()),
                col("t", &empty),
                col("box_z", &empty),
            ])
        }
    }
}

/// Writes the frames as a LAMMPS text dump to `path` (through a temporary
/// file and a rename): per frame `ITEM: TIME` (s), `ITEM: TIMESTEP` (steps
/// of δt), the box bounds (x in [0, lx], y in [0, ly], z from the floor to
/// the lid, lab frame, `ff` walls) and the columns `id type x y z vx vy vz
/// omegax omegay omegaz radius`, then `quatw quati quatj quatk` when
/// orientations are tracked. SI units (LAMMPS `units si`); z in the lab
/// frame (box frame plus the floor's position); ids from 1; type 1, or with
/// species the species' place in `particles.species` from 1, and each
/// sphere's radius; floats in the shortest form that reads back to the same
/// bits.
pub fn write_dump(path: &Path, f: &Frames, params: &Params) -> Result<(), IoError> {
    write_via_temp(path, |file| {
        let mut w = std::io::BufWriter::new(file);
        dump_to(&mut w, f, params)?;
        w.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        Ok(())
    })
}

/// The dump's text, written to `w` ([`write_dump`]).
pub fn dump_to(w: &mut impl Write, f: &Frames, params: &Params) -> std::io::Result<()> {
    let g = params.geom;
    let [lx, ly, lz] = [g.lx, g.ly, g.lz];
    let (kinds, radii) = size_columns(params).unwrap_or_else(|| (vec![0; params.n], vec![params.radius; params.n]));
    for (k, s) in f.snaps.iter().enumerate() {
        let zb = f.box_z[k];
        writeln!(w, "ITEM: TIME\n{:?}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}", s.t, f.step[k], s.x.len())?;
        writeln!(w, "ITEM: BOX BOUNDS ff ff ff\n{:?} {lx:?}\n{:?} {ly:?}\n{zb:?} {:?}", 0.0, 0.0, zb + lz)?;
        let quat = if s.q.is_some() { " quatw quati quatj quatk" } else { "" };
        writeln!(w, "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius{quat}")?;
        for i in 0..s.x.len() {
            write!(
                w,
                "{} {} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
                i + 1,
                kinds[i] + 1,
                s.x[i],
                s.y[i],
                s.z[i] + zb,
                s.vx[i],
                s.vy[i],
                s.vz[i],
                s.wx[i],
                s.wy[i],
                s.wz[i],
                radii[i]
            )?;
            if let Some(q) = &s.q {
                write!(w, " {:?} {:?} {:?} {:?}", q[0][i], q[1][i], q[2][i], q[3][i])?;
            }
            writeln!(w)?;
        }
    }
    Ok(())
}
