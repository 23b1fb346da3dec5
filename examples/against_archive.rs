//! The linear start's check against archived paper-fidelity runs (README,
//! "The linear start"): the fits of `results/linear-start/` (run `pdlab run
//! experiments/linear-start.yaml` first) against those of the published
//! dataset `results/speed-vs-error/`, whose 13.12 s dense-bed runs are too
//! costly to repeat here (up to 55 core-minutes each). Both experiments
//! share the base scene, record window and analysis, so the settings they
//! both have must fit identically: the first two rows say they do. No DEM
//! runs.
//!
//! cargo run --release --example against_archive

use std::collections::BTreeMap;
use std::path::Path;

/// The fits (numerator `effective`) of an experiment's published table:
/// setting → (M_eff kg, C_eff N s/m).
fn fits(dir: &str) -> anyhow::Result<BTreeMap<String, (f64, f64)>> {
    let df = pdlab::io::read_parquet(&Path::new(dir).join("fits.parquet"))?;
    let curve: Vec<String> = df.column("curve")?.str()?.into_no_null_iter().map(str::to_string).collect();
    let rows = pdlab::io::analysis::read_fits(&df)?;
    let mut out = BTreeMap::new();
    for (c, r) in curve.iter().zip(rows) {
        if r.numerator != "effective" {
            continue;
        }
        let setting = c.split(',').find_map(|kv| kv.strip_prefix("setting=")).unwrap_or(c).to_string();
        out.insert(setting, (r.fit.m_eff, r.fit.c_eff));
    }
    Ok(out)
}

fn main() -> anyhow::Result<()> {
    let archive = fits("results/speed-vs-error")?;
    let here = fits("results/linear-start")?;
    let m_p = 250.0 * 8030.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    // (setting here, archived reference)
    let pairs = [
        ("soft1000-dt2-3s-dense", "soft1000-dt2-3s-dense"),
        ("soft1000-dt2-3s-dense057-c26", "soft1000-dt2-3s-dense057-c26"),
        ("soft1000-dt2-3s-dense", "paper-long-dense"),
        ("lin-1.5s-dense", "paper-long-dense"),
        ("lin-2s-dense", "paper-long-dense"),
        ("lin-3s-dense", "paper-long-dense"),
        ("soft1000-dt2-3s-dense057-c26", "paper-c26-dense057"),
        ("rest-1.5s-dense057-c26", "paper-c26-dense057"),
        ("lin-1.5s-dense057-c26", "paper-c26-dense057"),
        ("lin-2s-dense057-c26", "paper-c26-dense057"),
    ];
    println!("{:30} {:30} {:>9} {:>9} {:>12} {:>12}", "setting (linear-start)", "against (speed-vs-error)", "M_eff", "C_eff", "ΔM_eff/m_p", "ΔC_eff/C_eff");
    for (s, r) in pairs {
        let (Some(a), Some(b)) = (here.get(s), archive.get(r)) else {
            anyhow::bail!("no fit of {s} in results/linear-start or of {r} in results/speed-vs-error; run pdlab run experiments/linear-start.yaml");
        };
        // a setting both experiments have: the same runs, so the same bits
        if s == r && (a.0.to_bits(), a.1.to_bits()) != (b.0.to_bits(), b.1.to_bits()) {
            anyhow::bail!("{s} fits differently here ({a:?}) and in the archive ({b:?}): the two experiments no longer share their scene");
        }
        println!("{s:30} {r:30} {:9.4} {:9.3} {:+12.4} {:+12.4}", a.0, a.1, (a.0 - b.0) / m_p, (a.1 - b.1) / b.1);
    }
    Ok(())
}
