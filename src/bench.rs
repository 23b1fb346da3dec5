//! The speed benchmark (`pdlab bench`, `make bench`): the paper's scene —
//! 250 deposited spheres, Lz = 0.1225 m, δt = 8.75e-8 s, one core — coupled
//! at 15 Hz and shaken with A = 0.02 m at 15 Hz, F_part gathered every step.
//! The driven cases settle for 1 s of simulated time (the transient of the
//! spring–mass decays in well under that) and are then timed over three whole
//! drive periods, one segment per period: the figure quoted is the total wall
//! time over the total steps of those periods (what a steady-state run costs),
//! beside the median and the slowest period, and ns per contact evaluation,
//! measured in the same run; the gas case runs with and without
//! adaptive time steps (µs per δt of simulated time), so their ratio is
//! measured in one run. A last set of cases tiles the deposited bed over
//! boxes k × k times the paper's cross-section (N = 250, 1000, 4000) and times
//! the steps and the neighbour-list build alone, so the contact search's
//! growth with N is measured, not assumed. The cost of a checkpoint of the
//! coupled scene ([`checkpoint_cost`]) is measured the same way, against
//! the same run without. Two cases run the bed at rest and the coupled
//! scene declared as two species of one size, on the contact loop of beds
//! of several species, beside the same cases on the one-size loop.

use std::time::Instant;

use crate::dem::deposit::{deposit, Bed, DepositionParams};
use crate::dem::neighbor::NeighborLists;
use crate::dem::params::{Adaptive, BoxGeom};
use crate::dem::{DemError, Drive, Params, Simulation};

/// One benchmark case.
#[derive(Debug, Clone)]
pub struct BenchRow {
    pub case: String,
    /// Wall time per step of δt (simulated time / δt) over all timed
    /// segments: total wall time / total steps, µs.
    pub us_per_step: f64,
    /// The median segment's µs per step.
    pub us_median: f64,
    /// The slowest segment's µs per step.
    pub us_max: f64,
    /// Active contacts per step over all segments.
    pub contacts_per_step: f64,
    /// Wall time per contact evaluation (total wall / total contacts), ns.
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

/// Times `segments` × `steps` steps after `warmup` s of simulated time
/// (for a driven case, `steps` is one drive period).
pub fn time_case(case: &str, params: Params, bed: &[[f64; 3]], warmup: f64, segments: usize, steps: u64) -> Result<BenchRow, DemError> {
    let mut sim = Simulation::new(params.clone(), bed)?;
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
    let (p, wl) = sim.list_sizes();
    // segments are of equal length: means over them are totals over the steps
    let n = us.len() as f64;
    let us_mean = us.iter().sum::<f64>() / n;
    let cps_mean = cps.iter().sum::<f64>() / n;
    Ok(BenchRow {
        case: case.to_string(),
        us_per_step: us_mean,
        us_median: median(us.clone()),
        us_max: us.iter().cloned().fold(0.0, f64::max),
        contacts_per_step: cps_mean,
        ns_per_contact: us_mean * 1e3 / cps_mean.max(1.0),
        candidates: p + wl,
        steps_per_build: (segments as u64 * steps) as f64 / builds as f64,
        contact_free: (sim.acc.contact_free - f0) as f64 / (segments as u64 * steps) as f64,
    })
}

/// Runs the benchmark; `quick` shortens the warm-up and the segments.
pub fn run(quick: bool) -> Result<(Bed, f64, Vec<BenchRow>), DemError> {
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    let t0 = Instant::now();
    // the bed is a static equilibrium: settle it at a coarser step, time at the paper's
    let bed = deposit(&base, &DepositionParams { dt: Some(4e-7), ..DepositionParams::default() })?;
    let dep = t0.elapsed().as_secs_f64();
    // driven: 1 s to steady state, then three periods of 15 Hz, one segment each
    let period = (1.0 / (15.0 * base.dt)).round() as u64;
    let (warm, seg, steps) = if quick { (0.01, 3, 20_000) } else { (1.0, 3, period) };
    let rows = vec![
        time_case("bed at rest (fixed box)", base.clone(), &bed.positions, 0.0, seg, steps)?,
        time_case(
            "coupled, 15 Hz, C = 7.6",
            Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }),
            &bed.positions,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "coupled, 15 Hz, C = 7.6, Lz = 0.372 (gas)",
            Params::paper(0.372, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }),
            &bed.positions,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "the gas, time.adaptive 64 δt (per δt)",
            Params { adaptive: Some(Adaptive::default()), ..Params::paper(0.372, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }) },
            &bed.positions,
            warm,
            seg,
            steps,
        )?,
        time_case(
            "shaker, A = 0.02 m, 15 Hz",
            Params::paper(0.1225, 7.6, Drive::Shaker { f: 15.0, a: 0.02 }),
            &bed.positions,
            warm,
            seg,
            steps,
        )?,
        time_case("bed at rest, two species of one size", two_species(base.clone()), &bed.positions, 0.0, seg, steps)?,
        time_case(
            "coupled 15 Hz, two species of one size",
            two_species(Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 })),
            &bed.positions,
            warm,
            seg,
            steps,
        )?,
    ];
    Ok((bed, dep, rows))
}

/// `p`'s bed declared as two species of its one size and density (125 +
/// 125): the same physics on the contact loop of beds of several species
/// (each sphere's radius, 1/m and 1/I, constants by species), so that its
/// rows against the one-size rows measure what that path costs.
fn two_species(mut p: Params) -> Params {
    let half = crate::dem::species::Species { n: p.n / 2, radius: p.radius, density: p.density, material: None };
    p.species = Some(vec![half, crate::dem::species::Species { n: p.n - half.n, ..half }]);
    p
}

/// One row of the growth-with-N benchmark: the bed at rest tiled k × k.
#[derive(Debug, Clone)]
pub struct ScaleRow {
    /// Spheres, 250 k².
    pub n: usize,
    /// The steps, as in [`BenchRow`].
    pub step: BenchRow,
    /// Wall time per step per sphere (mean over the segments), ns.
    pub ns_per_sphere_step: f64,
    /// Median wall time of one neighbour-list build, µs, the same positions
    /// built again and again (the branch predictor learns a small bed's
    /// build: optimistic below a few thousand spheres).
    pub build_us: f64,
    /// The same per sphere, ns.
    pub build_ns_per_sphere: f64,
    /// Median wall time of one build, µs, the spheres renumbered at random
    /// (seeded) before each: the same pairs and distance tests in an order
    /// the predictor has not seen, as in a run, where the spheres move
    /// between builds and the contact loop runs in between.
    pub build_fresh_us: f64,
    /// Distance tests of one build (all pairs would be N(N−1)/2).
    pub pair_tests: u64,
}

/// The bed `positions` tiled over a k × k wider box: k² times N in the
/// same packing (which relaxes where the side walls were, docs/benchmarks.md,
/// "Growth with N").
pub fn tiled(positions: &[[f64; 3]], geom: &BoxGeom, k: usize) -> Vec<[f64; 3]> {
    let mut pos = Vec::with_capacity(positions.len() * k * k);
    for a in 0..k {
        for b in 0..k {
            pos.extend(positions.iter().map(|p| [p[0] + a as f64 * geom.lx, p[1] + b as f64 * geom.ly, p[2]]));
        }
    }
    pos
}

/// The median wall time of `builds` neighbour-list builds of `pos` in the
/// box `geom`, µs, and the lists of the last. With `fresh`, the spheres are
/// renumbered by another seeded random permutation before each build: the
/// same pairs and distance tests, in an order the branch predictor has not
/// seen; without it the same positions are built again and again.
pub fn time_builds(pos: &[[f64; 3]], geom: &BoxGeom, params: &Params, builds: usize, fresh: bool) -> (f64, NeighborLists) {
    let mut rng = crate::random::Stream::seeded(3);
    let mut order: Vec<usize> = (0..pos.len()).collect();
    let mut nl = NeighborLists::default();
    let mut t = Vec::with_capacity(builds);
    for _ in 0..builds {
        if fresh {
            rng.shuffle(&mut order);
        }
        let pick = |a: usize| order.iter().map(|&i| pos[i][a]).collect::<Vec<f64>>();
        let (x, y, z) = (pick(0), pick(1), pick(2));
        let t0 = Instant::now();
        nl.build(&x, &y, &z, 0.0, crate::dem::neighbor::Radii::One(params.radius), params.skin * params.radius, geom);
        t.push(t0.elapsed().as_secs_f64() * 1e6);
    }
    (median(t), nl)
}

/// Times the bed at rest and the list build at N = 250, 1000 and 4000.
pub fn scaling(bed: &Bed, quick: bool) -> Result<Vec<ScaleRow>, DemError> {
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    // segments of equal work: 250 × steps sphere-steps each
    let (segments, steps, builds) = if quick { (3, 2_000, 5) } else { (5, 20_000, 21) };
    let mut rows = Vec::new();
    for k in [1usize, 2, 4] {
        let pos = tiled(&bed.positions, &base.geom, k);
        let n = pos.len();
        let geom = BoxGeom { lx: base.geom.lx * k as f64, ly: base.geom.ly * k as f64, lz: base.geom.lz };
        let params = Params { n, geom, ..base.clone() };
        let step = time_case(&format!("bed at rest, N = {n}"), params.clone(), &pos, 0.0, segments, (steps / (k * k)) as u64)?;
        let (build_us, nl) = time_builds(&pos, &geom, &params, builds, false);
        let (build_fresh_us, _) = time_builds(&pos, &geom, &params, builds, true);
        rows.push(ScaleRow {
            n,
            ns_per_sphere_step: step.us_per_step * 1e3 / n as f64,
            step,
            build_us,
            build_ns_per_sphere: build_us * 1e3 / n as f64,
            build_fresh_us,
            pair_tests: nl.pair_tests,
        });
    }
    Ok(rows)
}

/// What a checkpoint of the paper's scene costs ([`checkpoint_cost`]).
#[derive(Debug, Clone)]
pub struct CheckpointRow {
    /// Samples recorded when the last checkpoint was taken.
    pub samples: usize,
    /// Its size, bytes.
    pub bytes: usize,
    /// Checkpoints taken (one per chunk of 1%).
    pub checkpoints: usize,
    /// Median time to encode and write one (to_bytes, write, fsync,
    /// rename), ms.
    pub save_ms: f64,
    /// The slowest, ms.
    pub save_ms_max: f64,
}

/// The coupled paper scene at 15 Hz from its bed at rest, its whole time
/// series recorded at 2 kHz (as a run with a steady stop records it), with a
/// checkpoint at every chunk of 1% written to a temporary file and timed.
/// (The run's wall time with and without them differs by less than its
/// run-to-run scatter, so the writes are timed themselves.)
pub fn checkpoint_cost(bed: &Bed, quick: bool) -> Result<CheckpointRow, DemError> {
    use crate::dem::checkpoint::{Checkpoint, Checkpointing};
    use crate::dem::record::{RunSpec, Start};
    use crate::dem::run::run_checkpointed;
    use std::sync::atomic::AtomicBool;
    let params = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
    let duration = if quick { 0.005 } else { 0.05 };
    let spec = RunSpec { duration, sample_rate: 2000.0, window: (0.0, duration), snapshot: false, steady_stop: None, keep_end: false, frames: None };
    let path = std::env::temp_dir().join(format!("pdlab-bench-{}.checkpoint", std::process::id()));
    let mut saves = Vec::new();
    let mut last = (0, 0);
    {
        let mut c = Checkpointing {
            every_s: 0.0,
            label: "bench".into(),
            save: Box::new(|c: &Checkpoint| {
                let s = Instant::now();
                c.write(&path)?;
                saves.push(s.elapsed().as_secs_f64() * 1e3);
                last = (c.steps_done() as usize, std::fs::metadata(&path).map_or(0, |m| m.len() as usize));
                Ok(())
            }),
        };
        run_checkpointed(&params, Start::Bed(&bed.positions), &spec, |_| {}, &AtomicBool::new(false), Some(&mut c))?;
    }
    let _ = std::fs::remove_file(&path);
    let every = (1.0 / (spec.sample_rate * params.dt)).round() as usize;
    let max = saves.iter().cloned().fold(0.0, f64::max);
    Ok(CheckpointRow { samples: last.0 / every + 1, bytes: last.1, checkpoints: saves.len(), save_ms: median(saves), save_ms_max: max })
}
