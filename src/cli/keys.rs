//! `pdlab keys`: every key of the scene and experiment files, with its
//! unit, default and reason, from [`pdlab::keydoc`] (`docs/keys.md` is its
//! `--markdown` output).

use clap::Args;

#[derive(Args)]
pub struct KeysArgs {
    /// Only the keys whose path contains this text (say `steady_stop`).
    pub filter: Option<String>,
    /// Print the Markdown of docs/keys.md instead of text.
    #[arg(long)]
    pub markdown: bool,
}

pub fn run(a: KeysArgs) -> anyhow::Result<()> {
    let tables = pdlab::keydoc::tables();
    if a.markdown {
        anyhow::ensure!(a.filter.is_none(), "--markdown prints every key (docs/keys.md); leave out the filter `{}`", a.filter.unwrap_or_default());
        print!("{}", pdlab::keydoc::markdown(&tables));
        return Ok(());
    }
    let text = pdlab::keydoc::text(&tables, a.filter.as_deref());
    anyhow::ensure!(!text.is_empty(), "no key contains `{}`; `pdlab keys` lists them all", a.filter.unwrap_or_default());
    print!("{text}");
    Ok(())
}
