//! The harness behind the README's same-session speed ratios: one 15 Hz
//! period of the paper's scene, resumed from a state stored after 1 s of
//! simulated time (the steady state), timed `reps` times; prints the median
//! and a hash of the end state (equal hashes: bit-identical engines).
//!
//!     cargo run --release --example steady_bench -- coupled 3   # also: gas, shaker, rest
//!
//! The first call of a case simulates the 1 s and stores the state in
//! `target/steady-<case>.txt` (full-precision text); later calls, of any
//! build, start from it. `rest` times the deposited bed at rest
//! (`target/steady-bed.txt`). One core; run nothing else beside it.
use pdlab::dem::deposit::{deposit, DepositionParams};
use pdlab::dem::{Drive, Params, Simulation};
use pdlab::dem::handoff::{end_state, EndState};
use pdlab::dem::record::Snapshot;
use std::time::Instant;
fn main() {
    let which = std::env::args().nth(1).unwrap_or("coupled".into());
    if which == "rest" {
        let bed = stored_bed();
        for _ in 0..3 {
            let r = pdlab::bench::time_case("rest", Params::paper(0.1225, 7.6, Drive::Fixed), &bed, 0.0, 3, 30_000).unwrap();
            println!("rest: {:.3} us/step median {:.3}", r.us_per_step, r.us_median);
        }
        return;
    }
    let (d, lz) = match which.as_str() { "coupled" => (Drive::Coupled { f: 15.0, u: 0.0045 }, 0.1225), "gas" => (Drive::Coupled { f: 15.0, u: 0.0045 }, 0.372), _ => (Drive::Shaker { f: 15.0, a: 0.02 }, 0.1225) };
    let params = Params::paper(lz, 7.6, d);
    let path = format!("target/steady-{which}.txt");
    let end: EndState = if let Ok(t) = std::fs::read_to_string(&path) {
        let v: Vec<Vec<f64>> = t.lines().map(|l| l.split(' ').map(|x| x.parse().unwrap()).collect()).collect();
        let h = &v[0];
        let col = |k: usize| v[1..].iter().map(|r| r[k]).collect::<Vec<f64>>();
        EndState { f: h[0], box_z: h[1], box_v: h[2], particles: Snapshot { t: h[3], x: col(0), y: col(1), z: col(2), vx: col(3), vy: col(4), vz: col(5), wx: col(6), wy: col(7), wz: col(8), q: None } }
    } else {
        let bed = stored_bed();
        let mut sim = Simulation::new(params.clone(), &bed).unwrap();
        sim.run((1.0 / params.dt) as u64, u64::MAX, |_| {}).unwrap();
        let e = end_state(&sim);
        let p = &e.particles;
        let mut s = format!("{:e} {:e} {:e} {:e}\n", e.f, e.box_z, e.box_v, p.t);
        for i in 0..p.x.len() { s += &format!("{:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}\n", p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]); }
        std::fs::write(&path, s).unwrap();
        e
    };
    let period = (1.0 / 15.0 / params.dt).round() as u64;
    let reps: usize = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(3);
    let mut times = vec![];
    let mut h = 0u64;
    for _ in 0..reps {
        let mut sim = Simulation::resume(params.clone(), &end, end.particles.t).unwrap();
        let c0 = sim.acc.contact_evals;
        let t0 = Instant::now();
        sim.run(period, u64::MAX, |_| {}).unwrap();
        let el = t0.elapsed().as_secs_f64();
        times.push(el / period as f64 * 1e6);
        let e = end_state(&sim);
        h = e.particles.x.iter().chain(&e.particles.vz).fold(0u64, |a, v| a.rotate_left(5) ^ v.to_bits());
        eprintln!("{:.3} us/step, {:.2} contacts/step", times.last().unwrap(), (sim.acc.contact_evals - c0) as f64 / period as f64);
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!("{which}: median {:.3} us/step min {:.3} hash {h:016x}", times[times.len() / 2], times[0]);
}

/// The paper's bed deposited as `make bench` does, stored once.
fn stored_bed() -> Vec<[f64; 3]> {
    let path = "target/steady-bed.txt";
    if let Ok(t) = std::fs::read_to_string(path) {
        return t.lines().map(|l| { let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect(); [v[0], v[1], v[2]] }).collect();
    }
    let base = Params::paper(0.1225, 7.6, Drive::Fixed);
    let bed = deposit(&base, &DepositionParams { dt: Some(4e-7), ..DepositionParams::default() }).unwrap();
    let s: Vec<String> = bed.positions.iter().map(|p| format!("{:e} {:e} {:e}", p[0], p[1], p[2])).collect();
    std::fs::write(path, s.join("\n")).unwrap();
    bed.positions
}
