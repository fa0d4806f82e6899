//! `uavtrack scenarios`: the built-in scenarios (names and descriptions), one scenario's
//! TOML, or the `--set` keys.

use std::process::ExitCode;

use uavtrack_scenarios::BUILTINS;

/// Arguments of `uavtrack scenarios`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print this built-in scenario as TOML (a starting point for a scenario file).
    pub name: Option<String>,
    /// List the keys `uavtrack simulate --set` accepts.
    #[arg(long, conflicts_with = "name")]
    pub keys: bool,
}

/// Runs `uavtrack scenarios`.
///
/// # Errors
/// An unknown scenario name (the message lists the built-ins).
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.keys {
        let width = uavtrack_scenarios::keys().iter().map(|k| k.key.len()).max().unwrap_or(0);
        for k in uavtrack_scenarios::keys() {
            crate::outln!(
                "{:<width$}  {}  (default {}; unit {})",
                k.key,
                k.values,
                k.default,
                k.unit
            );
            crate::outln!("{:<width$}  {}", "", k.description);
        }
        return Ok(ExitCode::SUCCESS);
    }
    match args.name {
        None => {
            let width = BUILTINS.iter().map(|b| b.name.len()).max().unwrap_or(0);
            for b in BUILTINS {
                crate::outln!("{:<width$}  {}", b.name, b.description);
            }
        }
        Some(name) => {
            let b = BUILTINS.iter().find(|b| b.name == name).ok_or_else(|| {
                anyhow::anyhow!(
                    "no built-in scenario `{name}`; the built-ins are: {}",
                    uavtrack_scenarios::builtin_names()
                )
            })?;
            crate::out!("{}", b.toml);
        }
    }
    Ok(ExitCode::SUCCESS)
}
