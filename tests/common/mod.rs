//! Helpers shared by the integration tests: a scratch directory that
//! removes itself when its test passes, and a run of an experiment text into
//! it (2 threads, no progress, no figures).

// each test file compiles its own copy and uses part of it
#![allow(dead_code)]

use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::from_text;
use pdlab::experiment::runner::{run, Progress, Report, RunOptions, Silent};
use pdlab::experiment::stages::Versions;

/// An empty directory `<test crate>-<pid>-<tag>` under cargo's scratch
/// directory for integration tests (`target/tmp`, so nothing lands in the
/// system's temp dir), removed on drop unless the test is failing: a failed
/// test leaves its files to be looked at, and says where.
pub struct Scratch(PathBuf);

impl Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("test files kept in {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// An empty scratch directory for one test (see [`Scratch`]), named after
/// the test file that asks for it.
pub fn tmp(tag: &str) -> Scratch {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{}-{}-{tag}", env!("CARGO_CRATE_NAME"), std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    Scratch(d)
}

/// Runs the experiment `text` (named `file` in errors) with its results and
/// cache under `root`.
pub fn run_text(root: &Path, text: &str, file: &str) -> Report {
    let opts = RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: Arc::new(Silent), results: root.join("results"), figures: None, checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
    run(&from_text(text, file).unwrap(), &Store::new(root.join("results/cache")), &opts).unwrap()
}

/// What the runner told a [`Recorder`], in core-seconds.
#[derive(Debug, Clone, Default)]
pub struct Events {
    pub starts: usize,
    pub runs: usize,
    /// Expected at the start.
    pub left: f64,
    /// Each update: (done, left).
    pub updates: Vec<(f64, f64)>,
    /// Each update's runs not yet ended.
    pub open: Vec<usize>,
    pub finished: bool,
}

/// A [`Progress`] that records what the runner reports.
#[derive(Default)]
pub struct Recorder(pub Mutex<Events>);

impl Progress for Recorder {
    fn start(&self, runs: usize, left_s: f64) {
        let mut e = self.0.lock().unwrap();
        e.starts += 1;
        e.runs = runs;
        e.left = left_s;
    }
    fn update(&self, done_s: f64, left_s: f64, open: usize) {
        let mut e = self.0.lock().unwrap();
        e.updates.push((done_s, left_s));
        e.open.push(open);
    }
    fn finish(&self) {
        self.0.lock().unwrap().finished = true;
    }
}

/// [`run_text`] with a [`Recorder`] for its progress.
pub fn run_recorded(root: &Path, text: &str, file: &str) -> (Report, Events) {
    let rec = Arc::new(Recorder::default());
    let opts = RunOptions { jobs: 2, versions: Versions::default(), cancel: Arc::new(AtomicBool::new(false)), progress: rec.clone(), results: root.join("results"), figures: None, checkpoint_every_s: pdlab::experiment::runner::CHECKPOINT_EVERY_S };
    let r = run(&from_text(text, file).unwrap(), &Store::new(root.join("results/cache")), &opts).unwrap();
    let e = rec.0.lock().unwrap().clone();
    (r, e)
}

/// Every check of a validation case passes; else the case's table.
pub fn assert_all(name: &str, checks: Vec<pdlab::validation::Check>) {
    assert!(!checks.is_empty(), "{name}: no checks");
    let failed: Vec<&pdlab::validation::Check> = checks.iter().filter(|c| !c.pass()).collect();
    assert!(failed.is_empty(), "{name} failed:\n{}", pdlab::validation::table(&checks));
}
