//! Why the neighbour-list build costs more per sphere at N = 4000 on machine
//! B (README, Speed, "Growth with N"): the paper's bed (stored by
//! `steady_bench`, `target/steady-bed.txt`) tiled 1 × 1, 2 × 2 and 4 × 4 as
//! `make bench` does, each built 41 times in the tiles' numbering (as
//! `make bench`), with the spheres renumbered in cell order (z, y, x slabs
//! of one sphere diameter), and renumbered at random before every build;
//! prints the median build time per sphere of each.
//!
//!     cargo run --release --example steady_bench -- rest   # once, stores the bed
//!     cargo run --release --example build_order
use pdlab::dem::neighbor::NeighborLists;
use pdlab::dem::params::BoxGeom;
use pdlab::dem::{Drive, Params};
use std::time::Instant;

/// Median of 41 builds; with `shuffle`, each build numbers the spheres by
/// another random permutation (the same pairs and distance tests, in
/// another order), as a real run's moving spheres present the build with
/// another sequence each time.
fn median_build_us(pos: &[[f64; 3]], geom: &BoxGeom, p: &Params, shuffle: bool) -> (f64, usize) {
    use rand::seq::SliceRandom;
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut nl = NeighborLists::default();
    let mut t = Vec::new();
    let mut order: Vec<usize> = (0..pos.len()).collect();
    for _ in 0..41 {
        if shuffle {
            order.shuffle(&mut rng);
        }
        let (x, y, z): (Vec<f64>, Vec<f64>, Vec<f64>) = (order.iter().map(|&i| pos[i][0]).collect(), order.iter().map(|&i| pos[i][1]).collect(), order.iter().map(|&i| pos[i][2]).collect());
        let t0 = Instant::now();
        nl.build(&x, &y, &z, 0.0, p.radius, p.skin * p.radius, geom);
        t.push(t0.elapsed().as_secs_f64() * 1e6);
    }
    t.sort_by(f64::total_cmp);
    (t[20], nl.pi.len())
}

fn main() {
    let text = std::fs::read_to_string("target/steady-bed.txt").expect("run `cargo run --release --example steady_bench -- rest` first");
    let bed: Vec<[f64; 3]> = text.lines().map(|l| { let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect(); [v[0], v[1], v[2]] }).collect();
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    for k in [1usize, 2, 4] {
        let geom = BoxGeom { lx: base.geom.lx * k as f64, ly: base.geom.ly * k as f64, lz: base.geom.lz };
        let mut pos = Vec::new();
        for a in 0..k {
            for b in 0..k {
                pos.extend(bed.iter().map(|q| [q[0] + a as f64 * base.geom.lx, q[1] + b as f64 * base.geom.ly, q[2]]));
            }
        }
        let (t_tiles, m) = median_build_us(&pos, &geom, &base, false);
        let c = 2.0 * base.radius;
        let cell = |q: &[f64; 3]| ((q[2] / c) as u64, (q[1] / c) as u64, (q[0] / c) as u64);
        let mut sorted = pos.clone();
        sorted.sort_by_key(cell);
        let (t_sorted, _) = median_build_us(&sorted, &geom, &base, false);
        let (t_shuffled, _) = median_build_us(&pos, &geom, &base, true);
        let n = pos.len() as f64;
        let per = |t: f64| t * 1e3 / n;
        println!("N = {:5}: {m:6} candidates; ns per sphere of a build: {:5.1} in the tiles' order, {:5.1} in cell order, {:5.1} renumbered at random for each build", pos.len(), per(t_tiles), per(t_sorted), per(t_shuffled));
    }
}
