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

/// A CSV line split into fields (RFC 4180: quoted fields, doubled quotes).
fn csv_fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted, mut chars) = (Vec::new(), String::new(), false, line.chars().peekable());
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    out.push(cur);
    out
}

#[test]
fn show_csv_writes_every_value_so_that_it_reads_back_exactly() {
    let dir = common::tmp("csv");
    let x = [0.1, 1.0 / 3.0, f64::NAN, -2.5e-300];
    let mut df = DataFrame::new(vec![
        Column::new("curve".into(), ["box.lz=0.057,sdof.c=7.6", "say \"hi\"", "plain", ""]),
        Column::new("x".into(), x),
        Column::new("n".into(), [1u32, 2, 3, 4]),
        Column::new("k".into(), [-1i64, 0, 7, i64::MAX]),
        Column::new("steady".into(), [true, false, true, false]),
    ])
    .unwrap();
    let path = dir.join("t.parquet");
    pdlab::io::write_parquet(&path, &mut df).unwrap();
    let out = Command::new(BIN).args(["show", "--csv"]).arg(&path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert_eq!(csv_fields(lines[0]), ["curve", "x", "n", "k", "steady"]);
    let rows: Vec<Vec<String>> = lines[1..].iter().map(|l| csv_fields(l)).collect();
    let curves: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(curves, ["box.lz=0.057,sdof.c=7.6", "say \"hi\"", "plain", ""]);
    for (r, v) in rows.iter().zip(x) {
        let back: f64 = r[1].parse().unwrap();
        assert!(back.to_bits() == v.to_bits() || (v.is_nan() && back.is_nan()), "{} against {v}", r[1]);
    }
    assert_eq!(rows.iter().map(|r| r[2].as_str()).collect::<Vec<_>>(), ["1", "2", "3", "4"]);
    assert_eq!(rows[3][3], i64::MAX.to_string());
    assert_eq!(rows.iter().map(|r| r[4].as_str()).collect::<Vec<_>>(), ["true", "false", "true", "false"]);
    // with --columns, only those, in that order
    let out = Command::new(BIN).args(["show", "--csv", "--columns", "n,curve"]).arg(&path).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().next(), Some("n,curve"));
    assert_eq!(text.lines().nth(1), Some("1,\"box.lz=0.057,sdof.c=7.6\""));
}
