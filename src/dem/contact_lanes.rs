//! Two sphere–sphere contacts at once: the geometry of a touching pair and
//! the contact law of [`super::contact`], evaluated in the two lanes of one
//! SSE2 register (baseline on x86_64, so no runtime detection and no build
//! flags). The engine's phase 2 ([`super::engine`]) hands it the touching
//! pairs two by two and scatters the results itself, in the order of the
//! scalar loop.
//!
//! **Bit-identical to the scalar path.** Each lane performs the operations of
//! [`pair_scalar`] (which calls [`contact::evaluate`]) in the same order:
//! IEEE add, multiply, divide and square root are correctly rounded in either
//! form, no fused multiply–add is formed (the build targets plain x86_64),
//! and the two branches of the law (the clamp of Eq. 1 and the friction cap
//! of Eq. 2) are both computed and the taken one selected per lane. The tests
//! below compare every output bit against the scalar path on random and edge
//! inputs; on other architectures the scalar path serves both.
//!
//! Why: the law is one long dependent chain (two square roots, two divisions
//! and some 80 flops); two lanes share its latency.

use nalgebra::Vector3;

use super::contact::{self, ContactConsts};

/// What one touching pair needs, for lanes 0 and 1: the separation
/// x_i − x_j (m), the predicted relative velocity ṽ_i − ṽ_j (m/s) and the
/// sum of the predicted angular velocities ω̃_i + ω̃_j (rad/s).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairIn {
    pub d: [[f64; 2]; 3],
    pub v: [[f64; 2]; 3],
    pub w: [[f64; 2]; 3],
}

/// What the engine applies for one pair: the force on i (N; −f on j), the
/// torque on both (N m), the dissipated power (W), the overlap (m) and the
/// approach speed (m/s); lanes 0 and 1.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairOut {
    pub f: [[f64; 2]; 3],
    pub tq: [[f64; 2]; 3],
    pub diss: [f64; 2],
    pub alpha: [f64; 2],
    pub alpha_dot: [f64; 2],
}

/// One touching pair on the scalar path, lane `l` of `inp` into lane `l` of
/// `out`: `dsum` = R_i + R_j, `r` = the sphere radius, m.
#[inline(always)]
pub fn pair_scalar(c: &ContactConsts, dsum: f64, r: f64, inp: &PairIn, out: &mut PairOut, l: usize) {
    let (dx, dy, dz) = (inp.d[0][l], inp.d[1][l], inp.d[2][l]);
    let r2 = dx * dx + dy * dy + dz * dz;
    let dist = r2.sqrt();
    let inv = 1.0 / dist;
    let nv = Vector3::new(dx * inv, dy * inv, dz * inv);
    let alpha = dsum - dist;
    let v = Vector3::new(inp.v[0][l], inp.v[1][l], inp.v[2][l]);
    let w = Vector3::new(inp.w[0][l], inp.w[1][l], inp.w[2][l]);
    let vc = v - r * w.cross(&nv);
    let cf = contact::evaluate(c, alpha, nv, vc);
    let f = cf.fn_total() * nv + cf.ft;
    let tq = -r * nv.cross(&cf.ft);
    for a in 0..3 {
        out.f[a][l] = f[a];
        out.tq[a][l] = tq[a];
    }
    out.diss[l] = cf.dissipation;
    out.alpha[l] = alpha;
    out.alpha_dot[l] = cf.alpha_dot;
}

/// Both lanes: SSE2 on x86_64, the scalar path elsewhere.
#[inline(always)]
pub fn pair_lanes(c: &ContactConsts, dsum: f64, r: f64, inp: &PairIn) -> PairOut {
    #[cfg(target_arch = "x86_64")]
    {
        sse2::pair(c, dsum, r, inp)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let mut out = PairOut::default();
        pair_scalar(c, dsum, r, inp, &mut out, 0);
        pair_scalar(c, dsum, r, inp, &mut out, 1);
        out
    }
}

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use super::{ContactConsts, PairIn, PairOut};
    use core::arch::x86_64::*;
    use std::ops::{Add, Div, Mul, Neg, Sub};

    // SAFETY (every `unsafe` of this module): SSE2 is part of the x86_64
    // baseline, so its intrinsics are always available; only the store
    // touches memory, and it writes a local array of two f64.

    /// Two f64 lanes.
    #[derive(Clone, Copy)]
    struct F2(__m128d);

    impl F2 {
        #[inline(always)]
        fn load(a: [f64; 2]) -> F2 {
            F2(unsafe { _mm_set_pd(a[1], a[0]) })
        }
        #[inline(always)]
        fn splat(x: f64) -> F2 {
            F2(unsafe { _mm_set1_pd(x) })
        }
        #[inline(always)]
        fn store(self) -> [f64; 2] {
            let mut a = [0.0; 2];
            unsafe { _mm_storeu_pd(a.as_mut_ptr(), self.0) };
            a
        }
        #[inline(always)]
        fn sqrt(self) -> F2 {
            F2(unsafe { _mm_sqrt_pd(self.0) })
        }
        /// |x|: the sign bit cleared, as f64::abs.
        #[inline(always)]
        fn abs(self) -> F2 {
            F2(unsafe { _mm_andnot_pd(_mm_set1_pd(-0.0), self.0) })
        }
        /// Per lane: all ones where self < o (false for NaN, as `<`).
        #[inline(always)]
        fn lt(self, o: F2) -> __m128d {
            unsafe { _mm_cmplt_pd(self.0, o.0) }
        }
        /// Per lane: all ones where self ≤ o (false for NaN, as `<=`).
        #[inline(always)]
        fn le(self, o: F2) -> __m128d {
            unsafe { _mm_cmple_pd(self.0, o.0) }
        }
        /// Per lane: `mask` (all ones) ? a : b.
        #[inline(always)]
        fn select(mask: __m128d, a: F2, b: F2) -> F2 {
            F2(unsafe { _mm_or_pd(_mm_and_pd(mask, a.0), _mm_andnot_pd(mask, b.0)) })
        }
    }
    impl Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            F2(unsafe { _mm_add_pd(self.0, o.0) })
        }
    }
    impl Sub for F2 {
        type Output = F2;
        #[inline(always)]
        fn sub(self, o: F2) -> F2 {
            F2(unsafe { _mm_sub_pd(self.0, o.0) })
        }
    }
    impl Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            F2(unsafe { _mm_mul_pd(self.0, o.0) })
        }
    }
    impl Div for F2 {
        type Output = F2;
        #[inline(always)]
        fn div(self, o: F2) -> F2 {
            F2(unsafe { _mm_div_pd(self.0, o.0) })
        }
    }
    impl Neg for F2 {
        type Output = F2;
        /// The sign bit flipped, as scalar negation.
        #[inline(always)]
        fn neg(self) -> F2 {
            F2(unsafe { _mm_xor_pd(_mm_set1_pd(-0.0), self.0) })
        }
    }

    /// [`super::pair_scalar`] in two lanes, operation for operation (the
    /// comments give the scalar form each line mirrors).
    #[inline(always)]
    pub(super) fn pair(c: &ContactConsts, dsum: f64, r: f64, inp: &PairIn) -> PairOut {
        let [dx, dy, dz] = inp.d.map(F2::load);
        let [vx, vy, vz] = inp.v.map(F2::load);
        let [wx, wy, wz] = inp.w.map(F2::load);
        let rr = F2::splat(r);
        let zero = F2::splat(0.0);
        // geometry: dist = √(d·d), n = d/dist, α = R_i + R_j − dist
        let r2 = dx * dx + dy * dy + dz * dz;
        let dist = r2.sqrt();
        let inv = F2::splat(1.0) / dist;
        let (nx, ny, nz) = (dx * inv, dy * inv, dz * inv);
        let alpha = F2::splat(dsum) - dist;
        // vc = v − r (w × n)
        let vcx = vx - rr * (wy * nz - wz * ny);
        let vcy = vy - rr * (wz * nx - wx * nz);
        let vcz = vz - rr * (wx * ny - wy * nx);
        // contact::evaluate
        let sa = alpha.sqrt();
        let vn = vcx * nx + vcy * ny + vcz * nz;
        let ad = -vn;
        let fe = F2::splat(c.kn) * alpha * sa;
        let mut fd = F2::splat(c.gamma_n) * ad * sa;
        if c.clamp {
            let attractive = (fe + fd).lt(zero);
            fd = F2::select(attractive, -fe, fd);
        }
        let vtx = vcx - vn * nx;
        let vty = vcy - vn * ny;
        let vtz = vcz - vn * nz;
        let fsum = fe + fd;
        // contact::tangential
        let cs = F2::splat(c.gamma_s) * sa;
        let cap = F2::splat(c.mu) * fsum.abs();
        let viscous2 = cs * cs * (zero + (vtx * vtx + vty * vty + vtz * vtz));
        let viscous = viscous2.le(cap * cap);
        let k = F2::select(viscous, -cs, -(cap / viscous2.sqrt()) * cs);
        let (ftx, fty, ftz) = (k * vtx, k * vty, k * vtz);
        let diss = fd * ad - (ftx * vtx + fty * vty + ftz * vtz);
        // f = (F_ne + F_nd) n + F_t; torque −r (n × F_t)
        let nr = -rr;
        PairOut {
            f: [fsum * nx + ftx, fsum * ny + fty, fsum * nz + ftz].map(F2::store),
            tq: [nr * (ny * ftz - nz * fty), nr * (nz * ftx - nx * ftz), nr * (nx * fty - ny * ftx)].map(F2::store),
            diss: diss.store(),
            alpha: alpha.store(),
            alpha_dot: ad.store(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn bits(o: &PairOut) -> Vec<u64> {
        let mut v = vec![];
        for a in 0..3 {
            v.extend(o.f[a].map(f64::to_bits));
            v.extend(o.tq[a].map(f64::to_bits));
        }
        for x in [o.diss, o.alpha, o.alpha_dot] {
            v.extend(x.map(f64::to_bits));
        }
        v
    }

    /// Which branches the scalar law takes in lane `l`: (friction capped,
    /// normal force clamped).
    fn branches(c: &ContactConsts, r: f64, inp: &PairIn, l: usize) -> (bool, bool) {
        let d = Vector3::new(inp.d[0][l], inp.d[1][l], inp.d[2][l]);
        let n = d / d.norm();
        let vc = Vector3::new(inp.v[0][l], inp.v[1][l], inp.v[2][l]) - r * Vector3::new(inp.w[0][l], inp.w[1][l], inp.w[2][l]).cross(&n);
        let cf = contact::evaluate(c, 2.0 * r - d.norm(), n, vc);
        let cap = c.mu * cf.fn_total().abs();
        (cf.ft.norm() >= cap * (1.0 - 1e-12), c.clamp && cf.fn_total() == 0.0)
    }

    fn scalar(c: &ContactConsts, d: f64, r: f64, inp: &PairIn) -> PairOut {
        let mut out = PairOut::default();
        pair_scalar(c, d, r, inp, &mut out, 0);
        pair_scalar(c, d, r, inp, &mut out, 1);
        out
    }

    /// Every output bit of the two-lane path equals the scalar path's, over
    /// random touching pairs of the paper's grains (overlaps 1e-12 to 1e-2 R,
    /// speeds 1e-6 to 10 m/s, so both friction branches and the clamp are
    /// taken), with and without the clamp, and on exact edge inputs.
    #[test]
    fn lanes_match_the_scalar_law_bit_for_bit() {
        let r = 0.0015;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut taken = [0usize; 3]; // capped friction, clamped normal, lanes
        for clamp in [true, false] {
            let c = ContactConsts { kn: 9.5e9, gamma_n: 3.66e3, gamma_s: 1.098e4, mu: 0.3, clamp };
            for _ in 0..20_000 {
                let mut inp = PairIn::default();
                for l in 0..2 {
                    let dir = Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0_f64)).normalize();
                    let gap = 2.0 * r * (1.0 - 10f64.powf(rng.gen_range(-12.0..-2.0)));
                    let sp = 10f64.powf(rng.gen_range(-6.0..1.0));
                    for a in 0..3 {
                        inp.d[a][l] = gap * dir[a];
                        inp.v[a][l] = sp * rng.gen_range(-1.0..1.0);
                        inp.w[a][l] = sp / r * rng.gen_range(-1.0..1.0);
                    }
                }
                let (s, p) = (scalar(&c, 2.0 * r, r, &inp), pair_lanes(&c, 2.0 * r, r, &inp));
                assert_eq!(bits(&s), bits(&p), "input {inp:?}");
                for l in 0..2 {
                    let (capped, clamped) = branches(&c, r, &inp, l);
                    taken[0] += capped as usize;
                    taken[1] += clamped as usize;
                    taken[2] += 1;
                }
            }
        }
        // both branches of both sub-models are exercised, in many lanes
        assert!(taken[0] > 2000 && taken[2] - taken[0] > 2000, "capped friction in {} of {} lanes", taken[0], taken[2]);
        assert!(taken[1] > 500, "clamped normal force in {} of {} lanes", taken[1], taken[2]);
        // edge inputs: exactly along an axis, no tangential slip (v_t = 0,
        // the viscous branch with 0/0 in the unselected lane), and a zero
        // relative velocity
        let c = ContactConsts { kn: 9.5e9, gamma_n: 3.66e3, gamma_s: 1.098e4, mu: 0.3, clamp: true };
        let mut inp = PairIn::default();
        inp.d = [[0.0, 0.0], [0.0, 2.9e-3], [2.9e-3, 0.0]];
        inp.v = [[0.0, 0.0], [0.0, -0.3], [-0.1, 0.0]];
        assert_eq!(bits(&scalar(&c, 2.0 * r, r, &inp)), bits(&pair_lanes(&c, 2.0 * r, r, &inp)));
        let out = pair_lanes(&c, 2.0 * r, r, &inp);
        assert!(out.f[2][0] > 0.0 && out.f[0][0] == 0.0 && out.diss[0] > 0.0);
        assert_eq!(bits(&scalar(&c, 2.0 * r, r, &PairIn { d: inp.d, ..PairIn::default() })), bits(&pair_lanes(&c, 2.0 * r, r, &PairIn { d: inp.d, ..PairIn::default() })));
    }
}
