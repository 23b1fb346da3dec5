//! The force evaluation of one step (`Simulation::compute_forces`): which
//! candidate pairs and wall entries of [`super::neighbor`]'s lists touch,
//! the contact law of [`super::contact`] on each touching one at the
//! predicted velocities, and what the step needs next: the forces and
//! torques on the spheres (into the scratch buffers the kicks of
//! [`super::engine`] read), F_part (the z-sum of the wall forces on the box,
//! paper Eq. 3), the force on the primary mass, and the energy dissipated.
//! The guards on overlap and finiteness run here, on the step's own numbers.
//! The loop is compiled twice, for a bed of one size (its constants in
//! registers) and for one of several species ([`super::species`]: each
//! sphere's radius, 1/m and 1/I, the constants by pair of species), through
//! the small `Sizing` trait below.

use nalgebra::Vector3;

use super::contact::{self, ContactConsts};
use super::engine::Simulation;
use super::error::DemError;
use super::neighbor::WALLS;
use super::params::Drive;
use super::species::Sizes;
use super::state::{Forces, Particles};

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

/// What the contact loop reads of the spheres' sizes: [`One`] (a single
/// R, m and I in registers: the paper's bed and every scene of one size)
/// or [`Mixed`] (each sphere's, and the contact constants by species,
/// [`super::species`]). The loop is compiled once for each, so a bed of one
/// size runs the arithmetic it always did, to the bit.
trait Sizing {
    /// (hh/m, hh/I) of sphere `i`, for its predicted velocity.
    fn kick(&self, i: usize) -> (f64, f64);
    /// The touching distance R_i + R_j, m, and its square.
    fn contact_distance(&self, i: usize, j: usize) -> (f64, f64);
    /// The constants of the pair's contact.
    fn pair(&self, i: usize, j: usize) -> &ContactConsts;
    /// The rotational part of the relative velocity at the contact point,
    /// (R_i ω_i + R_j ω_j) × n, m/s.
    fn spin_velocity(&self, i: usize, j: usize, wi: Vector3<f64>, wj: Vector3<f64>, nv: Vector3<f64>) -> Vector3<f64>;
    /// Torques on i and j of the tangential force `ft` on i, N m: −R_i n × F_t
    /// and −R_j n × F_t (the same sense on both: the force on j is −F_t at
    /// its contact point, on the other side of its centre).
    fn pair_torques(&self, i: usize, j: usize, nv: Vector3<f64>, ft: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>);
    /// Radius of sphere `i`, m, and its constants against a wall.
    fn wall(&self, i: usize) -> (f64, &ContactConsts);
}

/// One size.
struct One {
    r: f64,
    d: f64,
    d2: f64,
    hm: f64,
    hi: f64,
    pair: ContactConsts,
    wall: ContactConsts,
}

impl Sizing for One {
    #[inline(always)]
    fn kick(&self, _: usize) -> (f64, f64) {
        (self.hm, self.hi)
    }
    #[inline(always)]
    fn contact_distance(&self, _: usize, _: usize) -> (f64, f64) {
        (self.d, self.d2)
    }
    #[inline(always)]
    fn pair(&self, _: usize, _: usize) -> &ContactConsts {
        &self.pair
    }
    #[inline(always)]
    fn spin_velocity(&self, _: usize, _: usize, wi: Vector3<f64>, wj: Vector3<f64>, nv: Vector3<f64>) -> Vector3<f64> {
        self.r * (wi + wj).cross(&nv)
    }
    #[inline(always)]
    fn pair_torques(&self, _: usize, _: usize, nv: Vector3<f64>, ft: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let tq = -self.r * nv.cross(&ft);
        (tq, tq)
    }
    #[inline(always)]
    fn wall(&self, _: usize) -> (f64, &ContactConsts) {
        (self.r, &self.wall)
    }
}

/// Several sizes: each sphere's.
struct Mixed<'a> {
    s: &'a Sizes,
    hh: f64,
}

impl Sizing for Mixed<'_> {
    #[inline(always)]
    fn kick(&self, i: usize) -> (f64, f64) {
        (self.hh * self.s.inv_m[i], self.hh * self.s.inv_i[i])
    }
    #[inline(always)]
    fn contact_distance(&self, i: usize, j: usize) -> (f64, f64) {
        let d = self.s.radius[i] + self.s.radius[j];
        (d, d * d)
    }
    #[inline(always)]
    fn pair(&self, i: usize, j: usize) -> &ContactConsts {
        self.s.pair_consts(i, j)
    }
    #[inline(always)]
    fn spin_velocity(&self, i: usize, j: usize, wi: Vector3<f64>, wj: Vector3<f64>, nv: Vector3<f64>) -> Vector3<f64> {
        (self.s.radius[i] * wi + self.s.radius[j] * wj).cross(&nv)
    }
    #[inline(always)]
    fn pair_torques(&self, i: usize, j: usize, nv: Vector3<f64>, ft: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let c = nv.cross(&ft);
        (-self.s.radius[i] * c, -self.s.radius[j] * c)
    }
    #[inline(always)]
    fn wall(&self, i: usize) -> (f64, &ContactConsts) {
        (self.s.radius[i], self.s.wall_consts(i))
    }
}

/// What one evaluation of the contact loop found.
#[derive(Default)]
struct LoopTotals {
    /// Power dissipated in the contacts, W.
    diss: f64,
    /// Largest overlap, m.
    amax: f64,
    /// Largest approach speed, m/s.
    vimp: f64,
    /// Active contacts (pairs and walls).
    nc: usize,
    /// z-sum of the wall forces on the spheres, N.
    fz_walls: f64,
}

impl Simulation {
    /// Evaluates every force at the current positions with predicted
    /// velocities ṽ = v(t − δt/2) + `hh` a(t − δt) (`hh` = δt/2; 0 at the
    /// start, where ṽ = v(0)); sets F_part and the force on the primary mass.
    pub(super) fn compute_forces(&mut self, vb_eval: f64, hh: f64) -> Result<(), DemError> {
        let s = &mut self.scratch;
        std::mem::swap(&mut s.now, &mut s.prev);
        s.now.clear(self.contacts);
        let lt = if self.sizes.mono {
            let r = self.params.radius;
            let d = 2.0 * r;
            let s = &self.sizes;
            let one = One { r, d, d2: d * d, hm: hh * s.inv_m1, hi: hh * s.inv_i1, pair: s.pair[0], wall: s.wall[0] };
            self.contact_loop(&one, vb_eval, hh)
        } else {
            let sizes = std::mem::take(&mut self.sizes);
            let lt = self.contact_loop(&Mixed { s: &sizes, hh }, vb_eval, hh);
            self.sizes = sizes;
            lt
        };
        let LoopTotals { diss, amax, vimp, nc, fz_walls } = lt;
        self.f_part = -fz_walls;
        self.contacts = nc;
        let dt = self.dt_last;
        self.acc.e_contacts += diss * dt;
        self.acc.contact_evals += nc as u64;
        self.acc.contact_free += (nc == 0) as u64;
        self.acc.max_impact_speed = self.acc.max_impact_speed.max(vimp);
        self.acc.max_overlap = self.acc.max_overlap.max(amax);
        let r = self.sizes.r_min;
        if amax > self.params.guards.max_overlap * r {
            let particle = self.worst_overlap_particle();
            return Err(DemError::OverlapTooLarge {
                t: self.t,
                particle,
                overlap_rel: amax / r,
                limit: self.params.guards.max_overlap,
                radius: r,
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

    /// The contact loop over the lists: which candidate pairs and wall
    /// entries touch, and the contact law on those, summed into the
    /// scratch's current forces in (i, j) order.
    #[inline(always)]
    fn contact_loop<S: Sizing>(&mut self, sz: &S, vb_eval: f64, hh: f64) -> LoopTotals {
        let s = &mut self.scratch;
        let (fp, out) = (&s.prev, &mut s.now);
        let p = &self.particles;
        let hg = hh * self.params.gravity;
        let pred = |i: usize| {
            let (hm, hi) = sz.kick(i);
            predicted(p, fp, [hm, hi, hg], i)
        };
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
            let (d, d2) = sz.contact_distance(i, j);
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
            let alpha = sz.contact_distance(i, j).0 - dist;
            let ((vi, wi), (vj, wj)) = (pred(i), pred(j));
            let vc = (vi - vj) - sz.spin_velocity(i, j, wi, wj, nv);
            let cf = contact::evaluate(sz.pair(i, j), alpha, nv, vc);
            let f = cf.fn_total() * nv + cf.ft;
            let (ti, tj) = sz.pair_torques(i, j, nv, cf.ft);
            out.add(i, f, ti);
            out.add(j, -f, tj);
            diss += cf.dissipation;
            amax = amax.max(alpha);
            vimp = vimp.max(cf.alpha_dot);
        }
        nc += active.len();
        let g = self.params.geom;
        let dims = [g.lx, g.ly, g.lz];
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
                let (r, wc) = sz.wall(i);
                let alpha = r - dist;
                if alpha <= 0.0 {
                    wre[e] = drift - alpha;
                    continue;
                }
                let (vi, wi) = pred(i);
                let vc = Vector3::new(vi.x, vi.y, vi.z - vb_eval) - r * wi.cross(&nv);
                let cf = contact::evaluate(wc, alpha, nv, vc);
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
        LoopTotals { diss, amax, vimp, nc, fz_walls }
    }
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
