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
    s.split([' ', '(', ',']).next()?.parse().ok()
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
            "output.frames.interval" => parse_scene("output: {frames: {}}").unwrap().run.frames?.interval,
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
    assert!(p.law.clamp_normal && !p.orientations && !empty.run.snapshot && empty.run.frames.is_none());
    assert_eq!(parse_scene("output: {frames: {}}").unwrap().frame_formats, vec![pdlab::dem::frames::FrameFormat::Parquet]);
    assert_eq!(p.law.stiffness, pdlab::dem::params::StiffnessModel::Hertz);
}

#[test]
fn docs_keys_md_is_the_generated_reference() {
    let generated = keydoc::markdown(&keydoc::tables());
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/keys.md");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(committed == generated, "docs/keys.md is not the reference the code holds: run `./target/release/pdlab keys --markdown > docs/keys.md`");
}

#[test]
fn the_experiment_tables_defaults_are_the_resolvers() {
    // the least experiment: a scene and a frequency sweep
    let plan = pdlab::experiment::plan::from_text("scene: {time: {duration: 1.0}}\nsweep: {drive.f: [10, 15, 20]}\n", "least.yaml").unwrap();
    let doc = |path: &str| -> f64 {
        let k = pdlab::experiment::config_keys::TABLE.keys.iter().find(|k| k.path == path).unwrap_or_else(|| panic!("{path} not documented"));
        leading_number(k.default).unwrap_or_else(|| panic!("{path}: no number in its default `{}`", k.default))
    };
    assert_eq!(plan.name, "least", "name defaults to the file's stem");
    assert_eq!(plan.steady.window.fraction, doc("analysis.window.fraction"));
    assert_eq!(plan.steady.window.min_periods as f64, doc("analysis.window.min_periods"));
    assert_eq!(plan.steady.window.skip, doc("analysis.window.skip"));
    assert_eq!(plan.steady.steady_tol, doc("analysis.steady_tol"));
    assert_eq!(plan.steady.min_samples_per_period, doc("analysis.min_samples_per_period"));
    assert_eq!(plan.max_iters as f64, doc("analysis.max_iters"));
    assert_eq!(plan.record.fraction, doc("record.fraction"));
    assert_eq!(plan.record.min_periods as f64, doc("record.min_periods"));
    assert_eq!(plan.figure_curves.c, doc("figure_curves.c"));
    assert_eq!(plan.figure_curves.lz, [0.057, 0.1225, 0.372], "figure_curves.lz: its documented default");
    assert_eq!(plan.steady.amplitude, pdlab::analysis::Amplitude::FirstHarmonic);
    assert_eq!(plan.numerator, pdlab::analysis::Numerator::Effective);
    assert_eq!(plan.weights, pdlab::analysis::Weights::Uniform);
    assert_eq!(plan.fidelity, "as-written");
    assert!(plan.points.iter().all(|p| p.rigid.is_none()) && plan.figures.is_empty() && plan.timeseries.is_empty() && plan.snapshot.is_none());
    // the record widens to the analysis window where that is wider, and
    // holds the whole run where the window has a skip: a tail of fraction +
    // skip (0.7 of 1 s) trimmed to whole periods from the run's end starts
    // after this window at 15 Hz (0.3333 s against 0.3 s), which the default
    // of fraction + skip had refused
    let wide = pdlab::experiment::plan::from_text("scene: {time: {duration: 1.0}}\nsweep: {drive.f: [10, 15, 20]}\nanalysis: {window: {fraction: 0.6, min_periods: 3}}\n", "w.yaml").unwrap();
    assert!((wide.record.fraction - 0.6).abs() < 1e-12 && wide.record.min_periods == 3, "{:?}", wide.record);
    let skipped = pdlab::experiment::plan::from_text("scene: {time: {duration: 1.0}}\nsweep: {drive.f: [10, 15, 20]}\nanalysis: {window: {fraction: 0.6, skip: 0.1, min_periods: 3}}\n", "s.yaml").unwrap();
    assert!(skipped.record.fraction == 1.0 && skipped.record.min_periods == 3, "{:?}", skipped.record);
    assert!(skipped.points.iter().all(|p| p.scene.run.window.0 == 0.0), "the whole run recorded");
    // as the old default, the same window with its record given is refused
    // where the trimmed tail starts after it, naming the fix
    let e = pdlab::experiment::plan::from_text("scene: {time: {duration: 1.0}}\nsweep: {drive.f: [10, 15, 20]}\nrecord: {fraction: 0.7}\nanalysis: {window: {fraction: 0.6, skip: 0.1, min_periods: 3}}\n", "r.yaml").unwrap_err().to_string();
    assert!(e.contains("starts before the recorded tail") && e.contains("raise record.fraction"), "{e}");
}

#[test]
fn pdlab_keys_prints_the_reference_or_the_keys_that_match() {
    let run = |args: &[&str]| std::process::Command::new(env!("CARGO_BIN_EXE_pdlab")).args(args).output().unwrap();
    let all = run(&["keys"]);
    assert!(all.status.success());
    let text = String::from_utf8(all.stdout).unwrap();
    for k in pdlab::dem::scene_keys::TABLE.keys.iter().chain(pdlab::experiment::config_keys::TABLE.keys) {
        assert!(text.contains(&format!("{}  [", k.path)), "{} missing from `pdlab keys`", k.path);
    }
    let some = String::from_utf8(run(&["keys", "steady_stop"]).stdout).unwrap();
    assert!(some.contains("time.steady_stop.rule") && !some.contains("box.lz") && !some.contains("Experiment file"), "{some}");
    let md = run(&["keys", "--markdown"]);
    assert_eq!(String::from_utf8(md.stdout).unwrap(), keydoc::markdown(&keydoc::tables()));
    // a filter that matches nothing: an error that says how to list them all
    let none = run(&["keys", "lzz"]);
    let err = String::from_utf8(none.stderr).unwrap();
    assert!(!none.status.success() && err.contains("no key contains `lzz`") && err.contains("pdlab keys"), "{err}");
}
