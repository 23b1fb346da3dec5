//! The progress bars of `pdlab sim` and `pdlab run`: the one module that uses
//! indicatif. A bar is drawn on stderr, never into a table, and is hidden
//! with `--quiet` or when `CI` is set (a log file is no terminal).

use std::sync::Mutex;

use indicatif::{ProgressBar, ProgressStyle};

use pdlab::experiment::runner::Progress;

/// A bar with a label, a length and an ETA.
pub struct Bar {
    bar: ProgressBar,
    /// The runner's progress, core-seconds: (done, expected in all).
    tally: Mutex<(f64, f64)>,
}

impl Bar {
    /// A bar of `len` units labelled `msg`, hidden when `quiet` or under CI.
    pub fn new(quiet: bool, len: u64, msg: &str) -> Bar {
        let b = if quiet || std::env::var_os("CI").is_some() { ProgressBar::hidden() } else { ProgressBar::new(len.max(1)) };
        b.set_style(
            ProgressStyle::with_template("{msg:14} [{bar:40}] {percent:>3}% elapsed {elapsed} eta {eta}")
                .expect("a valid indicatif template")
                .progress_chars("=> "),
        );
        b.set_message(msg.to_string());
        Bar { bar: b, tally: Mutex::new((0.0, 0.0)) }
    }

    /// Moves the bar to `pos` units.
    pub fn set_position(&self, pos: u64) {
        self.bar.set_position(pos);
    }

    /// Removes the bar.
    pub fn clear(&self) {
        self.bar.finish_and_clear();
    }

    /// Applies `f` to the runner's tally and redraws: in milliseconds of
    /// core time, the length never under the position (a run that goes on
    /// past its expected length fills the bar until it ends and its
    /// [`Progress::revise`] comes).
    fn tally(&self, f: impl FnOnce(&mut (f64, f64))) {
        let mut t = self.tally.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut t);
        let ms = |s: f64| (s.max(0.0) * 1e3).round() as u64;
        self.bar.set_length(ms(t.0.max(t.1)).max(1));
        self.bar.set_position(ms(t.0));
    }
}

/// The runner's DEM progress, in expected core-seconds: the bar's rate is
/// then about the number of busy cores whatever runs, and its ETA holds.
impl Progress for Bar {
    fn start(&self, total_s: f64, runs: usize) {
        self.bar.set_message(format!("{runs} DEM runs"));
        self.tally(|t| *t = (0.0, total_s));
    }
    fn advance(&self, s: f64) {
        self.tally(|t| t.0 += s);
    }
    fn revise(&self, delta_s: f64) {
        self.tally(|t| t.1 += delta_s);
    }
    fn finish(&self) {
        self.clear();
    }
}
