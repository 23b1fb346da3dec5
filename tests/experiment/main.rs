//! The experiment runner: what reruns after which change (from the log of
//! executed stages), determinism across thread counts, crash and
//! concurrency safety of the cache (bad experiment files: `tests/config_errors.rs`).
//! All on `tests/fixtures/tiny.yaml` (45 soft spheres, 0.5 s runs). One test
//! binary (each binary links the whole crate, which CI pays for), split by
//! subject into the modules below; this file holds the shared helpers.

// `.err().expect(…)`: the Ok types (Simulation, Bed, Report) are not Debug
#![allow(clippy::err_expect)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, OnceLock};

use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::{from_text, Plan};
use pdlab::experiment::runner::{run, Report, RunOptions, Silent};
use pdlab::experiment::stages::Versions;
use pdlab::experiment::{archive, maintenance, status};

const TINY: &str = include_str!("../fixtures/tiny.yaml");
const BIN: &str = env!("CARGO_BIN_EXE_pdlab");

#[path = "../common/mod.rs"]
mod common;

mod commands;
mod comparison;
mod reruns;
mod safety;
mod shipped;

use common::tmp;

fn plan(text: &str) -> Plan {
    from_text(text, "tiny.yaml").unwrap()
}

fn try_run_in(root: &Path, text: &str, versions: Versions, jobs: usize) -> Result<Report, pdlab::experiment::runner::RunError> {
    let opts = RunOptions { jobs, versions, cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: None, checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
    run(&plan(text), &Store::new(root.join("results/cache")), &opts)
}

fn run_in(root: &Path, text: &str, versions: Versions, jobs: usize) -> Report {
    try_run_in(root, text, versions, jobs).unwrap()
}

/// Every file under `dir`, by its path relative to `root`, with its bytes.
fn read_tree(root: &Path, dir: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        if e.path().is_dir() {
            read_tree(root, &e.path(), out);
        } else {
            out.push((e.path().strip_prefix(root).unwrap().to_path_buf(), std::fs::read(e.path()).unwrap()));
        }
    }
}

/// A root holding a finished run of the tiny experiment (computed once and
/// kept in memory, so no template directory outlives the tests).
fn seeded(tag: &str) -> common::Scratch {
    static TEMPLATE: OnceLock<Vec<(PathBuf, Vec<u8>)>> = OnceLock::new();
    let files = TEMPLATE.get_or_init(|| {
        let d = tmp("template");
        let r = run_in(&d, TINY, Versions::default(), 2);
        assert_eq!((r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit")), (1, 8, 8, 4), "{r:?}");
        let mut files = Vec::new();
        read_tree(&d, &d, &mut files);
        files
    });
    let d = tmp(tag);
    for (rel, bytes) in files {
        let p = d.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
    d
}

fn counts(r: &Report) -> (usize, usize, usize, usize) {
    (r.ran("deposit"), r.ran("dem"), r.ran("steady"), r.ran("fit"))
}

fn write(d: &Path, name: &str, text: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn pdlab(d: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(BIN);
    c.args(args).args(["--results", d.join("results").to_str().unwrap(), "--figures", d.join("figures").to_str().unwrap()]).env("CI", "1");
    c
}
