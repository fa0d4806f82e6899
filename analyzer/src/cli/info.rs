//! `uavtrack info` (not implemented yet).

use std::process::ExitCode;

/// Arguments of `uavtrack info`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `uavtrack info`.
///
/// # Errors
/// Always, until implemented.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`uavtrack info` is not implemented yet")
}
