//! A coarse FRF of the paper's scene through the analysis: one deposited bed
//! of 250 spheres, Lz and C from the command line, short runs at a shortcut
//! time step, steady state and both forms of the Eq. 5 fit. A demonstration of
//! the analysis on real runs until the experiment runner (issue 4) exists —
//! not paper fidelity (dt and run length are shortcuts).
//!
//! cargo run --release --example frf_demo -- LZ C DT DURATION OUT_DIR

use pdlab::analysis::fit::{fit_frf, FitOptions};
use pdlab::analysis::model::{FrfModel, Numerator};
use pdlab::analysis::steady::{steady_point, window, SteadyOptions, WindowSpec};
use pdlab::dem::deposit::{deposit, DepositionParams};
use pdlab::dem::record::{run_scene, RunSpec};
use pdlab::dem::{Drive, Params};
use pdlab::io::analysis::{fits_frame, frf_curves, frf_frame, FitRow, FrfRow};
use rayon::prelude::*;

fn main() -> anyhow::Result<()> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| a.get(i).map(|s| s.parse::<f64>()).transpose().map(|v| v.unwrap_or(d));
    let (lz, c, dt, duration) = (num(0, 0.1225)?, num(1, 7.6)?, num(2, 3.5e-7)?, num(3, 1.5)?);
    let out = std::path::PathBuf::from(a.get(4).cloned().unwrap_or_else(|| "results/demo".into()));
    let mut base = Params::paper(lz, c, Drive::Fixed);
    base.dt = dt;
    let bed = deposit(&base, &DepositionParams { dt: Some(4e-7), ..Default::default() })?;
    eprintln!("bed: top {:.4} m, height {:.4} m, settled in {:.2} s", bed.top, bed.height, bed.settle_time);
    let opts = SteadyOptions { window: WindowSpec::last(1.0 / 3.0, 2), ..Default::default() };
    let freqs: Vec<f64> = (0..13).map(|i| 6.0 + 1.5 * i as f64).collect();
    let rows: Vec<FrfRow> = freqs
        .par_iter()
        .map(|&f| -> anyhow::Result<FrfRow> {
            let mut p = base.clone();
            p.drive = Drive::Coupled { f, u: 0.0045 };
            let w = window(duration, f, &opts.window)?;
            let spec = RunSpec { duration, sample_rate: 20_000.0, window: (w.t0 - 1e-3, duration), snapshot: false, steady_stop: None, keep_end: false, frames: None };
            let run = run_scene(&p, &bed.positions, &spec, |_| {})?;
            let point = steady_point(&run.series, duration, f, &opts)?;
            eprintln!("f {f:5.2} Hz: X {:.3e} m (pp {:.3e}), m_add {:.4} kg, c_add {:.2} N s/m, steady {} ({:.3}), {:.0} s",
                point.x, point.x_pp, point.m_add, point.c_add, point.steady, point.spread, run.summary.wall_time_s);
            Ok(FrfRow { c, lz, point })
        })
        .collect::<anyhow::Result<_>>()?;
    let mut fits = Vec::new();
    for (c, lz, d) in frf_curves(&rows) {
        for numerator in [Numerator::Effective, Numerator::Primary] {
            let fit = fit_frf(&d, &FitOptions::new(FrfModel { k: 21500.0, u: 0.0045, c_primary: c, numerator }))?;
            println!(
                "Lz {lz} C {c} numerator {:9}: M_eff {:.4} ± {:.4} kg, C_eff {:.2} ± {:.2} N s/m, rms {:.2e} m, {} it ({})",
                numerator.name(), fit.m_eff, fit.m_eff_se, fit.c_eff, fit.c_eff_se, fit.rms_residual, fit.iterations, fit.termination
            );
            fits.push(FitRow { c, lz, numerator: numerator.name().into(), fit });
        }
    }
    pdlab::io::write_parquet(&out.join("frf.parquet"), &mut frf_frame(&rows)?)?;
    pdlab::io::write_parquet(&out.join("fits.parquet"), &mut fits_frame(&fits)?)?;
    Ok(())
}
