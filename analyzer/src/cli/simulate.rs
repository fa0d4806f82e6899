//! `uavtrack simulate` (not implemented yet).

use std::process::ExitCode;

/// Arguments of `uavtrack simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `uavtrack simulate`.
///
/// # Errors
/// Always, until implemented.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`uavtrack simulate` is not implemented yet")
}
