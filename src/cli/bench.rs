//! `pdlab bench [--quick]`: the paper's scene on one core; prints medians.

use anyhow::Context;
use clap::Args;

#[derive(Args)]
pub struct BenchArgs {
    /// Shorter warm-up and segments.
    #[arg(long)]
    pub quick: bool,
    /// Also write the deposited bed as a LAMMPS data file (bench/lammps/run.sh).
    #[arg(long)]
    pub lammps_data: Option<std::path::PathBuf>,
}

pub fn run(a: BenchArgs) -> anyhow::Result<()> {
    println!("machine: {}", pdlab::machine::describe());
    let (bed, dep, rows) = pdlab::bench::run(a.quick)?;
    if let Some(path) = &a.lammps_data {
        let mut s = format!(
            "pdlab bed\n\n{} atoms\n1 atom types\n\n0 0.03675 xlo xhi\n0 0.03675 ylo yhi\n-0.03 0.16 zlo zhi\n\nAtoms # sphere\n\n",
            bed.positions.len()
        );
        for (i, p) in bed.positions.iter().enumerate() {
            s += &format!("{} 1 0.006 8030 {:.12e} {:.12e} {:.12e}\n", i + 1, p[0], p[1], p[2]);
        }
        std::fs::write(path, s).with_context(|| format!("cannot write {}", path.display()))?;
    }
    println!(
        "deposition of 250 spheres (settled at dt = 4e-7 s): {:.1} s wall, {} steps, at rest after {:.3} s, top {:.4} m",
        dep, bed.steps, bed.settle_time, bed.top
    );
    println!(
        "{:<42} {:>10} {:>9} {:>9} {:>10} {:>12} {:>11} {:>14} {:>13}",
        "case", "us/step", "median", "slowest", "contacts", "ns/contact", "candidates", "steps/rebuild", "contact-free"
    );
    for r in rows {
        println!(
            "{:<42} {:>10.3} {:>9.3} {:>9.3} {:>10.1} {:>12.2} {:>11} {:>14.0} {:>12.2}%",
            r.case,
            r.us_per_step,
            r.us_median,
            r.us_max,
            r.contacts_per_step,
            r.ns_per_contact,
            r.candidates,
            r.steps_per_build,
            100.0 * r.contact_free
        );
    }
    println!("us/step: total wall / total steps over the timed segments (driven cases: 3 whole periods after 1 s); median and slowest: per segment");
    println!("contact-free: the share of steps with no active contact, the most an adaptive time step could enlarge");
    let c = pdlab::bench::checkpoint_cost(&bed, a.quick)?;
    println!(
        "checkpoint of the coupled scene ({} samples recorded, {:.0} kB): {:.2} ms to encode and write (median of {}; slowest {:.2})",
        c.samples,
        c.bytes as f64 / 1e3,
        c.save_ms,
        c.checkpoints,
        c.save_ms_max
    );
    println!();
    println!("growth with N: the bed tiled over k x k times the cross-section (it relaxes where the side walls were)");
    println!("build: the same positions built again and again; fresh: renumbered at random before each build (the predictor cannot learn it)");
    println!(
        "{:>6} {:>10} {:>14} {:>12} {:>12} {:>12} {:>14} {:>16} {:>12}",
        "N", "us/step", "ns/sphere-step", "contacts", "ns/contact", "build us", "build ns/sph", "fresh ns/sph", "pair tests"
    );
    for r in pdlab::bench::scaling(&bed, a.quick)? {
        println!(
            "{:>6} {:>10.2} {:>14.1} {:>12.1} {:>12.2} {:>12.1} {:>14.1} {:>16.1} {:>12}",
            r.n,
            r.step.us_per_step,
            r.ns_per_sphere_step,
            r.step.contacts_per_step,
            r.step.ns_per_contact,
            r.build_us,
            r.build_ns_per_sphere,
            r.build_fresh_us * 1e3 / r.n as f64,
            r.pair_tests
        );
    }
    Ok(())
}
