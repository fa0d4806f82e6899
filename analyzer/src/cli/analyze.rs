//! `uavtrack analyze` (not implemented yet).

use std::process::ExitCode;

/// Arguments of `uavtrack analyze`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `uavtrack analyze`.
///
/// # Errors
/// Always, until implemented.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`uavtrack analyze` is not implemented yet")
}
