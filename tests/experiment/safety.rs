//! The cache under damage: corrupted entries, crashes at every write
//! point, kill -9, Ctrl-C, two processes on one cache, and gc.

use super::*;

fn dem_series_files(root: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root.join("results/cache/dem"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.to_string_lossy().ends_with(".series.parquet"))
        .collect();
    v.sort();
    v
}

#[test]
fn a_corrupted_entry_is_reported_and_recomputed() {
    let d = seeded("corrupt");
    let f = &dem_series_files(&d)[0];
    let mut bytes = std::fs::read(f).unwrap();
    let n = bytes.len();
    bytes[n / 2] ^= 0xff;
    std::fs::write(f, bytes).unwrap();
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert_eq!(v.corrupt.len(), 1, "{v:?}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    // the run is recomputed, bit-identical, so its analysis is not
    assert_eq!(counts(&r), (0, 1, 0, 0));
    assert!(maintenance::verify(&store).unwrap().corrupt.is_empty());
}

#[test]
fn a_corrupted_published_run_is_removed_then_recomputed() {
    // without `verify` first: the runner reuses DEM entries by their
    // metadata, and publishing the time series of c = 7.6, lz = 0.03, f = 14
    // and the snapshot of lz = 0.04, f = 10 (tiny.yaml) find their files
    // corrupt. That run fails, removes both entries and says so; the next run
    // recomputes those two alone (bit-identical, so no analysis reruns).
    let d = seeded("corrupt-published");
    for f in dem_series_files(&d) {
        let mut bytes = std::fs::read(&f).unwrap();
        let n = bytes.len();
        bytes[n / 2] ^= 0xff;
        std::fs::write(&f, bytes).unwrap();
    }
    let e = try_run_in(&d, TINY, Versions::default(), 2).err().expect("publishing a corrupt series fails");
    assert!(e.to_string().contains("was corrupt") && e.to_string().contains("removed"), "{e}");
    assert!(e.to_string().contains("and 1 more"), "{e}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!(counts(&r), (0, 2, 0, 0), "{:?}", r.executed);
}

#[test]
fn a_publish_cut_off_between_tables_leaves_the_directory_unpublished() {
    let d = seeded("cut-publish");
    let p = plan(TINY);
    let dir = d.join("results/tiny");
    let find = || pdlab::experiment::publish::Published::find(&p, &d.join("results"));
    assert!(find().is_ok());
    let before: Vec<Vec<u8>> = ["frf.parquet", "fits.parquet"].iter().map(|t| std::fs::read(dir.join(t)).unwrap()).collect();
    // the fit stage's version bumped (new code, the experiment file as it
    // was): every fit reruns, and the publish cannot write fits.parquet (a
    // directory with a file in it stands in its place, so the table on disk
    // differs from the one to write), after frf.parquet
    let fits = dir.join("fits.parquet");
    std::fs::remove_file(&fits).unwrap();
    std::fs::create_dir_all(fits.join("x")).unwrap();
    let v = Versions { fit: Versions::default().fit + 1, ..Versions::default() };
    let e = try_run_in(&d, TINY, v, 1).unwrap_err().to_string();
    assert!(e.contains("fits.parquet"), "{e}");
    // the obstacle gone (the disk freed, say), what is there reads as not
    // published, not as the old manifest over tables changed since
    std::fs::remove_dir_all(&fits).unwrap();
    let found = find().unwrap_err().to_string();
    assert!(found.contains("no manifest.json") && found.contains("pdlab run"), "{found}");
    // the next run publishes whole (the same tables: the bump reran the
    // fits to the same bytes)
    run_in(&d, TINY, v, 1);
    assert!(find().is_ok());
    let after: Vec<Vec<u8>> = ["frf.parquet", "fits.parquet"].iter().map(|t| std::fs::read(dir.join(t)).unwrap()).collect();
    assert!(before == after);
}

#[test]
fn a_table_no_longer_published_is_removed() {
    let d = seeded("stale");
    let snap = d.join("results/tiny/snapshot.parquet");
    assert!(snap.exists());
    let r = run_in(&d, &TINY.replace("  snapshot: {c: 7.6, lz: 0.04, f: 10.0}\n", ""), Versions::default(), 2);
    // the snapshot flag is part of that run's key (the run writes its end
    // particles): it reruns, bit-identical, and no analysis follows
    assert_eq!(counts(&r), (0, 1, 0, 0));
    assert!(!snap.exists(), "a stale snapshot.parquet would be drawn as Fig. 1b");
    assert!(d.join("results/tiny/timeseries.parquet").exists());
}

#[test]
fn gc_keeps_every_fidelity_of_an_experiment() {
    // `pdlab gc experiments/paper.yaml` keeps the entries of the presets
    // not run today (the comparison's settings, the study as written)
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let f = pdlab::experiment::plan::fidelities(&root.join("experiments/paper.yaml")).unwrap();
    assert_eq!(f[0], "as-written");
    assert!(f.iter().any(|x| x == "fast"), "{f:?}");
    // a comparison's settings are one plan, its one fidelity
    let f = pdlab::experiment::plan::fidelities(&root.join("experiments/speed-vs-error.yaml")).unwrap();
    assert_eq!(f, ["as-written"]);
}
fn wait_for_dem_entries(d: &Path, n: usize, child: &mut std::process::Child) {
    let dir = d.join("results/cache/dem");
    for _ in 0..3000 {
        let k = std::fs::read_dir(&dir).map(|r| r.flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".meta.json")).count()).unwrap_or(0);
        if k >= n {
            return;
        }
        assert!(child.try_wait().unwrap().is_none(), "the run finished before it could be interrupted");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("no DEM entries appeared");
}

#[test]
fn kill_9_mid_sweep_leaves_no_corrupt_entry_and_the_rerun_computes_only_the_rest() {
    let d = tmp("kill");
    let exp = write(&d, "tiny.yaml", TINY);
    let mut child = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "2"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    wait_for_dem_entries(&d, 2, &mut child);
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert!(v.corrupt.is_empty(), "{v:?}");
    let done = v.ok - 1; // minus the deposition
    assert!((2..8 + 8).contains(&done), "{v:?}");
    let cached_dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!(r.ran("deposit"), 0);
    assert_eq!(r.ran("dem"), 8 - cached_dem, "{:?}", r.executed);
}

/// Crashes at chosen points of the writes, not wherever a timer lands: the
/// k-th atomic write of a process aborts it between writing the temporary
/// and renaming it (`PDLAB_FAULT_ABORT_AT_WRITE`, see `cache.rs`). Writes
/// 1–2 are the deposition's bed and metadata, then each DEM run's files
/// and metadata, so these points die mid-file, between an entry's files and
/// its metadata, and between entries. After each crash the cache verifies
/// clean, and the next process goes on from what the last one left; a last
/// clean run computes only what is missing and publishes the same bytes as
/// a run never interrupted.
#[test]
fn crashes_at_every_kind_of_write_point_lose_and_corrupt_nothing() {
    let d = tmp("abort");
    let exp = write(&d, "tiny.yaml", TINY);
    let store = Store::new(d.join("results/cache"));
    let mut dem_before = 0;
    for k in [1, 2, 3, 4, 5, 7] {
        let status = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"])
            .env("PDLAB_FAULT_ABORT_AT_WRITE", k.to_string())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(!status.success() && status.code().is_none(), "write {k}: the run should have aborted, {status:?}");
        let v = maintenance::verify(&store).unwrap();
        assert!(v.corrupt.is_empty(), "write {k}: {v:?}");
        let dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
        assert!(dem >= dem_before, "write {k}: finished runs were lost ({dem} < {dem_before})");
        dem_before = dem;
        let temps = walk(&d.join("results/cache")).into_iter().filter(|p| p.file_name().unwrap().to_string_lossy().ends_with(".tmp")).count();
        assert!(temps >= 1, "write {k}: the abort left no temporary; it did not land mid-write");
    }
    assert!(dem_before >= 2, "the crashes should have let some runs finish: {dem_before}");
    let r = run_in(&d, TINY, Versions::default(), 2);
    assert_eq!((r.ran("deposit"), r.ran("dem")), (0, 8 - dem_before), "{:?}", r.executed);
    let clean = seeded("abort-reference");
    for t in ["frf.parquet", "fits.parquet", "manifest.json"] {
        assert!(std::fs::read(d.join("results/tiny").join(t)).unwrap() == std::fs::read(clean.join("results/tiny").join(t)).unwrap(), "{t} differs");
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if e.path().is_dir() {
            out.extend(walk(&e.path()));
        } else {
            out.push(e.path());
        }
    }
    out
}

#[test]
fn ctrl_c_finishes_cleanly_and_keeps_finished_runs() {
    let d = tmp("sigint");
    let exp = write(&d, "tiny.yaml", TINY);
    let mut child = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    wait_for_dem_entries(&d, 1, &mut child);
    Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    let code = child.wait().unwrap().code();
    assert_eq!(code, Some(130));
    let store = Store::new(d.join("results/cache"));
    assert!(maintenance::verify(&store).unwrap().corrupt.is_empty());
    assert!(!d.join("results/tiny/manifest.json").exists(), "an interrupted run publishes nothing");
    let cached_dem = store.entries().unwrap().iter().filter(|(s, _)| s == "dem").count();
    assert!((1..8).contains(&cached_dem));
    assert_eq!(run_in(&d, TINY, Versions::default(), 2).ran("dem"), 8 - cached_dem);
}

/// The checkpoint files under the DEM cache of `d`.
fn checkpoints(d: &Path) -> Vec<PathBuf> {
    walk(&d.join("results/cache/dem")).into_iter().filter(|p| p.extension().is_some_and(|e| e == "checkpoint")).collect()
}

#[test]
fn runs_cut_off_resume_from_their_checkpoints_to_the_same_bytes() {
    // Ctrl-C: each run in flight writes a checkpoint as it stops; kill -9:
    // the clock's last checkpoint (every 0.05 s here) is what is left. The
    // rerun resumes those runs and publishes what a run never cut publishes.
    let clean = seeded("resume-reference");
    for (signal, every) in [("-INT", "inf"), ("-KILL", "0.05")] {
        let mut resumed = 0;
        for attempt in 0..3 {
            let d = tmp(&format!("resume{signal}{attempt}"));
            let exp = write(&d, "tiny.yaml", TINY);
            let log = std::fs::File::create(d.join("stderr.log")).unwrap();
            let mut child = pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1", "--checkpoint-every", every]).env("PDLAB_TRACE", "1").stdout(std::process::Stdio::null()).stderr(log).spawn().unwrap();
            // the second DEM run in flight (PDLAB_TRACE logs each start)
            let started = || std::fs::read_to_string(d.join("stderr.log")).unwrap_or_default().matches("dem start").count();
            for _ in 0..3000 {
                if started() >= 2 {
                    break;
                }
                assert!(child.try_wait().unwrap().is_none(), "the run finished before it could be cut");
                std::thread::sleep(std::time::Duration::from_millis(10));
            }
            if signal == "-KILL" {
                // a checkpoint of the run in flight, then the kill
                for _ in 0..500 {
                    if !checkpoints(&d).is_empty() {
                        break;
                    }
                    std::thread::sleep(std::time::Duration::from_millis(10));
                }
            }
            Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
            child.wait().unwrap();
            let left = checkpoints(&d);
            if left.is_empty() {
                eprintln!("{signal} attempt {attempt}: no checkpoint; {}", std::fs::read_to_string(d.join("stderr.log")).unwrap());
                continue; // the run in flight had just ended: try again
            }
            let store = Store::new(d.join("results/cache"));
            assert!(maintenance::verify(&store).unwrap().corrupt.is_empty());
            // `pdlab status` counts them, and only what is left of them
            let st = status::status(&plan(TINY), &store, &Versions::default(), &d.join("results"));
            assert!(st.resuming >= 1 && st.resuming <= left.len() && st.resumed_steps > 0, "{signal}: status resuming {} of {}", st.resuming, left.len());
            let r = run_in(&d, TINY, Versions::default(), 2);
            assert!(r.resumed >= 1 && r.resumed <= left.len(), "{signal}: {} resumed of {} checkpoints", r.resumed, left.len());
            for t in ["frf.parquet", "fits.parquet", "manifest.json", "timeseries.parquet", "snapshot.parquet"] {
                assert!(std::fs::read(d.join("results/tiny").join(t)).unwrap() == std::fs::read(clean.join("results/tiny").join(t)).unwrap(), "{signal}: {t} differs from a run never cut");
            }
            assert!(checkpoints(&d).is_empty(), "{signal}: checkpoints left after their runs were stored");
            // a checkpoint beside an entry already stored (another process
            // stored it first) is stray: gc removes it, and it resumes nothing
            let stale = left[0].clone();
            std::fs::write(&stale, b"stale").unwrap();
            let removed = maintenance::gc(&[plan(TINY)], &store, &Versions::default()).removed;
            assert_eq!(removed, vec![stale], "{signal}");
            resumed = r.resumed;
            break;
        }
        assert!(resumed >= 1, "{signal}: no attempt left a checkpoint to resume");
    }
}

#[test]
fn two_processes_on_one_cache_do_not_corrupt_each_other() {
    let d = tmp("two");
    let exp = write(&d, "tiny.yaml", TINY);
    let spawn = || pdlab(&d, &["run", exp.to_str().unwrap(), "-j", "1"]).stdout(std::process::Stdio::null()).spawn().unwrap();
    let (mut a, mut b) = (spawn(), spawn());
    assert!(a.wait().unwrap().success() && b.wait().unwrap().success());
    let store = Store::new(d.join("results/cache"));
    let v = maintenance::verify(&store).unwrap();
    assert!(v.corrupt.is_empty() && v.ok == 1 + 8 + 8 + 4, "{v:?}");
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (0, 0, 0, 0));
    // and what they published (both wrote the same directory) is what one
    // process alone publishes, byte for byte
    let alone = seeded("two-alone");
    for t in ["frf.parquet", "fits.parquet", "manifest.json", "timeseries.parquet"] {
        let (a, b) = (std::fs::read(d.join("results/tiny").join(t)).unwrap(), std::fs::read(alone.join("results/tiny").join(t)).unwrap());
        assert!(a == b, "{t} differs from a run alone");
    }
}

#[test]
fn gc_keeps_what_listed_experiments_use() {
    let d = seeded("gc");
    let bigger = TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]");
    run_in(&d, &bigger, Versions::default(), 2);
    let store = Store::new(d.join("results/cache"));
    std::fs::write(d.join("results/cache/dem/.stray.tmp"), b"half").unwrap();
    // a temporary of a writer that is gone (no pid is that large), and one of
    // a writer still running (this process): only the first is stray
    let dead = d.join(format!("results/cache/dem/.k.parquet.{}.0.tmp", u32::MAX));
    let alive = d.join(format!("results/cache/dem/.k.parquet.{}.0.tmp", std::process::id()));
    std::fs::write(&dead, b"half").unwrap();
    std::fs::write(&alive, b"half").unwrap();
    let removed = maintenance::gc(&[plan(TINY)], &store, &Versions::default()).removed;
    // 4 DEM runs (meta, series, summary), 4 steady and 2 fits (meta + table), two stray files
    assert_eq!(removed.len(), 4 * 3 + 4 * 2 + 2 * 2 + 2, "{removed:?}");
    assert!(removed.contains(&dead) && !removed.contains(&alive) && alive.exists(), "{removed:?}");
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (0, 0, 0, 0));
}

#[test]
fn gc_keeps_the_entries_it_cannot_name_until_their_inputs_are_back() {
    // the deposition gone: the DEM keys hash its content, so gc cannot tell
    // which DEM entries the experiment uses; it keeps them all, and the
    // rerun recomputes the bed (bit-identical) and reuses every run
    let d = seeded("gc-unknown");
    let store = Store::new(d.join("results/cache"));
    let (stage, key) = store.entries().unwrap().into_iter().find(|(s, _)| s == "deposit").unwrap();
    store.remove(&stage, &key);
    // a stray DEM run of another scene is still collected
    let other = seeded("gc-unknown-other");
    let bigger = TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]");
    run_in(&other, &bigger, Versions::default(), 2);
    let ours = store.entries().unwrap();
    let theirs: Vec<(String, String)> =
        Store::new(other.join("results/cache")).entries().unwrap().into_iter().filter(|e| e.0 == "dem" && !ours.contains(e)).collect();
    assert_eq!(theirs.len(), 4);
    for (s, k) in &theirs {
        for f in std::fs::read_dir(other.join("results/cache").join(s)).unwrap().flatten().filter(|f| f.file_name().to_string_lossy().starts_with(k.as_str())) {
            std::fs::copy(f.path(), d.join("results/cache").join(s).join(f.file_name())).unwrap();
        }
    }
    let c = maintenance::gc(&[plan(TINY)], &store, &Versions::default());
    assert_eq!(c.kept_pending, 8, "{c:?}");
    assert!(c.kept_unknown == ["fit", "steady"], "{c:?}");
    assert!(c.removed.len() == 3 * theirs.len() && c.removed.iter().all(|f| theirs.iter().any(|(_, k)| f.to_string_lossy().contains(k.as_str()))), "{c:?}");
    assert_eq!(counts(&run_in(&d, TINY, Versions::default(), 2)), (1, 0, 0, 0));
    // with the bed back, every key is known again and nothing is kept blindly
    let c = maintenance::gc(&[plan(TINY)], &store, &Versions::default());
    assert!(c.removed.is_empty() && c.kept_unknown.is_empty(), "{c:?}");
}
