//! Simulation state kept apart from parameters and scratch (as in rapier):
//! [`Particles`] is the hot struct-of-arrays the integrator and the contact
//! loop stream through; [`BoxState`] is the primary mass. Positions are in the
//! lab frame; the box floor sits at `z_box`, its side walls at x = 0, Lx and
//! y = 0, Ly.

use nalgebra::{UnitQuaternion, Vector3};

/// Struct-of-arrays particle state. All lengths equal `n`.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Particles {
    /// Position, m (lab frame).
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// Velocity at the last half step, v(t − δt/2), m/s: the velocity of the
    /// last drift. Whole-step velocities come from
    /// [`super::Simulation::velocities`].
    pub hvx: Vec<f64>,
    pub hvy: Vec<f64>,
    pub hvz: Vec<f64>,
    /// Angular velocity at the last half step, ω(t − δt/2), rad/s.
    pub hwx: Vec<f64>,
    pub hwy: Vec<f64>,
    pub hwz: Vec<f64>,
    /// Orientation, tracked only when an output asks for it (else empty).
    pub q: Vec<UnitQuaternion<f64>>,
}

impl Particles {
    /// Particles at rest at the given positions (box frame shifted by `z_box`).
    pub fn at_rest(pos: &[[f64; 3]], z_box: f64, orientations: bool) -> Self {
        let n = pos.len();
        Particles {
            x: pos.iter().map(|p| p[0]).collect(),
            y: pos.iter().map(|p| p[1]).collect(),
            z: pos.iter().map(|p| p[2] + z_box).collect(),
            hvx: vec![0.0; n],
            hvy: vec![0.0; n],
            hvz: vec![0.0; n],
            hwx: vec![0.0; n],
            hwy: vec![0.0; n],
            hwz: vec![0.0; n],
            q: if orientations { vec![UnitQuaternion::identity(); n] } else { Vec::new() },
        }
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
}

/// The box and the primary mass it rides on.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BoxState {
    /// Floor height z, m (the primary-mass displacement of Eq. 3).
    pub z: f64,
    /// Velocity ż, m/s.
    pub v: f64,
}

/// Contact forces and torques on each particle (gravity excluded), N and N m.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Forces {
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub fz: Vec<f64>,
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
    pub tz: Vec<f64>,
    /// Particles that [`Forces::add`] touched since the last clear (with
    /// repeats), so that clearing and kicking cost what the contacts cost,
    /// not N. Kept only while `sparse`.
    touched: Vec<u32>,
    /// Whether `touched` is being kept (few contacts expected).
    sparse: bool,
}

impl Forces {
    pub fn new(n: usize) -> Self {
        let z = || vec![0.0; n];
        Forces { fx: z(), fy: z(), fz: z(), tx: z(), ty: z(), tz: z(), touched: Vec::new(), sparse: true }
    }

    /// Sorts the particles touched since the last clear into index order,
    /// each once, and returns true; returns false, leaving them, when they
    /// are so many that a full pass is cheaper.
    pub fn dedup_touched(&mut self) -> bool {
        if !self.touched_is_cheap() {
            return false;
        }
        self.touched.sort_unstable();
        self.touched.dedup();
        true
    }

    /// The particles touched since the last clear (once each after
    /// [`Forces::dedup_touched`] returned true).
    pub fn touched(&self) -> &[u32] {
        &self.touched
    }

    /// Whether `touched` is complete and short enough that visiting it beats
    /// a full pass over the particles.
    fn touched_is_cheap(&self) -> bool {
        self.sparse && self.touched.len() <= self.fx.len() / 4
    }

    /// Sets every force and torque to zero, expecting about `contacts`
    /// contacts before the next clear (a dense bed stops tracking which
    /// particles were touched).
    pub fn clear(&mut self, contacts: usize) {
        if !self.touched_is_cheap() {
            for a in [&mut self.fx, &mut self.fy, &mut self.fz, &mut self.tx, &mut self.ty, &mut self.tz] {
                a.fill(0.0);
            }
        } else {
            for &i in &self.touched {
                let i = i as usize;
                (self.fx[i], self.fy[i], self.fz[i]) = (0.0, 0.0, 0.0);
                (self.tx[i], self.ty[i], self.tz[i]) = (0.0, 0.0, 0.0);
            }
        }
        self.touched.clear();
        self.sparse = 2 * contacts <= self.fx.len() / 4;
    }

    /// Adds force `f` (N) and torque `t` (N m) on particle `i`.
    #[inline(always)]
    pub fn add(&mut self, i: usize, f: Vector3<f64>, t: Vector3<f64>) {
        if self.sparse {
            self.touched.push(i as u32);
        }
        self.fx[i] += f.x;
        self.fy[i] += f.y;
        self.fz[i] += f.z;
        self.tx[i] += t.x;
        self.ty[i] += t.y;
        self.tz[i] += t.z;
    }
}

/// Per-step force accumulators, reused every step (never part of the state):
/// the forces at the current step and those of the step before, which the
/// contact loop needs for the predicted velocities (see [`super::forces`]).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Scratch {
    /// Forces at the current step t.
    pub now: Forces,
    /// Forces at t − δt.
    pub prev: Forces,
}

impl Scratch {
    pub fn new(n: usize) -> Self {
        Scratch { now: Forces::new(n), prev: Forces::new(n) }
    }
}
