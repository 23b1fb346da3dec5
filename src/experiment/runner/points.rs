//! The work of one job of the runner's pool ([`super::run`]): a chain of
//! sweep points run in order (each from the end state of the one before,
//! most chains being one point), or a family of box heights run tallest
//! first with the lower boxes stored lid-free where they can be
//! ([`crate::experiment::lid`]). For each point: reuse the cached DEM and
//! steady entries, or compute and store them; the steady points go back
//! to the runner, which fits and publishes them.

use std::collections::BTreeMap;

use rayon::prelude::*;

use super::{timed, Ctx, Got, RunError};
use crate::analysis::SteadyPoint;
use crate::dem::deposit::Bed;
use crate::dem::handoff::EndState;
use crate::experiment::canon::Hash;
use crate::experiment::keys::steady_input;
use crate::experiment::plan::Plan;
use crate::experiment::stages::{self, key, DemInput, DepositInput, StageError};

/// One job of the worker pool.
#[derive(Clone, Copy)]
pub(crate) enum Job<'a> {
    /// A chain of runs, in order (most are one point).
    Chain(&'a [usize]),
    /// A family of box heights, tallest first.
    Family(&'a [usize]),
}

/// A run's end state with its content hash: what the next run of a chain
/// starts from and puts in its key.
pub(super) type End = (Hash, EndState);

#[allow(clippy::large_enum_variant)] // one per sweep point, moved once
pub(super) enum PointResult {
    /// The steady entry's content hash and point, and the run's end state
    /// where it keeps one.
    Done(Hash, SteadyPoint, Option<End>),
    Cancelled,
    /// Not run: an earlier run of its chain failed.
    Blocked,
}

/// The end state stored with a DEM entry (None: the entry has none, or its
/// file does not match its hash).
fn stored_end(cx: &Ctx, key: &str) -> Option<End> {
    let meta = cx.store.meta("dem", key)?;
    let hash = stages::end_hash(&meta)?;
    let bytes = cx.store.file("dem", key, stages::END_FILE)?;
    let e = crate::io::frame_from_bytes(&bytes).and_then(|df| crate::io::read_end_state(&df)).ok()?;
    Some((hash, e))
}

/// One chain of points, in order: each continues from the end state of the
/// one before it (or starts from its bed when alone).
pub(super) fn chain(cx: &Ctx, plan: &Plan, chain: &[usize], beds: &BTreeMap<Hash, (Hash, Bed)>) -> Vec<(usize, Result<PointResult, RunError>)> {
    let mut out = Vec::with_capacity(chain.len());
    let mut prev: Option<End> = None;
    let mut stop: Option<PointResult> = None;
    for &i in chain {
        if let Some(s) = &stop {
            out.push((i, Ok(if matches!(s, PointResult::Cancelled) { PointResult::Cancelled } else { PointResult::Blocked })));
            continue;
        }
        let start = if plan.points[i].after.is_some() { prev.take() } else { None };
        let r = point(cx, plan, i, beds, start.as_ref(), None);
        match &r {
            Ok(PointResult::Done(_, _, end)) => prev = end.clone(),
            Ok(PointResult::Cancelled) => stop = Some(PointResult::Cancelled),
            _ => stop = Some(PointResult::Blocked),
        }
        out.push((i, r));
    }
    out
}

/// A family of box heights ([`crate::experiment::lid::families`]): the tallest first,
/// then the others, each stored from the tallest's run where its bed never
/// came within reach of their lid, else run.
pub(super) fn family(cx: &Ctx, plan: &Plan, members: &[usize], beds: &BTreeMap<Hash, (Hash, Bed)>) -> Vec<(usize, Result<PointResult, RunError>)> {
    let tall = members[0];
    let first = point(cx, plan, tall, beds, None, None);
    let tall_key = match &first {
        Ok(PointResult::Done(..)) => Some(dem_key_of(cx, &plan.points[tall], beds, None).0),
        _ => None,
    };
    let rest: Vec<(usize, Result<PointResult, RunError>)> =
        members[1..].par_iter().with_max_len(1).map(|&i| (i, point(cx, plan, i, beds, None, tall_key.as_deref()))).collect();
    std::iter::once((tall, first)).chain(rest).collect()
}

/// The DEM key of point `p` and its bed, continuing from `start`.
fn dem_key_of<'b>(cx: &Ctx, p: &crate::experiment::plan::Point, beds: &'b BTreeMap<Hash, (Hash, Bed)>, start: Option<&End>) -> (Hash, &'b Bed) {
    let v = &cx.opts.versions;
    let (bed_hash, bed) = &beds[&key(v, "deposit", &DepositInput::of(&p.scene), &[])];
    (crate::experiment::keys::dem_key(v, p, bed_hash, start.map(|s| s.0.as_str())), bed)
}

/// One point: its DEM run (if missing or needed) and its steady analysis.
/// `start`: the end state it continues from (a chained point after the
/// first). `taller`: the key of a taller box's run of the same scene, which
/// this point's entry is stored from where its bed never reached this lid.
fn point(cx: &Ctx, plan: &Plan, i: usize, beds: &BTreeMap<Hash, (Hash, Bed)>, start: Option<&End>, taller: Option<&str>) -> Result<PointResult, RunError> {
    let v = &cx.opts.versions;
    let p = &plan.points[i];
    if let (Some(sp), Some(h)) = (p.rigid, crate::experiment::keys::rigid_hash(plan, i)) {
        cx.reused("rigid");
        return Ok(PointResult::Done(h, sp, None));
    }
    let mut ticket = cx.ticket(i);
    let (dem_key, bed) = dem_key_of(cx, p, beds, start);
    let dem_input = DemInput::of(&p.scene);
    let lock = cx.key_lock(&dem_key);
    let _held = lock.lock().unwrap_or_else(|e| e.into_inner());
    let keeps_end = p.scene.run.keep_end;
    let sin = steady_input(plan, i);
    let guards = p.scene.params.guards;
    // a cached run is reused only if it passes the current guards
    let check_guards = || -> Result<(), RunError> {
        if let Some(summary) = cx.store.file("dem", &dem_key, "summary.json") {
            stages::passes_guards(&dem_input, guards, &summary, &p.label)?;
        }
        Ok(())
    };
    let dem_meta = cx.store.meta("dem", &dem_key);
    let checked = dem_meta.is_some();
    if checked {
        check_guards()?;
    }
    // fast path: the run's metadata and its steady entry (and the end state
    // it keeps) are cached
    let stored = if keeps_end { stored_end(cx, &dem_key) } else { None };
    if let Some(series) = dem_meta.and_then(|m| stages::series_hash(&m)).filter(|_| !keeps_end || stored.is_some()) {
        let sk = key(v, "steady", &sin, &[&series]);
        if let Got::Data(h, files) = cx.get("steady", &sk) {
            let sp = stages::read_steady(&files).map_err(|e| RunError::Entry { stage: "steady".into(), key: sk.clone(), error: e })?;
            cx.reused("dem");
            cx.reused("steady");
            return Ok(PointResult::Done(h, sp, stored));
        }
    }
    let dem_files: Option<(Hash, Vec<Vec<u8>>)> = match cx.get("dem", &dem_key) {
        Got::Data(h, f) => {
            if !checked {
                check_guards()?; // written by another process since
            }
            cx.reused("dem");
            Some((h, f))
        }
        Got::Missing => {
            if cx.cancelled() {
                return Ok(PointResult::Cancelled);
            }
            // a taller box's run, where this bed never came within reach of the lid
            let copy = match taller.filter(|&t| t != dem_key) {
                Some(t) => {
                    let params = crate::dem::Params { guards, ..dem_input.params.clone() };
                    crate::experiment::lid::copy_if_lid_free(cx.store, t, &params, &bed.positions, &p.label)?
                }
                None => None,
            };
            if let Some(out) = copy {
                cx.log.lock().unwrap().lid_free += 1;
                Some(cx.put("dem", &dem_key, &p.label, &dem_input, out, 0.0)?)
            } else {
                run_dem_entry(cx, p, &dem_key, &dem_input, bed, start, &mut ticket)?
            }
        }
    };
    let Some((_, dem_files)) = dem_files else { return Ok(PointResult::Cancelled) };
    let sk = key(v, "steady", &sin, &[&crate::experiment::canon::hash_bytes(&dem_files[0])]);
    let (h, files) = match cx.get("steady", &sk) {
        Got::Data(h, f) => {
            cx.reused("steady");
            (h, f)
        }
        Got::Missing => {
            let (res, wall) = timed(|| stages::run_steady(&sin, &dem_files[0], &p.label));
            cx.put("steady", &sk, &p.label, &sin, res?.0, wall)?
        }
    };
    let sp = stages::read_steady(&files).map_err(|e| RunError::Entry { stage: "steady".into(), key: sk, error: e })?;
    // the end state as stored (and verified) with the entry
    let end = match keeps_end {
        false => None,
        true => Some(stored_end(cx, &dem_key).ok_or(RunError::NoEndState { key: dem_key })?),
    };
    Ok(PointResult::Done(h, sp, end))
}

/// Runs the DEM of point `p` into the cache under `dem_key`; None when
/// cancelled.
fn run_dem_entry(
    cx: &Ctx,
    p: &crate::experiment::plan::Point,
    dem_key: &str,
    dem_input: &DemInput,
    bed: &Bed,
    start: Option<&End>,
    ticket: &mut super::Ticket,
) -> Result<Option<(Hash, Vec<Vec<u8>>)>, RunError> {
    let guards = p.scene.params.guards;
    let steps = dem_input.steps();
    let mut last = 0u64;
    ticket.start();
    let progress = |frac: f64| {
        let now = (frac * steps as f64) as u64;
        if now > last {
            ticket.steps(now);
            last = now;
        }
    };
    let trace = std::env::var_os("PDLAB_TRACE").is_some();
    if trace {
        eprintln!("dem start {}", p.label);
    }
    let from = start.map(|s| &s.1);
    let ck_path = cx.store.checkpoint_path(dem_key);
    let ck = stages::DemCheckpoint { path: &ck_path, every_s: cx.opts.checkpoint_every_s, key: dem_key };
    let (res, wall) = timed(|| stages::run_dem(dem_input, guards, &bed.positions, from, &p.label, progress, &cx.opts.cancel, Some(ck)));
    if trace {
        eprintln!("dem end   {} {wall:.1} s {}", p.label, if res.is_ok() { "ok" } else { "error" });
    }
    let (out, summary, resumed) = match res {
        Err(StageError::Dem { error: crate::dem::DemError::Cancelled { .. }, .. }) => return Ok(None),
        r => r?,
    };
    ticket.ran(out.work as u64);
    // a resumed run's time: its stepping over every part of it
    let wall = if resumed { summary.wall_time_s } else { wall };
    if resumed {
        cx.log.lock().unwrap().resumed += 1;
    }
    let stored = cx.put("dem", dem_key, &p.label, dem_input, out, wall)?;
    // the entry holds the run now
    let _ = std::fs::remove_file(&ck_path);
    Ok(Some(stored))
}

