//! What can be read off a [`Simulation`] between steps: whole-step
//! velocities (the integrator stores half-step ones), energies, overlaps, the
//! bed's extent and the list sizes. Used by [`super::record`], the deposition's
//! rest criterion, the validation cases and the benchmark; none of it runs in
//! the step loop.

use super::contact;
use super::engine::Simulation;
use super::params::Drive;

/// Energy of the current state, J.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    /// Translational kinetic energy of the particles.
    pub kinetic: f64,
    /// Rotational kinetic energy of the particles.
    pub rotational: f64,
    /// Gravitational potential Σ m g z of the particles (lab frame).
    pub gravity: f64,
    /// Hertz elastic energy in all contacts.
    pub elastic: f64,
    /// Kinetic energy of the primary mass.
    pub box_kinetic: f64,
    /// Spring energy ½K(z − u)².
    pub spring: f64,
}

impl Energy {
    pub fn total(&self) -> f64 {
        self.kinetic + self.rotational + self.gravity + self.elastic + self.box_kinetic + self.spring
    }
}
/// Whole-step velocities v(t) = v(t − δt/2) + ½δt a(t) (δt the last step), m/s, and angular
/// velocities ω(t), rad/s, struct-of-arrays.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Velocities {
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub vz: Vec<f64>,
    pub wx: Vec<f64>,
    pub wy: Vec<f64>,
    pub wz: Vec<f64>,
}

impl Simulation {
    /// Whole-step velocity and angular velocity of particle `i` at the current
    /// time, m/s and rad/s: the last half-step value plus the half kick of the
    /// current forces.
    pub fn velocity(&self, i: usize) -> ([f64; 3], [f64; 3]) {
        let p = &self.particles;
        let f = &self.scratch.now;
        let h = 0.5 * self.dt_last;
        let s = &self.sizes;
        let (hm, hi, hg) = (h * s.inv_m[i], h * s.inv_i[i], h * self.params.gravity);
        (
            [p.hvx[i] + hm * f.fx[i], p.hvy[i] + hm * f.fy[i], p.hvz[i] + (hm * f.fz[i] - hg)],
            [p.hwx[i] + hi * f.tx[i], p.hwy[i] + hi * f.ty[i], p.hwz[i] + hi * f.tz[i]],
        )
    }

    /// Every particle's whole-step velocity (see [`Simulation::velocity`]).
    pub fn velocities(&self) -> Velocities {
        let n = self.particles.len();
        let mut out = Velocities::default();
        for i in 0..n {
            let (v, w) = self.velocity(i);
            out.vx.push(v[0]);
            out.vy.push(v[1]);
            out.vz.push(v[2]);
            out.wx.push(w[0]);
            out.wy.push(w[1]);
            out.wz.push(w[2]);
        }
        out
    }

    /// Integrator steps taken: `steps` counts δt, a long step
    /// (`time.adaptive`) counts once here.
    pub fn integrator_steps(&self) -> u64 {
        self.steps - self.acc.long_ticks + self.acc.long_steps
    }

    /// Largest whole-step particle speed, m/s.
    pub fn max_speed(&self) -> f64 {
        (0..self.particles.len())
            .map(|i| {
                let (v, _) = self.velocity(i);
                v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
            })
            .fold(0.0, f64::max)
            .sqrt()
    }

    /// Visits every positive overlap in the current lists and at the walls:
    /// `f(i, alpha, wall)`, α in m. Diagnostics only; the contact loop does
    /// its own, faster pass.
    /// `f(i, j, alpha, wall)`: j = i at a wall.
    pub(super) fn for_each_overlap(&self, mut f: impl FnMut(usize, usize, f64, bool)) {
        let p = &self.particles;
        let rad = &self.sizes.radius;
        for k in 0..self.lists.pi.len() {
            let (i, j) = (self.lists.pi[k] as usize, self.lists.pj[k] as usize);
            // one size: r + r is 2r to the bit
            let a = (rad[i] + rad[j]) - ((p.x[i] - p.x[j]).powi(2) + (p.y[i] - p.y[j]).powi(2) + (p.z[i] - p.z[j]).powi(2)).sqrt();
            if a > 0.0 {
                f(i, j, a, false);
            }
        }
        let g = self.params.geom;
        for (i, &r) in rad.iter().enumerate() {
            let zr = p.z[i] - self.boxs.z;
            for d in [p.x[i], g.lx - p.x[i], p.y[i], g.ly - p.y[i], zr, g.lz - zr] {
                if d < r {
                    f(i, i, r - d, true);
                }
            }
        }
    }

    pub(super) fn worst_overlap_particle(&self) -> usize {
        let mut best = (0usize, f64::MIN);
        self.for_each_overlap(|i, _, a, _| {
            if a > best.1 {
                best = (i, a);
            }
        });
        best.0
    }

    /// Active contacts at the current step.
    pub fn active_contacts(&self) -> usize {
        self.contacts
    }

    /// Candidate pairs and wall entries in the current lists.
    pub fn list_sizes(&self) -> (usize, usize) {
        (self.lists.pi.len(), self.lists.wall_candidates())
    }

    /// Number of neighbour-list builds so far.
    pub fn list_builds(&self) -> u64 {
        self.lists.builds
    }

    /// The highest sphere centre above the floor at any list build, m
    /// ([`super::neighbor::lid_never_within_reach`]).
    pub fn top_at_builds(&self) -> f64 {
        self.lists.top_at_builds
    }

    /// Energy of the current state (whole-step velocities).
    pub fn energy(&self) -> Energy {
        let mut e = Energy::default();
        (e.kinetic, e.rotational) = self.kinetic_energy();
        e.gravity = self.particles.z.iter().zip(&self.sizes.mass).map(|(z, m)| m * self.params.gravity * z).sum();
        e.elastic = self.elastic_energy();
        if let Drive::Coupled { .. } = self.params.drive {
            let (u, _) = self.base(self.t);
            e.box_kinetic = 0.5 * self.params.sdof.m * self.boxs.v.powi(2);
            e.spring = 0.5 * self.params.sdof.k * (self.boxs.z - u).powi(2);
        }
        e
    }

    fn elastic_energy(&self) -> f64 {
        let s = &self.sizes;
        let mut e = 0.0;
        self.for_each_overlap(|i, j, a, wall| {
            let kn = if wall { s.wall_consts(i).kn } else { s.pair_consts(i, j).kn };
            e += contact::elastic_energy(kn, a)
        });
        e
    }

    /// Translational and rotational kinetic energy of the particles, J.
    pub fn kinetic_energy(&self) -> (f64, f64) {
        let (mut t, mut r) = (0.0, 0.0);
        for k in 0..self.particles.len() {
            let (m, i) = (self.sizes.mass[k], self.sizes.inertia[k]);
            let (v, w) = self.velocity(k);
            t += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            r += 0.5 * i * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        }
        (t, r)
    }

    /// Box-frame positions (floor at z = 0), m.
    pub fn positions_box_frame(&self) -> Vec<[f64; 3]> {
        let p = &self.particles;
        (0..p.len()).map(|i| [p.x[i], p.y[i], p.z[i] - self.boxs.z]).collect()
    }

    /// Lowest and highest particle centre relative to the floor, m.
    pub fn bed_extent(&self) -> (f64, f64) {
        let p = &self.particles;
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for &z in &p.z {
            lo = lo.min(z);
            hi = hi.max(z);
        }
        (lo - self.boxs.z, hi - self.boxs.z)
    }}
