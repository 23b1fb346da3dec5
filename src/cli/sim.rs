//! `pdlab sim SCENE.yaml [--out run.parquet] [--checkpoint-every S]`:
//! deposit (unless positions are given), run, write `run.parquet` (time
//! series), `run.snapshot.parquet` (when `output.snapshot`),
//! `run.frames.parquet` and/or `run.lammpstrj` (when `output.frames`) and
//! `run.summary.json`, print the summary. With `--checkpoint-every` the run
//! keeps `run.checkpoint` beside them (and writes one on Ctrl-C), resumes
//! from it when the same command runs again, and removes it at the end.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use anyhow::{bail, Context};
use clap::Args;

use pdlab::dem::checkpoint::{inputs_hash, Checkpoint, Checkpointing};
use pdlab::dem::deposit::deposit;
use pdlab::dem::frames::FrameFormat;
use pdlab::dem::record::{RunOutput, Start};
use pdlab::dem::run::run_checkpointed;
use pdlab::dem::scene::{parse_scene, Scene};
use pdlab::dem::DemError;
use pdlab::io;

#[derive(Args)]
pub struct SimArgs {
    /// Scene file (see experiments/scene-paper.yaml).
    pub scene: PathBuf,
    /// Time-series output; the snapshot and summary go beside it.
    #[arg(long, default_value = "run.parquet")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Keep a checkpoint beside the output (`run.checkpoint`), rewritten
    /// after every SECONDS of wall-clock time and on Ctrl-C; rerunning the
    /// same command resumes from it, with the output of an uncut run to the
    /// bit. Removed when the run ends.
    #[arg(long, value_name = "SECONDS")]
    pub checkpoint_every: Option<f64>,
}

/// What a checkpoint of this scene starts from: the deposition's settings
/// or the given positions (their exact decimal forms), hashed.
fn start_label(scene: &Scene) -> String {
    let text = format!("{:?} {:?}", scene.deposition, scene.positions);
    format!("bed {}", blake3::hash(text.as_bytes()).to_hex())
}

pub fn run(a: SimArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&a.scene).with_context(|| format!("cannot read scene {}", a.scene.display()))?;
    let scene = parse_scene(&text).with_context(|| format!("in scene {}", a.scene.display()))?;
    for note in &scene.notes {
        eprintln!("{note}");
    }
    // refuse a bad time step before spending minutes on the deposition
    pdlab::dem::checks::check_time_step(&scene.params, 0.0).with_context(|| format!("in scene {}", a.scene.display()))?;
    let out = match a.checkpoint_every {
        Some(every) => run_with_checkpoints(&a, &scene, every)?,
        None => {
            let positions = bed(&scene)?;
            let pb = super::progress::Bar::new(a.quiet, 1000, "simulating");
            let out = run_checkpointed(&scene.params, Start::Bed(&positions), &scene.run, |f| pb.set_position((f * 1000.0) as u64), &AtomicBool::new(false), None)
                .context("simulation stopped")?;
            pb.clear();
            out
        }
    };
    write_outputs(&a.out, &scene, &out)
}

/// The scene's bed: its given positions, or a deposition.
fn bed(scene: &Scene) -> anyhow::Result<Vec<[f64; 3]>> {
    if let Some(p) = &scene.positions {
        return Ok(p.clone());
    }
    eprintln!("depositing {} spheres (seed {}) ...", scene.params.n, scene.deposition.seed);
    let t = std::time::Instant::now();
    let bed = deposit(&scene.params, &scene.deposition).context("deposition failed")?;
    eprintln!(
        "bed at rest after {:.3} s simulated ({} steps, {:.1} s wall): top {:.4} m, packing height {:.4} m",
        bed.settle_time,
        bed.steps,
        t.elapsed().as_secs_f64(),
        bed.top,
        bed.height
    );
    Ok(bed.positions)
}

fn run_with_checkpoints(a: &SimArgs, scene: &Scene, every: f64) -> anyhow::Result<RunOutput> {
    if !(every.is_finite() && every > 0.0) {
        bail!("--checkpoint-every = {every}: use a number of wall-clock seconds > 0, e.g. 300");
    }
    let path = a.out.with_extension("checkpoint");
    let label = start_label(scene);
    let resume = if path.exists() {
        let c = Checkpoint::read(&path)?;
        if c.label() != label || c.inputs() != inputs_hash(&scene.params, &scene.run) {
            bail!(
                "{} is the checkpoint of another scene (or of this one before an edit); delete it to start afresh, or give another --out",
                path.display()
            );
        }
        eprintln!("resuming from {} at t = {:.4} s ({:.1}% of the run)", path.display(), c.t(), 100.0 * c.fraction(&scene.params, &scene.run));
        Some(c)
    } else {
        None
    };
    let positions = if resume.is_some() { Vec::new() } else { bed(scene)? };
    let start = match &resume {
        Some(c) => Start::Resume(c),
        None => Start::Bed(&positions),
    };
    let cancel = super::interrupt::flag(
        "interrupt: writing a checkpoint at the next 1% of the run (Ctrl-C again to exit at once; the last checkpoint is kept)",
        "second interrupt: exiting now (the last checkpoint is kept)",
    )?;
    let saver = |c: &Checkpoint| c.write(&path);
    let mut ck = Checkpointing { every_s: every, label, save: Box::new(saver) };
    let pb = super::progress::Bar::new(a.quiet, 1000, "simulating");
    let res = run_checkpointed(&scene.params, start, &scene.run, |f| pb.set_position((f * 1000.0) as u64), &cancel, Some(&mut ck));
    pb.clear();
    match res {
        Ok(out) => {
            remove_checkpoint(&path);
            Ok(out)
        }
        Err(DemError::Cancelled { t }) => {
            eprintln!("stopped at t = {t:.4} s; checkpoint in {}: run the same command to go on", path.display());
            std::process::exit(130);
        }
        Err(e) => Err(anyhow::Error::new(e).context("simulation stopped")),
    }
}

fn remove_checkpoint(path: &Path) {
    if let Err(e) = std::fs::remove_file(path) {
        if e.kind() != std::io::ErrorKind::NotFound {
            eprintln!("warning: could not remove {}: {e}", path.display());
        }
    }
}

fn write_outputs(out_path: &Path, scene: &Scene, out: &RunOutput) -> anyhow::Result<()> {
    let mut df = io::timeseries_frame(&out.series)?;
    io::write_parquet(out_path, &mut df)?;
    if let Some(s) = &out.snapshot {
        let mut sdf = io::sized_snapshot_frame(s, &scene.params)?;
        io::write_parquet(&out_path.with_extension("snapshot.parquet"), &mut sdf)?;
    }
    for format in &scene.frame_formats {
        let path = match format {
            FrameFormat::Parquet => {
                let p = out_path.with_extension("frames.parquet");
                io::write_parquet(&p, &mut io::frames::frames_frame(&out.frames, &scene.params)?)?;
                p
            }
            FrameFormat::LammpsDump => {
                let p = out_path.with_extension("lammpstrj");
                io::frames::write_dump(&p, &out.frames, &scene.params)?;
                p
            }
        };
        eprintln!("wrote {} ({} frames of {} spheres)", path.display(), out.frames.len(), scene.params.n);
    }
    let summary = serde_json::to_string_pretty(&out.summary)?;
    let spath = out_path.with_extension("summary.json");
    io::write_bytes(&spath, summary.as_bytes()).with_context(|| format!("cannot write {}", spath.display()))?;
    let mut sum_df = io::summary_frame(&out.summary)?;
    io::write_parquet(&out_path.with_extension("summary.parquet"), &mut sum_df)?;
    println!("{summary}");
    println!("wrote {} ({} samples)", out_path.display(), out.series.t.len());
    Ok(())
}
