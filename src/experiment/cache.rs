//! The stage cache: `results/cache/<stage>/<key>.<file>` plus
//! `<key>.meta.json`. An entry is its files and a metadata record (the stage,
//! its version, the canonical inputs, each file's blake3, the content hash,
//! timing, host). Data goes to [`super::runner`], which reads and fills it.
//!
//! Crash safety: every file is written to a unique temporary name and renamed
//! into place, and the metadata record is written last, so an entry exists
//! only once all its files do. A kill at any moment leaves at most stray
//! temporaries (never read; removed by `gc`). Loading re-hashes the files, so
//! a corrupted entry is never used: it is reported and recomputed. Two
//! processes that compute one entry write identical files (stages are
//! deterministic) and the last rename wins.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::{Deserialize, Serialize};

use super::canon::{hash_bytes, Hash};

/// The metadata record of an entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    pub stage: String,
    pub key: Hash,
    pub version: u32,
    /// blake3 of the files' hashes in order: what downstream keys use.
    pub content_hash: Hash,
    /// (file suffix, blake3, bytes), in the stage's order.
    pub files: Vec<(String, Hash, u64)>,
    /// The canonical input the key was made from.
    pub inputs: serde_json::Value,
    /// Seconds of compute (not deterministic; never hashed or published).
    pub wall_s: f64,
    /// Compute units of the entry (steps for a DEM run), for estimates.
    pub work: f64,
    pub host: String,
    /// The CPU and build the wall time was measured on
    /// ([`crate::machine::describe`]; empty in records written before it).
    #[serde(default)]
    pub cpu: String,
    pub pdlab: String,
    /// A DEM run's reach beyond its files (absent elsewhere, and in records
    /// written before it).
    #[serde(default, flatten)]
    pub extent: Extent,
}

/// What a DEM entry records of its run's reach: which lower boxes it stands
/// for ([`crate::dem::neighbor::lid_never_within_reach`]). Not content: never
/// hashed into a key or published.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Extent {
    /// The highest sphere centre above the floor at any list build, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top_at_builds: Option<f64>,
    /// For an entry stored from a taller box's run (its files, unchanged):
    /// that run's key.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub same_as: Option<Hash>,
}

/// One loaded entry.
#[derive(Debug, Clone)]
pub struct Entry {
    pub meta: Meta,
    /// The files' bytes, in the order of `meta.files`.
    pub files: Vec<Vec<u8>>,
}

/// What happened when an entry was looked up.
#[derive(Debug, Clone, PartialEq)]
pub enum Lookup {
    Missing,
    /// Present but a file is missing or its hash does not match.
    Corrupt(String),
}

/// Errors of the store, with the path.
#[derive(Debug, thiserror::Error)]
pub enum CacheError {
    #[error("cannot write the cache entry {path}: {error}")]
    Write { path: PathBuf, error: std::io::Error },
    #[error("cannot read the cache directory {path}: {error}")]
    Read { path: PathBuf, error: std::io::Error },
}

/// The content hash over a list of file hashes.
pub fn content_hash(file_hashes: &[&str]) -> Hash {
    hash_bytes(file_hashes.join("\n").as_bytes())
}

static TMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Fault injection for the crash tests: with `PDLAB_FAULT_ABORT_AT_WRITE=k`
/// in the environment, the process aborts (SIGABRT, no unwinding, no
/// cleanup: as a kill does) at its k-th atomic write, after the temporary is
/// written and before it is renamed into place. The write order of an entry
/// (data files, then the metadata last) makes every crash point reachable:
/// a half-done write, and an entry with files but no metadata. Never set
/// outside tests; it changes no output, only where a run dies.
const FAULT_ENV: &str = "PDLAB_FAULT_ABORT_AT_WRITE";

fn fault_point() -> Option<u64> {
    static AT: std::sync::OnceLock<Option<u64>> = std::sync::OnceLock::new();
    *AT.get_or_init(|| std::env::var(FAULT_ENV).ok().and_then(|v| v.parse().ok()))
}

/// Writes `bytes` to `path` through a unique temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.{}.tmp", std::process::id(), TMP_COUNTER.fetch_add(1, Ordering::Relaxed)));
    let res = (|| {
        std::fs::write(&tmp, bytes)?;
        static WRITES: AtomicU64 = AtomicU64::new(0);
        if fault_point().is_some_and(|k| WRITES.fetch_add(1, Ordering::SeqCst) + 1 == k) {
            std::process::abort();
        }
        std::fs::rename(&tmp, path)
    })();
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}

/// The store under a root directory (default `results/cache`).
#[derive(Debug, Clone)]
pub struct Store {
    pub root: PathBuf,
}

impl Store {
    pub fn new(root: impl Into<PathBuf>) -> Self {
        Store { root: root.into() }
    }

    fn path(&self, stage: &str, key: &str, suffix: &str) -> PathBuf {
        self.root.join(stage).join(format!("{key}.{suffix}"))
    }

    fn meta_path(&self, stage: &str, key: &str) -> PathBuf {
        self.path(stage, key, "meta.json")
    }

    /// Where a DEM run in flight keeps its checkpoint
    /// ([`crate::dem::checkpoint`]): beside the entry it will be. Not an
    /// entry (it has no metadata record, so `verify` passes it by and `gc`
    /// keeps it while a listed experiment uses the key); removed once the
    /// entry is stored.
    pub fn checkpoint_path(&self, key: &str) -> PathBuf {
        self.path("dem", key, "checkpoint")
    }

    /// Is there a metadata record (without verifying the files)?
    pub fn has(&self, stage: &str, key: &str) -> bool {
        self.meta_path(stage, key).is_file()
    }

    /// Does the store hold no entry of any stage (a fresh checkout, or a
    /// cleared cache)? An unreadable root counts as empty.
    pub fn is_empty(&self) -> bool {
        self.entries().map_or(true, |e| e.is_empty())
    }

    /// Reads the metadata record only.
    pub fn meta(&self, stage: &str, key: &str) -> Option<Meta> {
        let text = std::fs::read_to_string(self.meta_path(stage, key)).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// One file of an entry, verified against its metadata; `None` if the
    /// entry, the file or its hash does not check out.
    pub fn file(&self, stage: &str, key: &str, suffix: &str) -> Option<Vec<u8>> {
        let meta = self.meta(stage, key)?;
        let (_, hash, _) = meta.files.iter().find(|f| f.0 == suffix)?;
        let bytes = std::fs::read(self.path(stage, key, suffix)).ok()?;
        (hash_bytes(&bytes) == *hash).then_some(bytes)
    }

    /// Loads and verifies an entry.
    pub fn load(&self, stage: &str, key: &str) -> Result<Entry, Lookup> {
        let Ok(text) = std::fs::read_to_string(self.meta_path(stage, key)) else {
            return Err(Lookup::Missing);
        };
        let meta: Meta = serde_json::from_str(&text).map_err(|e| Lookup::Corrupt(format!("unreadable metadata: {e}")))?;
        if meta.key != key || meta.stage != stage {
            return Err(Lookup::Corrupt("metadata names another entry".into()));
        }
        let mut files = Vec::with_capacity(meta.files.len());
        for (suffix, hash, _) in &meta.files {
            let p = self.path(stage, key, suffix);
            let bytes = std::fs::read(&p).map_err(|e| Lookup::Corrupt(format!("{}: {e}", p.display())))?;
            if &hash_bytes(&bytes) != hash {
                return Err(Lookup::Corrupt(format!("{} does not match its hash", p.display())));
            }
            files.push(bytes);
        }
        let hashes: Vec<&str> = meta.files.iter().map(|f| f.1.as_str()).collect();
        if content_hash(&hashes) != meta.content_hash {
            return Err(Lookup::Corrupt("content hash does not match the files".into()));
        }
        Ok(Entry { meta, files })
    }

    /// Stores an entry: files first, then the metadata record. Returns the
    /// metadata with its content hash filled in.
    #[allow(clippy::too_many_arguments)]
    pub fn store(
        &self,
        stage: &str,
        key: &str,
        version: u32,
        inputs: serde_json::Value,
        files: &[(&str, Vec<u8>)],
        wall_s: f64,
        work: f64,
        extent: Extent,
    ) -> Result<Meta, CacheError> {
        let mut listed = Vec::new();
        for (suffix, bytes) in files {
            let p = self.path(stage, key, suffix);
            write_atomic(&p, bytes).map_err(|e| CacheError::Write { path: p.clone(), error: e })?;
            listed.push((suffix.to_string(), hash_bytes(bytes), bytes.len() as u64));
        }
        let hashes: Vec<&str> = listed.iter().map(|f| f.1.as_str()).collect();
        let meta = Meta {
            stage: stage.into(),
            key: key.into(),
            version,
            content_hash: content_hash(&hashes),
            files: listed,
            inputs,
            wall_s,
            work,
            host: host(),
            cpu: crate::machine::describe(),
            pdlab: crate::CODE_VERSION.into(),
            extent,
        };
        let p = self.meta_path(stage, key);
        let text = serde_json::to_string_pretty(&meta).expect("metadata serialises");
        write_atomic(&p, text.as_bytes()).map_err(|e| CacheError::Write { path: p, error: e })?;
        Ok(meta)
    }

    /// Removes an entry (all its files and the metadata record).
    pub fn remove(&self, stage: &str, key: &str) {
        let dir = self.root.join(stage);
        if let Ok(rd) = std::fs::read_dir(&dir) {
            let prefix = format!("{key}.");
            for e in rd.flatten() {
                if e.file_name().to_string_lossy().starts_with(&prefix) {
                    let _ = std::fs::remove_file(e.path());
                }
            }
        }
    }

    /// Every (stage, key) with a metadata record, sorted.
    pub fn entries(&self) -> Result<Vec<(String, String)>, CacheError> {
        let mut out = Vec::new();
        let rd = match std::fs::read_dir(&self.root) {
            Ok(rd) => rd,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(out),
            Err(e) => return Err(CacheError::Read { path: self.root.clone(), error: e }),
        };
        for stage in rd.flatten().filter(|e| e.path().is_dir()) {
            let sname = stage.file_name().to_string_lossy().into_owned();
            let files = std::fs::read_dir(stage.path()).map_err(|e| CacheError::Read { path: stage.path(), error: e })?;
            for f in files.flatten() {
                let n = f.file_name().to_string_lossy().into_owned();
                if let Some(key) = n.strip_suffix(".meta.json") {
                    out.push((sname.clone(), key.to_string()));
                }
            }
        }
        out.sort();
        Ok(out)
    }

    /// Every file under the root that belongs to no entry in `live` (including
    /// stray temporaries, and checkpoints of runs already stored), sorted.
    pub fn unreferenced(&self, live: &std::collections::BTreeSet<(String, String)>) -> Vec<PathBuf> {
        let mut out = Vec::new();
        let Ok(rd) = std::fs::read_dir(&self.root) else { return out };
        for stage in rd.flatten().filter(|e| e.path().is_dir()) {
            let sname = stage.file_name().to_string_lossy().into_owned();
            for f in std::fs::read_dir(stage.path()).into_iter().flatten().flatten() {
                let n = f.file_name().to_string_lossy().into_owned();
                let key = n.split('.').next().unwrap_or("").to_string();
                if n.starts_with('.') {
                    // a temporary: stray only if its writer is gone
                    if !temp_writer_alive(&n) {
                        out.push(f.path());
                    }
                } else if !live.contains(&(sname.clone(), key.clone())) {
                    out.push(f.path());
                } else if n.ends_with(".checkpoint") && self.has(&sname, &key) {
                    // a run's checkpoint left beside the entry it became
                    // (another process stored it first)
                    out.push(f.path());
                }
            }
        }
        out.sort();
        out
    }
}

/// The process id in a temporary's name `.{file}.{pid}.{n}.tmp`
/// ([`write_atomic`]); None for any other name.
pub fn temp_writer(name: &str) -> Option<u32> {
    let mut parts = name.strip_prefix('.')?.rsplitn(4, '.');
    let (tmp, n, pid, _file) = (parts.next()?, parts.next()?, parts.next()?, parts.next()?);
    if tmp != "tmp" || n.parse::<u64>().is_err() {
        return None;
    }
    pid.parse().ok()
}

/// Whether the process that writes temporary `name` may still be running:
/// `gc` must not pull a file from under a `pdlab run` beside it. On Linux,
/// whether /proc holds its pid; elsewhere, or for a name of another form,
/// false (the file is stray). A pid reused by another process keeps a stray
/// file until a later `gc`; never the reverse.
fn temp_writer_alive(name: &str) -> bool {
    match temp_writer(name) {
        Some(pid) if Path::new("/proc/self").exists() => Path::new(&format!("/proc/{pid}")).exists(),
        _ => false,
    }
}

fn host() -> String {
    std::fs::read_to_string("/etc/hostname").map(|s| s.trim().to_string()).unwrap_or_else(|_| "unknown".into())
}
