//! The speed benchmark (`pdlab bench`, `make bench`): the paper's scene —
//! 250 deposited spheres, Lz = 0.1225 m, δt = 8.75e-8 s, one core — coupled
//! at 15 Hz and shaken with A = 0.02 m at 15 Hz, F_part gathered every step.
//! Reports the median over segments of µs per step and ns per contact
//! evaluation, measured in the same run; the gas case runs with and without
//! adaptive time steps (µs per δt of simulated time), so their ratio is
//! measured in one run.

use std::time::Instant;

use crate::dem::deposit::{deposit, Bed, DepositionParams};
use crate::dem::params::Adaptive;
use crate::dem::{Drive, Params, Simulation};

/// One benchmark case.
#[derive(Debug, Clone)]
pub struct BenchRow {
    pub case: String,
    /// Median wall time per step of δt (simulated time / δt), µs.
    pub us_per_step: f64,
    /// Median active contacts per step.
    pub contacts_per_step: f64,
    /// Median wall time per contact evaluation (step time / contacts), ns.
    pub ns_per_contact: f64,
    /// Candidate pairs + wall entries in the lists at the end.
    pub candidates: usize,
    /// Steps per neighbour-list build over the timed segments.
    pub steps_per_build: f64,
    /// Fraction of the timed steps with no active contact: an adaptive time
    /// step could enlarge at most these.
    pub contact_free: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Times `segments` × `steps` steps after `warmup` s of simulated time.
pub fn time_case(case: &str, params: Params, bed: &Bed, warmup: f64, segments: usize, steps: u64) -> anyhow::Result<BenchRow> {
    let mut sim = Simulation::new(params.clone(), &bed.positions)?;
    let w = (warmup / params.dt) as u64;
    sim.run(w, u64::MAX, |_| {})?;
    let mut us = Vec::new();
    let mut cps = Vec::new();
    let b0 = sim.list_builds();
    let f0 = sim.acc.contact_free;
    for _ in 0..segments {
        let c0 = sim.acc.contact_evals;
        let t0 = Instant::now();
        // `run` takes the long steps of time.adaptive where allowed; a
        // "step" below is one δt of simulated time
        sim.run(steps, u64::MAX, |_| {})?;
        let el = t0.elapsed().as_secs_f64();
        us.push(el / steps as f64 * 1e6);
        cps.push((sim.acc.contact_evals - c0) as f64 / steps as f64);
    }
    let builds = (sim.list_builds() - b0).max(1);
    let ns: Vec<f64> = us.iter().zip(&cps).map(|(u, c)| u * 1e3 / c.max(1.0)).collect();
    let (p, wl) = sim.list_sizes();
    Ok(BenchRow {
        case: case.to_string(),
        us_per_step: median(us),
        contacts_per_step: median(cps),
        ns_per_contact: median(ns),
        candidates: p + wl,
        steps_per_build: (segments as u64 * steps) as f64 / builds as f64,
        contact_free: (sim.acc.contact_free - f0) as f64 / (segments as u64 * steps) as f64,
    })
}

/// Runs the benchmark; `quick` shortens the warm-up and the segments.
pub fn run(quick: bool) -> anyhow::Result<(Bed, f64, Vec<BenchRow>)> {
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    let t0 = Instant::now();
    // the bed is a static equilibrium: settle it at a coarser step, time at the paper's
    let bed = deposit(&base, &DepositionParams { dt: Some(4e-7), ..DepositionParams::default() })?;
    let dep = t0.elapsed().as_secs_f64();
    let (warm, seg, steps) = if quick { (0.01, 3, 20_000) } else { (0.2, 7, 100_000) };
    let rows = vec![
        time_case("bed at rest (fixed box)", base.clone(), &bed, 0.0, seg, steps)?,
        time_case(
            "coupled, 15 Hz, C = 7.6",
            Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }),
            &bed,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "coupled, 15 Hz, C = 7.6, Lz = 0.372 (gas)",
            Params::paper(0.372, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }),
            &bed,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "the gas, time.adaptive 64 δt (per δt)",
            Params { adaptive: Some(Adaptive::default()), ..Params::paper(0.372, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }) },
            &bed,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "shaker, A = 0.02 m, 15 Hz",
            Params::paper(0.1225, 7.6, Drive::Shaker { f: 15.0, a: 0.02 }),
            &bed,
            warm,
            seg,
            steps,
        )?,
    ];
    Ok((bed, dep, rows))
}
