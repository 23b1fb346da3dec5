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
use pdlab::bench::{tiled, time_builds};
use pdlab::dem::params::BoxGeom;
use pdlab::dem::{Drive, Params};

fn main() {
    let text = std::fs::read_to_string("target/steady-bed.txt").expect("run `cargo run --release --example steady_bench -- rest` first");
    let bed: Vec<[f64; 3]> = text.lines().map(|l| { let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect(); [v[0], v[1], v[2]] }).collect();
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    for k in [1usize, 2, 4] {
        let geom = BoxGeom { lx: base.geom.lx * k as f64, ly: base.geom.ly * k as f64, lz: base.geom.lz };
        let pos = tiled(&bed, &base.geom, k);
        let (t_tiles, nl) = time_builds(&pos, &geom, &base, 41, false);
        let c = 2.0 * base.radius;
        let cell = |q: &[f64; 3]| ((q[2] / c) as u64, (q[1] / c) as u64, (q[0] / c) as u64);
        let mut sorted = pos.clone();
        sorted.sort_by_key(cell);
        let (t_sorted, _) = time_builds(&sorted, &geom, &base, 41, false);
        let (t_shuffled, _) = time_builds(&pos, &geom, &base, 41, true);
        let n = pos.len() as f64;
        let per = |t: f64| t * 1e3 / n;
        println!("N = {:5}: {:6} candidates; ns per sphere of a build: {:5.1} in the tiles' order, {:5.1} in cell order, {:5.1} renumbered at random for each build", pos.len(), nl.pi.len(), per(t_tiles), per(t_sorted), per(t_shuffled));
    }
}
