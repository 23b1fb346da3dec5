//! The integrator: velocity Verlet (paper §2) for the spheres and the primary
//! mass together (paper Eq. 3). The forces of each step come from
//! [`super::forces`] (the contact law of [`super::contact`] over the lists of
//! [`super::neighbor`]).
//!
//! One step from t to t + δt:
//! 1. half kick and drift: v ← v + ½δt a(t); x ← x + δt v. Dissipative forces
//!    are evaluated at the first-order prediction ṽ = v(t) + δt a(t) of
//!    v(t + δt) (the modified velocity Verlet of Groot & Warren with λ = 1),
//!    which makes the damping second-order accurate; the same holds for the
//!    dashpot.
//! 2. forces at t + δt; F_part is minus the z-sum of every wall force.
//! 3. second half kick.
//!
//! For the particles, the state holds the half-step velocity v(t − δt/2), so
//! steps 3 and 1 of consecutive steps merge into one kick by δt a(t): the same
//! velocity Verlet, one pass over the particles fewer, and whole-step
//! velocities v(t) = v(t − δt/2) + ½δt a(t) are formed only when asked for
//! ([`super::diagnostics`]). The contact forces kick only the particles they
//! touched (a flying bed has a few contacts among 250 spheres); gravity, the
//! drift and the displacement bound are one fused pass. The primary mass, a
//! single number, keeps the whole-step form.
//!
//! With `time.adaptive` a step may span m δt where [`super::adaptive`] finds
//! that no contact can begin in it; the merged kick then spans half of each
//! adjoining step, (dt_last + dt)/2, and `steps` counts δt, so t = t0 + steps δt
//! stays on the grid.
//!
//! Energy is accounted from the integrator's own numbers: the dissipated power
//! of each contact (F_nd α̇ − F_t·v_t at ṽ) times δt, the dashpot's and the
//! base's work from the forces the kicks apply. Output goes to
//! [`super::record`] through [`Simulation::run`]. Runs start in
//! [`super::start`].

use nalgebra::{UnitQuaternion, Vector3};

use super::error::DemError;
use super::neighbor::{NeighborLists, Radii};
use super::species::Sizes;
use super::params::{Drive, Params};
use super::state::{BoxState, Forces, Particles, Scratch};

/// Running totals of one simulation (reported in the summary).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Accumulators {
    /// Energy dissipated in contacts, J.
    pub e_contacts: f64,
    /// Energy dissipated in the dashpot, J.
    pub e_dashpot: f64,
    /// Work done by the drive (base through spring and dashpot, or shaker), J.
    pub w_drive: f64,
    /// ∫ F_part dt, N s.
    pub impulse_part: f64,
    /// Largest overlap seen, m.
    pub max_overlap: f64,
    /// Largest approach speed seen at a contact, m/s (the largest impact speed
    /// to O(δt)).
    pub max_impact_speed: f64,
    /// Contact evaluations (active contacts summed over steps).
    pub contact_evals: u64,
    /// Force evaluations that found no active contact: the steps an adaptive
    /// time step could enlarge, at most (issue 6).
    pub contact_free: u64,
    /// Steps longer than δt (`time.adaptive`).
    pub long_steps: u64,
    /// Time steps δt covered by those long steps.
    pub long_ticks: u64,
    /// Long steps after which a contact was active: the displacement bound of
    /// [`super::adaptive`] failed to hold (0 when it works; tested).
    pub long_step_contacts: u64,
}


/// One DEM run: parameters, state, lists, scratch and totals, kept apart.
pub struct Simulation {
    pub params: Params,
    pub particles: Particles,
    pub boxs: BoxState,
    /// Current time, s.
    pub t: f64,
    /// Time at the start of the run, s (0 unless continued).
    pub t0: f64,
    /// Time steps δt elapsed: t = t0 + steps δt (a long step counts as many).
    pub steps: u64,
    pub acc: Accumulators,
    /// F_part at the current step, N.
    pub f_part: f64,
    pub(super) lists: NeighborLists,
    pub(super) scratch: Scratch,
    /// Every sphere's radius, mass and inertia, and the contact constants by
    /// species; the contact loop and the kicks read the per-sphere arrays
    /// only where `sizes.mono` is false (else the one size's constants).
    pub(super) sizes: Sizes,
    /// Total force on the primary mass at the current step, N.
    pub(super) f_box: f64,
    /// Spring force at the current step, N (for the base-work trapezoid).
    pub(super) f_spring: f64,
    /// Base velocity u̇ at the current step, m/s.
    pub(super) du_now: f64,
    /// Active contacts at the current step.
    pub(super) contacts: usize,
    /// Indices of touching candidate pairs (scratch of the contact loop).
    pub(super) active: Vec<u32>,
    /// Length of the last step, s (δt unless it was long): the stored
    /// half-step velocities are v(t − dt_last/2).
    pub(super) dt_last: f64,
    /// Largest particle speed relative to the box over the last step, m/s.
    pub(super) vmax_rel: f64,
}

impl Simulation {
    /// Base displacement u and velocity u̇ at time t (coupled drive), m and m/s.
    #[inline]
    pub fn base(&self, t: f64) -> (f64, f64) {
        match self.params.drive {
            Drive::Coupled { u, .. } => {
                let w = self.params.drive.omega();
                (u * (w * t).cos(), -u * w * (w * t).sin())
            }
            _ => (0.0, 0.0),
        }
    }

    /// Sets a prescribed box position and velocity for time t.
    pub(super) fn place_box(&mut self, t: f64) {
        match self.params.drive {
            Drive::Shaker { a, .. } => {
                let w = self.params.drive.omega();
                self.boxs.z = a * (w * t).sin();
                self.boxs.v = a * w * (w * t).cos();
            }
            Drive::Fixed => {
                self.boxs.z = 0.0;
                self.boxs.v = 0.0;
            }
            Drive::Coupled { .. } => {}
        }
    }

    pub(super) fn rebuild(&mut self) -> Result<(), DemError> {
        let p = &self.particles;
        let g = self.params.geom;
        for i in 0..p.len() {
            let q = [p.x[i], p.y[i], p.z[i] - self.boxs.z];
            let inside = q[0] >= 0.0 && q[0] <= g.lx && q[1] >= 0.0 && q[1] <= g.ly && q[2] >= 0.0 && q[2] <= g.lz;
            if !inside {
                if q.iter().any(|v| !v.is_finite()) {
                    return Err(DemError::NonFinite { t: self.t, what: format!("the position of particle {i}") });
                }
                return Err(DemError::ParticleEscaped { t: self.t, particle: i, position: q });
            }
        }
        let r = self.params.radius;
        let radii = if self.sizes.mono { Radii::One(r) } else { Radii::Each(&self.sizes.radius) };
        self.lists.build(&p.x, &p.y, &p.z, self.boxs.z, radii, self.params.skin * r, &g);
        Ok(())
    }

    /// Advances one step of δt.
    #[inline]
    pub fn step(&mut self) -> Result<(), DemError> {
        self.advance(1)
    }

    /// Advances one step of `m` δt (m > 1 only where [`Self::long_factor`]
    /// allows it: no contact active or able to begin). The kick that joins
    /// two steps spans half of each, (dt_last + dt)/2, which for equal steps
    /// is dt to the bit.
    #[inline]
    pub fn advance(&mut self, m: u64) -> Result<(), DemError> {
        let dt = self.params.dt * m as f64; // × 1.0 is exact: δt to the bit
        let h = 0.5 * dt;
        let kdt = 0.5 * (self.dt_last + dt);
        let g = self.params.gravity;
        let (inv_m, inv_i) = (self.sizes.inv_m1, self.sizes.inv_i1);

        // primary mass: half kick and drift (or prescribed motion)
        let zb_old = self.boxs.z;
        let vb_eval = match self.params.drive {
            Drive::Coupled { .. } => {
                let ab = self.f_box / self.params.sdof.m;
                let vh = self.boxs.v + h * ab;
                self.boxs.z += dt * vh;
                self.boxs.v = vh;
                vh + h * ab
            }
            _ => {
                self.place_box(self.t + dt);
                self.boxs.v
            }
        };
        let vb_mid = (self.boxs.z - zb_old) / dt;

        // particles: the second half kick of the last step and the first of
        // this one merged into one kick of the half-step velocity. The contact
        // forces kick only the particles they touched (all of them in a dense
        // bed); gravity, the drift and the speed bound go in one pass.
        let p = &mut self.particles;
        let f = &mut self.scratch.now;
        let n = p.len();
        let (dt_m, dt_i) = (kdt * inv_m, kdt * inv_i);
        let sz = &self.sizes;
        // each sphere's 1/m and 1/I where the bed has several sizes
        let ks = |i: usize| if sz.mono { (dt_m, dt_i) } else { (kdt * sz.inv_m[i], kdt * sz.inv_i[i]) };
        if f.dedup_touched() {
            // an untouched particle's force is exactly zero: v + 0 = v, so
            // both branches give the same bits
            for &i in f.touched() {
                kick_one(p, f, i as usize, ks(i as usize));
            }
        } else if !sz.mono {
            for i in 0..n {
                kick_one(p, f, i, ks(i));
            }
        } else {
            for (v, a, k) in [
                (&mut p.hvx, &f.fx, dt_m),
                (&mut p.hvy, &f.fy, dt_m),
                (&mut p.hvz, &f.fz, dt_m),
                (&mut p.hwx, &f.tx, dt_i),
                (&mut p.hwy, &f.ty, dt_i),
                (&mut p.hwz, &f.tz, dt_i),
            ] {
                for (v, a) in v.iter_mut().zip(a.iter()) {
                    *v += k * a;
                }
            }
        }
        // largest speed relative to the box, four lanes to break the chain
        let dtg = kdt * g;
        let mut m4 = [0.0f64; 4];
        let mut s4 = [0.0f64; 4]; // NaN or inf anywhere poisons the sums
        {
            let (x, y, z) = (&mut p.x[..n], &mut p.y[..n], &mut p.z[..n]);
            let (vx, vy, vz) = (&p.hvx[..n], &p.hvy[..n], &mut p.hvz[..n]);
            // lane l = i mod 4; whole chunks of four, each lane in a fixed
            // register, so that the compiler packs two lanes per instruction
            let whole = n - n % 4;
            let chunks = x[..whole]
                .chunks_exact_mut(4)
                .zip(y[..whole].chunks_exact_mut(4))
                .zip(z[..whole].chunks_exact_mut(4))
                .zip(vx[..whole].chunks_exact(4))
                .zip(vy[..whole].chunks_exact(4))
                .zip(vz[..whole].chunks_exact_mut(4));
            for (((((xc, yc), zc), vxc), vyc), vzc) in chunks {
                for l in 0..4 {
                    let q = drift_one(&mut xc[l], &mut yc[l], &mut zc[l], vxc[l], vyc[l], &mut vzc[l], [dt, dtg, vb_mid]);
                    m4[l] = if q > m4[l] { q } else { m4[l] };
                    s4[l] += q;
                }
            }
            for i in whole..n {
                let l = i % 4;
                let q = drift_one(&mut x[i], &mut y[i], &mut z[i], vx[i], vy[i], &mut vz[i], [dt, dtg, vb_mid]);
                m4[l] = if q > m4[l] { q } else { m4[l] };
                s4[l] += q;
            }
        }
        let vmax2 = m4[0].max(m4[1]).max(m4[2]).max(m4[3]);
        let vsum = s4[0] + s4[1] + s4[2] + s4[3];
        if !p.q.is_empty() {
            for i in 0..n {
                let w = Vector3::new(p.hwx[i], p.hwy[i], p.hwz[i]);
                let mut q = UnitQuaternion::from_scaled_axis(w * dt) * p.q[i];
                q.renormalize_fast();
                p.q[i] = q;
            }
        }
        self.steps += m;
        self.t = self.t0 + self.steps as f64 * self.params.dt;
        if !(vsum.is_finite() && self.boxs.z.is_finite()) {
            return Err(DemError::NonFinite { t: self.t, what: "a velocity".into() });
        }
        self.vmax_rel = vmax2.sqrt();
        self.lists.drift += self.vmax_rel * dt;
        if self.lists.drift > self.lists.half_skin {
            self.rebuild()?;
        }

        self.dt_last = dt;
        self.compute_forces(vb_eval, h)?;
        if m > 1 {
            self.acc.long_steps += 1;
            self.acc.long_ticks += m;
            self.acc.long_step_contacts += (self.contacts > 0) as u64;
        }

        // the primary mass's second half kick; the particles' is merged into
        // the next step's kick
        match self.params.drive {
            Drive::Coupled { .. } => {
                self.boxs.v += h * self.f_box / self.params.sdof.m;
                let du = self.du_now;
                let c = self.params.sdof.c;
                let f_dash = -c * (vb_eval - du);
                self.acc.e_dashpot -= f_dash * (self.boxs.v - du) * dt;
                self.acc.w_drive += f_dash * du * dt;
            }
            Drive::Shaker { .. } => {
                self.acc.w_drive -= self.f_part * self.boxs.v * dt;
            }
            Drive::Fixed => {}
        }
        self.acc.impulse_part += self.f_part * dt;
        Ok(())
    }

    /// Runs `n_steps` time steps δt, calling `on_sample` every `every` of
    /// them (and at the start when `self.steps == 0`). With `time.adaptive`
    /// long steps never cross a sample.
    pub fn run(&mut self, n_steps: u64, every: u64, mut on_sample: impl FnMut(&Simulation)) -> Result<(), DemError> {
        let every = every.max(1);
        if self.steps == 0 {
            on_sample(self);
        }
        let end = self.steps + n_steps;
        while self.steps < end {
            if self.advance_until(every, end)? {
                on_sample(self);
            }
        }
        Ok(())
    }

    /// One step, as long as [`Self::long_factor`] allows but never past the
    /// next multiple of `every` δt or past `end` (both in `steps`); true when
    /// it lands on a sample (`steps` a multiple of `every`).
    #[inline]
    pub fn advance_until(&mut self, every: u64, end: u64) -> Result<bool, DemError> {
        let m = self.long_factor((every - self.steps % every).min(end - self.steps));
        self.advance(m)?;
        Ok(self.steps % every == 0)
    }

}

/// Kicks sphere `i`'s half-step velocity and spin by its contact force and
/// torque, `k` = (kdt/m, kdt/I).
#[inline(always)]
fn kick_one(p: &mut Particles, f: &Forces, i: usize, k: (f64, f64)) {
    let (km, ki) = k;
    p.hvx[i] += km * f.fx[i];
    p.hvy[i] += km * f.fy[i];
    p.hvz[i] += km * f.fz[i];
    p.hwx[i] += ki * f.tx[i];
    p.hwy[i] += ki * f.ty[i];
    p.hwz[i] += ki * f.tz[i];
}

/// One sphere's gravity kick and drift, `k` = [δt, δt g, ż_box]: vz ← vz − δt g,
/// x ← x + δt v; returns its squared speed relative to the box, m²/s².
#[inline(always)]
fn drift_one(x: &mut f64, y: &mut f64, z: &mut f64, vx: f64, vy: f64, vz: &mut f64, k: [f64; 3]) -> f64 {
    let [dt, dtg, vb] = k;
    let wz = *vz - dtg;
    *vz = wz;
    *x += dt * vx;
    *y += dt * vy;
    *z += dt * wz;
    let rz = wz - vb;
    vx * vx + vy * vy + rz * rz
}
