//! Simulation state kept apart from parameters and scratch (as in rapier):
//! [`Particles`] is the hot struct-of-arrays the integrator and the contact
//! loop stream through; [`BoxState`] is the primary mass. Positions are in the
//! lab frame; the box floor sits at `z_box`, its side walls at x = 0, Lx and
//! y = 0, Ly.

use nalgebra::{UnitQuaternion, Vector3};

/// Struct-of-arrays particle state. All lengths equal `n`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Particles {
    /// Position, m (lab frame).
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// Velocity at the current whole step, m/s.
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub vz: Vec<f64>,
    /// Angular velocity, rad/s.
    pub wx: Vec<f64>,
    pub wy: Vec<f64>,
    pub wz: Vec<f64>,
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
            vx: vec![0.0; n],
            vy: vec![0.0; n],
            vz: vec![0.0; n],
            wx: vec![0.0; n],
            wy: vec![0.0; n],
            wz: vec![0.0; n],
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
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BoxState {
    /// Floor height z, m (the primary-mass displacement of Eq. 3).
    pub z: f64,
    /// Velocity ż, m/s.
    pub v: f64,
}

/// Per-step force accumulators, reused every step (never part of the state).
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// Force on each particle, N (gravity excluded).
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub fz: Vec<f64>,
    /// Torque, N m.
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
    pub tz: Vec<f64>,
    /// Velocities at which dissipative forces are evaluated: the first-order
    /// prediction v(t) + δt a(t) of v(t + δt) (see [`super::engine`]).
    pub ex: Vec<f64>,
    pub ey: Vec<f64>,
    pub ez: Vec<f64>,
    pub ewx: Vec<f64>,
    pub ewy: Vec<f64>,
    pub ewz: Vec<f64>,
}

impl Scratch {
    /// Adds force `f` (N) and torque `t` (N m) on particle `i`.
    #[inline(always)]
    pub fn add(&mut self, i: usize, f: Vector3<f64>, t: Vector3<f64>) {
        self.fx[i] += f.x;
        self.fy[i] += f.y;
        self.fz[i] += f.z;
        self.tx[i] += t.x;
        self.ty[i] += t.y;
        self.tz[i] += t.z;
    }

    pub fn new(n: usize) -> Self {
        let z = || vec![0.0; n];
        Scratch {
            fx: z(),
            fy: z(),
            fz: z(),
            tx: z(),
            ty: z(),
            tz: z(),
            ex: z(),
            ey: z(),
            ez: z(),
            ewx: z(),
            ewy: z(),
            ewz: z(),
        }
    }
}
