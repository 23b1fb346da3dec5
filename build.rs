//! Records the git commit of the build as PDLAB_GIT (for manifests and
//! archives); "unknown" outside a git checkout. "-dirty" marks a build
//! whose own inputs (src/, assets/, Cargo.toml, Cargo.lock, build.rs)
//! differ from the commit; edits elsewhere (the published results/ and
//! figures/, docs, tests, experiments, which the manifests hash on their
//! own) do not make the code dirty, so publishing a run does not change
//! the version the next build records.
use std::process::Command;

/// What the binary is built from: the paths whose edits make it dirty.
const BUILD_INPUTS: [&str; 5] = ["src", "assets", "Cargo.toml", "Cargo.lock", "build.rs"];

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let rev = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let mut status = vec!["status", "--porcelain", "--untracked-files=no", "--"];
    status.extend(BUILD_INPUTS);
    let dirty = git(&status).map(|s| !s.is_empty()).unwrap_or(false);
    println!("cargo:rustc-env=PDLAB_GIT={rev}{}", if dirty { "-dirty" } else { "" });
    // rerun when a build input changes (its dirtiness may have) or the
    // commit moves: HEAD, the branch it points to, packed refs. Not on
    // .git/index, which any `git status` rewrites: that rebuilt the crate
    // after every publish.
    for p in BUILD_INPUTS {
        println!("cargo:rerun-if-changed={p}");
    }
    let mut refs = vec!["HEAD".to_string(), "packed-refs".to_string()];
    if let Some(branch) = git(&["symbolic-ref", "-q", "HEAD"]) {
        refs.push(branch);
    }
    for r in refs {
        if let Some(path) = git(&["rev-parse", "--git-path", &r]) {
            if std::path::Path::new(&path).exists() {
                println!("cargo:rerun-if-changed={path}");
            }
        }
    }
}
