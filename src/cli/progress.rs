//! The progress bars of `pdlab sim` and `pdlab run`: the one module that uses
//! indicatif. A bar is drawn on stderr, never into a table, and is hidden
//! with `--quiet` or when `CI` is set (a log file is no terminal).

use std::sync::atomic::{AtomicUsize, Ordering};

use indicatif::{ProgressBar, ProgressStyle};

use pdlab::experiment::runner::Progress;

/// A bar with a label, a length and an ETA; for the runner, the number of
/// its DEM runs.
pub struct Bar(ProgressBar, AtomicUsize);

impl Bar {
    /// A bar of `len` units labelled `msg`, hidden when `quiet` or under CI.
    pub fn new(quiet: bool, len: u64, msg: &str) -> Bar {
        let b = if quiet || std::env::var_os("CI").is_some() { ProgressBar::hidden() } else { ProgressBar::new(len.max(1)) };
        b.set_style(
            ProgressStyle::with_template("{msg:18} [{bar:40}] {percent:>3}% elapsed {elapsed} eta {eta}")
                .expect("a valid indicatif template")
                .progress_chars("=> "),
        );
        b.set_message(msg.to_string());
        Bar(b, AtomicUsize::new(0))
    }

    /// Moves the bar to `pos` units.
    pub fn set_position(&self, pos: u64) {
        self.0.set_position(pos);
    }

    /// Removes the bar.
    pub fn clear(&self) {
        self.0.finish_and_clear();
    }
}

/// Milliseconds, the bar's unit for the runner's core-seconds.
fn ms(s: f64) -> u64 {
    (s.max(0.0) * 1e3).round() as u64
}

/// The runner's DEM progress in core-seconds, done against done + left:
/// indicatif's rate is then about the number of busy cores whatever runs,
/// and its ETA (left over that rate) holds.
impl Progress for Bar {
    fn start(&self, runs: usize, left_s: f64) {
        self.1.store(runs, Ordering::Relaxed);
        self.0.set_message(format!("0/{runs} DEM runs"));
        self.0.set_length(ms(left_s).max(1));
    }
    fn update(&self, done_s: f64, left_s: f64, open: usize) {
        let runs = self.1.load(Ordering::Relaxed);
        self.0.set_message(format!("{}/{runs} DEM runs", runs.saturating_sub(open)));
        self.0.set_length(ms(done_s + left_s).max(1));
        self.0.set_position(ms(done_s));
    }
    fn finish(&self) {
        self.clear();
    }
}
