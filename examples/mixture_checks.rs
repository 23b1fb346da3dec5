//! Prints the mixture validation cases' table at the test suite's resolution
//! (`cargo run --release --example mixture_checks`); `pdlab validate` runs
//! them at full resolution with the rest.
use pdlab::validation::{mixtures, table, Resolution};

fn main() {
    let mut all = Vec::new();
    for case in [mixtures::unequal_collisions, mixtures::oblique, mixtures::energy, mixtures::static_bed] {
        all.extend(case(Resolution::Quick).expect("case runs"));
    }
    println!("{}", table(&all));
}
