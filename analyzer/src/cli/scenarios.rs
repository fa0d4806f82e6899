//! `uavtrack scenarios` (not implemented yet).

use std::process::ExitCode;

/// Arguments of `uavtrack scenarios`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `uavtrack scenarios`.
///
/// # Errors
/// Always, until implemented.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`uavtrack scenarios` is not implemented yet")
}
