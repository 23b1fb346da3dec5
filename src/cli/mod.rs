//! Command implementations of the `pdlab` binary (the only place that uses
//! clap and anyhow; indicatif is behind [`progress`], ctrlc behind
//! [`interrupt`]).

pub mod bench;
pub mod experiment;
pub mod interrupt;
pub mod keys;
pub mod progress;
pub mod show;
pub mod sim;
pub mod validate;
