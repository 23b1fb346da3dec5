//! `pdlab show FILE.parquet [--columns a,b,...] [--csv]`: prints a published
//! table (every row) so results can be read without Python, or writes it as
//! CSV for tools that do not read Parquet.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;

#[derive(Args)]
pub struct ShowArgs {
    /// A Parquet table, e.g. results/speed-vs-error/comparison.parquet.
    pub file: PathBuf,
    /// Only these columns, comma-separated.
    #[arg(long, value_delimiter = ',')]
    pub columns: Vec<String>,
    /// Write CSV (RFC 4180; floats that read back to the same bits) instead
    /// of a table, e.g. `pdlab show results/paper/fits.parquet --csv > fits.csv`.
    #[arg(long)]
    pub csv: bool,
}

pub fn run(a: ShowArgs) -> Result<()> {
    let df = pdlab::io::read_parquet(&a.file).with_context(|| format!("reading {}", a.file.display()))?;
    let names: Vec<String> = df.get_column_names().iter().map(|n| n.to_string()).collect();
    if let Some(bad) = a.columns.iter().find(|c| !names.contains(c)) {
        anyhow::bail!("--columns: {} has no column `{bad}`; its columns are {}", a.file.display(), names.join(", "));
    }
    let df = if a.columns.is_empty() { df } else { df.select(a.columns.iter().map(String::as_str)).context("selecting --columns")? };
    if a.csv {
        let mut buf = Vec::new();
        pdlab::io::csv::write_csv(&df, &mut buf).map_err(|e| anyhow::anyhow!("{e}")).with_context(|| format!("writing {} as CSV", a.file.display()))?;
        return print_to_stdout(String::from_utf8_lossy(&buf).trim_end_matches('\n'));
    }
    std::env::set_var("POLARS_FMT_MAX_ROWS", "-1");
    std::env::set_var("POLARS_FMT_MAX_COLS", "-1");
    std::env::set_var("POLARS_FMT_STR_LEN", "60");
    // polars' own name for it: without it the table is squeezed to 100
    // characters and the columns' names and values cut short
    std::env::set_var("POLARS_TABLE_WIDTH", "65535");
    print_to_stdout(&df.to_string())
}

/// Prints `text`; a reader that stops early (`pdlab show … | head`) is not
/// an error.
fn print_to_stdout(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.context("writing to stdout"),
    }
}
