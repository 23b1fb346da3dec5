//! The integrator: velocity Verlet (paper §2) for the spheres and the primary
//! mass together (paper Eq. 3), with the contact law of [`super::contact`]
//! evaluated over the lists of [`super::neighbor`].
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

use super::contact::{self, ContactConsts};
use super::error::DemError;
use super::neighbor::{NeighborLists, WALLS};
use super::params::{Drive, Params};
use super::state::{BoxState, Forces, Particles, Scratch};

/// Running totals of one simulation (reported in the summary).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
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


/// Derived constants of a run.
#[derive(Debug, Clone, Copy)]
pub(super) struct Consts {
    pub(super) pair: ContactConsts,
    pub(super) wall: ContactConsts,
    pub(super) inv_m: f64,
    pub(super) inv_i: f64,
    pub(super) m: f64,
    pub(super) i: f64,
}

/// Runs `$body` for every entry k, in ascending order, of `$recheck` that is
/// due at this `drift` (`!(drift < recheck[k])`, so a NaN is due): the same
/// entries in the same order as a plain loop with a skip. Most entries of a
/// flying bed sleep, and testing them eight at a time ([`due_mask`]: four
/// packed compares and their sign masks) costs a fraction of a branch on
/// each; where most are due (`dense`: a bed at rest or jammed) the plain
/// loop, whose branch is then well predicted, is cheaper and is taken. A
/// macro, so that the body is written once and compiled into both loops; it
/// may rewrite `$recheck[k]` (its mask was taken before).
macro_rules! for_each_due {
    ($recheck:ident, $drift:expr, $dense:expr, |$k:ident| $body:block) => {{
        const W: usize = 8;
        let drift: f64 = $drift;
        let n = $recheck.len();
        let mut k0 = 0;
        if !$dense {
            while k0 + W <= n {
                let c: &[f64; W] = $recheck[k0..k0 + W].try_into().expect("a chunk of W");
                let mut mask = due_mask(c, drift);
                while mask != 0 {
                    let $k = k0 + mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    $body
                }
                k0 += W;
            }
        }
        for $k in k0..n {
            if drift < $recheck[$k] {
                continue;
            }
            $body
        }
    }};
}

/// Bit b set where `!(drift < c[b])` (due; NaN is due).
#[inline(always)]
fn due_mask(c: &[f64; 8], drift: f64) -> u32 {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    {
        use std::arch::x86_64::{_mm_cmpnlt_pd, _mm_loadu_pd, _mm_movemask_pd, _mm_set1_pd};
        // SAFETY: SSE2 is enabled (cfg above); the four unaligned loads read
        // c[0..2], c[2..4], c[4..6], c[6..8], all inside the array.
        unsafe {
            let d = _mm_set1_pd(drift);
            let p = c.as_ptr();
            let m = |o: usize| _mm_movemask_pd(_mm_cmpnlt_pd(d, _mm_loadu_pd(p.add(o)))) as u32;
            m(0) | m(2) << 2 | m(4) << 4 | m(6) << 6
        }
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    {
        let mut mask = 0u32;
        for (b, &w) in c.iter().enumerate() {
            mask |= u32::from(!(drift < w)) << b;
        }
        mask
    }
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
    pub(super) k: Consts,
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
        self.lists.build(&p.x, &p.y, &p.z, self.boxs.z, r, self.params.skin * r, &g);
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
        let Consts { inv_m, inv_i, .. } = self.k;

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
        if f.dedup_touched() {
            // an untouched particle's force is exactly zero: v + 0 = v, so
            // both branches give the same bits
            for &i in f.touched() {
                let i = i as usize;
                p.hvx[i] += dt_m * f.fx[i];
                p.hvy[i] += dt_m * f.fy[i];
                p.hvz[i] += dt_m * f.fz[i];
                p.hwx[i] += dt_i * f.tx[i];
                p.hwy[i] += dt_i * f.ty[i];
                p.hwz[i] += dt_i * f.tz[i];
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

    /// Evaluates every force at the current positions with predicted
    /// velocities ṽ = v(t − δt/2) + `hh` a(t − δt) (`hh` = δt/2; 0 at the
    /// start, where ṽ = v(0)); sets F_part and the force on the primary mass.
    pub(super) fn compute_forces(&mut self, vb_eval: f64, hh: f64) -> Result<(), DemError> {
        let s = &mut self.scratch;
        std::mem::swap(&mut s.now, &mut s.prev);
        s.now.clear(self.contacts);
        let (fp, out) = (&s.prev, &mut s.now);
        let p = &self.particles;
        let kick = [hh * self.k.inv_m, hh * self.k.inv_i, hh * self.params.gravity];
        let pred = |i: usize| predicted(p, fp, kick, i);
        let r = self.params.radius;
        let d = 2.0 * r;
        let d2 = d * d;
        let pc = self.k.pair;
        let mut diss = 0.0;
        let mut amax: f64 = 0.0;
        let mut vimp: f64 = 0.0;
        let mut nc = 0usize;
        // phase 1: which candidate pairs touch. A pair seen apart is skipped
        // until the displacement bound could have closed its gap.
        // the contacts of the last step against the candidates: a dense bed
        let dense = 4 * self.contacts > self.lists.pi.len() + self.lists.wall_candidates();
        let (li, lj) = (&self.lists.pi, &self.lists.pj);
        let recheck = &mut self.lists.precheck;
        let drift = self.lists.drift;
        let active = &mut self.active;
        active.clear();
        let (px, py, pz) = (&p.x[..], &p.y[..], &p.z[..]);
        for_each_due!(recheck, drift, dense, |k| {
            let i = li[k] as usize;
            let j = lj[k] as usize;
            let dx = px[i] - px[j];
            let dy = py[i] - py[j];
            let dz = pz[i] - pz[j];
            let r2 = dx * dx + dy * dy + dz * dz;
            if r2 < d2 {
                active.push(k as u32);
            } else {
                recheck[k] = drift + 0.5 * (r2.sqrt() - d);
            }
        });
        // phase 2: the contact law on touching pairs only
        for &ku in active.iter() {
            let k = ku as usize;
            let i = li[k] as usize;
            let j = lj[k] as usize;
            let dx = p.x[i] - p.x[j];
            let dy = p.y[i] - p.y[j];
            let dz = p.z[i] - p.z[j];
            let r2 = dx * dx + dy * dy + dz * dz;
            let dist = r2.sqrt();
            let inv = 1.0 / dist;
            let nv = Vector3::new(dx * inv, dy * inv, dz * inv);
            let alpha = d - dist;
            let ((vi, wi), (vj, wj)) = (pred(i), pred(j));
            let vc = (vi - vj) - r * (wi + wj).cross(&nv);
            let cf = contact::evaluate(&pc, alpha, nv, vc);
            let f = cf.fn_total() * nv + cf.ft;
            let tq = -r * nv.cross(&cf.ft);
            out.add(i, f, tq);
            out.add(j, -f, tq);
            diss += cf.dissipation;
            amax = amax.max(alpha);
            vimp = vimp.max(cf.alpha_dot);
        }
        nc += active.len();
        let g = self.params.geom;
        let dims = [g.lx, g.ly, g.lz];
        let wc = self.k.wall;
        let mut fz_walls = 0.0;
        for (w, wall) in WALLS.iter().enumerate() {
            let l = dims[wall.axis];
            let sign = if wall.upper { -1.0 } else { 1.0 };
            let mut nv = Vector3::zeros();
            nv[wall.axis] = sign;
            let wre = &mut self.lists.wrecheck[w];
            // distance to the wall: sign·coordinate + offset
            let (coord, off) = match wall.axis {
                0 => (&p.x, 0.0),
                1 => (&p.y, 0.0),
                _ => (&p.z, -self.boxs.z),
            };
            let (sd, od) = if wall.upper { (-1.0, l - off) } else { (1.0, off) };
            for (e, &iu) in self.lists.walls[w].iter().enumerate() {
                if drift < wre[e] {
                    continue;
                }
                let i = iu as usize;
                let dist = sd * coord[i] + od;
                let alpha = r - dist;
                if alpha <= 0.0 {
                    wre[e] = drift - alpha;
                    continue;
                }
                let (vi, wi) = pred(i);
                let vc = Vector3::new(vi.x, vi.y, vi.z - vb_eval) - r * wi.cross(&nv);
                let cf = contact::evaluate(&wc, alpha, nv, vc);
                let f = cf.fn_total() * nv + cf.ft;
                let tq = -r * nv.cross(&cf.ft);
                out.add(i, f, tq);
                fz_walls += f.z;
                diss += cf.dissipation;
                amax = amax.max(alpha);
                vimp = vimp.max(cf.alpha_dot);
                nc += 1;
            }
        }
        self.f_part = -fz_walls;
        self.contacts = nc;
        let dt = self.dt_last;
        self.acc.e_contacts += diss * dt;
        self.acc.contact_evals += nc as u64;
        self.acc.contact_free += (nc == 0) as u64;
        self.acc.max_impact_speed = self.acc.max_impact_speed.max(vimp);
        self.acc.max_overlap = self.acc.max_overlap.max(amax);
        if amax > self.params.guards.max_overlap * r {
            let particle = self.worst_overlap_particle();
            return Err(DemError::OverlapTooLarge {
                t: self.t,
                particle,
                overlap_rel: amax / r,
                limit: self.params.guards.max_overlap,
            });
        }
        if !self.f_part.is_finite() {
            return Err(DemError::NonFinite { t: self.t, what: "F_part".into() });
        }
        if let Drive::Coupled { .. } = self.params.drive {
            let (u, du) = self.base(self.t);
            let sd = self.params.sdof;
            let f_spring = -sd.k * (self.boxs.z - u);
            // base work through the spring: trapezoid of F_s u̇
            if self.steps > 0 {
                self.acc.w_drive += 0.5 * (self.f_spring * self.du_now + f_spring * du) * dt;
            }
            self.f_spring = f_spring;
            self.du_now = du;
            self.f_box = f_spring - sd.c * (vb_eval - du) + self.f_part;
        }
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

/// Predicted velocity and angular velocity of particle `i`:
/// v(t − δt/2) + `kick`·a(t − δt), with `kick` = [hh/m, hh/I, hh g].
#[inline(always)]
fn predicted(p: &Particles, f: &Forces, kick: [f64; 3], i: usize) -> (Vector3<f64>, Vector3<f64>) {
    let [hm, hi, hg] = kick;
    (
        Vector3::new(p.hvx[i] + hm * f.fx[i], p.hvy[i] + hm * f.fy[i], p.hvz[i] + (hm * f.fz[i] - hg)),
        Vector3::new(p.hwx[i] + hi * f.tx[i], p.hwy[i] + hi * f.ty[i], p.hwz[i] + hi * f.tz[i]),
    )
}
