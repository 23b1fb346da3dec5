//! Contact search: a cell list in the box frame builds Verlet lists of
//! candidate sphere pairs and of spheres near each of the six walls, with a
//! skin so the lists stay valid until some sphere has moved half the skin
//! relative to the box. Cost is linear in N for any box height (cells are only
//! as many as the box holds) and for beds that fly (the lists follow the
//! particles, not the floor). Consumed by the contact loop in
//! [`super::forces`].

use super::params::BoxGeom;

/// The six walls, in the order of [`WALLS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wall {
    /// Axis of the wall normal: 0 = x, 1 = y, 2 = z.
    pub axis: usize,
    /// true for the upper wall (x = Lx, y = Ly, ceiling), whose inward normal is −axis.
    pub upper: bool,
}

/// Walls: x = 0, x = Lx, y = 0, y = Ly, floor, ceiling.
pub const WALLS: [Wall; 6] = [
    Wall { axis: 0, upper: false },
    Wall { axis: 0, upper: true },
    Wall { axis: 1, upper: false },
    Wall { axis: 1, upper: true },
    Wall { axis: 2, upper: false },
    Wall { axis: 2, upper: true },
];

/// The radii a build reads: one for every sphere (the monodisperse path,
/// whose arithmetic is that of a single R), or each sphere's, m.
#[derive(Debug, Clone, Copy)]
pub enum Radii<'a> {
    One(f64),
    Each(&'a [f64]),
}

impl Radii<'_> {
    /// Radius of sphere `i`, m.
    #[inline(always)]
    pub fn of(&self, i: usize) -> f64 {
        match self {
            Radii::One(r) => *r,
            Radii::Each(r) => r[i],
        }
    }

    /// The largest radius, m.
    pub fn max(&self) -> f64 {
        match self {
            Radii::One(r) => *r,
            Radii::Each(r) => r.iter().copied().fold(0.0, f64::max),
        }
    }
}

/// Verlet lists and the reference positions they were built at.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct NeighborLists {
    /// Candidate pairs (i < j), as parallel arrays sorted by (i, j).
    pub pi: Vec<u32>,
    pub pj: Vec<u32>,
    /// Drift at which each pair must next be looked at, m. A pair found
    /// apart by a surface gap g at drift D cannot touch before every sphere
    /// may have moved g/2, so it is skipped until `drift >= D + g/2`; the
    /// skip uses the same guaranteed displacement bound as the lists.
    pub precheck: Vec<f64>,
    /// Spheres within reach of each wall, per wall of [`WALLS`], in index order.
    pub walls: [Vec<u32>; 6],
    /// Drift at which each wall entry must next be looked at, m (D + g).
    pub wrecheck: [Vec<f64>; 6],
    /// Upper bound of any sphere's displacement relative to the box since the
    /// last build, m.
    pub drift: f64,
    /// Half the skin, m: rebuild when `drift` exceeds it.
    pub half_skin: f64,
    /// Number of builds so far.
    pub builds: u64,
    /// The highest sphere centre above the floor at any build so far, m
    /// (z − z_box as the lid's list computes it; 0 before the first build).
    /// See [`lid_never_within_reach`].
    pub top_at_builds: f64,
    /// Sphere pairs whose distance the last build computed: about half of
    /// 27 × the spheres per cell × N (each pair once), so linear in N at a
    /// given density (all pairs would be N(N−1)/2).
    pub pair_tests: u64,
    // the build's scratch (rewritten by every build, read by nothing
    // else): not part of a checkpoint
    #[serde(skip)]
    cell_start: Vec<u32>,
    #[serde(skip)]
    cell_items: Vec<u32>,
    #[serde(skip)]
    cell_of: Vec<u32>,
    /// Scratch of the build: (i << 32 | j, surface gap) of the pairs found.
    #[serde(skip)]
    cand: Vec<(u64, f64)>,
}

impl NeighborLists {
    /// Rebuild from box-frame coordinates (x, y, z − z_box). `radii` R
    /// (one, or each sphere's), `skin` in m. A pair is listed when its
    /// surface gap is below the skin, a sphere for a wall when its centre is
    /// nearer than its radius plus the skin; the cells are as wide as the
    /// largest pair's reach.
    #[allow(clippy::too_many_arguments)] // explicit inputs: the build reads nothing else
    pub fn build(&mut self, x: &[f64], y: &[f64], z: &[f64], z_box: f64, radii: Radii, skin: f64, geom: &BoxGeom) {
        let n = x.len();
        let radius = radii.max();
        let cut = 2.0 * radius + skin;
        let dims = [geom.lx, geom.ly, geom.lz];
        let nc: [usize; 3] = dims.map(|l| ((l / cut).floor() as usize).clamp(1, 1 << 20));
        let cs: [f64; 3] = [dims[0] / nc[0] as f64, dims[1] / nc[1] as f64, dims[2] / nc[2] as f64];
        let ncell = nc[0] * nc[1] * nc[2];
        let cidx = |p: f64, a: usize| -> usize { ((p / cs[a]).floor().max(0.0) as usize).min(nc[a] - 1) };

        // counting sort of particles into cells
        self.cell_start.clear();
        self.cell_start.resize(ncell + 1, 0);
        self.cell_of.clear();
        for i in 0..n {
            let c = (cidx(z[i] - z_box, 2) * nc[1] + cidx(y[i], 1)) * nc[0] + cidx(x[i], 0);
            self.cell_of.push(c as u32);
            self.cell_start[c + 1] += 1;
        }
        for c in 0..ncell {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cell_items.clear();
        self.cell_items.resize(n, 0);
        let mut fill = self.cell_start.clone();
        for i in 0..n {
            let c = self.cell_of[i] as usize;
            self.cell_items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }

        // pairs, cell by cell over half the 27-cell stencil: the pairs within
        // the cell, and those with the 13 neighbours that come after it in
        // (z, y, x) order, so each pair is met once and no j ≤ i test is
        // needed. A row's cells are contiguous in cell_items, so the 13
        // neighbours are at most 5 ranges: the next cell of the row, the next
        // row's three cells, and three rows of three cells one layer up.
        let mut cand = std::mem::take(&mut self.cand);
        cand.clear();
        let cut2 = cut * cut;
        let d = 2.0 * radius;
        let mut tests = 0u64;
        let mut ranges: Vec<(u32, u32)> = Vec::with_capacity(5);
        let row_range = |cs: &[u32], kz: usize, ky: usize, x0: usize, x1: usize| -> (u32, u32) {
            let row = (kz * nc[1] + ky) * nc[0];
            (cs[row + x0], cs[row + x1])
        };
        for c in 0..ncell {
            let (a, b) = (self.cell_start[c], self.cell_start[c + 1]);
            if a == b {
                continue;
            }
            let (cx, cy, cz) = (c % nc[0], (c / nc[0]) % nc[1], c / (nc[0] * nc[1]));
            let (x0, x1) = (cx.saturating_sub(1), (cx + 2).min(nc[0]));
            ranges.clear();
            if cx + 1 < nc[0] {
                ranges.push(row_range(&self.cell_start, cz, cy, cx + 1, cx + 2));
            }
            if cy + 1 < nc[1] {
                ranges.push(row_range(&self.cell_start, cz, cy + 1, x0, x1));
            }
            if cz + 1 < nc[2] {
                for ky in cy.saturating_sub(1)..(cy + 2).min(nc[1]) {
                    ranges.push(row_range(&self.cell_start, cz + 1, ky, x0, x1));
                }
            }
            for s in a..b {
                let i = self.cell_items[s as usize] as usize;
                let (xi, yi, zi) = (x[i], y[i], z[i] - z_box);
                let own = (s + 1, b);
                for &(r0, r1) in std::iter::once(&own).chain(ranges.iter()) {
                    for t in r0..r1 {
                        let j = self.cell_items[t as usize] as usize;
                        tests += 1;
                        let (ddx, ddy, ddz) = (xi - x[j], yi - y[j], zi - (z[j] - z_box));
                        let r2 = ddx * ddx + ddy * ddy + ddz * ddz;
                        // one size: the single R's reach (r + r is 2r exactly)
                        let (cut2, d) = match radii {
                            Radii::One(_) => (cut2, d),
                            Radii::Each(r) => {
                                let d = r[i] + r[j];
                                ((d + skin) * (d + skin), d)
                            }
                        };
                        if r2 < cut2 {
                            let (lo, hi) = if i < j { (i, j) } else { (j, i) };
                            cand.push(((lo as u64) << 32 | hi as u64, r2.sqrt() - d));
                        }
                    }
                }
            }
        }
        // (i, j) order, so that the contact loop sums forces in an order that
        // does not depend on the skin, the cells or when the lists were
        // built: a counting sort on i, then an insertion sort of each i's few
        // partners by j (linear in the pairs; the keys are distinct)
        self.pair_tests = tests;
        let m = cand.len();
        let start = &mut self.cell_of; // reused: one slot per sphere + 1
        start.clear();
        start.resize(n + 1, 0);
        for &(key, _) in &cand {
            start[(key >> 32) as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        self.pi.clear();
        self.pi.resize(m, 0);
        self.pj.clear();
        self.pj.resize(m, 0);
        self.precheck.clear();
        self.precheck.resize(m, 0.0);
        let fill = &mut self.cell_items; // reused as the next free slot per sphere
        fill.clear();
        fill.extend_from_slice(&start[..n]);
        for &(key, g) in &cand {
            let i = (key >> 32) as usize;
            let (j, mut at) = (key as u32, fill[i] as usize);
            fill[i] += 1;
            // insertion among the partners of i placed so far
            let lo = start[i] as usize;
            while at > lo && self.pj[at - 1] > j {
                self.pj[at] = self.pj[at - 1];
                self.precheck[at] = self.precheck[at - 1];
                at -= 1;
            }
            self.pj[at] = j;
            self.precheck[at] = 0.5 * g;
        }
        for i in 0..n {
            self.pi[start[i] as usize..start[i + 1] as usize].fill(i as u32);
        }
        self.cand = cand;

        for (w, wall) in WALLS.iter().enumerate() {
            let (list, gaps) = (&mut self.walls[w], &mut self.wrecheck[w]);
            list.clear();
            gaps.clear();
            let l = dims[wall.axis];
            let coord = match wall.axis {
                0 => x,
                1 => y,
                _ => z,
            };
            let off = if wall.axis == 2 { z_box } else { 0.0 };
            let lid = wall.axis == 2 && wall.upper;
            for (i, &c) in coord.iter().enumerate() {
                let p = c - off;
                if lid {
                    self.top_at_builds = self.top_at_builds.max(p);
                }
                let d = if wall.upper { l - p } else { p };
                let ri = radii.of(i);
                if d < Self::wall_reach(ri, skin) {
                    list.push(i as u32);
                    gaps.push(d - ri);
                }
            }
        }
        self.drift = 0.0;
        self.half_skin = 0.5 * skin;
        self.builds += 1;
    }

    /// The reach of a wall's list: a sphere is listed for a wall when the
    /// distance of its centre is below it, m.
    pub fn wall_reach(radius: f64, skin: f64) -> f64 {
        radius + skin
    }

    /// Number of candidate sphere–wall entries.
    pub fn wall_candidates(&self) -> usize {
        self.walls.iter().map(|w| w.len()).sum()
    }
}

/// Whether a box of height `lz` (m) would have had an empty lid list at every
/// build of a run whose spheres' centres reached at most `top_at_builds`
/// above the floor at its builds, for lists of `radius` R and `skin` (m).
///
/// The lid is the only part of a run that depends on the box height: pairs
/// are listed and summed in (i, j) order whatever the cell grid, the other
/// walls do not move, and a sphere touches the lid only through its list.
/// So a lower box for which this holds runs, step for step and bit for bit,
/// the taller box's run: from the same start, each build finds the same
/// spheres with an empty lid list (the build's `lz − p < reach` is false for
/// every p ≤ top, floating-point subtraction being monotone), and so the same
/// forces follow. [`crate::experiment`] uses it to store a taller box's run
/// for the lower boxes its bed never came within reach of
/// (`tests/lid_free.rs` runs both and compares the bytes).
pub fn lid_never_within_reach(lz: f64, top_at_builds: f64, radius: f64, skin: f64) -> bool {
    !(lz - top_at_builds < NeighborLists::wall_reach(radius, skin))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cell-list pairs equal the brute-force pairs within the cutoff.
    #[test]
    fn cell_list_matches_brute_force() {
        let mut rng = crate::random::Stream::seeded(7);
        // boxes of one, two and many cells along each axis
        for &(lx, ly, lz) in &[(0.03675, 0.03675, 0.013), (0.03675, 0.03675, 0.05), (0.03675, 0.03675, 0.372), (0.0065, 0.0127, 0.05)] {
            let geom = BoxGeom { lx, ly, lz };
            let n = 300;
            let x: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, geom.lx)).collect();
            let y: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, geom.ly)).collect();
            let z: Vec<f64> = (0..n).map(|_| 0.2 + rng.uniform(0.0, lz)).collect();
            let mut nl = NeighborLists::default();
            nl.build(&x, &y, &z, 0.2, Radii::One(0.003), 0.0003, &geom);
            let cut2 = 0.0063f64.powi(2);
            let mut brute = Vec::new();
            for i in 0..n {
                for j in i + 1..n {
                    let d2 = (x[i] - x[j]).powi(2) + (y[i] - y[j]).powi(2) + (z[i] - z[j]).powi(2);
                    if d2 < cut2 {
                        brute.push((i as u32, j as u32));
                    }
                }
            }
            let got: Vec<(u32, u32)> = nl.pi.iter().zip(&nl.pj).map(|(&a, &b)| (a, b)).collect();
            assert_eq!(got, brute, "lz = {lz}");
            let floor: Vec<u32> = (0..n as u32).filter(|&i| z[i as usize] - 0.2 < 0.0033).collect();
            assert_eq!(nl.walls[4], floor);
        }
    }

    /// Spheres of two sizes: the pairs whose surface gap is below the skin
    /// and the spheres within their radius plus the skin of the floor, as
    /// brute force finds them, with each pair's gap.
    #[test]
    fn cell_list_of_two_sizes_matches_brute_force() {
        let mut rng = crate::random::Stream::seeded(9);
        let geom = BoxGeom { lx: 0.03675, ly: 0.03675, lz: 0.06 };
        let n = 400;
        let r: Vec<f64> = (0..n).map(|i| if i % 3 == 0 { 0.003 } else { 0.001 }).collect();
        let x: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, geom.lx)).collect();
        let y: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, geom.ly)).collect();
        let z: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, geom.lz)).collect();
        let skin = 0.0003;
        let mut nl = NeighborLists::default();
        nl.build(&x, &y, &z, 0.0, Radii::Each(&r), skin, &geom);
        let mut brute = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let d = ((x[i] - x[j]).powi(2) + (y[i] - y[j]).powi(2) + (z[i] - z[j]).powi(2)).sqrt();
                if d - (r[i] + r[j]) < skin {
                    brute.push((i as u32, j as u32, 0.5 * (d - (r[i] + r[j]))));
                }
            }
        }
        let got: Vec<(u32, u32)> = nl.pi.iter().zip(&nl.pj).map(|(&a, &b)| (a, b)).collect();
        let want: Vec<(u32, u32)> = brute.iter().map(|b| (b.0, b.1)).collect();
        assert_eq!(got, want);
        assert!(got.iter().any(|&(i, j)| r[i as usize] != r[j as usize]), "no mixed pair listed");
        for (k, b) in brute.iter().enumerate() {
            assert!((nl.precheck[k] - b.2).abs() < 1e-15, "pair {k}: {} vs {}", nl.precheck[k], b.2);
        }
        let floor: Vec<u32> = (0..n as u32).filter(|&i| z[i as usize] < r[i as usize] + skin).collect();
        assert_eq!(nl.walls[4], floor);
        // the largest spheres set the cells: as many pairs as a build with
        // every sphere at 3 mm would test, at most
        let mut big = NeighborLists::default();
        big.build(&x, &y, &z, 0.0, Radii::One(0.003), skin, &geom);
        assert_eq!(nl.pair_tests, big.pair_tests);
    }

    /// The build's work grows linearly with N: at the density of a settled
    /// bed, in boxes k × k times the paper's cross-section (N = 250 k²), the
    /// distance tests per sphere stay bounded (all pairs would grow 64-fold
    /// from k = 1 to 8), and so in a tall box with the spheres in flight.
    #[test]
    fn build_work_is_linear_in_n() {
        let mut rng = crate::random::Stream::seeded(11);
        let mut per_sphere = Vec::new();
        for k in [1usize, 2, 4, 8] {
            let geom = BoxGeom { lx: 0.03675 * k as f64, ly: 0.03675 * k as f64, lz: 0.0612 };
            let n = 250 * k * k;
            // the bed's density: 250 spheres in 0.03675² × 0.04 m
            let x: Vec<f64> = (0..n).map(|_| rng.uniform(0.003, geom.lx - 0.003)).collect();
            let y: Vec<f64> = (0..n).map(|_| rng.uniform(0.003, geom.ly - 0.003)).collect();
            let z: Vec<f64> = (0..n).map(|_| rng.uniform(0.003, 0.037)).collect();
            let mut nl = NeighborLists::default();
            nl.build(&x, &y, &z, 0.0, Radii::One(0.003), 0.0003, &geom);
            assert!(nl.pi.windows(2).zip(nl.pj.windows(2)).all(|(a, b)| (a[0], b[0]) < (a[1], b[1])), "sorted (i, j)");
            per_sphere.push(nl.pair_tests as f64 / n as f64);
        }
        // boundary cells hold fewer neighbours, so the small boxes test less per
        // sphere; the per-sphere work levels off instead of growing with N
        eprintln!("distance tests per sphere, k = 1, 2, 4, 8: {per_sphere:?}");
        let (first, last) = (per_sphere[0], per_sphere[3]);
        assert!(last / first < 1.6, "tests per sphere {per_sphere:?}");
        assert!((per_sphere[3] / per_sphere[2] - 1.0).abs() < 0.1, "tests per sphere {per_sphere:?}");
        // 300 spheres spread through the paper's tallest box
        let geom = BoxGeom { lx: 0.03675, ly: 0.03675, lz: 0.372 };
        let x: Vec<f64> = (0..300).map(|_| rng.uniform(0.0, geom.lx)).collect();
        let y: Vec<f64> = (0..300).map(|_| rng.uniform(0.0, geom.ly)).collect();
        let z: Vec<f64> = (0..300).map(|_| rng.uniform(0.0, geom.lz)).collect();
        let mut nl = NeighborLists::default();
        nl.build(&x, &y, &z, 0.0, Radii::One(0.003), 0.0003, &geom);
        assert!(nl.pair_tests < 300 * 299 / 2 / 20, "{} of {} pairs tested", nl.pair_tests, 300 * 299 / 2);
    }
}
