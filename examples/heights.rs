//! What the default's box heights cost (README, "The box heights of the
//! default"): the fits of the preset `fast` (13 heights at C = 7.6, 14 at
//! C = 26.3) against those of `all-heights` (all 22 of the study as written,
//! the same fidelity per regime; the heights both run share their runs). At
//! each height fast leaves out, the fast curve's linear interpolation
//! between its neighbours against the fit there; and the optimal heights
//! (`optimum.parquet`) of both. No DEM runs: run `make figures` and
//! `pdlab run experiments/paper.yaml --fidelity all-heights` first.
//!
//! cargo run --release --example heights

use std::path::Path;

/// One fit: C (N s/m), Lz (m), M_eff and its SE (kg), C_eff and its SE (N s/m).
type Fit = (f64, f64, f64, f64, f64, f64);

fn fits(dir: &str) -> anyhow::Result<Vec<Fit>> {
    let df = pdlab::io::read_parquet(&Path::new(dir).join("fits.parquet"))?;
    let num: Vec<String> = pdlab::io::str_column(&df, "numerator")?;
    let col = |c: &str| pdlab::io::f64_column(&df, c);
    let (c, lz, m, ms, ce, cs) = (col("c")?, col("lz")?, col("m_eff")?, col("m_eff_se")?, col("c_eff")?, col("c_eff_se")?);
    let mut out: Vec<_> = (0..c.len()).filter(|&i| num[i] == "effective").map(|i| (c[i], lz[i], m[i], ms[i], ce[i], cs[i])).collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    Ok(out)
}

fn optimum(dir: &str) -> anyhow::Result<Vec<(f64, [f64; 4])>> {
    let df = pdlab::io::read_parquet(&Path::new(dir).join("optimum.parquet"))?;
    let num: Vec<String> = pdlab::io::str_column(&df, "numerator")?;
    let col = |c: &str| pdlab::io::f64_column(&df, c);
    let (c, a, ase, b, bse) = (col("c")?, col("lz_max_damping")?, col("lz_max_damping_se")?, col("lz_m_eff_equals_m")?, col("lz_m_eff_equals_m_se")?);
    Ok((0..c.len()).filter(|&i| num[i] == "effective").map(|i| (c[i], [a[i], ase[i], b[i], bse[i]])).collect())
}

fn main() -> anyhow::Result<()> {
    let m_p = 250.0 * 8030.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    let (fast, all) = (fits("results/paper")?, fits("results/paper-all-heights")?);
    println!("heights fast leaves out: fast's interpolation against the fit there (effective numerator)");
    println!("{:>5} {:>7} {:>9} {:>9} {:>10} {:>9} {:>9} {:>10} {:>9}", "C", "Lz", "M_eff", "interp", "dM/m_p", "C_eff", "interp", "dC/C_eff", "C_eff se");
    let (mut worst_m, mut worst_c) = (0.0f64, 0.0f64);
    for &(c, lz, m, _, ce, cs) in &all {
        let curve: Vec<_> = fast.iter().filter(|f| f.0 == c).collect();
        if curve.iter().any(|f| f.1 == lz) {
            // a height both presets run: the same runs, so the same fit
            let f = curve.iter().find(|f| f.1 == lz).unwrap();
            anyhow::ensure!(f.2 == m && f.4 == ce, "C = {c}, Lz = {lz}: the presets disagree at a shared height");
            continue;
        }
        let (Some(lo), Some(hi)) = (curve.iter().rev().find(|f| f.1 < lz), curve.iter().find(|f| f.1 > lz)) else { continue };
        let t = (lz - lo.1) / (hi.1 - lo.1);
        let (mi, ci) = (lo.2 + t * (hi.2 - lo.2), lo.4 + t * (hi.4 - lo.4));
        let (dm, dc) = ((mi - m) / m_p, (ci - ce) / ce);
        worst_m = worst_m.max(dm.abs());
        worst_c = worst_c.max(dc.abs());
        println!("{c:>5} {lz:>7} {m:>9.4} {mi:>9.4} {dm:>+10.3} {ce:>9.3} {ci:>9.3} {:>+9.1}% {:>8.1}%", 100.0 * dc, 100.0 * cs / ce);
    }
    println!("largest: |dM_eff| {worst_m:.3} m_p, |dC_eff| {:.1}%", 100.0 * worst_c);
    println!("\noptimal heights (m, ± the fits' standard errors propagated)");
    let (of, oa) = (optimum("results/paper")?, optimum("results/paper-all-heights")?);
    for (c, a) in &oa {
        if let Some((_, f)) = of.iter().find(|o| o.0 == *c) {
            println!(
                "C = {c}: largest C_eff at {:.4} ± {:.4} (fast) and {:.4} ± {:.4} (all heights); M_eff = M at {:.4} ± {:.4} and {:.4} ± {:.4}",
                f[0], f[1], a[0], a[1], f[2], f[3], a[2], a[3]
            );
        }
    }
    Ok(())
}
