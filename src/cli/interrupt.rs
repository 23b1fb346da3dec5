//! Ctrl-C for `pdlab run` and `pdlab sim`: the one module that uses the
//! `ctrlc` crate. The first interrupt sets a flag the run polls at its next
//! chunk (about 1% of a DEM run) and prints what will be kept; a second one
//! exits at once (status 130), which loses nothing written: every file is
//! written to a temporary name and renamed into place.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::Context;

/// Installs the handler; the flag it sets. `first` is printed at the first
/// interrupt, `second` at the second, before exiting.
pub fn flag(first: &'static str, second: &'static str) -> anyhow::Result<Arc<AtomicBool>> {
    let cancel = Arc::new(AtomicBool::new(false));
    let c = cancel.clone();
    ctrlc::set_handler(move || {
        if c.swap(true, Ordering::SeqCst) {
            eprintln!("\n{second}");
            std::process::exit(130);
        }
        eprintln!("\n{first}");
    })
    .context("cannot install the Ctrl-C handler")?;
    Ok(cancel)
}
