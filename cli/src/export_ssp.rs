//! `uavtrack export-ssp`: a scenario (built-in or file, after `--set`) written as an SSP 1.0
//! archive (`uavtrack-ssp`): the FMUs inside, every connection, every parameter the run would
//! set, units, the default experiment. The same scenario gives the same bytes.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use uavtrack_master::SimOptions;

/// Arguments of `uavtrack export-ssp`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A built-in scenario name (see `uavtrack scenarios`) or a scenario TOML file.
    pub scenario: String,
    /// The `.ssp` archive to write.
    #[arg(long, short)]
    pub out: PathBuf,
    /// Override a scenario setting, `key=value` (repeatable; keys in `uavtrack simulate --help`).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// FMI version of the archives put inside (default: the scenario's, normally 3).
    #[arg(long, value_parser = ["2", "3"])]
    pub fmi: Option<String>,
    /// Stepping order recorded for the uavtrack master (`stepping` key); other SSP tools
    /// use their own.
    #[arg(long, value_parser = ["gauss-seidel", "jacobi"])]
    pub stepping: Option<String>,
    /// Directory holding `fmi3/<id>.fmu` and `fmi2/<id>.fmu`.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
}

/// Runs `uavtrack export-ssp`.
///
/// # Errors
/// Unknown scenario or key, an FMU that cannot be found or read, a write error.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    anyhow::ensure!(
        !crate::system::is_ssp(&args.scenario),
        "{} is an SSP already: export-ssp takes a scenario (built-in or TOML)",
        args.scenario
    );
    let mut loaded = crate::system::load(&args.scenario, args.fmi.as_deref(), &args.sets)?;
    if let Some(s) = &args.stepping {
        loaded.scenario.set("stepping", s)?;
    }
    let options = SimOptions { fmu_dir: args.fmu_dir.clone(), software_version: None };
    let bytes =
        uavtrack_ssp::export(&loaded.scenario, &options, &crate::simulate::software_version())
            .with_context(|| format!("exporting {}", loaded.scenario.name))?;
    let mut partial = args.out.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    partial.push(".partial");
    let partial = args.out.with_file_name(partial);
    std::fs::write(&partial, &bytes).with_context(|| format!("writing {}", partial.display()))?;
    std::fs::rename(&partial, &args.out)
        .with_context(|| format!("renaming {} to {}", partial.display(), args.out.display()))?;
    crate::outln!(
        "{}: SSP 1.0 of {} ({} instances, FMI {}), {:.0} kB",
        args.out.display(),
        loaded.scenario.name,
        loaded.scenario.instances.len(),
        loaded.scenario.fmi_version.as_str(),
        bytes.len() as f64 / 1000.0
    );
    Ok(ExitCode::SUCCESS)
}
