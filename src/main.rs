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
}

fn main() {
    let args = Args::parse();
    let res = match args.cmd {
        Cmd::Sim(a) => cli::sim::run(a),
        Cmd::Validate(a) => cli::validate::run(a),
        Cmd::Bench(a) => cli::bench::run(a),
    };
    if let Err(e) = res {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
