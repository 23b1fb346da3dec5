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
//! Energy is accounted from the integrator's own numbers: the dissipated power
//! of each contact (F_nd α̇ − F_t·v_t at ṽ) times δt, the dashpot's and the
//! base's work from the forces the kicks apply. Output goes to
//! [`super::record`] through [`Simulation::run`].

use nalgebra::{UnitQuaternion, Vector3};

use super::checks;
use super::contact::{self, ContactConsts};
use super::error::DemError;
use super::neighbor::{NeighborLists, WALLS};
use super::params::{Drive, Params};
use super::state::{BoxState, Particles, Scratch};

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
}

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

/// Derived constants of a run.
#[derive(Debug, Clone, Copy)]
struct Consts {
    pair: ContactConsts,
    wall: ContactConsts,
    inv_m: f64,
    inv_i: f64,
    m: f64,
    i: f64,
}

/// One DEM run: parameters, state, lists, scratch and totals, kept apart.
pub struct Simulation {
    pub params: Params,
    pub particles: Particles,
    pub boxs: BoxState,
    /// Current time, s.
    pub t: f64,
    /// Steps taken.
    pub steps: u64,
    pub acc: Accumulators,
    /// F_part at the current step, N.
    pub f_part: f64,
    lists: NeighborLists,
    scratch: Scratch,
    k: Consts,
    /// Total force on the primary mass at the current step, N.
    f_box: f64,
    /// Spring force at the current step, N (for the base-work trapezoid).
    f_spring: f64,
    /// Base velocity u̇ at the current step, m/s.
    du_now: f64,
    /// Active contacts at the current step.
    contacts: usize,
    /// Indices of touching candidate pairs (scratch of the contact loop).
    active: Vec<u32>,
}

impl Simulation {
    /// A run starting from `pos` (box frame: floor at z = 0), particles at
    /// rest; the box starts at its static equilibrium under the bed's weight
    /// (coupled drive) or at z = 0. Checks parameters, positions and δt.
    pub fn new(params: Params, pos: &[[f64; 3]]) -> Result<Self, DemError> {
        Self::with_velocities(params, pos, None)
    }

    /// As [`Simulation::new`], with initial particle velocities, m/s.
    pub fn with_velocities(params: Params, pos: &[[f64; 3]], vel: Option<&[[f64; 3]]>) -> Result<Self, DemError> {
        params.validate()?;
        if pos.len() != params.n {
            return Err(DemError::invalid(
                "particles.n",
                params.n,
                &format!("must equal the number of initial positions ({})", pos.len()),
            ));
        }
        check_positions(&params, pos)?;
        let z0 = match params.drive {
            Drive::Coupled { .. } => -params.total_particle_mass() * params.gravity / params.sdof.k,
            _ => 0.0,
        };
        let mut particles = Particles::at_rest(pos, z0, params.orientations);
        let mut vmax: f64 = 0.0;
        if let Some(v) = vel {
            for (i, vi) in v.iter().enumerate().take(params.n) {
                particles.vx[i] = vi[0];
                particles.vy[i] = vi[1];
                particles.vz[i] = vi[2];
                vmax = vmax.max((vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]).sqrt());
            }
        }
        checks::check_time_step(&params, vmax)?;
        let m = params.particle_mass();
        let i = 0.4 * m * params.radius * params.radius;
        let mat = params.material;
        let mk = |kn| ContactConsts {
            kn,
            gamma_n: mat.gamma_n,
            gamma_s: mat.gamma_s,
            mu: mat.friction,
            clamp: params.law.clamp_normal,
        };
        let k = Consts { pair: mk(params.kn_pair()), wall: mk(params.kn_wall()), inv_m: 1.0 / m, inv_i: 1.0 / i, m, i };
        let n = params.n;
        let mut sim = Simulation {
            params,
            particles,
            boxs: BoxState { z: z0, v: 0.0 },
            t: 0.0,
            steps: 0,
            acc: Accumulators::default(),
            f_part: 0.0,
            lists: NeighborLists::default(),
            scratch: Scratch::new(n),
            k,
            f_box: 0.0,
            f_spring: 0.0,
            du_now: 0.0,
            contacts: 0,
            active: Vec::new(),
        };
        sim.place_box(0.0);
        // the first kick uses v as the prediction of itself
        sim.scratch.ex.copy_from_slice(&sim.particles.vx);
        sim.scratch.ey.copy_from_slice(&sim.particles.vy);
        sim.scratch.ez.copy_from_slice(&sim.particles.vz);
        sim.rebuild()?;
        let vb = sim.boxs.v;
        sim.compute_forces(vb)?;
        Ok(sim)
    }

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
    fn place_box(&mut self, t: f64) {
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

    fn rebuild(&mut self) -> Result<(), DemError> {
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

    /// Advances one step.
    #[inline]
    pub fn step(&mut self) -> Result<(), DemError> {
        let dt = self.params.dt;
        let h = 0.5 * dt;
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

        // particles: half kick, drift, predicted velocity for dissipation;
        // one streaming pass per axis so the loops vectorize
        let p = &mut self.particles;
        let s = &mut self.scratch;
        let n = p.len();
        let axes = [
            (&mut p.x, &mut p.vx, &s.fx, &mut s.ex, 0.0),
            (&mut p.y, &mut p.vy, &s.fy, &mut s.ey, 0.0),
            (&mut p.z, &mut p.vz, &s.fz, &mut s.ez, g),
        ];
        for (x, v, f, e, ga) in axes {
            for (((x, v), f), e) in x.iter_mut().zip(v.iter_mut()).zip(f.iter()).zip(e.iter_mut()) {
                let a = f * inv_m - ga;
                let vh = *v + h * a;
                *x += dt * vh;
                *v = vh;
                *e = vh + h * a;
            }
        }
        for (w, t, e) in [(&mut p.wx, &s.tx, &mut s.ewx), (&mut p.wy, &s.ty, &mut s.ewy), (&mut p.wz, &s.tz, &mut s.ewz)] {
            for ((w, t), e) in w.iter_mut().zip(t.iter()).zip(e.iter_mut()) {
                let b = t * inv_i;
                let wh = *w + h * b;
                *w = wh;
                *e = wh + h * b;
            }
        }
        // largest speed relative to the box, four lanes to break the chain
        let mut m4 = [0.0f64; 4];
        let mut s4 = [0.0f64; 4]; // NaN or inf anywhere poisons the sums
        let n4 = n - n % 4;
        for c in (0..n4).step_by(4) {
            for l in 0..4 {
                let rz = p.vz[c + l] - vb_mid;
                let q = p.vx[c + l] * p.vx[c + l] + p.vy[c + l] * p.vy[c + l] + rz * rz;
                m4[l] = if q > m4[l] { q } else { m4[l] };
                s4[l] += q;
            }
        }
        for i in n4..n {
            let rz = p.vz[i] - vb_mid;
            let q = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + rz * rz;
            m4[0] = if q > m4[0] { q } else { m4[0] };
            s4[0] += q;
        }
        let vmax2 = m4[0].max(m4[1]).max(m4[2]).max(m4[3]);
        let vsum = s4[0] + s4[1] + s4[2] + s4[3];
        if !p.q.is_empty() {
            for i in 0..n {
                let w = Vector3::new(p.wx[i], p.wy[i], p.wz[i]);
                let mut q = UnitQuaternion::from_scaled_axis(w * dt) * p.q[i];
                q.renormalize_fast();
                p.q[i] = q;
            }
        }
        self.t = (self.steps + 1) as f64 * dt;
        self.steps += 1;
        if !(vsum.is_finite() && self.boxs.z.is_finite()) {
            return Err(DemError::NonFinite { t: self.t, what: "a velocity".into() });
        }
        self.lists.drift += vmax2.sqrt() * dt;
        if self.lists.drift > self.lists.half_skin {
            self.rebuild()?;
        }

        self.compute_forces(vb_eval)?;

        // second half kick
        let p = &mut self.particles;
        let s = &self.scratch;
        for (v, f, ga) in [(&mut p.vx, &s.fx, 0.0), (&mut p.vy, &s.fy, 0.0), (&mut p.vz, &s.fz, g)] {
            for (v, f) in v.iter_mut().zip(f.iter()) {
                *v += h * (f * inv_m - ga);
            }
        }
        for (w, t) in [(&mut p.wx, &s.tx), (&mut p.wy, &s.ty), (&mut p.wz, &s.tz)] {
            for (w, t) in w.iter_mut().zip(t.iter()) {
                *w += h * t * inv_i;
            }
        }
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
    /// velocities; sets F_part and the force on the primary mass.
    fn compute_forces(&mut self, vb_eval: f64) -> Result<(), DemError> {
        let s = &mut self.scratch;
        for a in [&mut s.fx, &mut s.fy, &mut s.fz, &mut s.tx, &mut s.ty, &mut s.tz] {
            a.fill(0.0);
        }
        let p = &self.particles;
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
        let (li, lj) = (&self.lists.pi, &self.lists.pj);
        let recheck = &mut self.lists.precheck;
        let drift = self.lists.drift;
        let active = &mut self.active;
        active.clear();
        for k in 0..li.len() {
            if drift < recheck[k] {
                continue;
            }
            let i = li[k] as usize;
            let j = lj[k] as usize;
            let dx = p.x[i] - p.x[j];
            let dy = p.y[i] - p.y[j];
            let dz = p.z[i] - p.z[j];
            let r2 = dx * dx + dy * dy + dz * dz;
            if r2 < d2 {
                active.push(k as u32);
            } else {
                recheck[k] = drift + 0.5 * (r2.sqrt() - d);
            }
        }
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
            let ws = Vector3::new(s.ewx[i] + s.ewx[j], s.ewy[i] + s.ewy[j], s.ewz[i] + s.ewz[j]);
            let vc = Vector3::new(s.ex[i] - s.ex[j], s.ey[i] - s.ey[j], s.ez[i] - s.ez[j]) - r * ws.cross(&nv);
            let cf = contact::evaluate(&pc, alpha, nv, vc);
            let f = cf.fn_total() * nv + cf.ft;
            let tq = -r * nv.cross(&cf.ft);
            s.add(i, f, tq);
            s.add(j, -f, tq);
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
            for (e, &iu) in self.lists.walls[w].iter().enumerate() {
                if drift < wre[e] {
                    continue;
                }
                let i = iu as usize;
                let q = match wall.axis {
                    0 => p.x[i],
                    1 => p.y[i],
                    _ => p.z[i] - self.boxs.z,
                };
                let dist = if wall.upper { l - q } else { q };
                let alpha = r - dist;
                if alpha <= 0.0 {
                    wre[e] = drift - alpha;
                    continue;
                }
                let wv = Vector3::new(s.ewx[i], s.ewy[i], s.ewz[i]);
                let vc = Vector3::new(s.ex[i], s.ey[i], s.ez[i] - vb_eval) - r * wv.cross(&nv);
                let cf = contact::evaluate(&wc, alpha, nv, vc);
                let f = cf.fn_total() * nv + cf.ft;
                let tq = -r * nv.cross(&cf.ft);
                s.add(i, f, tq);
                fz_walls += f.z;
                diss += cf.dissipation;
                amax = amax.max(alpha);
                vimp = vimp.max(cf.alpha_dot);
                nc += 1;
            }
        }
        self.f_part = -fz_walls;
        self.contacts = nc;
        let dt = self.params.dt;
        self.acc.e_contacts += diss * dt;
        self.acc.contact_evals += nc as u64;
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

    /// Visits every positive overlap in the current lists and at the walls:
    /// `f(i, alpha, wall)`, α in m. Diagnostics only; the contact loop does
    /// its own, faster pass.
    fn for_each_overlap(&self, mut f: impl FnMut(usize, f64, bool)) {
        let p = &self.particles;
        let r = self.params.radius;
        for k in 0..self.lists.pi.len() {
            let (i, j) = (self.lists.pi[k] as usize, self.lists.pj[k] as usize);
            let a = 2.0 * r - ((p.x[i] - p.x[j]).powi(2) + (p.y[i] - p.y[j]).powi(2) + (p.z[i] - p.z[j]).powi(2)).sqrt();
            if a > 0.0 {
                f(i, a, false);
            }
        }
        let g = self.params.geom;
        for i in 0..p.len() {
            let zr = p.z[i] - self.boxs.z;
            for d in [p.x[i], g.lx - p.x[i], p.y[i], g.ly - p.y[i], zr, g.lz - zr] {
                if d < r {
                    f(i, r - d, true);
                }
            }
        }
    }

    fn worst_overlap_particle(&self) -> usize {
        let mut best = (0usize, f64::MIN);
        self.for_each_overlap(|i, a, _| {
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

    /// Energy of the current state (whole-step velocities).
    pub fn energy(&self) -> Energy {
        let mut e = Energy::default();
        (e.kinetic, e.rotational) = self.kinetic_energy();
        e.gravity = self.particles.z.iter().map(|z| self.k.m * self.params.gravity * z).sum();
        e.elastic = self.elastic_energy();
        if let Drive::Coupled { .. } = self.params.drive {
            let (u, _) = self.base(self.t);
            e.box_kinetic = 0.5 * self.params.sdof.m * self.boxs.v.powi(2);
            e.spring = 0.5 * self.params.sdof.k * (self.boxs.z - u).powi(2);
        }
        e
    }

    fn elastic_energy(&self) -> f64 {
        let (kp, kw) = (self.k.pair.kn, self.k.wall.kn);
        let mut e = 0.0;
        self.for_each_overlap(|_, a, wall| e += contact::elastic_energy(if wall { kw } else { kp }, a));
        e
    }

    /// Translational and rotational kinetic energy of the particles, J.
    pub fn kinetic_energy(&self) -> (f64, f64) {
        let p = &self.particles;
        let (m, i) = (self.k.m, self.k.i);
        let (mut t, mut r) = (0.0, 0.0);
        for k in 0..p.len() {
            t += 0.5 * m * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] + p.vz[k] * p.vz[k]);
            r += 0.5 * i * (p.wx[k] * p.wx[k] + p.wy[k] * p.wy[k] + p.wz[k] * p.wz[k]);
        }
        (t, r)
    }

    /// Runs `n_steps` steps, calling `on_sample` every `every` steps (and at
    /// the start when `self.steps == 0`).
    pub fn run(&mut self, n_steps: u64, every: u64, mut on_sample: impl FnMut(&Simulation)) -> Result<(), DemError> {
        let every = every.max(1);
        if self.steps == 0 {
            on_sample(self);
        }
        for _ in 0..n_steps {
            self.step()?;
            if self.steps % every == 0 {
                on_sample(self);
            }
        }
        Ok(())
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
    }
}

/// Rejects positions outside the box and overlapping spheres (O(N²) once).
/// Overlaps below 1e-2 R (those of a settled bed) are accepted.
pub fn check_positions(p: &Params, pos: &[[f64; 3]]) -> Result<(), DemError> {
    let r = p.radius;
    // 1% of R: the static overlaps of a settled bed of soft grains (about 0.1% of R
    // at the bottom of the paper's bed with E/1000) are contacts, not errors
    let tol = 1e-2 * r;
    let g = p.geom;
    let top = pos.iter().map(|q| q[2] + r).fold(f64::NEG_INFINITY, f64::max);
    if top > g.lz + tol && pos.iter().all(|q| q[2] < g.lz) {
        return Err(DemError::LidBelowBed { lz: g.lz, bed_top: top });
    }
    for (i, q) in pos.iter().enumerate() {
        let lo = r - tol;
        let ok = q.iter().all(|v| v.is_finite())
            && q[0] >= lo
            && q[0] <= g.lx - lo
            && q[1] >= lo
            && q[1] <= g.ly - lo
            && q[2] >= lo
            && q[2] <= g.lz - lo;
        if !ok {
            return Err(DemError::PositionOutsideBox { i, position: *q });
        }
    }
    let d2 = 4.0 * r * r;
    for i in 0..pos.len() {
        for j in i + 1..pos.len() {
            let dd = (pos[i][0] - pos[j][0]).powi(2) + (pos[i][1] - pos[j][1]).powi(2) + (pos[i][2] - pos[j][2]).powi(2);
            if dd < d2 && 2.0 * r - dd.sqrt() > tol {
                return Err(DemError::OverlappingPositions { i, j, overlap: 2.0 * r - dd.sqrt() });
            }
        }
    }
    Ok(())
}
