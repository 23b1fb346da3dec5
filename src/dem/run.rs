//! One run from its start to its end: [`run_from`] steps a [`Simulation`]
//! over a [`RunSpec`] in chunks of about 1% of it, feeding the samples to
//! the recorders of [`super::record`] and [`super::frames`] and to the
//! steady stop, and collects the [`RunOutput`]. Between chunks it reports
//! progress, honours a cancel, and, when asked, hands a
//! [`Checkpoint`] of everything it holds to the caller
//! ([`Checkpointing`]); `Start::Resume` goes on from one to the bit.

use std::sync::atomic::{AtomicBool, Ordering};

use super::checkpoint::{Checkpoint, Checkpointing, RunProgress};
use super::engine::Simulation;
use super::error::DemError;
use super::frames::FrameRecorder;
use super::handoff::{end_state, resume_time};
use super::params::Params;
use super::record::{snapshot, AdaptiveStats, Recorder, RunOutput, RunSpec, Start, Summary};
use super::steady_stop::StopWatch;

/// Runs `params` from the bed `positions` over `spec`. `progress` gets the
/// completed fraction about every 1% of the run.
pub fn run_scene(params: &Params, positions: &[[f64; 3]], spec: &RunSpec, progress: impl FnMut(f64)) -> Result<RunOutput, DemError> {
    run_scene_cancellable(params, positions, spec, progress, &AtomicBool::new(false))
}

/// [`run_scene`] that stops with [`DemError::Cancelled`] at the next 1% mark
/// once `cancel` is set.
pub fn run_scene_cancellable(
    params: &Params,
    positions: &[[f64; 3]],
    spec: &RunSpec,
    progress: impl FnMut(f64),
    cancel: &AtomicBool,
) -> Result<RunOutput, DemError> {
    run_from(params, Start::Bed(positions), spec, progress, cancel)
}

/// Runs `params` from `start` over `spec`: the window, the steady stop and
/// the duration count from the run's own start time.
pub fn run_from(params: &Params, start: Start, spec: &RunSpec, progress: impl FnMut(f64), cancel: &AtomicBool) -> Result<RunOutput, DemError> {
    run_checkpointed(params, start, spec, progress, cancel, None)
}

/// A run's progress at its start: the recorders, the steady stop's watch,
/// the energy at the start and the first sample (not fed to the watch).
/// `every`: steps of δt between samples.
fn fresh(params: &Params, spec: &RunSpec, sim: Simulation, every: u64) -> (Simulation, RunProgress) {
    let t_start = sim.t;
    // with a steady stop the end is unknown: record everything, trim at the end
    let window = if spec.steady_stop.is_some() { (0.0, spec.duration) } else { spec.window };
    let mut run = RunProgress {
        rec: Recorder::new((t_start + window.0, t_start + window.1), t_start),
        framer: spec.frames.map(|f| FrameRecorder::new(f, every as f64 * params.dt, t_start)),
        watch: match (spec.steady_stop, params.drive.omega()) {
            (Some(rule), w) if w > 0.0 => Some(StopWatch::new(rule, w / (2.0 * std::f64::consts::PI))),
            _ => None,
        },
        done: 0,
        e0: sim.energy().total(),
        t_start,
        wall_s: 0.0,
    };
    run.record(&sim);
    (sim, run)
}

/// [`run_from`] that hands a [`Checkpoint`] to `checkpoints` at the first
/// chunk boundary after each of its intervals, and on a cancel before it
/// returns [`DemError::Cancelled`]. Where the checkpoints are taken
/// changes no output bit (`tests/checkpoint.rs`).
pub fn run_checkpointed(
    params: &Params,
    start: Start,
    spec: &RunSpec,
    mut progress: impl FnMut(f64),
    cancel: &AtomicBool,
    mut checkpoints: Option<&mut Checkpointing>,
) -> Result<RunOutput, DemError> {
    for (f, v) in [("time.duration", spec.duration), ("output.sample_rate", spec.sample_rate)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(DemError::invalid(f, v, "must be a finite number > 0"));
        }
    }
    let n_steps = (spec.duration / params.dt).round() as u64;
    let every = ((1.0 / (spec.sample_rate * params.dt)).round() as u64).max(1);
    if let Some(f) = spec.frames {
        f.validate(spec.duration, spec.sample_rate, params.n)?;
    }
    let (mut sim, mut run) = match start {
        Start::Resume(c) => c.restore(params, spec)?,
        Start::Bed(positions) => fresh(params, spec, Simulation::new(params.clone(), positions)?, every),
        Start::Continue(end) => {
            let f = params.drive.omega() / (2.0 * std::f64::consts::PI);
            let n = end.particles.x.len();
            if n != params.n || !(f > 0.0) {
                return Err(DemError::invalid("start state", format!("{n} spheres"), "a run continues only from a run of the same scene at another drive frequency"));
            }
            fresh(params, spec, Simulation::resume(params.clone(), end, resume_time(end, f))?, every)
        }
    };
    let mut stopped = false;
    let chunk = (n_steps / 100).max(every);
    let chunk = chunk - chunk % every;
    let clock = std::time::Instant::now();
    let wall_before = run.wall_s;
    let mut last_checkpoint = 0.0;
    while run.done < n_steps {
        let k = chunk.min(n_steps - run.done);
        // sim.steps counts δt; a long step (time.adaptive) stops at the next
        // sample and at the chunk's end
        let end = run.done + k;
        while sim.steps < end {
            if sim.advance_until(every, end)? && run.sample(&sim) {
                stopped = true;
                break;
            }
        }
        if stopped {
            // the share of the duration run: a progress bar's total learns
            // that the rest will not be
            progress(sim.steps as f64 / n_steps as f64);
            break;
        }
        run.done += k;
        progress(run.done as f64 / n_steps as f64);
        let cancelled = cancel.load(Ordering::Relaxed) && run.done < n_steps;
        if let Some(c) = checkpoints.as_deref_mut() {
            let elapsed = clock.elapsed().as_secs_f64();
            if run.done < n_steps && (cancelled || elapsed - last_checkpoint >= c.every_s) {
                run.wall_s = wall_before + elapsed;
                let ck = Checkpoint::take(params, spec, &c.label, &sim, &run);
                (c.save)(&ck)?;
                last_checkpoint = elapsed;
            }
        }
        if cancelled {
            return Err(DemError::Cancelled { t: sim.t });
        }
    }
    let wall = wall_before + clock.elapsed().as_secs_f64();
    let RunProgress { mut rec, framer, e0, .. } = run;
    if spec.steady_stop.is_some() {
        // keep a tail as long as the planned window: it covers any analysis
        // window the planned one covered, the run being no longer
        rec.series.trim_before(sim.t - (spec.duration - spec.window.0));
    }
    let e1 = sim.energy().total();
    let a = sim.acc;
    let summary = Summary {
        steps: sim.steps,
        t_end: sim.t,
        wall_time_s: wall,
        max_overlap_rel: a.max_overlap / params.r_min(),
        max_impact_speed: a.max_impact_speed,
        e_dissipated_contacts: a.e_contacts,
        e_dissipated_dashpot: a.e_dashpot,
        w_drive: a.w_drive,
        delta_energy: e1 - e0,
        energy_residual: (e1 - e0) + a.e_contacts + a.e_dashpot - a.w_drive,
        contacts_per_step: a.contact_evals as f64 / sim.steps.max(1) as f64,
        contact_free_fraction: a.contact_free as f64 / (sim.steps + 1) as f64,
        list_builds: sim.list_builds(),
        adaptive: params.adaptive.map(|_| AdaptiveStats {
            integrator_steps: sim.integrator_steps(),
            long_steps: a.long_steps,
            long_time_fraction: a.long_ticks as f64 / sim.steps.max(1) as f64,
            long_step_contacts: a.long_step_contacts,
        }),
    };
    let snap = if spec.snapshot { Some(snapshot(&sim)) } else { None };
    let end = if spec.keep_end { Some(end_state(&sim)) } else { None };
    let frames = framer.map(|f| f.frames).unwrap_or_default();
    Ok(RunOutput { series: rec.series, snapshot: snap, frames, summary, end, top_at_builds: sim.top_at_builds() })
}
