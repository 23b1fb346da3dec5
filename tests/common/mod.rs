//! Helpers shared by the runner's integration tests: a fresh scratch root
//! and a run of an experiment text into it (2 threads, no progress, no
//! figures).

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::from_text;
use pdlab::experiment::runner::{run, Report, RunOptions, Silent};
use pdlab::experiment::stages::Versions;

/// An empty directory `pdlab-<suite>-<pid>-<tag>` under the system's temp dir.
pub fn tmp(suite: &str, tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pdlab-{suite}-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the experiment `text` (named `file` in errors) with its results and
/// cache under `root`.
pub fn run_text(root: &Path, text: &str, file: &str) -> Report {
    let opts = RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: None };
    run(&from_text(text, file).unwrap(), &Store::new(root.join("results/cache")), &opts).unwrap()
}
