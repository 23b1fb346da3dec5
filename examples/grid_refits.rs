//! The refits of "The frequency grid" (README): the `paper-grid` runs of
//! `results/grid/` (run `pdlab run experiments/grid.yaml` first), fitted over
//! subsets of their 60 frequencies, unweighted and with spacing weights,
//! against the fit over all 60. No DEM runs.
//!
//! cargo run --release --example grid_refits

use pdlab::analysis::fit::{fit_frf, FitOptions, FrfData, Weights};
use pdlab::analysis::model::{FrfModel, Numerator};

fn main() -> anyhow::Result<()> {
    let df = pdlab::io::read_parquet(std::path::Path::new("results/grid/comparison_points.parquet"))?;
    let setting: Vec<String> = df.column("setting")?.str()?.into_no_null_iter().map(str::to_string).collect();
    let col = |c: &str| pdlab::io::f64_column(&df, c);
    let (c, lz, f, x) = (col("c")?, col("lz")?, col("f")?, col("x")?);
    let m_p = 250.0 * 8030.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    let half = |a: f64, b: f64| -> Vec<f64> { (0..=((b - a) / 0.5).round() as usize).map(|i| a + 0.5 * i as f64).collect() };
    let with_rigid = |dem: &[f64]| -> Vec<f64> { half(0.5, 6.0).into_iter().chain(dem.iter().copied()).collect() };
    let g24 = [8., 10., 12., 13., 14., 14.5, 15., 15.5, 16., 18., 22., 30.];
    let g25 = [8., 10., 12., 13., 14., 14.5, 15., 15.5, 16., 17., 18., 22., 30.];
    let fine: Vec<f64> = half(12.0, 18.0).into_iter().chain([8., 10., 19., 20., 22., 26., 30.]).collect();
    let grids = [
        ("24 points, unweighted", with_rigid(&g24), Weights::Uniform),
        ("24 points, spacing weights", with_rigid(&g24), Weights::Spacing),
        ("25 points, unweighted", with_rigid(&g25), Weights::Uniform),
        ("25 points, spacing weights", with_rigid(&g25), Weights::Spacing),
        ("0.5 Hz over 12-18 Hz + 7, unweighted", with_rigid(&fine), Weights::Uniform),
    ];
    println!("ΔM_eff / m_p and ΔC_eff / C_eff against the fit over all 60 frequencies (unweighted)");
    for (name, grid, weights) in &grids {
        let mut line = format!("{name:<40}");
        for &(cc, ll) in &[(7.6, 0.057), (7.6, 0.1225), (7.6, 0.372), (26.3, 0.087)] {
            let pts: Vec<(f64, f64)> =
                (0..setting.len()).filter(|&i| setting[i] == "paper-grid" && c[i] == cc && lz[i] == ll).map(|i| (f[i], x[i])).collect();
            anyhow::ensure!(pts.len() == 60, "C = {cc}, Lz = {ll}: {} points; run experiments/grid.yaml", pts.len());
            let model = FrfModel { k: 21500.0, u: 0.0045, c_primary: cc, numerator: Numerator::Effective };
            let fit = |sel: &[f64], w: Weights| {
                let d = FrfData { f: sel.to_vec(), x: sel.iter().map(|q| pts.iter().find(|p| p.0 == *q).expect("on the grid").1).collect() };
                fit_frf(&d, &FitOptions { weights: w, ..FitOptions::new(model) })
            };
            let all: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let (rf, r) = (fit(&all, Weights::Uniform)?, fit(grid, *weights)?);
            line += &format!("  C {cc}, Lz {ll}: {:+.3}, {:+.1}%", (r.m_eff - rf.m_eff) / m_p, 100.0 * (r.c_eff - rf.c_eff) / rf.c_eff);
        }
        println!("{line}");
    }
    Ok(())
}
