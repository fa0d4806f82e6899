//! `uavtrack sweep` (not implemented yet).

use std::process::ExitCode;

/// Arguments of `uavtrack sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `uavtrack sweep`.
///
/// # Errors
/// Always, until implemented.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`uavtrack sweep` is not implemented yet")
}
