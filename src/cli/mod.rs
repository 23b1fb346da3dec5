//! Command implementations of the `pdlab` binary (the only place that uses
//! clap, indicatif and anyhow).

pub mod bench;
pub mod experiment;
pub mod show;
pub mod sim;
pub mod validate;
