//! The `uavtrack` command line: every subcommand (`simulate`, `scenarios`, `analyze`, `info`,
//! `dump`, `convert`, `sweep`, `merge`), one module each with its clap `Args` and `run`.
//!
//! The only crate that depends on clap, anyhow and indicatif; the libraries below it report
//! typed errors and draw no progress. It adds no behaviour of its own beyond parsing
//! arguments, printing and exit codes.

pub mod analyze;
pub mod convert;
pub mod dump;
pub mod export_ssp;
pub mod info;
pub mod merge;
pub mod scenarios;
pub mod simulate;
pub mod sweep;
pub mod system;

use clap::{Parser, Subcommand};

/// `print!` for the commands' output: the same as [`outln!`] without the newline.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::write_stdout(format_args!($($arg)*), false)
    };
}
pub(crate) use out;

/// `println!` for the commands' output: a closed standard output (`uavtrack info … | head`)
/// ends the process quietly with exit code 0 instead of panicking as `println!` does; any
/// other write error is reported and exits with code 2.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::write_stdout(format_args!($($arg)*), true)
    };
}
pub(crate) use outln;

/// Text, and a newline when `newline`, to standard output (see [`outln!`]).
pub(crate) fn write_stdout(args: std::fmt::Arguments<'_>, newline: bool) {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    let nl: &[u8] = if newline { b"\n" } else { b"" };
    if let Err(e) = out.write_fmt(args).and_then(|()| out.write_all(nl)).and_then(|()| out.flush())
    {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: writing to standard output: {e}");
        std::process::exit(2);
    }
}

/// uavtrack: multi-target tracking and homography visual servoing as FMUs, co-simulation,
/// flight logs and their analysis.
#[derive(Debug, Parser)]
#[command(name = "uavtrack", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scenario (or an SSP system) through the FMUs and write an MCAP flight log.
    Simulate(simulate::Args),
    /// Write a scenario as an SSP 1.0 system (.ssp: the FMUs, connections, parameters).
    ExportSsp(export_ssp::Args),
    /// List the built-in scenarios (or print one as TOML).
    Scenarios(scenarios::Args),
    /// Score flight logs: field-of-view retention and servo convergence.
    Analyze(analyze::Args),
    /// Describe what an MCAP or PX4 ULog file contains.
    Info(info::Args),
    /// Print the messages of an MCAP file as JSON lines (json, protobuf, ROS 2 CDR).
    Dump(dump::Args),
    /// Run a grid of scenario variations in parallel, one row per run.
    Sweep(sweep::Args),
    /// Merge the per-shard tables of a sweep into one.
    Merge(merge::Args),
    /// Convert a PX4 ULog file into an MCAP with Foxglove schemas.
    Convert(convert::Args),
    /// FMU tools: `uavtrack fmu check FILE.fmu...` (see `uavtrack fmu check --help`).
    #[command(subcommand)]
    Fmu(FmuCommand),
}

/// `uavtrack fmu …`.
#[derive(Debug, Subcommand)]
pub enum FmuCommand {
    /// Compliance check of FMI 2.0 / 3.0 FMUs (static, binary, dynamic); `docs/fmu-check.md`.
    #[command(disable_help_flag = true)]
    Check {
        /// Everything after `check`, as `fmu-check` takes it.
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<std::ffi::OsString>,
    },
}

/// Runs the parsed command line; the process exit code is the returned value.
///
/// # Errors
/// Whatever the subcommand reports (printed by `main` with its causes).
pub fn run(cli: Cli) -> anyhow::Result<std::process::ExitCode> {
    match cli.command {
        Command::Simulate(a) => simulate::run(a),
        Command::ExportSsp(a) => export_ssp::run(a),
        Command::Scenarios(a) => scenarios::run(a),
        Command::Analyze(a) => analyze::run(a),
        Command::Info(a) => info::run(a),
        Command::Dump(a) => dump::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Fmu(FmuCommand::Check { args }) => Ok(uavtrack_fmu_check::cli_main(&args)),
    }
}
