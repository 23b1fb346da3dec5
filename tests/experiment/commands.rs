//! `pdlab archive` and `pdlab status`.

use super::*;

#[test]
fn an_archive_is_self_describing_and_checked() {
    let d = seeded("archive");
    let out = d.join("tiny.tar");
    let n = archive::archive(&plan(TINY), &d.join("results"), &d.join("figures"), &out).unwrap();
    assert_eq!(archive::check(&out).unwrap() + 1, n);
    // tamper with one byte of a member
    let mut bytes = std::fs::read(&out).unwrap();
    let pos = bytes.windows(8).position(|w| w == b"\"points\"").unwrap();
    bytes[pos + 1] = b'P';
    let bad = d.join("bad.tar");
    std::fs::write(&bad, bytes).unwrap();
    let e = archive::check(&bad).unwrap_err().to_string();
    assert!(e.contains("manifest.json: hash mismatch"), "{e}");
    // a table changed and BLAKE3SUMS redone to match: the manifest disagrees
    let mut members: Vec<(String, Vec<u8>)> = Vec::new();
    for e in tar::Archive::new(std::fs::File::open(&out).unwrap()).entries().unwrap() {
        let mut e = e.unwrap();
        let name = e.path().unwrap().to_string_lossy().into_owned();
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut b).unwrap();
        members.push((name, b));
    }
    let frf = members.iter().position(|(n, _)| n.ends_with("results/frf.parquet")).unwrap();
    members[frf].1.push(0);
    let sums: String = members
        .iter()
        .filter(|(n, _)| !n.ends_with("BLAKE3SUMS"))
        .map(|(n, b)| format!("{}  {}\n", pdlab::experiment::canon::hash_bytes(b), n.split_once('/').unwrap().1))
        .collect();
    let resummed = d.join("resummed.tar");
    let mut tb = tar::Builder::new(std::fs::File::create(&resummed).unwrap());
    for (n, b) in &members {
        let b = if n.ends_with("BLAKE3SUMS") { sums.as_bytes() } else { b.as_slice() };
        let mut h = tar::Header::new_gnu();
        h.set_size(b.len() as u64);
        h.set_mode(0o644);
        h.set_cksum();
        tb.append_data(&mut h, n, b).unwrap();
    }
    tb.into_inner().unwrap();
    let e = archive::check(&resummed).unwrap_err().to_string();
    assert!(e.contains("results/frf.parquet: its blake3 is not the manifest's") && !e.contains("hash mismatch"), "{e}");
    // the experiment file edited since its results were published
    let edited = format!("# a comment\n{TINY}");
    let e = archive::archive(&plan(&edited), &d.join("results"), &d.join("figures"), &d.join("x.tar")).unwrap_err().to_string();
    assert!(e.contains("another version of the experiment file") && e.contains("pdlab run"), "{e}");
    // a published table changed since: refused before a bundle is written
    let fits = d.join("results/tiny/fits.parquet");
    let mut b = std::fs::read(&fits).unwrap();
    b.push(0);
    std::fs::write(&fits, b).unwrap();
    let e = archive::archive(&plan(TINY), &d.join("results"), &d.join("figures"), &d.join("y.tar")).unwrap_err().to_string();
    assert!(e.contains("fits.parquet") && e.contains("not the manifest's") && !d.join("y.tar").exists(), "{e}");
}

#[test]
fn status_says_why_entries_must_run() {
    let d = seeded("status");
    let store = Store::new(d.join("results/cache"));
    let v = Versions::default();
    let st = status::status(&plan(&TINY.replace("dt: 5.0e-7", "dt: 4.0e-7")), &store, &v, &d.join("results"));
    // the bed is shared across time steps; the runs say what changed
    assert_eq!(st.stages[0].to_run, 0, "{:?}", st.stages[0].reasons);
    assert!(st.stages[1].reasons.keys().any(|r| r.contains("params.dt: 5e-7 → 4e-7")), "{:?}", st.stages[1].reasons);
    let st = status::status(&plan(&TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]")), &store, &v, &d.join("results"));
    assert_eq!((st.stages[1].cached, st.stages[1].to_run), (8, 4));
    assert_eq!(st.stages[1].reasons.get("new point"), Some(&4));
    assert!(st.calibrated_on == 8 && st.core_seconds() > 0.0);
    // the four new runs (the tallest box, each its own job or heading its
    // family, whose lower boxes are cached): the longest job is the dearest
    // of them, and all four add up to the estimate, each at the prior times
    // the factor of the cached run of its class at its frequency nearest in
    // box height (0.04 m)
    let p4 = plan(&TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"));
    let cal = status::plan_calibration(&p4, &store, &v);
    let new: Vec<f64> = p4
        .points
        .iter()
        .filter(|q| q.scene.params.geom.lz == 0.05)
        .map(|q| pdlab::experiment::stages::DemInput::of(&q.scene).steps() as f64 * status::prior_s_per_step(&q.scene.params) * cal.factor(&status::cost_class(q), q.f, 0.05))
        .collect();
    assert_eq!(new.len(), 4);
    // the three frequencies where the bed flies share one class (six cached
    // runs), the one where it rests is another (two)
    assert_eq!(st.by_class, 4, "{cal:?}");
    assert_eq!(cal.classes.values().map(|c| c.runs.len()).collect::<Vec<_>>(), vec![6, 2], "{cal:?}");
    // each from the 0.04 m run: measured ÷ prior of that run's own record
    let p2 = plan(TINY);
    let keys = pdlab::experiment::keys::plan_keys(&p2, &store, &v);
    for q in p4.points.iter().filter(|q| q.scene.params.geom.lz == 0.05) {
        let (k, twin) = keys.dem.iter().zip(&p2.points).find(|(_, t)| t.f == q.f && t.scene.params.geom.lz == 0.04).unwrap();
        let m = store.meta("dem", k.as_ref().unwrap()).unwrap();
        let want = m.wall_s / m.work / status::prior_s_per_step(&twin.scene.params);
        assert_eq!(cal.factor(&status::cost_class(q), q.f, 0.05), want, "{} Hz", q.f);
    }
    let dearest = new.iter().copied().fold(0.0, f64::max);
    assert!((st.longest_prior_s * st.scale / dearest - 1.0).abs() < 1e-9, "{} against {dearest}", st.longest_prior_s * st.scale);
    assert!((new.iter().sum::<f64>() / st.core_seconds() - 1.0).abs() < 1e-9);
    // a fresh checkout: the results published, the cache empty
    let st = status::status(&plan(TINY), &Store::new(d.join("no-cache")), &v, &d.join("results"));
    // (the bed's key is known; the later stages' keys wait on its output)
    let fresh = |r: &String| r.contains("published from these inputs, but the cache is empty");
    assert!(st.stages[0].to_run == 1 && st.stages[0].reasons.keys().all(fresh), "{:?}", st.stages);
    assert!(st.stages.iter().all(|s| s.reasons.keys().all(|r| !r.contains("removed"))), "{:?}", st.stages);
    // one entry lost from a cache that holds the rest
    let (_, lost) = store.entries().unwrap().into_iter().find(|(s, _)| s == "dem").unwrap();
    store.remove("dem", &lost);
    let st = status::status(&plan(TINY), &store, &v, &d.join("results"));
    assert_eq!(st.stages[1].to_run, 1, "{:?}", st.stages[1].reasons);
    assert!(st.stages[1].reasons.keys().all(|r| r.starts_with("not in the cache (removed")), "{:?}", st.stages[1].reasons);
    assert_eq!((st.self_stopping, st.stopping_share), (0, 0.0));
    // runs that stop themselves are counted, at their full length
    let stop = TINY.replace("duration: 0.5}", "duration: 0.5, steady_stop: {rule: transient}}");
    let st = status::status(&plan(&stop), &store, &v, &d.join("results"));
    assert_eq!(st.self_stopping, 8);
    assert!((st.stopping_share - 1.0).abs() < 1e-12, "{}", st.stopping_share);
}

#[test]
fn status_calibrates_its_estimate_on_this_machine() {
    // an empty cache: the estimate is scaled by a calibration run here, not
    // left at the prior; with this CPU's runs cached, by those runs
    let d = tmp("status-calibration");
    let exp = write(&d, "tiny.yaml", TINY);
    let out = |d: &Path| {
        let o = pdlab(d, &["status", exp.to_str().unwrap()]).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    let empty = out(&d);
    let line = empty.lines().find(|l| l.starts_with("estimate:")).unwrap_or_else(|| panic!("{empty}"));
    assert!(line.contains("calibration run") && !line.contains("the prior,"), "{line}");
    let factor: f64 = line.split("the prior × ").nth(1).and_then(|r| r.split(',').next()).unwrap().parse().unwrap();
    assert!(factor > 0.05 && factor < 20.0, "{line}");
    let s = seeded("status-calibration-seeded");
    let seeded_exp = write(&s, "tiny.yaml", &TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"));
    let o = pdlab(&s, &["status", seeded_exp.to_str().unwrap()]).output().unwrap();
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("cached runs of this CPU") && !text.contains("calibration run"), "{text}");
}

/// The `to run` count of `stage` in a status table.
fn to_run(status: &str, stage: &str) -> usize {
    let line = status.lines().find(|l| l.split_whitespace().next() == Some(stage)).unwrap_or_else(|| panic!("no {stage} row in:\n{status}"));
    line.split_whitespace().nth(2).unwrap().parse().unwrap()
}

fn files_under(d: &Path) -> usize {
    std::fs::read_dir(d).map(|r| r.count()).unwrap_or(0)
}

#[test]
fn the_commands_work_from_the_command_line() {
    let d = seeded("cli");
    let out = |args: &[&str]| {
        let o = pdlab(&d, args).output().unwrap();
        (o.status.code(), String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    // run --dry-run prints the plan status prints, and runs nothing
    let bigger = write(&d, "bigger.yaml", &TINY.replace("box.lz: [0.03, 0.04]", "box.lz: [0.03, 0.04, 0.05]"));
    let bigger = bigger.to_str().unwrap();
    let dem_dir = d.join("results/cache/dem");
    let before = files_under(&dem_dir);
    let (code, status_out, _) = out(&["status", bigger]);
    assert_eq!(code, Some(0));
    assert_eq!(to_run(&status_out, "dem"), 4, "{status_out}");
    let (code, dry, _) = out(&["run", bigger, "--dry-run"]);
    assert_eq!(code, Some(0));
    assert_eq!(dry, status_out);
    assert_eq!(files_under(&dem_dir), before, "a dry run wrote cache entries");
    // gc keeps what the listed experiment uses: nothing of it to run after
    let tiny = write(&d, "tiny.yaml", TINY);
    let tiny = tiny.to_str().unwrap();
    let (code, _, err) = out(&["gc", tiny]);
    assert_eq!(code, Some(0), "{err}");
    let (_, st, _) = out(&["status", tiny]);
    assert_eq!((to_run(&st, "dem"), to_run(&st, "fit")), (0, 0), "{st}");
    // verify: 0 when every entry checks, 2 (and the entry removed) when one does not
    let (code, v, _) = out(&["verify"]);
    assert_eq!(code, Some(0), "{v}");
    assert!(v.contains(" 0 corrupted"), "{v}");
    let series = std::fs::read_dir(&dem_dir).unwrap().map(|e| e.unwrap().path()).find(|p| p.to_string_lossy().ends_with("series.parquet")).unwrap();
    let mut b = std::fs::read(&series).unwrap();
    let n = b.len();
    b[n / 2] ^= 0xff;
    std::fs::write(&series, b).unwrap();
    let (code, v, _) = out(&["verify"]);
    assert_eq!(code, Some(2), "{v}");
    assert!(v.contains("corrupted (removed; the next run recomputes it)") && v.contains(" 1 corrupted"), "{v}");
    let (_, st, _) = out(&["status", tiny]);
    assert_eq!(to_run(&st, "dem"), 1, "{st}");
    // archive and archive --check: 0 on the bundle, non-zero and the member named on a tampered one
    let (code, _, err) = out(&["run", tiny, "-j", "2"]);
    assert_eq!(code, Some(0), "{err}");
    let tar = d.join("t.tar");
    let (code, _, err) = out(&["archive", tiny, "-o", tar.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let (code, _, err) = out(&["archive", "--check", tar.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let mut bytes = std::fs::read(&tar).unwrap();
    let pos = bytes.windows(8).position(|w| w == b"\"points\"").unwrap();
    bytes[pos + 1] = b'P';
    std::fs::write(&tar, bytes).unwrap();
    let (code, o, err) = out(&["archive", "--check", tar.to_str().unwrap()]);
    assert_ne!(code, Some(0));
    assert!(format!("{o}{err}").contains("manifest.json: hash mismatch"), "{o}{err}");
}
