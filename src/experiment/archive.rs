//! `pdlab archive`: one self-describing tar bundle of an experiment — its
//! YAML, the published tables and figures, the manifest, a README describing
//! the schema, `KEYS.md` (every key of the YAML: [`crate::keydoc`]), and
//! `BLAKE3SUMS` listing every member's hash. `--check` re-hashes the members
//! against that list.

use std::io::Read;
use std::path::{Path, PathBuf};

use super::canon::hash_bytes;
use super::plan::Plan;

#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    #[error("{path}: {error}")]
    Io { path: PathBuf, error: std::io::Error },
    #[error(transparent)]
    Published(#[from] super::publish::PublishedError),
    #[error("{0}")]
    Check(String),
}

const README: &str = include_str!("archive_readme.md");

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> ArchiveError + '_ {
    move |e| ArchiveError::Io { path: path.to_path_buf(), error: e }
}

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            let hidden = e.file_name().to_string_lossy().starts_with('.');
            if p.is_dir() {
                stack.push(p);
            } else if !hidden {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Writes the bundle of `plan` (results under `results`, figures under
/// `figures`) to `out`. Members are in sorted order with fixed metadata, so
/// the same results give the same bytes.
pub fn archive(plan: &Plan, results: &Path, figures: &Path, out: &Path) -> Result<usize, ArchiveError> {
    // the results must be those of this experiment file, their tables as
    // the manifest lists them
    let rdir = super::publish::Published::find(plan, results)?.dir;
    let mut members: Vec<(String, Vec<u8>)> = vec![
        ("README.md".into(), README.replace("{name}", &plan.name).replace("{code}", crate::CODE_VERSION).into_bytes()),
        ("experiment.yaml".into(), plan.source.clone().into_bytes()),
        // what every key of experiment.yaml means, as this code reads it
        ("KEYS.md".into(), crate::keydoc::markdown(&crate::keydoc::tables()).into_bytes()),
    ];
    for (dir, prefix) in [(rdir.clone(), "results"), (figures.join(&plan.name), "figures")] {
        for f in files_under(&dir) {
            let rel = f.strip_prefix(&dir).expect("under dir").to_string_lossy().replace('\\', "/");
            members.push((format!("{prefix}/{rel}"), std::fs::read(&f).map_err(io_err(&f))?));
        }
    }
    let sums: String = members.iter().map(|(n, b)| format!("{}  {n}\n", hash_bytes(b))).collect();
    members.push(("BLAKE3SUMS".into(), sums.into_bytes()));
    let tmp = out.with_extension("tmp");
    if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(io_err(d))?;
    }
    let file = std::fs::File::create(&tmp).map_err(io_err(&tmp))?;
    let mut tar = tar::Builder::new(file);
    let root = format!("{}-archive", plan.name);
    for (name, bytes) in &members {
        let mut h = tar::Header::new_gnu();
        h.set_size(bytes.len() as u64);
        h.set_mode(0o644);
        h.set_mtime(0);
        h.set_cksum();
        tar.append_data(&mut h, format!("{root}/{name}"), bytes.as_slice()).map_err(io_err(out))?;
    }
    tar.into_inner().map_err(io_err(out))?;
    std::fs::rename(&tmp, out).map_err(io_err(out))?;
    Ok(members.len())
}

/// Verifies a bundle: every member listed in BLAKE3SUMS is present with its
/// hash, and nothing else is; and the manifest agrees with the members (the
/// experiment file's blake3, and each table it lists present with its
/// blake3). Returns the number of members checked.
pub fn check(path: &Path) -> Result<usize, ArchiveError> {
    let file = std::fs::File::open(path).map_err(io_err(path))?;
    let mut ar = tar::Archive::new(file);
    let mut members = std::collections::BTreeMap::new();
    for e in ar.entries().map_err(io_err(path))? {
        let mut e = e.map_err(io_err(path))?;
        let name = e.path().map_err(io_err(path))?.to_string_lossy().into_owned();
        let name = name.split_once('/').map(|(_, n)| n.to_string()).unwrap_or(name);
        let mut b = Vec::new();
        e.read_to_end(&mut b).map_err(io_err(path))?;
        members.insert(name, b);
    }
    let sums = members.remove("BLAKE3SUMS").ok_or_else(|| ArchiveError::Check(format!("{}: no BLAKE3SUMS member; not a pdlab archive", path.display())))?;
    let sums = String::from_utf8_lossy(&sums).into_owned();
    let mut problems = Vec::new();
    let mut listed = std::collections::BTreeSet::new();
    for line in sums.lines() {
        let Some((hash, name)) = line.split_once("  ") else { continue };
        listed.insert(name.to_string());
        match members.get(name) {
            None => problems.push(format!("{name}: listed but missing")),
            Some(b) if hash_bytes(b) != hash => problems.push(format!("{name}: hash mismatch")),
            _ => {}
        }
    }
    for name in members.keys().filter(|n| !listed.contains(*n)) {
        problems.push(format!("{name}: not listed in BLAKE3SUMS"));
    }
    problems.extend(manifest_problems(&members));
    if problems.is_empty() {
        Ok(listed.len())
    } else {
        Err(ArchiveError::Check(format!("{}: {}", path.display(), problems.join("; "))))
    }
}

/// Where `results/manifest.json` disagrees with the other members.
fn manifest_problems(members: &std::collections::BTreeMap<String, Vec<u8>>) -> Vec<String> {
    let Some(bytes) = members.get("results/manifest.json") else {
        return vec!["results/manifest.json: missing".into()];
    };
    let Ok(m) = serde_json::from_slice::<serde_json::Value>(bytes) else {
        return vec!["results/manifest.json: not valid JSON".into()];
    };
    let mut out = Vec::new();
    let yaml = members.get("experiment.yaml").map(|b| hash_bytes(b));
    if yaml.as_deref() != m["experiment_blake3"].as_str() {
        out.push("experiment.yaml: its blake3 is not the manifest's experiment_blake3".into());
    }
    for t in m["tables"].as_array().into_iter().flatten() {
        let (Some(name), Some(hash)) = (t[0].as_str(), t[1].as_str()) else {
            out.push(format!("results/manifest.json: a malformed table entry {t}"));
            continue;
        };
        match members.get(&format!("results/{name}")) {
            None => out.push(format!("results/{name}: in the manifest but missing")),
            Some(b) if hash_bytes(b) != hash => out.push(format!("results/{name}: its blake3 is not the manifest's")),
            _ => {}
        }
    }
    out
}
