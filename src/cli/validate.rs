//! `pdlab validate [--quick]`: every validation case, printed as a table;
//! exits non-zero if any check fails.

use clap::Args;

use pdlab::validation::{run_all, table, Resolution};

#[derive(Args)]
pub struct ValidateArgs {
    /// The test suite's resolution (60-sphere bed, coarser steps) instead of full.
    #[arg(long)]
    pub quick: bool,
}

pub fn run(a: ValidateArgs) -> anyhow::Result<()> {
    let res = if a.quick { Resolution::Quick } else { Resolution::Full };
    let t = std::time::Instant::now();
    let checks = run_all(res)?;
    print!("{}", table(&checks));
    let failed = checks.iter().filter(|c| !c.pass()).count();
    println!("{} checks, {} failed, {:.1} s", checks.len(), failed, t.elapsed().as_secs_f64());
    if failed > 0 {
        anyhow::bail!("{failed} validation checks failed");
    }
    Ok(())
}
