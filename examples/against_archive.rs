//! Checks against archived paper-fidelity runs: the fits of an experiment
//! whose base scene, record window and analysis are those of
//! `experiments/speed-vs-error.yaml` against the published dataset
//! `results/speed-vs-error/`, whose paper-fidelity runs are too costly to
//! repeat here (up to 55 core-minutes each). Settings that both experiments
//! have must fit identically: those rows say they do. No DEM runs.
//!
//! - `linear-start` (the default; README, "The linear start"): the dense
//!   beds started on the linear orbit, against the 13.12 s dense runs;
//! - `step-check` (README, "The time step of the chaotic regimes"): E/10 at
//!   two and three times its scaled step, against the paper's model near
//!   the optimum at both dashpots.
//!
//! Run the experiment first (`pdlab run experiments/NAME.yaml`), then
//! `cargo run --release --example against_archive -- NAME`.

use std::collections::BTreeMap;
use std::path::Path;

/// (setting, C N s/m, Lz m) of a curve: a key that orders and compares.
type Curve = (String, String, String);

/// The fits (numerator `effective`) of an experiment's published table:
/// curve → (M_eff kg, C_eff N s/m).
fn fits(dir: &str) -> anyhow::Result<BTreeMap<Curve, (f64, f64)>> {
    let df = pdlab::io::read_parquet(&Path::new(dir).join("fits.parquet"))?;
    let curve: Vec<String> = df.column("curve")?.str()?.into_no_null_iter().map(str::to_string).collect();
    let rows = pdlab::io::analysis::read_fits(&df)?;
    let mut out = BTreeMap::new();
    for (c, r) in curve.iter().zip(rows) {
        if r.numerator != "effective" {
            continue;
        }
        let get = |k: &str| c.split(',').find_map(|kv| kv.strip_prefix(k)).map(str::to_string);
        let key = (get("setting=").unwrap_or(c.clone()), format!("{}", r.c), format!("{}", r.lz));
        out.insert(key, (r.fit.m_eff, r.fit.c_eff));
    }
    Ok(out)
}

/// (setting here, archived experiment, its reference setting) of each
/// experiment.
fn pairs(name: &str) -> anyhow::Result<Vec<(&'static str, &'static str, &'static str)>> {
    const SVE: &str = "speed-vs-error";
    const RC: &str = "regime-check";
    Ok(match name {
        "linear-start" => vec![
            ("soft1000-dt2-3s-dense", SVE, "soft1000-dt2-3s-dense"),
            ("soft1000-dt2-3s-dense057-c26", SVE, "soft1000-dt2-3s-dense057-c26"),
            ("soft1000-dt2-3s-dense", SVE, "paper-long-dense"),
            ("lin-1.5s-dense", SVE, "paper-long-dense"),
            ("lin-2s-dense", SVE, "paper-long-dense"),
            ("lin-3s-dense", SVE, "paper-long-dense"),
            ("soft1000-dt2-3s-dense057-c26", SVE, "paper-c26-dense057"),
            ("rest-1.5s-dense057-c26", SVE, "paper-c26-dense057"),
            ("lin-1.5s-dense057-c26", SVE, "paper-c26-dense057"),
            ("lin-2s-dense057-c26", SVE, "paper-c26-dense057"),
        ],
        "step-check" => vec![
            ("soft10", SVE, "soft10"),
            ("soft10-c26", SVE, "soft10-c26"),
            ("soft10-c26-dense", SVE, "soft10-c26-dense"),
            ("soft10", SVE, "paper"),
            ("soft10-dt2", SVE, "paper"),
            ("soft10-dt3", SVE, "paper"),
            ("soft10", SVE, "paper-long"),
            ("soft10-dt2", SVE, "paper-long"),
            ("soft10-dt3", SVE, "paper-long"),
            ("soft10-c26", SVE, "paper-c26"),
            ("soft10-dt2-c26", SVE, "paper-c26"),
            ("soft10-dt3-c26", SVE, "paper-c26"),
            ("soft10-c26", SVE, "paper-long-c26"),
            ("soft10-dt2-c26", SVE, "paper-long-c26"),
            ("soft10-dt3-c26", SVE, "paper-long-c26"),
            ("soft10-c26-dense", SVE, "paper-c26-dense"),
            ("soft10-dt2-c26-dense", SVE, "paper-c26-dense"),
            ("soft10-dt3-c26-dense", SVE, "paper-c26-dense"),
            // C = 7.6 at 0.087 m, the chaotic regime's lowest box
            ("soft10", RC, "soft10"),
            ("soft10", RC, "paper"),
            ("soft10-dt2", RC, "paper"),
            ("soft10-dt3", RC, "paper"),
            ("soft10", RC, "paper-3s"),
            ("soft10-dt2", RC, "paper-3s"),
            ("soft10-dt3", RC, "paper-3s"),
        ],
        other => anyhow::bail!("no checks for `{other}`; use linear-start or step-check"),
    })
}

fn main() -> anyhow::Result<()> {
    let name = std::env::args().nth(1).unwrap_or_else(|| "linear-start".into());
    let pairs = pairs(&name)?;
    let here = fits(&format!("results/{name}"))?;
    let mut archives = BTreeMap::new();
    for (_, a, _) in &pairs {
        if !archives.contains_key(a) {
            archives.insert(*a, fits(&format!("results/{a}"))?);
        }
    }
    let m_p = 250.0 * 8030.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    println!(
        "{:22} {:30} {:>5} {:>7} {:>9} {:>9} {:>12} {:>12}",
        format!("setting ({name})"),
        "against (archived experiment)",
        "C",
        "Lz",
        "M_eff",
        "C_eff",
        "ΔM_eff/m_p",
        "ΔC_eff/C_eff"
    );
    for (s, a, r) in pairs {
        let archive = &archives[a];
        // every curve of the setting here that the reference has too
        let rows: Vec<_> = here
            .iter()
            .filter(|((hs, ..), _)| hs == s)
            .filter_map(|((_, c, lz), x)| archive.get(&(r.to_string(), c.clone(), lz.clone())).map(|y| (c, lz, x, y)))
            .collect();
        if rows.is_empty() {
            anyhow::bail!("no common curve of {s} in results/{name} and {r} in results/{a}; run pdlab run experiments/{name}.yaml");
        }
        for (c, lz, x, y) in rows {
            // a setting both experiments have: the same runs, so the same bits
            if s == r && (x.0.to_bits(), x.1.to_bits()) != (y.0.to_bits(), y.1.to_bits()) {
                anyhow::bail!("{s} at C = {c}, Lz = {lz} fits differently here ({x:?}) and in results/{a} ({y:?}): the two experiments no longer share their scene");
            }
            let against = format!("{r} ({a})");
            println!("{s:22} {against:30} {c:>5} {lz:>7} {:9.4} {:9.3} {:+12.4} {:+12.4}", x.0, x.1, (x.0 - y.0) / m_p, (x.1 - y.1) / y.1);
        }
    }
    Ok(())
}
