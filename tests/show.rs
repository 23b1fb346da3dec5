//! `pdlab show`: a published table printed in full (no name or value cut
//! short, every row), and a reader that stops early (`| head`) is not a
//! crash.

use std::io::Read;
use std::process::{Command, Stdio};

use polars::prelude::*;

mod common;

const BIN: &str = env!("CARGO_BIN_EXE_pdlab");

/// A table like comparison_fits.parquet: long setting names, long column
/// names, `rows` rows.
fn table(dir: &std::path::Path, rows: usize) -> std::path::PathBuf {
    let names: Vec<String> = (0..rows).map(|i| format!("rest-8s-vs-paper-number-{i:05}")).collect();
    let values: Vec<f64> = (0..rows).map(|i| 0.123456789 + i as f64).collect();
    let mut df = DataFrame::new(vec![
        Column::new("setting".into(), names),
        Column::new("dm_eff_mp".into(), values.clone()),
        Column::new("dc_eff_rel".into(), values.clone()),
        Column::new("goal_m_mp".into(), values.clone()),
        Column::new("goal_c_rel".into(), values.clone()),
        Column::new("a_rather_long_column_name_one".into(), values.clone()),
        Column::new("a_rather_long_column_name_two".into(), values),
    ])
    .unwrap();
    let path = dir.join("t.parquet");
    pdlab::io::write_parquet(&path, &mut df).unwrap();
    path
}

#[test]
fn show_prints_every_row_and_column_uncut() {
    let dir = common::tmp("uncut");
    let path = table(&dir, 150);
    let out = Command::new(BIN).arg("show").arg(&path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in ["rest-8s-vs-paper-number-00000", "rest-8s-vs-paper-number-00149", "a_rather_long_column_name_two", "dc_eff_rel", "149.123457"] {
        assert!(text.contains(needle), "`{needle}` missing from:\n{text}");
    }
    assert!(!text.contains('…'), "something was cut short:\n{text}");
    // --columns: only those
    let out = Command::new(BIN).args(["show", "--columns", "setting,goal_c_rel"]).arg(&path).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("goal_c_rel") && !text.contains("dm_eff_mp"), "{text}");
}

#[test]
fn a_reader_that_stops_early_is_not_an_error() {
    // far more than a pipe's buffer (64 KiB), so the write meets a closed pipe
    let dir = common::tmp("pipe");
    let path = table(&dir, 20_000);
    let mut child = Command::new(BIN).arg("show").arg(&path).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let mut first = [0u8; 100];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap(); // then the pipe closes
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    let status = child.wait().unwrap();
    assert!(status.success(), "exit {status}: {err}");
    assert!(!err.contains("panicked"), "{err}");
}
