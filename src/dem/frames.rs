//! A particle trajectory: every sphere's state at evenly spaced times of a
//! run (`output.frames`), for viewers such as OVITO, ParaView or VMD and
//! for analyses of the bed's motion that the box's time series cannot give.
//! [`FrameSpec`] says when; [`FrameRecorder`] takes the frames at the run's
//! samples (`super::record::run_from` feeds it); [`Frames`] holds them and
//! goes to `crate::io::frames` (Parquet) and `crate::io::dump` (LAMMPS text
//! dump). Nothing is recorded, and nothing costs a step, unless a scene
//! asks for frames.

use serde::{Deserialize, Serialize};

use super::engine::Simulation;
use super::error::DemError;
use super::record::{snapshot, Snapshot};

/// The most sphere states a run keeps in memory for its frames (one row of
/// the frames table each, about 100 bytes): 5e6 rows is about 0.5 GB.
pub const MAX_FRAME_ROWS: u64 = 5_000_000;

/// The files `pdlab sim` writes the frames to (`output.frames.format`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FrameFormat {
    /// `run.frames.parquet`: one row per sphere and frame.
    Parquet,
    /// `run.lammpstrj`: a LAMMPS text dump (`dump custom`), which OVITO,
    /// VMD, ParaView and LAMMPS's own `read_dump` and `rerun` read.
    LammpsDump,
}

/// When frames are taken.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrameSpec {
    /// Simulated time between frames, s, at least one sample interval: frame
    /// k is the sample nearest start + k·interval (samples fall on whole
    /// steps, so within half a sample interval of it).
    pub interval: f64,
    /// The frames' nominal times lie in [start, end], s, counted from the
    /// run's start.
    pub window: (f64, f64),
}

impl FrameSpec {
    /// The number of frames a run takes at most.
    pub fn count(&self) -> u64 {
        ((self.window.1 - self.window.0) / self.interval * (1.0 + 1e-12)).floor() as u64 + 1
    }

    /// Checks the spec against the run it belongs to: `duration`, s, at
    /// `sample_rate`, Hz, for `n` spheres. Errors name the `output.frames`
    /// key at fault and say how to fix it.
    pub fn validate(&self, duration: f64, sample_rate: f64, n: usize) -> Result<(), DemError> {
        let per_sample = 1.0 / sample_rate;
        if !(self.interval.is_finite() && self.interval > 0.0) {
            return Err(DemError::invalid("output.frames.interval", self.interval, "use a time between frames > 0 s, e.g. 0.005"));
        }
        if self.interval < per_sample * (1.0 - 1e-9) {
            return Err(DemError::invalid(
                "output.frames.interval",
                self.interval,
                &format!("frames are taken at samples: use at least one sample interval (1/output.sample_rate = {per_sample:e} s), or raise output.sample_rate"),
            ));
        }
        let (a, b) = self.window;
        if !(a >= 0.0 && a <= b && b <= duration) {
            return Err(DemError::invalid(
                "output.frames.window",
                format!("{:?}", [a, b]),
                &format!("use [start, end] with 0 <= start <= end <= time.duration = {duration} s"),
            ));
        }
        let rows = self.count().saturating_mul(n as u64);
        if rows > MAX_FRAME_ROWS {
            return Err(DemError::invalid(
                "output.frames",
                format!("{} frames of {n} spheres = {rows} rows", self.count()),
                &format!("a run keeps at most {MAX_FRAME_ROWS} sphere states in memory; lengthen output.frames.interval or shorten output.frames.window"),
            ));
        }
        Ok(())
    }
}

/// The frames of a run, in time order.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Frames {
    /// Steps of δt since the simulation's start at each frame (the LAMMPS
    /// dump's TIMESTEP).
    pub step: Vec<u64>,
    /// Box (floor) position at each frame, m (lab frame).
    pub box_z: Vec<f64>,
    /// The spheres at each frame (box frame: floor at z = 0), with the time.
    pub snaps: Vec<Snapshot>,
}

impl Frames {
    pub fn len(&self) -> usize {
        self.snaps.len()
    }
    pub fn is_empty(&self) -> bool {
        self.snaps.is_empty()
    }
}

/// Takes frames at the samples of a run.
#[derive(Clone, Serialize, Deserialize)]
pub struct FrameRecorder {
    spec: FrameSpec,
    /// The run's sample interval, s (a whole number of steps).
    h: f64,
    /// The next frame's number.
    next: u64,
    t_start: f64,
    pub frames: Frames,
}

impl FrameRecorder {
    /// A recorder for a run that starts at `t_start`, s, and samples every
    /// `h` s.
    pub fn new(spec: FrameSpec, h: f64, t_start: f64) -> FrameRecorder {
        FrameRecorder { spec, h, next: 0, t_start, frames: Frames::default() }
    }

    /// Called at every sample of the run: takes the frames whose nominal
    /// time is nearer this sample than the next one.
    pub fn sample(&mut self, sim: &Simulation) {
        let t = sim.t - self.t_start + 0.5 * self.h;
        let nominal = |k: u64| self.spec.window.0 + k as f64 * self.spec.interval;
        if nominal(self.next) > t || nominal(self.next) > self.spec.window.1 * (1.0 + 1e-12) {
            return;
        }
        self.frames.step.push(sim.steps);
        self.frames.box_z.push(sim.boxs.z);
        self.frames.snaps.push(snapshot(sim));
        while nominal(self.next) <= t {
            self.next += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn count() {
        assert_eq!(FrameSpec { interval: 0.01, window: (0.0, 0.1) }.count(), 11);
        assert_eq!(FrameSpec { interval: 0.03, window: (0.0, 0.1) }.count(), 4);
        assert!(FrameSpec { interval: 0.01, window: (0.0, 0.1) }.validate(0.1, 1000.0, 250).is_ok());
    }

    #[test]
    fn bad_specs_name_the_key() {
        for (s, field, hint) in [
            (FrameSpec { interval: 0.0, window: (0.0, 1.0) }, "output.frames.interval", "> 0"),
            (FrameSpec { interval: 1e-4, window: (0.0, 1.0) }, "output.frames.interval", "at least one sample interval"),
            (FrameSpec { interval: 0.01, window: (0.5, 0.2) }, "output.frames.window", "start <= end"),
            (FrameSpec { interval: 0.01, window: (0.0, 2.0) }, "output.frames.window", "time.duration = 1"),
            (FrameSpec { interval: 1e-3, window: (0.0, 1.0) }, "output.frames", "lengthen output.frames.interval"),
        ] {
            let e = s.validate(1.0, 1000.0, if hint.starts_with("lengthen") { 10_000 } else { 250 }).unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(hint), "{s:?}: {e}");
        }
    }
}
