//! The experiment commands: `pdlab run`, `status`, `figures`, `verify`,
//! `gc`, `archive`. Each loads the plan, works on `results/cache` and prints what
//! it did; the work itself is in `pdlab::experiment`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{bail, Context};
use clap::Args;

use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::{load_at, Plan};
use pdlab::experiment::runner::{self, RunOptions};
use pdlab::experiment::stages::Versions;
use pdlab::experiment::{archive, maintenance, status};

/// Where the cache and published results live.
#[derive(Args, Clone)]
pub struct Dirs {
    /// Results root: `<results>/<name>/` and `<results>/cache/`.
    #[arg(long, default_value = "results")]
    pub results: PathBuf,
    /// Figures root: `<figures>/<name>/`.
    #[arg(long, default_value = "figures")]
    pub figures: PathBuf,
}

impl Dirs {
    fn store(&self) -> Store {
        Store::new(self.results.join("cache"))
    }
}

#[derive(Args)]
pub struct RunArgs {
    /// Experiment file (see experiments/quick.yaml).
    pub experiment: PathBuf,
    /// Worker threads (each DEM run uses one).
    #[arg(short, long, default_value_t = default_jobs(), value_parser = parse_jobs)]
    pub jobs: usize,
    /// Print the plan (what is cached, what must run and why) and stop.
    #[arg(long)]
    pub dry_run: bool,
    /// The fidelity preset (default: the experiment's `fidelity.default`).
    #[arg(long)]
    pub fidelity: Option<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Wall-clock seconds between the checkpoints of each DEM run in flight
    /// (results/cache/dem/<key>.checkpoint), which the next `pdlab run`
    /// resumes from with the same bits; Ctrl-C writes one regardless; `inf`:
    /// on Ctrl-C only.
    #[arg(long, value_name = "SECONDS", default_value_t = runner::CHECKPOINT_EVERY_S, value_parser = parse_seconds)]
    pub checkpoint_every: f64,
    #[command(flatten)]
    pub dirs: Dirs,
}

/// `--checkpoint-every S`: a positive number of seconds, or `inf`.
fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 => Ok(v),
        _ => Err("use a number of wall-clock seconds > 0, e.g. 120, or inf for checkpoints on Ctrl-C only".into()),
    }
}

/// `-j N`: at least one worker.
fn parse_jobs(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("use a whole number of workers ≥ 1 (this machine has {} cores, the default)", default_jobs())),
    }
}

fn default_jobs() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

#[derive(Args)]
pub struct StatusArgs {
    pub experiment: PathBuf,
    /// The fidelity preset (default: the experiment's `fidelity.default`).
    #[arg(long)]
    pub fidelity: Option<String>,
    /// Threads the estimate assumes.
    #[arg(short, long, default_value_t = default_jobs(), value_parser = parse_jobs)]
    pub jobs: usize,
    #[command(flatten)]
    pub dirs: Dirs,
}

#[derive(Args)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub dirs: Dirs,
}

#[derive(Args)]
pub struct GcArgs {
    /// The experiments whose entries to keep (at every fidelity: as written
    /// and each preset).
    #[arg(required = true)]
    pub experiments: Vec<PathBuf>,
    #[command(flatten)]
    pub dirs: Dirs,
}

#[derive(Args)]
pub struct ArchiveArgs {
    /// Experiment file (omit with --check).
    pub experiment: Option<PathBuf>,
    /// Output bundle (.tar).
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Verify a bundle instead of writing one.
    #[arg(long, value_name = "FILE")]
    pub check: Option<PathBuf>,
    /// The fidelity preset whose published results to bundle (default: the
    /// experiment's `fidelity.default`).
    #[arg(long)]
    pub fidelity: Option<String>,
    #[command(flatten)]
    pub dirs: Dirs,
}

#[derive(Args)]
pub struct FiguresArgs {
    /// Experiment file whose published results (`<results>/<name>/`) to draw.
    pub experiment: PathBuf,
    /// The fidelity preset (default: the experiment's `fidelity.default`).
    #[arg(long)]
    pub fidelity: Option<String>,
    /// Draw even where `figures.json` says the figures are up to date.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub dirs: Dirs,
}

fn plan_at(path: &Path, fidelity: Option<&str>) -> anyhow::Result<Plan> {
    if !path.exists() {
        bail!("experiment file {} does not exist; the experiments are in experiments/ (for example experiments/quick.yaml)", path.display());
    }
    Ok(load_at(path, fidelity)?)
}

/// Where the sweep makes groups: which group's runs the published time
/// series and snapshot are (a selection without `group` takes the first
/// group that has its point).
fn print_published_groups(plan: &Plan) {
    let group = |i: usize| plan.curves[plan.points[i].curve].group.as_str();
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for &i in &plan.timeseries {
        match counts.iter_mut().find(|(g, _)| *g == group(i)) {
            Some((_, n)) => *n += 1,
            None => counts.push((group(i), 1)),
        }
    }
    let mut parts = Vec::new();
    if !counts.is_empty() {
        let of: Vec<String> = counts.iter().map(|(g, n)| format!("{g} ({n})")).collect();
        parts.push(format!("time series of {}", of.join(", ")));
    }
    if let Some(i) = plan.snapshot {
        parts.push(format!("the snapshot of {}", group(i)));
    }
    if !parts.is_empty() {
        println!("publish: {}; a selection without group: {{...}} takes the first group that has its point", parts.join("; "));
    }
}

fn print_status(plan: &Plan, s: &status::Status, jobs: usize) {
    let groups = pdlab::experiment::figures_stage::groups(plan).names.len();
    let in_groups = if groups > 1 { format!(" in {groups} groups") } else { String::new() };
    println!("experiment {} (fidelity {}): {} points, {} curves{in_groups}", plan.name, plan.fidelity, plan.points.len(), plan.curves.len());
    if groups > 1 {
        print_published_groups(plan);
    }
    println!("{:8} {:>7} {:>7}  why", "stage", "cached", "to run");
    for st in &s.stages {
        let why: Vec<String> = st.reasons.iter().map(|(r, n)| format!("{n} × {r}")).collect();
        println!("{:8} {:>7} {:>7}  {}", st.stage, st.cached, st.to_run, why.join("; "));
    }
    if s.rigid > 0 {
        println!("rigid    {:>7} points skip the DEM: the box stays below shortcuts.rigid_below_g × g, so the bed rests on the floor", s.rigid);
    }
    // with no run of this CPU cached, time the calibration scene here
    // (about 0.5 s) rather than trust another machine's speed or the prior's
    let measured = if s.calibrated_here || s.steps == 0 { None } else { pdlab::calibration::factor().ok() };
    let (scale, calib) = match measured {
        Some(f) => {
            let other = if s.calibrated_on > 0 { format!("; {} cached runs of another machine would say × {:.2}", s.calibrated_on, s.scale) } else { String::new() };
            (f, format!("{:.2} µs/step on average: the prior × {f:.2}, this CPU's speed on a 0.5 s calibration run against the prior's machine{other}", s.s_per_step_at(f) * 1e6))
        }
        None if s.calibrated_on > 0 => {
            let whose = if s.calibrated_here { "of this CPU" } else { "of another machine (none of this CPU cached)" };
            let classes = if s.by_class > 0 { format!(", {} of the runs to do from the cached run of their setting, regime and grains at their frequency nearest in box height", s.by_class) } else { String::new() };
            (s.scale, format!("{:.2} µs/step on average: the prior × {:.2}, from {} cached runs {whose}{classes}", s.s_per_step * 1e6, s.scale, s.calibrated_on))
        }
        None => (s.scale, format!("{:.2} µs/step on average: the prior, no cached runs to calibrate on", s.s_per_step * 1e6)),
    };
    if s.lid_free > 0 {
        println!("lid-free {:>6} dem runs will be stored from their family's tallest box's cached run (its bed never came within reach of their lid): no compute", s.lid_free);
    }
    if s.resuming > 0 {
        println!("resume   {:>6} dem runs go on from the checkpoint of a cut-off run ({:.3e} of their steps done, not in the estimate)", s.resuming, s.resumed_steps as f64);
    }
    if s.steps == 0 {
        println!("estimate: no DEM steps to compute");
        return;
    }
    let cs = s.steps as f64 * s.s_per_step_at(scale);
    // the core-seconds shared evenly, or the longest job where that is longer
    // (the runner starts the longest jobs first)
    let longest = s.longest_prior_s * scale;
    let even = cs / jobs.max(1) as f64;
    let bound = if longest > even { " (its longest job alone)" } else { "" };
    println!("estimate: {:.3e} DEM steps, ~{} of one core ({calib}); ~{} with -j {jobs}{bound}", s.steps as f64, human(cs), human(even.max(longest)));
    if s.lid_free_maybe > 0 {
        let saved = cs * s.maybe_share;
        println!(
            "         an upper bound: {} of these runs ({:.0}% of it, ~{} with -j {jobs}) share their scene with a taller box not yet run, and those whose lid its bed never comes within reach of will be stored from its run, not run",
            s.lid_free_maybe,
            100.0 * s.maybe_share,
            human(saved / jobs.max(1) as f64)
        );
    }
    if s.self_stopping > s.stopping_known {
        println!(
            "         an upper bound: {} of these runs ({:.0}% of it) stop themselves once steady (time.steady_stop) and are counted at their full duration",
            s.self_stopping - s.stopping_known,
            100.0 * s.stopping_share
        );
    }
    if s.stopping_known > 0 {
        println!(
            "         {} of these runs stop themselves once steady (time.steady_stop): counted at the length the cached run of their setting, regime, grains and stop at their frequency nearest in box height stopped at",
            s.stopping_known
        );
    }
}

/// Seconds as s, min, h or days.
fn human(s: f64) -> String {
    match s {
        s if s < 120.0 => format!("{s:.0} s"),
        s if s < 7200.0 => format!("{:.1} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.1} h", s / 3600.0),
        s => format!("{:.1} days", s / 86400.0),
    }
}

pub fn run(a: RunArgs) -> anyhow::Result<()> {
    let plan = plan_at(&a.experiment, a.fidelity.as_deref())?;
    let store = a.dirs.store();
    let versions = Versions::default();
    let st = status::status(&plan, &store, &versions, &a.dirs.results);
    print_status(&plan, &st, a.jobs);
    if a.dry_run {
        return Ok(());
    }
    let cancel = super::interrupt::flag(
        "interrupt: stopping the runs in flight, each with a checkpoint the next run resumes from; finished entries are kept (Ctrl-C again to exit at once)",
        "second interrupt: exiting now (finished entries are safe)",
    )?;
    let pb = super::progress::Bar::new(a.quiet, 1, "DEM runs");
    let opts = RunOptions { jobs: a.jobs, versions, cancel: cancel.clone(), progress: Arc::new(pb), results: a.dirs.results.clone(), figures: Some(a.dirs.figures.clone()), checkpoint_every_s: a.checkpoint_every };
    let t = std::time::Instant::now();
    let report = runner::run(&plan, &store, &opts).with_context(|| format!("running {}", a.experiment.display()))?;
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    for c in &report.corrupt {
        eprintln!("corrupted cache entry recomputed: {c}");
    }
    let stages = ["deposit", "dem", "steady", "fit"];
    let summary: Vec<String> = stages.iter().map(|s| format!("{s} {} run / {} cached", report.ran(s), report.reused.get(*s).copied().unwrap_or(0))).collect();
    println!("{} in {:.1} s", summary.join(", "), t.elapsed().as_secs_f64());
    if report.resumed > 0 {
        println!("resumed {:>6} of the dem runs from the checkpoint of a cut-off run", report.resumed);
    }
    if report.lid_free > 0 {
        println!("lid-free {:>6} of the dem runs stored from a taller box's run: the bed never came within reach of their lid", report.lid_free);
    }
    if report.cancelled {
        println!("interrupted: the finished entries are cached, and the runs in flight left checkpoints; run the same command to continue");
        std::process::exit(130);
    }
    if let Some(p) = &report.published {
        println!("published {}: {}", p.dir.display(), p.files.iter().map(|f| f.0.as_str()).collect::<Vec<_>>().join(", "));
        let fig = a.dirs.figures.join(&plan.name);
        if plan.figures.is_empty() {
            println!("figures: none asked (list them under `figures:` in the experiment, e.g. [fig2, fig5])");
        } else {
            let state = if report.drew_figures { "drawn" } else { "up to date" };
            println!("figures {}: {} {state}", fig.display(), plan.figures.join(", "));
        }
    }
    Ok(())
}

pub fn status(a: StatusArgs) -> anyhow::Result<()> {
    let plan = plan_at(&a.experiment, a.fidelity.as_deref())?;
    let st = status::status(&plan, &a.dirs.store(), &Versions::default(), &a.dirs.results);
    print_status(&plan, &st, a.jobs);
    Ok(())
}

pub fn verify(a: VerifyArgs) -> anyhow::Result<()> {
    let v = maintenance::verify(&a.dirs.store())?;
    for c in &v.corrupt {
        println!("corrupted (removed; the next run recomputes it): {c}");
    }
    println!("{} entries verified, {} corrupted", v.ok, v.corrupt.len());
    if !v.corrupt.is_empty() {
        std::process::exit(2);
    }
    Ok(())
}

pub fn gc(a: GcArgs) -> anyhow::Result<()> {
    // every fidelity of every listed file: the cache of a preset not run
    // today (paper-as-written, a comparison's settings) is kept
    let mut plans = Vec::new();
    for p in &a.experiments {
        if !p.exists() {
            bail!("experiment file {} does not exist; the experiments are in experiments/ (for example experiments/quick.yaml)", p.display());
        }
        for f in pdlab::experiment::plan::fidelities(p)? {
            plans.push(plan_at(p, Some(&f)).with_context(|| format!("{} at fidelity {f}", p.display()))?);
        }
    }
    let c = maintenance::gc(&plans, &a.dirs.store(), &Versions::default());
    println!("removed {} files ({:.1} MB) that no listed experiment uses", c.removed.len(), c.bytes as f64 / 1e6);
    if c.kept_pending > 0 {
        println!("kept {} DEM runs whose beds are missing: a rerun recomputes the bed and reuses them", c.kept_pending);
    }
    if !c.kept_unknown.is_empty() {
        println!(
            "kept every {} entry: some of the listed experiments' keys there are not known until an entry they depend on is recomputed; run them, then gc again",
            c.kept_unknown.join(", ")
        );
    }
    Ok(())
}

pub fn figures(a: FiguresArgs) -> anyhow::Result<()> {
    use pdlab::experiment::figures_stage;
    let plan = plan_at(&a.experiment, a.fidelity.as_deref())?;
    let published = pdlab::experiment::publish::Published::find(&plan, &a.dirs.results)?;
    let out = a.dirs.figures.join(&plan.name);
    if a.force {
        // the record is what says "up to date"; without it everything is drawn
        let _ = std::fs::remove_file(out.join("figures.json"));
    }
    let drew = figures_stage::figures(&plan, &published, &a.dirs.figures).with_context(|| format!("drawing the figures of {}", a.experiment.display()))?;
    let what = if drew { "drawn" } else { "up to date" };
    if plan.figures.is_empty() {
        // the stage still records its key, as `pdlab run` does
        println!("figures {}: none listed (`figures:` in the experiment file)", out.display());
    } else {
        println!("figures {}: {} {what} (from the tables in {})", out.display(), plan.figures.join(", "), published.dir.display());
    }
    Ok(())
}

pub fn archive(a: ArchiveArgs) -> anyhow::Result<()> {
    if let Some(f) = &a.check {
        let n = archive::check(f)?;
        println!("{}: ok, {n} members match BLAKE3SUMS, and the manifest matches its tables and experiment file", f.display());
        return Ok(());
    }
    let Some(exp) = &a.experiment else { bail!("give an experiment file to archive, or --check FILE to verify a bundle") };
    let plan = plan_at(exp, a.fidelity.as_deref())?;
    let out = a.out.clone().unwrap_or_else(|| PathBuf::from(format!("{}-archive.tar", plan.name)));
    let n = archive::archive(&plan, &a.dirs.results, &a.dirs.figures, &out)?;
    println!("wrote {} ({n} members)", out.display());
    Ok(())
}
