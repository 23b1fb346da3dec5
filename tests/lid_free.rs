//! Lid-free runs (src/experiment/lid.rs): a lower box whose lid the taller
//! box's bed never came within reach of is stored from the taller box's run.
//! Checked here against running every box height on its own: the entries
//! are byte-identical, both branches (stored and run) are taken, and where
//! the bed did reach the lower lid the runs differ, so the criterion is not
//! idle.

mod common;

use common::tmp;

use std::path::Path;

use pdlab::dem::neighbor::lid_never_within_reach;
use pdlab::experiment::cache::Store;
use pdlab::experiment::plan::from_text;
use pdlab::experiment::runner::Report;
use pdlab::experiment::stages::Versions;
use pdlab::experiment::status::status;

/// 45 soft spheres (a bed two layers deep, its top near 0.011 m), 0.7 s runs.
/// The start (u = U at t = 0) rings the system at its natural frequency and
/// throws the bed to about 0.07 m whatever the drive; near the resonance
/// (14 Hz) it flies to the lid of the tallest box, 0.2 m.
fn experiment(lz: &str) -> String {
    format!(
        "name: lid\nscene:\n  particles: {{n: 45}}\n  material: {{young: 2.03e9, gamma_n: 231.0, gamma_s: 693.0}}\n  time: {{dt: 5.0e-7, duration: 0.7}}\n  output: {{sample_rate: 2000}}\n  deposition: {{seed: 3}}\n  checks: {{max_overlap: 0.3}}\nsweep:\n  box.lz: [{lz}]\n  drive.f: [6.0, 14.0, 30.0]\nrecord: {{fraction: 0.5}}\nanalysis:\n  window: {{fraction: 0.5}}\n"
    )
}


fn run_in(root: &Path, text: &str) -> Report {
    common::run_text(root, text, "lid.yaml")
}

#[test]
fn a_lower_box_stored_from_a_taller_run_is_the_run_it_would_have_made() {
    let heights = ["0.2", "0.15", "0.1"];
    let together = tmp("together");
    let (r, progress) = common::run_recorded(&together, &experiment(&heights.join(", ")), "lid.yaml");
    assert_eq!(r.ran("dem"), 9, "{r:?}");
    let alone = tmp("alone");
    let all = from_text(&experiment(&heights.join(", ")), "lid.yaml").unwrap();
    let v = Versions::default();
    // on an empty cache status cannot know which runs will be stored: the
    // six lower-box runs may be, and are counted as runs
    let empty = status(&all, &Store::new(alone.join("results/cache")), &v, &alone.join("results"));
    assert_eq!((empty.lid_free, empty.lid_free_maybe, empty.stages[1].to_run), (0, 6, 9), "{empty:?}");
    assert!((empty.maybe_share - 6.0 / 9.0).abs() < 1e-12 && empty.maybe_steps * 9 == empty.steps * 6, "{empty:?}");
    let mut foreseen = None;
    for h in heights {
        let a = run_in(&alone, &experiment(h));
        assert_eq!(a.lid_free, 0, "one box height: no family");
        if foreseen.is_none() {
            // the tallest box is cached: status foresees exactly which
            // lower runs the combined run stores (checked against it below)
            let s = status(&all, &Store::new(alone.join("results/cache")), &v, &alone.join("results"));
            assert_eq!((s.lid_free_maybe, s.stages[1].cached, s.stages[1].to_run), (0, 3, 6), "{s:?}");
            assert_eq!(s.steps * 9, empty.steps * (6 - s.lid_free as u64), "only the runs not stored count: {s:?}");
            foreseen = Some(s.lid_free);
        }
    }
    let (st, sa) = (Store::new(together.join("results/cache")), Store::new(alone.join("results/cache")));
    let entries = st.entries().unwrap();
    let dem: Vec<&String> = entries.iter().filter(|(s, _)| s == "dem").map(|(_, k)| k).collect();
    assert_eq!(dem.len(), 9);
    let (mut stored, mut ran_lower, mut differ) = (0, 0, 0);
    for k in &dem {
        let (a, b) = (st.load("dem", k).unwrap(), sa.load("dem", k).unwrap());
        assert_eq!(a.files, b.files, "dem entry {k}: stored and run differ");
        assert_eq!(a.meta.content_hash, b.meta.content_hash);
        let lz = a.meta.inputs["params"]["geom"]["lz"].as_f64().unwrap();
        match &a.meta.extent.same_as {
            Some(tall) => {
                stored += 1;
                assert_eq!(a.meta.wall_s, 0.0, "a stored entry records no compute");
                let t = st.meta("dem", tall).unwrap();
                let top = t.extent.top_at_builds.unwrap();
                assert!(lid_never_within_reach(lz, top, 0.003, 0.1 * 0.003), "lz {lz}, top {top}");
                assert_eq!(t.inputs["params"]["geom"]["lz"].as_f64(), Some(0.2));
            }
            None => {
                assert!(b.meta.extent.top_at_builds.is_some());
                if lz < 0.2 {
                    ran_lower += 1;
                    // the taller run at the same frequency: the bed came
                    // within reach of this lid, and the run differs from it
                    let f = a.meta.inputs["params"]["drive"]["Coupled"]["f"].as_f64().unwrap();
                    let tall = dem
                        .iter()
                        .map(|k| st.load("dem", k).unwrap())
                        .find(|e| e.meta.inputs["params"]["geom"]["lz"].as_f64() == Some(0.2) && e.meta.inputs["params"]["drive"]["Coupled"]["f"].as_f64() == Some(f))
                        .unwrap();
                    assert!(!lid_never_within_reach(lz, tall.meta.extent.top_at_builds.unwrap(), 0.003, 0.1 * 0.003));
                    if tall.files[0] != a.files[0] {
                        differ += 1;
                    }
                }
            }
        }
    }
    assert_eq!(stored, r.lid_free);
    // the progress counted all nine runs at their prior (nothing cached),
    // and ended with none left, the stored ones included
    let prior = pdlab::experiment::estimate::calibration(&[]);
    let want: f64 = all.points.iter().map(|q| pdlab::experiment::estimate::run_cost(&prior, q).seconds()).sum();
    assert_eq!(progress.runs, 9, "{progress:?}");
    assert!((progress.left - want).abs() <= 1e-12 * want, "{progress:?}");
    assert_eq!(progress.updates.last().map(|u| u.1), Some(0.0), "{progress:?}");
    assert_eq!(foreseen, Some(stored), "status foresaw the stored runs");
    assert!(stored >= 2, "off resonance (6, 30 Hz) the bed never reaches 0.15 or 0.1 m: {stored} stored");
    assert!(ran_lower >= 1 && differ >= 1, "near resonance the bed reaches a lower lid and changes the run: {ran_lower} run, {differ} differ");
    // published tables: the same from both caches
    for t in ["frf.parquet", "fits.parquet"] {
        let a = std::fs::read(together.join("results/lid").join(t)).unwrap();
        let again = tmp("again");
        copy_cache(&alone, &again);
        run_in(&again, &experiment(&heights.join(", ")));
        assert_eq!(a, std::fs::read(again.join("results/lid").join(t)).unwrap(), "{t}");
    }
}

fn copy_cache(from: &Path, to: &Path) {
    let (src, dst) = (from.join("results/cache"), to.join("results/cache"));
    for stage in std::fs::read_dir(&src).unwrap().flatten() {
        let d = dst.join(stage.file_name());
        std::fs::create_dir_all(&d).unwrap();
        for f in std::fs::read_dir(stage.path()).unwrap().flatten() {
            std::fs::copy(f.path(), d.join(f.file_name())).unwrap();
        }
    }
}

#[test]
fn the_criterion_is_the_lid_list_of_the_build() {
    // listed when lz − p < R + skin: a sphere exactly at the reach is not
    let (r, skin) = (0.003, 0.0003);
    let lz = 0.05;
    let top = lz - (r + skin);
    assert_eq!(lz - top < r + skin, !lid_never_within_reach(lz, top, r, skin));
    assert!(lid_never_within_reach(lz, 0.04, r, skin));
    assert!(!lid_never_within_reach(lz, 0.047, r, skin));
    assert!(!lid_never_within_reach(lz, f64::INFINITY, r, skin));
}

/// The experiment above with a bed of two species (30 spheres of 3 mm and
/// 30 of 1.5 mm), two heights.
fn mixture(lz: &str) -> String {
    experiment(lz).replace("particles: {n: 45}", "particles: {species: [{n: 30, radius: 0.003}, {n: 30, radius: 0.0015}]}")
}

#[test]
fn a_mixture_stored_from_a_taller_run_is_the_run_it_would_have_made() {
    // the lists' reach is each sphere's radius plus the skin, the
    // criterion's the largest radius plus it: stored only where no sphere of
    // either size was listed for the lower lid
    let together = tmp("mix-together");
    let r = run_in(&together, &mixture("0.2, 0.15"));
    assert_eq!(r.ran("dem"), 6, "{r:?}");
    assert!(r.lid_free >= 1, "off resonance the bed never reaches 0.15 m: {r:?}");
    let alone = tmp("mix-alone");
    for h in ["0.2", "0.15"] {
        run_in(&alone, &mixture(h));
    }
    let (st, sa) = (Store::new(together.join("results/cache")), Store::new(alone.join("results/cache")));
    let entries = st.entries().unwrap();
    let dem: Vec<&String> = entries.iter().filter(|(s, _)| s == "dem").map(|(_, k)| k).collect();
    assert_eq!(dem.len(), 6);
    let mut stored = 0;
    for k in &dem {
        let (a, b) = (st.load("dem", k).unwrap(), sa.load("dem", k).unwrap());
        assert_eq!(a.files, b.files, "dem entry {k}: stored and run differ");
        stored += a.meta.extent.same_as.is_some() as usize;
    }
    assert_eq!(stored, r.lid_free);
}
