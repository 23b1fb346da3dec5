//! `pdlab sim SCENE.yaml [--out run.parquet]`: deposit (unless positions are
//! given), run, write `run.parquet` (time series), `run.snapshot.parquet`
//! (when `output.snapshot`), `run.frames.parquet` and/or `run.lammpstrj`
//! (when `output.frames`) and `run.summary.json`, print the summary.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;

use pdlab::dem::deposit::deposit;
use pdlab::dem::frames::FrameFormat;
use pdlab::dem::record::run_scene;
use pdlab::dem::scene::parse_scene;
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
}

pub fn run(a: SimArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&a.scene).with_context(|| format!("cannot read scene {}", a.scene.display()))?;
    let scene = parse_scene(&text).with_context(|| format!("in scene {}", a.scene.display()))?;
    // refuse a bad time step before spending minutes on the deposition
    pdlab::dem::checks::check_time_step(&scene.params, 0.0).with_context(|| format!("in scene {}", a.scene.display()))?;
    let positions = match &scene.positions {
        Some(p) => p.clone(),
        None => {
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
            bed.positions
        }
    };
    let pb = super::progress::Bar::new(a.quiet, 1000, "simulating");
    let out = run_scene(&scene.params, &positions, &scene.run, |f| pb.set_position((f * 1000.0) as u64))
        .context("simulation stopped")?;
    pb.clear();
    let mut df = io::timeseries_frame(&out.series)?;
    io::write_parquet(&a.out, &mut df)?;
    if let Some(s) = &out.snapshot {
        let mut sdf = io::snapshot_frame(s)?;
        io::write_parquet(&a.out.with_extension("snapshot.parquet"), &mut sdf)?;
    }
    for format in &scene.frame_formats {
        let g = scene.params.geom;
        let path = match format {
            FrameFormat::Parquet => {
                let p = a.out.with_extension("frames.parquet");
                io::write_parquet(&p, &mut io::frames::frames_frame(&out.frames)?)?;
                p
            }
            FrameFormat::LammpsDump => {
                let p = a.out.with_extension("lammpstrj");
                io::frames::write_dump(&p, &out.frames, [g.lx, g.ly, g.lz], scene.params.radius)?;
                p
            }
        };
        eprintln!("wrote {} ({} frames of {} spheres)", path.display(), out.frames.len(), scene.params.n);
    }
    let summary = serde_json::to_string_pretty(&out.summary)?;
    let spath = a.out.with_extension("summary.json");
    std::fs::write(&spath, &summary).with_context(|| format!("cannot write {}", spath.display()))?;
    let mut sum_df = io::summary_frame(&out.summary)?;
    io::write_parquet(&a.out.with_extension("summary.parquet"), &mut sum_df)?;
    println!("{summary}");
    println!("wrote {} ({} samples)", a.out.display(), out.series.t.len());
    Ok(())
}
