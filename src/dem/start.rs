//! How a [`Simulation`] starts: from a bed at rest (the primary mass at its
//! static equilibrium), from given velocities, or from another run's
//! [`EndState`] (a neighbouring frequency, [`super::handoff`]). Checks the
//! parameters, the positions and δt, evaluates the forces once and sets the
//! half-step velocities the integrator of [`super::engine`] steps from.

use super::checks;
use super::engine::{Accumulators, Simulation};
use super::error::DemError;
use super::handoff::EndState;
use super::neighbor::NeighborLists;
use super::params::{Drive, Params};
use super::species::Sizes;
use super::state::{BoxState, Particles, Scratch};

impl Simulation {
    /// A run starting from `pos` (box frame: floor at z = 0), particles at
    /// rest; the box starts at its static equilibrium under the bed's weight
    /// (coupled drive) or at z = 0. Checks parameters, positions and δt.
    /// `pos` is taken as a settled bed: overlaps up to 1% of R pass
    /// ([`check_positions`]), which at the paper's stiffness store about
    /// 0.01 J a pair, a kick of several m/s. Positions that are an
    /// arrangement rather than a bed should pass
    /// [`check_positions_within`] with [`given_overlap_tolerance`] first, as
    /// scene files do.
    pub fn new(params: Params, pos: &[[f64; 3]]) -> Result<Self, DemError> {
        Self::with_velocities(params, pos, None)
    }

    /// As [`Simulation::new`], with initial particle velocities, m/s.
    pub fn with_velocities(params: Params, pos: &[[f64; 3]], vel: Option<&[[f64; 3]]>) -> Result<Self, DemError> {
        Self::start(params, pos, vel, None, None)
    }

    /// A run that continues from `end`, the end state of another run (a
    /// neighbouring frequency): positions, velocities, spins, the primary
    /// mass and the time, which sets the drive's phase (see
    /// [`super::handoff::resume_time`]). Orientations restart at identity.
    pub fn resume(params: Params, end: &EndState, t: f64) -> Result<Self, DemError> {
        let e = &end.particles;
        let pos: Vec<[f64; 3]> = (0..e.x.len()).map(|i| [e.x[i], e.y[i], e.z[i]]).collect();
        let vel: Vec<[f64; 3]> = (0..e.x.len()).map(|i| [e.vx[i], e.vy[i], e.vz[i]]).collect();
        let spin: Vec<[f64; 3]> = (0..e.x.len()).map(|i| [e.wx[i], e.wy[i], e.wz[i]]).collect();
        Self::start(params, &pos, Some(&vel), Some(&spin), Some((end.box_z, end.box_v, t)))
    }

    /// The common start: positions (box frame), velocities and spins (else
    /// at rest), and the primary mass's (z, ż, t) (else at rest at t = 0).
    fn start(
        params: Params,
        pos: &[[f64; 3]],
        vel: Option<&[[f64; 3]]>,
        spin: Option<&[[f64; 3]]>,
        primary: Option<(f64, f64, f64)>,
    ) -> Result<Self, DemError> {
        params.validate()?;
        if pos.len() != params.n {
            return Err(DemError::invalid(
                "particles.n",
                params.n,
                &format!("must equal the number of initial positions ({})", pos.len()),
            ));
        }
        // a continued state is a running bed: its overlaps are contacts, and
        // rebuild() still checks that every sphere is inside the box
        if primary.is_none() {
            check_positions(&params, pos)?;
        }
        let (z0, v0, t0) = match (params.drive, primary) {
            (Drive::Coupled { .. }, Some(b)) => b,
            (_, Some((_, _, t))) => (0.0, 0.0, t),
            (Drive::Coupled { f, u }, None) => {
                let z_static = -params.total_particle_mass() * params.gravity / params.sdof.k;
                let (z, v) = match params.linear_start {
                    Some(phi) => {
                        let s = params.sdof;
                        linear_orbit(s.m + phi * params.total_particle_mass(), s.c, s.k, u, 2.0 * std::f64::consts::PI * f)
                    }
                    None => (0.0, 0.0),
                };
                (z_static + z, v, 0.0)
            }
            _ => (0.0, 0.0, 0.0),
        };
        if !(t0.is_finite() && t0 >= 0.0 && z0.is_finite() && v0.is_finite()) {
            return Err(DemError::invalid("start state", format!("t = {t0}, z = {z0}, ż = {v0}"), "a continued run needs a finite end state of its neighbour"));
        }
        let mut particles = Particles::at_rest(pos, z0, params.orientations);
        if primary.is_none() && vel.is_none() && params.linear_start.is_some() {
            // the bed moves with the box: no relative speed, so none for the δt check
            particles.hvz.iter_mut().for_each(|v| *v = v0);
        }
        let mut vmax: f64 = 0.0;
        if let Some(v) = vel {
            for (i, vi) in v.iter().enumerate().take(params.n) {
                particles.hvx[i] = vi[0];
                particles.hvy[i] = vi[1];
                particles.hvz[i] = vi[2];
                vmax = vmax.max((vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]).sqrt());
            }
        }
        if let Some(w) = spin {
            for (i, wi) in w.iter().enumerate().take(params.n) {
                particles.hwx[i] = wi[0];
                particles.hwy[i] = wi[1];
                particles.hwz[i] = wi[2];
            }
        }
        checks::check_time_step(&params, vmax)?;
        let n = params.n;
        let mut sim = Simulation::from_parts(params, particles, BoxState { z: z0, v: v0 }, NeighborLists::default(), Scratch::new(n))?;
        (sim.t, sim.t0, sim.vmax_rel) = (t0, t0, vmax);
        sim.place_box(t0);
        sim.vmax_rel = vmax + sim.boxs.v.abs();
        sim.rebuild()?;
        // the first evaluation uses v(0) as the prediction of itself; then the
        // stored half-step velocity v(−δt/2) = v(0) − ½δt a(0) makes the first
        // merged kick the first half kick
        let vb = sim.boxs.v;
        sim.compute_forces(vb, 0.0)?;
        let h = 0.5 * sim.params.dt;
        let hg = h * sim.params.gravity;
        let (p, f, sz) = (&mut sim.particles, &sim.scratch.now, &sim.sizes);
        for i in 0..n {
            // each sphere's own 1/m and 1/I (one size: all equal to k's)
            let (hm, hi) = (h * sz.inv_m[i], h * sz.inv_i[i]);
            p.hvx[i] -= hm * f.fx[i];
            p.hvy[i] -= hm * f.fy[i];
            p.hvz[i] -= hm * f.fz[i] - hg;
            p.hwx[i] -= hi * f.tx[i];
            p.hwy[i] -= hi * f.ty[i];
            p.hwz[i] -= hi * f.tz[i];
        }
        Ok(sim)
    }
}

impl Simulation {
    /// A simulation of `params` from its parts, at t = 0 with no totals
    /// and no forces yet: the common ground of a start here (which then
    /// sets the time, evaluates the forces and sets the half-step
    /// velocities) and of a checkpoint ([`super::checkpoint`], which sets
    /// the rest of its state). The parts must have `params.n` spheres.
    pub(super) fn from_parts(params: Params, particles: Particles, boxs: BoxState, lists: NeighborLists, scratch: Scratch) -> Result<Self, DemError> {
        params.validate()?;
        if particles.len() != params.n || scratch.now.fx.len() != params.n {
            return Err(DemError::invalid("particles.n", params.n, &format!("the checkpoint holds {} spheres; resume it with the scene it was taken from", particles.len())));
        }
        let sizes = Sizes::of(&params);
        let dt = params.dt;
        Ok(Simulation {
            params,
            particles,
            boxs,
            t: 0.0,
            t0: 0.0,
            steps: 0,
            acc: Accumulators::default(),
            f_part: 0.0,
            lists,
            scratch,
            sizes,
            f_box: 0.0,
            f_spring: 0.0,
            du_now: 0.0,
            contacts: 0,
            active: Vec::new(),
            dt_last: dt,
            vmax_rel: 0.0,
        })
    }
}

/// The state at t = 0, (z, ż) in m and m/s, of the steady response of the
/// linear base-excited system m z̈ + c ż + k z = c u̇ + k u to u = U cos ωt
/// (`u` = U m, `omega` rad/s): z = Re(H U e^(iωt)) with H of
/// [`checks::base_response`], so z(0) = U Re H and ż(0) = −ωU Im H.
pub fn linear_orbit(m: f64, c: f64, k: f64, u: f64, omega: f64) -> (f64, f64) {
    let (re, im) = checks::base_response(m, c, k, omega);
    (u * re, -omega * u * im)
}

/// Rejects positions outside the box and overlapping spheres (O(N²) once).
/// Overlaps below 1e-2 R (those of a settled bed) are accepted.
pub fn check_positions(p: &Params, pos: &[[f64; 3]]) -> Result<(), DemError> {
    // 1% of R: the static overlaps of a settled bed of soft grains (about 0.1% of R
    // at the bottom of the paper's bed with E/1000) are contacts, not errors
    check_positions_within(p, pos, 1e-2 * p.r_min())
}

/// The overlap, m, that user-given positions (`particles.positions`) may
/// have: that of one sphere–wall contact carrying the weight of the whole
/// bed, (N m g / k_n)^(2/3) (an upper bound of any static overlap; 1.4e-4 R
/// for the paper's 250 spheres), at most 1% of R. A larger overlap is stored
/// elastic energy the run would release as a spurious kick.
pub fn given_overlap_tolerance(p: &Params) -> f64 {
    let w = p.total_particle_mass() * p.gravity.abs();
    // the softest wall contact: the smallest or softest species' (one size: k_n at R)
    let kn = p.contact_kinds().iter().filter(|k| k.wall).map(|k| k.consts.kn).fold(f64::INFINITY, f64::min);
    (w / kn).powf(2.0 / 3.0).min(1e-2 * p.r_min())
}

/// As [`check_positions`] with overlaps (between spheres, and into a wall)
/// of at most `tol` m.
pub fn check_positions_within(p: &Params, pos: &[[f64; 3]], tol: f64) -> Result<(), DemError> {
    let radii = p.radii();
    let rad = |i: usize| radii.get(i).copied().unwrap_or(p.radius);
    let g = p.geom;
    let top = pos.iter().enumerate().map(|(i, q)| q[2] + rad(i)).fold(f64::NEG_INFINITY, f64::max);
    // a bed whose top is above the lid: name box.lz whenever the spheres are
    // otherwise inside the side walls and above the floor
    let inside_sides = pos.iter().enumerate().all(|(i, q)| {
        let r = rad(i);
        q[0] >= r - tol && q[0] <= g.lx - r + tol && q[1] >= r - tol && q[1] <= g.ly - r + tol && q[2] >= r - tol
    });
    if top > g.lz + tol && inside_sides {
        return Err(DemError::LidBelowBed { lz: g.lz, bed_top: top });
    }
    for (i, q) in pos.iter().enumerate() {
        let lo = rad(i) - tol;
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
    for i in 0..pos.len() {
        for j in i + 1..pos.len() {
            // (R_i + R_j)²: one size, (2R)² = 4R² to the bit
            let d = rad(i) + rad(j);
            let dd = (pos[i][0] - pos[j][0]).powi(2) + (pos[i][1] - pos[j][1]).powi(2) + (pos[i][2] - pos[j][2]).powi(2);
            if dd < d * d && d - dd.sqrt() > tol {
                return Err(DemError::OverlappingPositions { i, j, overlap: d - dd.sqrt() });
            }
        }
    }
    Ok(())
}
