//! `pdlab`: a thin dispatcher over the library; each command lives in
//! `cli/<command>.rs` and returns an `anyhow` error with context.

mod cli;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "pdlab", version, about = "Particle-damper DEM (Sánchez & Pugnaloni) and experiment runner")]
struct Args {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run one scene (YAML) and write its time series as Parquet.
    Sim(cli::sim::SimArgs),
    /// Run the physics validation cases and print measured vs reference.
    Validate(cli::validate::ValidateArgs),
    /// Time the paper's scene: µs per step and ns per contact.
    Bench(cli::bench::BenchArgs),
    /// Run an experiment: every missing stage, then publish results/<name>/.
    Run(cli::experiment::RunArgs),
    /// Show what of an experiment is cached, what must run and why.
    Status(cli::experiment::StatusArgs),
    /// Draw an experiment's figures from its published tables (no cache needed).
    Figures(cli::experiment::FiguresArgs),
    /// Re-hash every cache entry; remove the corrupted ones.
    Verify(cli::experiment::VerifyArgs),
    /// Remove the cache entries no listed experiment uses.
    Gc(cli::experiment::GcArgs),
    /// Bundle an experiment's YAML, results and figures, or check a bundle.
    Archive(cli::experiment::ArchiveArgs),
    /// Print a Parquet table (a published result) in full.
    Show(cli::show::ShowArgs),
    /// List every key of the scene and experiment files: unit, default, reason.
    Keys(cli::keys::KeysArgs),
}

fn main() {
    let args = Args::parse();
    let res = match args.cmd {
        Cmd::Sim(a) => cli::sim::run(a),
        Cmd::Validate(a) => cli::validate::run(a),
        Cmd::Bench(a) => cli::bench::run(a),
        Cmd::Run(a) => cli::experiment::run(a),
        Cmd::Status(a) => cli::experiment::status(a),
        Cmd::Figures(a) => cli::experiment::figures(a),
        Cmd::Verify(a) => cli::experiment::verify(a),
        Cmd::Gc(a) => cli::experiment::gc(a),
        Cmd::Archive(a) => cli::experiment::archive(a),
        Cmd::Show(a) => cli::show::run(a),
        Cmd::Keys(a) => cli::keys::run(a),
    };
    if let Err(e) = res {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
