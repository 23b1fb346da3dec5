//! The physics validation cases of `pdlab validate`, at the test suite's
//! resolution. Each case compares the engine with an analytic or independent
//! result; the tolerances are stated in `src/validation`.

use pdlab::validation::{collisions, system, Check, Resolution};

mod common;
use common::assert_all;


#[test]
fn empty_box_matches_eq5() {
    assert_all("empty box", system::empty_box(Resolution::Quick).unwrap());
}

#[test]
fn elastic_collisions_match_hertz() {
    assert_all("elastic", collisions::elastic(Resolution::Quick).unwrap());
}

#[test]
fn viscoelastic_restitution_matches_theory() {
    let checks = collisions::viscoelastic(Resolution::Quick).unwrap();
    assert_all("viscoelastic", checks.clone());
    // the clamped and the unclamped law are told apart: at 5 m/s head-on
    // (D = 0.154) their restitutions differ by 1.9e-3, and each law's run
    // matches its own reference 50× closer than that
    let find = |unclamped: bool| {
        checks
            .iter()
            .find(|c| c.name.contains("sphere-sphere v=5 ") && c.name.contains("unclamped") == unclamped)
            .expect("the 5 m/s head-on case")
            .clone()
    };
    let (cl, un) = (find(false), find(true));
    assert!((cl.reference - un.reference).abs() > 1.5e-3, "{} vs {}", cl.reference, un.reference);
    for c in [&cl, &un] {
        assert!((c.measured - c.reference).abs() < 4e-5, "{}: {} vs {}", c.name, c.measured, c.reference);
    }
    assert!((un.measured - cl.reference).abs() > 1e-3, "the unclamped run is not the clamped law");
}

#[test]
fn energy_is_conserved_and_balanced() {
    assert_all("energy", system::energy(Resolution::Quick).unwrap());
}

#[test]
fn static_bed_weighs_its_weight() {
    assert_all("static bed", system::static_bed(Resolution::Quick).unwrap());
}

#[test]
fn sliding_sphere_ends_rolling_at_five_sevenths() {
    assert_all("rolling", collisions::rolling(Resolution::Quick).unwrap());
}

/// The checks can fail: a wrong reference is caught.
#[test]
fn a_wrong_reference_fails() {
    let c = Check::rel("x", 1.0, 1.01, 1e-3);
    assert!(!c.pass());
}
