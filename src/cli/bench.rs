//! `pdlab bench [--quick]`: the paper's scene on one core; prints medians.

use clap::Args;

#[derive(Args)]
pub struct BenchArgs {
    /// Shorter warm-up and segments.
    #[arg(long)]
    pub quick: bool,
}

pub fn run(a: BenchArgs) -> anyhow::Result<()> {
    let (bed, dep, rows) = pdlab::bench::run(a.quick)?;
    println!(
        "deposition of 250 spheres (settled at dt = 4e-7 s): {:.1} s wall, {} steps, at rest after {:.3} s, top {:.4} m",
        dep, bed.steps, bed.settle_time, bed.top
    );
    println!("{:<30} {:>10} {:>12} {:>12} {:>11} {:>14}", "case", "us/step", "contacts", "ns/contact", "candidates", "steps/rebuild");
    for r in rows {
        println!(
            "{:<30} {:>10.3} {:>12.1} {:>12.2} {:>11} {:>14.0}",
            r.case, r.us_per_step, r.contacts_per_step, r.ns_per_contact, r.candidates, r.steps_per_build
        );
    }
    Ok(())
}
