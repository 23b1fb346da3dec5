//! The cost estimate of `pdlab status` (and the runner's longest-first
//! order): a prior cost per DEM step from the scene alone, and the
//! calibration the experiment's cached runs give it, per class of scene and
//! by the cached run nearest in box height. [`super::status`] sums it over
//! the runs to do, and the runner's progress account
//! ([`super::runner::Tracker`]) recalibrates it as its runs end; nothing
//! here enters a key or a result.

use std::collections::BTreeMap;

use super::cache::Store;
use super::canon::Hash;
use super::keys::plan_keys;
use super::plan::Plan;
use super::stages::{DemInput, Versions};

/// The prior cost of one DEM step of `p`, s, before any run is measured,
/// per 250 spheres. A step costs a fixed part plus a part per active contact.
/// - A bed that never leaves the floor (the rigid box's peak acceleration
///   under g, or a fixed box) keeps every resting contact active: 37 µs, the
///   benchmark's bed at rest (`make bench`), whatever the grains' stiffness.
/// - A bed that flies: (3 + 0.5 r) µs, with r the scene's Hertz contact time
///   over that of the paper's grains (sphere–sphere at 1 m/s), since the
///   contacts active at once grow with their duration. Fitted to this
///   machine's coupled runs of the paper's scene: 3.5 µs at the paper's
///   grains (r = 1), 4.4 at E/10 (r = 2.5), 6.2 at E/100 (6.3), 10 at E/1000
///   (15.8) in a gas; a dense bed at E/1000 costs twice that.
///
/// The cached runs then scale it to the machine and the scenes at hand.
pub fn prior_s_per_step(p: &crate::dem::Params) -> f64 {
    use crate::dem::checks::hertz_contact_time;
    use crate::dem::Drive;
    let per = (p.n as f64 / 250.0).max(0.05);
    if rests(p) {
        return 37e-6 * per;
    }
    let tc = |q: &crate::dem::Params| hertz_contact_time(0.5 * q.particle_mass(), q.kn_pair(), 1.0);
    let paper = crate::dem::Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
    let r = tc(p) / tc(&paper);
    let r = if r.is_finite() && r > 0.0 { r } else { 1.0 };
    1e-6 * (3.0 + 0.5 * r) * per
}

/// Whether the prior takes `p`'s bed to stay on the floor: the rigid box's
/// peak acceleration under g, or a fixed box.
fn rests(p: &crate::dem::Params) -> bool {
    use crate::dem::Drive;
    let w = p.drive.omega();
    match p.drive {
        Drive::Coupled { f, .. } => super::plan::rigid_system(p).is_some_and(|s| s.peak_acceleration(f) < p.gravity),
        Drive::Shaker { a, .. } => a * w * w < p.gravity,
        Drive::Fixed => true,
    }
}

/// The class of scenes a cached run's cost calibrates: the point's
/// comparison setting and regime (which fix its grains, step and bed
/// state), whether the prior takes its bed to rest, and the prior itself to
/// three figures (grains and spheres). A dense bed of E/1000 grains costs
/// about twice a gas of the same grains per step, and E/10 grains in a
/// chaotic bed more over the prior than E/1000 grains in a gas, which one
/// factor for all scenes cannot follow (2026-12-20: the median of the
/// default's runs, mostly E/1000, put the E/10 heights of `all-heights` at
/// 16.5 minutes for a run of 25.2).
pub fn cost_class(point: &super::plan::Point) -> String {
    let p = &point.scene.params;
    format!(
        "{}|{}|{}|{:.3e}",
        point.setting.as_deref().unwrap_or(""),
        point.regime.as_deref().unwrap_or(""),
        if rests(p) { "rests" } else { "flies" },
        prior_s_per_step(p)
    )
}

/// A class with no cached run at a run's frequency lends it its median
/// from this many cached runs up; below, the global median serves.
pub const MIN_CLASS_RUNS: usize = 3;

/// The factors on the prior that the cached runs give (measured ÷ prior
/// seconds per step), over all of them and per [`cost_class`]; and the
/// lengths the self-stopping ones stopped at, per [`length_class`].
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The median factor over every run used (1 with none).
    pub global: f64,
    /// The runs used.
    pub used: usize,
    /// Whether they are this CPU's.
    pub here: bool,
    /// Class → its runs' factors.
    pub classes: BTreeMap<String, ClassRuns>,
    /// [`length_class`] → its runs' steps run ÷ steps of the full duration.
    pub lengths: BTreeMap<String, ClassRuns>,
}

/// One class's cached runs: (drive frequency, Hz; box height, m; value),
/// in the cache's order, and the median value.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassRuns {
    pub runs: Vec<(f64, f64, f64)>,
    pub median: f64,
}

impl ClassRuns {
    /// The value for a run at `f` Hz in a box `lz` m tall: that of the
    /// cached run at the same frequency nearest in box height (the lower on
    /// a tie), since a lower box packs its bed tighter and each step
    /// evaluates more contacts (the nine box heights `all-heights` adds cost
    /// up to 1.3 times their regime's median a step); with no run at `f`,
    /// the median where [`MIN_CLASS_RUNS`] runs are cached; else None.
    pub fn pick(&self, f: f64, lz: f64) -> Option<f64> {
        let near = self.runs.iter().filter(|r| r.0 == f).min_by(|a, b| (a.1 - lz).abs().total_cmp(&(b.1 - lz).abs()).then(a.1.total_cmp(&b.1)));
        match near {
            Some(r) => Some(r.2),
            None => (self.runs.len() >= MIN_CLASS_RUNS).then_some(self.median),
        }
    }
}

impl Calibration {
    /// The factor its own class gives a run of `class` at `f` Hz, `lz` m
    /// ([`ClassRuns::pick`]; None: its class has too few cached runs).
    pub fn own_factor(&self, class: &str, f: f64, lz: f64) -> Option<f64> {
        self.classes.get(class).and_then(|c| c.pick(f, lz))
    }

    /// The factor for a run of `class` at `f` Hz, `lz` m: its class's
    /// ([`Calibration::own_factor`]), else the global median.
    pub fn factor(&self, class: &str, f: f64, lz: f64) -> f64 {
        self.own_factor(class, f, lz).unwrap_or(self.global)
    }

    /// The share of its full duration a self-stopping run of `class` at
    /// `f` Hz, `lz` m is expected to run ([`ClassRuns::pick`]; None: not
    /// known, count it in full).
    pub fn length(&self, class: &str, f: f64, lz: f64) -> Option<f64> {
        self.lengths.get(class).and_then(|c| c.pick(f, lz))
    }
}

/// What one DEM run to do is expected to cost ([`run_cost`]): what
/// `pdlab status` sums and the runner's progress bar counts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunCost {
    /// Steps it is expected to run: its full duration's, or for a run that
    /// stops itself the share of them its [`length_class`]'s cached run
    /// stopped at ([`Calibration::length`]), where known.
    pub steps: u64,
    /// Seconds per step, the prior's ([`prior_s_per_step`]).
    pub prior_s_per_step: f64,
    /// Seconds per step: the prior × its class's factor where
    /// `own_class`, else × the global one ([`Calibration::factor`]).
    pub s_per_step: f64,
    /// Whether the factor is its own [`cost_class`]'s.
    pub own_class: bool,
    /// For a run that stops itself (`time.steady_stop`): whether its length
    /// is known from a cached run (else it is counted in full, an upper
    /// bound); None for a run of fixed length.
    pub stop_length_known: Option<bool>,
}

impl RunCost {
    /// The expected compute, s of one core.
    pub fn seconds(&self) -> f64 {
        self.steps as f64 * self.s_per_step
    }
}

/// The expected cost of point `p`'s DEM run under `cal`.
pub fn run_cost(cal: &Calibration, p: &super::plan::Point) -> RunCost {
    let lz = p.scene.params.geom.lz;
    let stops = p.scene.run.steady_stop.is_some();
    let length = if stops { cal.length(&length_class(p), p.f, lz) } else { None };
    let steps = (DemInput::of(&p.scene).steps() as f64 * length.unwrap_or(1.0)).round() as u64;
    let prior = prior_s_per_step(&p.scene.params);
    let own = cal.own_factor(&cost_class(p), p.f, lz);
    RunCost { steps, prior_s_per_step: prior, s_per_step: prior * own.unwrap_or(cal.global), own_class: own.is_some(), stop_length_known: stops.then_some(length.is_some()) }
}

/// One cached run's measured cost, for [`calibration`].
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Its [`cost_class`].
    pub class: String,
    /// Its drive frequency, Hz, and box height, m.
    pub f: f64,
    pub lz: f64,
    /// Measured ÷ prior seconds per step.
    pub ratio: f64,
    /// Measured on this CPU.
    pub here: bool,
    /// For a run that stops itself: its [`length_class`] and the steps it
    /// ran ÷ the steps of its full duration.
    pub length: Option<(String, f64)>,
}

impl Sample {
    /// The sample of point `p`'s run, which took `wall` s for `steps` steps
    /// (`here`: on this CPU).
    pub fn of(p: &super::plan::Point, wall: f64, steps: f64, here: bool) -> Sample {
        Sample {
            class: cost_class(p),
            f: p.f,
            lz: p.scene.params.geom.lz,
            ratio: wall / steps / prior_s_per_step(&p.scene.params),
            here,
            length: p.scene.run.steady_stop.is_some().then(|| (length_class(p), steps / DemInput::of(&p.scene).steps() as f64)),
        }
    }
}

/// The class whose self-stopping runs' lengths predict a run's:
/// [`cost_class`] and the stop's settings.
pub fn length_class(point: &super::plan::Point) -> String {
    format!("{}|{:?}", cost_class(point), point.scene.run.steady_stop)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// (class, f, lz, value) items grouped by class.
fn class_runs<'a>(items: impl Iterator<Item = (&'a str, f64, f64, f64)>) -> BTreeMap<String, ClassRuns> {
    let mut groups: BTreeMap<String, Vec<(f64, f64, f64)>> = BTreeMap::new();
    for (c, f, lz, v) in items {
        groups.entry(c.to_string()).or_default().push((f, lz, v));
    }
    groups
        .into_iter()
        .map(|(c, runs)| {
            let median = median(runs.iter().map(|r| r.2).collect());
            (c, ClassRuns { runs, median })
        })
        .collect()
}

/// The calibration from the cached runs' samples: this CPU's runs where
/// there are any, else all (timings of another machine are better than
/// none, but only just: machines here differ by 1.6×; their ratios between
/// classes carry over better than their level). Lengths count steps, not
/// time, so they come from every machine's runs.
pub fn calibration(samples: &[Sample]) -> Calibration {
    let here = samples.iter().any(|r| r.here);
    let used: Vec<&Sample> = samples.iter().filter(|r| r.here || !here).collect();
    let lengths = class_runs(samples.iter().filter_map(|r| r.length.as_ref().map(|(c, l)| (c.as_str(), r.f, r.lz, *l))));
    if used.is_empty() {
        return Calibration { global: 1.0, used: 0, here: false, classes: BTreeMap::new(), lengths };
    }
    let classes = class_runs(used.iter().map(|r| (r.class.as_str(), r.f, r.lz, r.ratio)));
    Calibration { global: median(used.iter().map(|r| r.ratio).collect()), used: used.len(), here, classes, lengths }
}

/// The calibration from the plan's cached DEM runs (as
/// [`super::status::status`] makes it), each against its own prior. A run
/// stored from a taller box's run records no wall time of its own, and is
/// left out with the other entries that record none.
pub fn plan_calibration(plan: &Plan, store: &Store, v: &Versions) -> Calibration {
    calibrate(plan, store, &plan_keys(plan, store, v).dem)
}

pub(super) fn calibrate(plan: &Plan, store: &Store, dem_keys: &[Option<Hash>]) -> Calibration {
    calibration(&samples(plan, store, dem_keys))
}

/// The [`Sample`] of each of the plan's cached DEM runs that records its
/// compute.
pub fn samples(plan: &Plan, store: &Store, dem_keys: &[Option<Hash>]) -> Vec<Sample> {
    let cpu = crate::machine::describe();
    dem_keys
        .iter()
        .zip(&plan.points)
        .filter_map(|(k, p)| k.as_ref().and_then(|k| store.meta("dem", k)).map(|m| (m, p)))
        .filter(|(m, _)| m.work > 0.0 && m.wall_s > 0.0)
        .map(|(m, p)| Sample::of(p, m.wall_s, m.work, m.cpu == cpu))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::{Drive, Params};

    fn r(class: &str, f: f64, here: bool) -> Sample {
        Sample { class: class.to_string(), f: 15.0, lz: 0.1, ratio: f, here, length: None }
    }

    #[test]
    fn calibration_prefers_this_machines_runs() {
        let none = calibration(&[]);
        assert_eq!((none.global, none.used, none.here, none.factor("a", 15.0, 0.1)), (1.0, 0, false, 1.0));
        // only another machine's runs: their median
        let c = calibration(&[r("a", 1.6, false), r("a", 1.2, false), r("a", 2.0, false)]);
        assert_eq!((c.global, c.used, c.here), (1.6, 3, false));
        // this machine's runs, however few, win over more of another's
        let c = calibration(&[r("a", 1.6, false), r("a", 0.6, true), r("a", 2.0, false), r("a", 0.7, true), r("a", 0.5, true)]);
        assert_eq!((c.global, c.used, c.here), (0.6, 3, true));
    }

    #[test]
    fn each_class_keeps_its_own_factor() {
        // five cheap runs of one class, three dear ones of another, two of a
        // third, all at 15 Hz in a 0.1 m box
        let mut v: Vec<_> = [0.5, 0.6, 0.55, 0.52, 0.58].iter().map(|&f| r("gas", f, true)).collect();
        v.extend([1.4, 1.5, 1.3].iter().map(|&f| r("chaotic", f, true)));
        v.extend([2.0, 2.2].iter().map(|&f| r("rare", f, true)));
        let c = calibration(&v);
        // at another frequency: the class's median
        assert_eq!(c.factor("gas", 14.0, 0.1), 0.55);
        assert_eq!(c.factor("chaotic", 14.0, 0.1), 1.4);
        // under MIN_CLASS_RUNS, and a class never seen: the (upper) median of all ten
        assert_eq!(c.global, 1.3);
        assert_eq!(c.factor("rare", 14.0, 0.1), 1.3);
        assert_eq!(c.factor("new", 15.0, 0.1), 1.3);
        // at a frequency the class has run: the run nearest in box height
        let mut w = v.clone();
        w.extend([(0.05, 0.9), (0.2, 0.4), (0.15, 0.45)].iter().map(|&(lz, f)| Sample { f: 16.0, lz, ..r("gas", f, true) }));
        let c = calibration(&w);
        assert_eq!(c.factor("gas", 16.0, 0.06), 0.9);
        assert_eq!(c.factor("gas", 16.0, 0.17), 0.45);
        assert_eq!(c.factor("gas", 16.0, 0.125), 0.45, "a tie: the lower box");
        assert_eq!(c.factor("rare", 15.0, 0.3), 2.0, "one run at the frequency serves, first of equals");
        // lengths: the nearest stopped run at the frequency, else from three such runs up, of any machine
        assert_eq!(c.length("gas", 15.0, 0.1), None);
        let stops = |n: usize, here: bool| (0..n).map(|k| Sample { length: Some(("stop".into(), 0.2 + 0.1 * k as f64)), ..r("gas", 1.0, here) }).collect::<Vec<_>>();
        assert_eq!(calibration(&stops(2, true)).length("stop", 14.0, 0.1), None);
        assert!((calibration(&stops(3, false)).length("stop", 14.0, 0.1).unwrap() - 0.3).abs() < 1e-12);
        assert_eq!(calibration(&stops(2, true)).length("stop", 15.0, 0.1), Some(0.2));
    }

    #[test]
    fn the_prior_grows_with_the_contact_time() {
        let paper = Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 });
        assert!((prior_s_per_step(&paper) - 3.5e-6).abs() < 1e-12);
        // E/s lengthens contacts by s^(2/5) (t_c ∝ k_n^(-2/5))
        for (s, want) in [(10.0f64, 4.256e-6), (100.0, 6.155e-6), (1000.0, 10.924e-6)] {
            let mut p = paper.clone();
            p.material.young /= s;
            let got = prior_s_per_step(&p);
            assert!((got - want).abs() < 2e-9, "E/{s}: {got:e} vs {want:e}");
        }
        // per sphere
        let mut p = paper.clone();
        p.n = 1000;
        assert!((prior_s_per_step(&p) - 4.0 * 3.5e-6).abs() < 1e-12);
        // a bed that stays on the floor (4 Hz: the rigid box at 0.29 g) keeps its resting contacts
        let low = Params::paper(0.1225, 7.6, Drive::Coupled { f: 4.0, u: 0.0045 });
        assert_eq!(prior_s_per_step(&low), 37e-6);
        assert_eq!(prior_s_per_step(&Params::paper(0.1225, 7.6, Drive::Fixed)), 37e-6);
    }
}
