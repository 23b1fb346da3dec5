//! The key reference (`src/keydoc.rs`, `pdlab keys`, `docs/keys.md`)
//! against the code: each table holds exactly the keys its serde reader
//! accepts, each numeric default of the scene is the one the reader
//! applies, and docs/keys.md is the generated Markdown.

use std::collections::BTreeSet;

use pdlab::dem::scene::{parse_scene, RawScene};
use pdlab::experiment::config::RawExperiment;
use pdlab::keydoc::{self, leaves, Key};

fn paths(keys: &[Key]) -> Vec<String> {
    keys.iter().map(|k| k.path.to_string()).collect()
}

/// `a` and `b` hold the same paths, once each; the message lists what only
/// one of them has.
fn same_set(what: &str, documented: &[String], accepted: &[String]) {
    let d: BTreeSet<&String> = documented.iter().collect();
    assert_eq!(d.len(), documented.len(), "{what}: a key is documented twice: {documented:?}");
    let a: BTreeSet<&String> = accepted.iter().collect();
    let missing: Vec<_> = a.difference(&d).collect();
    let extra: Vec<_> = d.difference(&a).collect();
    assert!(missing.is_empty() && extra.is_empty(), "{what}: accepted but not documented: {missing:?}; documented but not accepted: {extra:?}");
}

#[test]
fn the_scene_table_holds_exactly_the_keys_the_scene_reader_accepts() {
    let accepted = leaves::<RawScene>();
    assert!(accepted.len() > 40 && accepted.contains(&"time.steady_stop.rule".to_string()), "{accepted:?}");
    same_set("scene", &paths(pdlab::dem::scene_keys::TABLE.keys), &accepted);
}

#[test]
fn the_experiment_table_holds_exactly_the_keys_the_experiment_reader_accepts() {
    // the three kinds of overlay take the same keys, documented once
    let overlays = ["fidelity.presets.<name>.", "regimes.<name>.", "compare.settings.<name>."];
    let mut accepted: Vec<String> = Vec::new();
    let mut by_kind = [0usize; 3];
    for leaf in leaves::<RawExperiment>() {
        let path = match overlays.iter().position(|o| leaf.starts_with(o)) {
            Some(k) => {
                by_kind[k] += 1;
                format!("<overlay>.{}", &leaf[overlays[k].len()..])
            }
            None => leaf,
        };
        if !accepted.contains(&path) {
            accepted.push(path);
        }
    }
    // every kind of overlay was reached, with the same keys
    assert!(by_kind.iter().all(|&n| n == by_kind[0] && n > 10), "{by_kind:?}");
    // an overlay is itself a documented key
    accepted.extend(overlays.iter().map(|o| o.trim_end_matches('.').to_string()));
    same_set("experiment", &paths(pdlab::experiment::config_keys::TABLE.keys), &accepted);
}

/// The leading number of a documented default ("2.03e11 (Table 1)"), if any.
fn leading_number(s: &str) -> Option<f64> {
    s.split([' ', '(']).next()?.parse().ok()
}

#[test]
fn the_scene_tables_numeric_defaults_are_the_readers() {
    let empty = parse_scene("{}").unwrap();
    let p = &empty.params;
    let dep = &empty.deposition;
    // the value the reader applies for each key whose default is a number
    // (time.adaptive's, once it is on)
    let adaptive = parse_scene("time: {adaptive: {}}").unwrap().params.adaptive.unwrap();
    let stop = pdlab::dem::scene::parse_scene("time: {steady_stop: {rule: transient}}").unwrap().run.steady_stop.unwrap();
    let applied = |path: &str| -> Option<f64> {
        Some(match path {
            "particles.n" => p.n as f64,
            "particles.radius" => p.radius,
            "particles.density" => p.density,
            "material.young" => p.material.young,
            "material.poisson" => p.material.poisson,
            "material.friction" => p.material.friction,
            "material.gamma_n" => p.material.gamma_n,
            "material.gamma_s" => p.material.gamma_s,
            "material.softening" => parse_scene("material: {softening: 1}").unwrap().params.material.young / p.material.young,
            "box.lx" => p.geom.lx,
            "box.ly" => p.geom.ly,
            "box.lz" => p.geom.lz,
            "sdof.m" => p.sdof.m,
            "sdof.k" => p.sdof.k,
            "sdof.c" => p.sdof.c,
            "drive.f" => match p.drive {
                pdlab::dem::params::Drive::Coupled { f, .. } => f,
                _ => return None,
            },
            "drive.u" => match p.drive {
                pdlab::dem::params::Drive::Coupled { u, .. } => u,
                _ => return None,
            },
            "drive.a" => match parse_scene("drive: {mode: shaker}").unwrap().params.drive {
                pdlab::dem::params::Drive::Shaker { a, .. } => a,
                _ => return None,
            },
            "gravity" => p.gravity,
            "time.dt" => p.dt,
            "time.duration" => empty.run.duration,
            "time.min_steps_per_contact" => p.guards.min_steps_per_contact,
            "time.steady_stop.tolerance" => stop.tolerance,
            "time.steady_stop.periods" => stop.periods as f64,
            "time.steady_stop.min_time" => stop.min_time,
            "time.steady_stop.cycle" => match stop.rule {
                pdlab::dem::record::StopRule::Transient { cycle, .. } => cycle as f64,
                _ => return None,
            },
            "time.adaptive.max_factor" => adaptive.max_factor as f64,
            "time.adaptive.margin" => adaptive.margin,
            "deposition.seed" => dep.seed as f64,
            "deposition.fill_fraction" => dep.fill_fraction,
            "deposition.v_rest" => dep.v_rest,
            "deposition.check_interval" => dep.check_interval,
            "deposition.hold" => dep.hold as f64,
            "deposition.max_time" => dep.max_time,
            "output.sample_rate" => empty.run.sample_rate,
            "checks.max_overlap" => p.guards.max_overlap,
            "neighbor.skin" => p.skin,
            _ => return None,
        })
    };
    let mut checked = 0;
    for k in pdlab::dem::scene_keys::TABLE.keys {
        let Some(doc) = leading_number(k.default) else { continue };
        let got = applied(k.path).unwrap_or_else(|| panic!("{}: documented default {doc} has no check here; add its field", k.path));
        assert!((got - doc).abs() <= 1e-12 * doc.abs(), "{}: documented default {doc}, the reader applies {got}", k.path);
        checked += 1;
    }
    assert!(checked >= 35, "{checked} defaults checked");
    // the booleans and choices
    assert!(p.law.clamp_normal && !p.orientations && !empty.run.snapshot);
    assert_eq!(p.law.stiffness, pdlab::dem::params::StiffnessModel::Hertz);
}

#[test]
fn docs_keys_md_is_the_generated_reference() {
    let generated = keydoc::markdown(&keydoc::tables());
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/keys.md");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(committed == generated, "docs/keys.md is not the reference the code holds: run `./target/release/pdlab keys --markdown > docs/keys.md`");
}
