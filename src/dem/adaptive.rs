//! Adaptive time steps (`time.adaptive`, issue 6): how long the next step of
//! [`super::engine`] may be. While no contact is active, the spheres fly
//! under gravity alone and the leapfrog moves them exactly (constant force);
//! the only risk of a long step is a contact that begins, and perhaps ends,
//! inside it. A step of T = m δt is taken only if no contact can begin in it:
//!
//! - a candidate pair at gap g = |r| − 2R whose relative velocity w (the
//!   same for the whole step: both feel gravity only) closes it at
//!   c = −w·r̂ > 0 keeps |r + w s| ≥ |r| − c s, so it stays apart while
//!   c T < g; a pair that does not close (c ≤ 0) stays apart;
//! - a sphere near a side wall closes on it at its own normal speed; near the
//!   floor or the lid, at its speed relative to the box plus the most that
//!   gravity and the box's acceleration change it over the step;
//! - a pair or a wall entry outside the Verlet lists cannot touch while the
//!   displacement bound `drift` stays below half the skin.
//!
//! Each closing bound uses only `margin` of its gap; the list bound is exact
//! and used whole. The step is a whole number of δt, at most `max_factor`
//! and never past the next sample, so time and the samples stay on the δt
//! grid. After a long step no contact can be active; the engine counts any
//! that is (`long_step_contacts`, zero in the tests).
//!
//! The gain is bounded by the fraction of contact-free steps
//! (`Summary::contact_free_fraction`): nothing in a dense bed, where contacts
//! never all open at once, and at most 1/(1 − fraction) in a gas, less the
//! approach to each collision, which shortens the steps.

use super::engine::Simulation;
use super::neighbor::WALLS;
use super::params::Drive;

impl Simulation {
    /// The number of δt the next step may span, in [1, `limit`] (1 without
    /// `time.adaptive`, with a contact active, or when a contact is near).
    #[inline]
    pub fn long_factor(&self, limit: u64) -> u64 {
        let Some(a) = self.params.adaptive else { return 1 };
        if self.contacts > 0 || limit <= 1 || a.max_factor <= 1 {
            return 1;
        }
        let cap = limit.min(a.max_factor as u64);
        let dt = self.params.dt;
        // how much any velocity relative to the box can change over the kick,
        // which spans half of the last step and half of the next
        let dv = (self.params.gravity + self.box_accel_bound()) * (self.dt_last + cap as f64 * dt);
        let l = &self.lists;
        let v_list = self.vmax_rel + dv;
        let mut t_ok = if v_list > 0.0 { (l.half_skin - l.drift) / v_list } else { f64::INFINITY };
        let p = &self.particles;
        let rad = &self.sizes.radius;
        let mut t_close = f64::INFINITY;
        for (&i, &j) in l.pi.iter().zip(&l.pj) {
            let (i, j) = (i as usize, j as usize);
            let (rx, ry, rz) = (p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]);
            let dist = (rx * rx + ry * ry + rz * rz).sqrt();
            let closing = -((p.hvx[i] - p.hvx[j]) * rx + (p.hvy[i] - p.hvy[j]) * ry + (p.hvz[i] - p.hvz[j]) * rz) / dist;
            if closing > 0.0 {
                // one size: r + r is 2r to the bit
                t_close = t_close.min((dist - (rad[i] + rad[j])) / closing);
            }
        }
        let g = self.params.geom;
        let dims = [g.lx, g.ly, g.lz];
        for (w, wall) in WALLS.iter().enumerate() {
            let l_axis = dims[wall.axis];
            for &iu in &l.walls[w] {
                let i = iu as usize;
                let r = rad[i];
                let (q, v) = match wall.axis {
                    0 => (p.x[i], p.hvx[i]),
                    1 => (p.y[i], p.hvy[i]),
                    _ => (p.z[i] - self.boxs.z, p.hvz[i] - self.boxs.v),
                };
                let (gap, toward) = if wall.upper { (l_axis - q - r, v) } else { (q - r, -v) };
                let closing = if wall.axis == 2 { toward + dv } else { toward };
                if closing > 0.0 {
                    t_close = t_close.min(gap / closing);
                }
            }
        }
        t_ok = t_ok.min(a.margin * t_close);
        let m = (t_ok / dt).floor();
        if m >= cap as f64 {
            cap
        } else if m >= 1.0 {
            m as u64
        } else {
            1
        }
    }

    /// A bound on the box's acceleration over the next long step, m/s²:
    /// for the coupled system twice its present value plus the drive's scale
    /// K U / M (a long step is far shorter than the system's period), the
    /// shaker's A ω², zero for a fixed box.
    fn box_accel_bound(&self) -> f64 {
        match self.params.drive {
            Drive::Coupled { u, .. } => {
                let sd = self.params.sdof;
                (2.0 * self.f_box.abs() + sd.k * u) / sd.m
            }
            Drive::Shaker { a, .. } => {
                let w = self.params.drive.omega();
                a * w * w
            }
            Drive::Fixed => 0.0,
        }
    }
}
