//! What the runner reports as its progress ([`Progress`]): the compute its
//! DEM runs have taken so far and the compute they are expected still to
//! need, both in seconds of one core. The [`Tracker`] keeps the account; the
//! runner feeds it each run's start, steps and end with the time since the
//! run began, and `examples/eta.rs` replays a finished run through it.
//!
//! Steps would be the wrong unit: a step costs 1.2 µs in a tall box and
//! 43 µs in a jammed bed (machine E, the default study), so a rate in steps,
//! and an ETA from it, swings with the runs in flight. Here what has run
//! counts at its measured time, a run in flight at the time it has taken,
//! and what remains at the estimate of `pdlab status`
//! ([`super::super::estimate::run_cost`]), recalibrated on each run that
//! ends, so that the first run of a class of scenes corrects the estimate
//! of the rest of that class. Nothing here enters a key or a result.

use std::collections::{BTreeMap, BTreeSet};

use super::super::estimate::{calibration, run_cost, Calibration, Sample};
use super::super::plan::Plan;

/// The progress of the DEM runs, in core-seconds (the CLI draws it as a
/// bar whose ETA is what is left over its rate: about the number of busy
/// cores).
pub trait Progress: Send + Sync {
    /// `runs` DEM runs to do, expected to take `left_s` core-seconds.
    fn start(&self, runs: usize, left_s: f64);
    /// `done_s` core-seconds spent on them so far, `left_s` expected still,
    /// `open` of the runs not yet ended.
    fn update(&self, done_s: f64, left_s: f64, open: usize);
    fn finish(&self);
}

/// No progress display.
pub struct Silent;
impl Progress for Silent {
    fn start(&self, _: usize, _: f64) {}
    fn update(&self, _: f64, _: f64, _: usize) {}
    fn finish(&self) {}
}

/// A run in flight.
#[derive(Debug, Clone, Copy)]
struct InFlight {
    /// When it started, s since the runner began.
    start: f64,
    /// Steps done and expected ([`run_cost`]).
    done: u64,
    expected: u64,
}

/// The account of the runs to do: which wait, which run, what the ended
/// ones took, and the calibration their times and the cached runs' give.
pub struct Tracker<'p> {
    plan: &'p Plan,
    samples: Vec<Sample>,
    cal: Calibration,
    /// Points counted and not yet started, with their expected cost, s.
    pending: BTreeMap<usize, f64>,
    running: BTreeMap<usize, InFlight>,
    /// Core-seconds the ended runs took.
    ended_s: f64,
}

impl<'p> Tracker<'p> {
    /// An account of the runs of `counted` (point indices), calibrated on
    /// the cached runs' `samples`.
    pub fn new(plan: &'p Plan, samples: Vec<Sample>, counted: &BTreeSet<usize>) -> Tracker<'p> {
        let cal = calibration(&samples);
        let pending = counted.iter().map(|&i| (i, run_cost(&cal, &plan.points[i]).seconds())).collect();
        Tracker { plan, samples, cal, pending, running: BTreeMap::new(), ended_s: 0.0 }
    }

    /// The runs counted and not yet ended.
    pub fn open(&self) -> usize {
        self.pending.len() + self.running.len()
    }

    /// Point `i`'s run starts at `t` s.
    pub fn started(&mut self, i: usize, t: f64) {
        self.pending.remove(&i);
        let expected = run_cost(&self.cal, &self.plan.points[i]).steps;
        self.running.insert(i, InFlight { start: t, done: 0, expected });
    }

    /// Point `i`'s run has done `steps` steps.
    pub fn stepped(&mut self, i: usize, steps: u64) {
        if let Some(r) = self.running.get_mut(&i) {
            r.done = steps;
        }
    }

    /// Point `i` is done with at `t` s: its run ended having run `steps`
    /// steps (`Some`; it then calibrates the rest), or it needed none, or
    /// its run stopped short (cancelled, failed: `None`).
    pub fn ended(&mut self, i: usize, t: f64, steps: Option<u64>) {
        self.pending.remove(&i);
        let Some(r) = self.running.remove(&i) else { return };
        let took = (t - r.start).max(0.0);
        self.ended_s += took;
        if let Some(n) = steps.filter(|&n| n > 0 && took > 0.0) {
            self.samples.push(Sample::of(&self.plan.points[i], took, n as f64, true));
            self.cal = calibration(&self.samples);
            for (&j, c) in self.pending.iter_mut() {
                *c = run_cost(&self.cal, &self.plan.points[j]).seconds();
            }
        }
    }

    /// Core-seconds spent by `t` s: the ended runs' and the running ones'.
    pub fn done_s(&self, t: f64) -> f64 {
        // + 0.0: an empty sum is -0.0
        self.ended_s + self.running.values().map(|r| (t - r.start).max(0.0)).sum::<f64>() + 0.0
    }

    /// Core-seconds expected still at `t` s: each waiting run at its
    /// estimate, each running one at its own pace over the steps it is
    /// expected still to run (at its estimate until it has done a step).
    pub fn left_s(&self, t: f64) -> f64 {
        let running: f64 = self
            .running
            .iter()
            .map(|(&i, r)| match r.done {
                0 => (run_cost(&self.cal, &self.plan.points[i]).seconds() - (t - r.start)).max(0.0),
                d => r.expected.saturating_sub(d) as f64 * (t - r.start).max(0.0) / d as f64,
            })
            .sum();
        self.pending.values().sum::<f64>() + running + 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::plan::from_text;

    #[test]
    fn a_run_in_flight_goes_at_its_own_pace_and_one_that_ends_recalibrates_the_rest() {
        let plan = from_text(include_str!("../../../tests/fixtures/tiny.yaml"), "tiny.yaml").unwrap();
        let counted: BTreeSet<usize> = (0..plan.points.len()).filter(|&i| plan.points[i].rigid.is_none()).collect();
        assert_eq!(counted.len(), 8);
        let prior = calibration(&[]);
        let cost = |i: usize| run_cost(&prior, &plan.points[i]).seconds();
        let total: f64 = counted.iter().map(|&i| cost(i)).sum();
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-12 * total;
        let mut t = Tracker::new(&plan, vec![], &counted);
        assert!(near(t.left_s(0.0), total) && t.done_s(0.0) == 0.0 && t.open() == 8);
        // the 14 Hz run in the lower box
        let a = (0..8).find(|&i| plan.points[i].f == 14.0 && plan.points[i].scene.params.geom.lz == 0.03).unwrap();
        let (ca, n) = (cost(a), run_cost(&prior, &plan.points[a]).steps);
        t.started(a, 1.0);
        // no step done yet: its estimate less the time it has taken
        assert!(near(t.left_s(1.0 + ca / 4.0), total - ca / 4.0));
        // a quarter of its steps in half its estimate: three quarters left
        // at that pace, 1.5 times its estimate
        t.stepped(a, n / 4);
        let at = 1.0 + ca / 2.0;
        assert!(near(t.done_s(at), ca / 2.0));
        assert!(near(t.left_s(at), total - ca + 1.5 * ca), "{} vs {}", t.left_s(at), total + 0.5 * ca);
        // it ends at twice its estimate: the other 14 Hz run (its class at
        // its frequency) and every run whose class has no run of its own
        // at its frequency (the global median) now cost twice their prior
        t.ended(a, 1.0 + 2.0 * ca, Some(n));
        assert!(near(t.done_s(1e9), 2.0 * ca) && t.open() == 7);
        assert!(near(t.left_s(1e9), 2.0 * (total - ca)), "{} vs {}", t.left_s(1e9), 2.0 * (total - ca));
        // a run that stops short (cancelled) counts its time, calibrates nothing
        let b = (0..8).find(|&i| i != a).unwrap();
        let before = t.left_s(0.0) - 2.0 * cost(b);
        t.started(b, 100.0);
        t.ended(b, 100.5, None);
        assert!(near(t.done_s(1e9), 2.0 * ca + 0.5) && near(t.left_s(1e9), before));
        // a point that needed no run leaves the account with nothing spent
        let c = (0..8).find(|&i| i != a && i != b).unwrap();
        let before = t.left_s(0.0) - 2.0 * cost(c);
        t.ended(c, 200.0, None);
        assert!(near(t.left_s(1e9), before) && near(t.done_s(1e9), 2.0 * ca + 0.5) && t.open() == 5);
    }
}
