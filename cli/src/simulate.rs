//! `uavtrack simulate`: runs a scenario (or an SSP system, [`crate::system`]) through the FMUs (the co-simulation master of
//! `uavtrack-master`) and writes an MCAP flight log ([`uavtrack_recorder::McapRecorder`]).
//!
//! The log is written to `<out>.partial` and renamed to `<out>` when the run has finished,
//! so a failed run never leaves a truncated file under the requested name. A progress bar is
//! drawn on stderr only when stderr is a terminal; the one-line summary goes to stdout.

use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context as _;
use uavtrack_master::{SimOptions, Simulation};

use uavtrack_recorder::{McapRecorder, RecorderOptions};

/// The `--set` keys, for `--help`.
fn keys_help() -> String {
    let mut s = String::from("Keys of --set (and of a scenario file's [settings] table):\n");
    for k in uavtrack_scenarios::keys() {
        let unit = if k.unit == "-" { String::new() } else { format!(" [{}]", k.unit) };
        let _ = writeln!(
            s,
            "  {}{unit} = {}  (default {})\n      {}",
            k.key, k.values, k.default, k.description
        );
    }
    s.push_str(
        "\nThe FMUs are looked up in --fmu-dir, else $UAVTRACK_FMU_DIR, else target/fmu of this \
         build; `cargo xtask fmu --release` builds them.\nBuilt-in scenarios: `uavtrack scenarios`.",
    );
    s
}

/// Arguments of `uavtrack simulate`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = keys_help())]
pub struct Args {
    /// A built-in scenario name (see `uavtrack scenarios`), a scenario TOML file, or an SSP
    /// system (`.ssp`, e.g. from `uavtrack export-ssp` or another SSP tool).
    pub scenario: String,
    /// The MCAP log to write.
    #[arg(long, short)]
    pub out: PathBuf,
    /// Override a scenario setting, `key=value` (repeatable; keys in `--help`).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// FMI version of the archives to load (default: the scenario's, normally 3).
    #[arg(long, value_parser = ["2", "3"])]
    pub fmi: Option<String>,
    /// Order of a macro step: `gauss-seidel` (default: in declared order, each instance sees
    /// the outputs of those before it) or `jacobi` (every instance from the previous step's
    /// outputs, as most other masters); the `stepping` key.
    #[arg(long, value_parser = ["gauss-seidel", "jacobi"])]
    pub stepping: Option<String>,
    /// Directory holding `fmi3/<id>.fmu` and `fmi2/<id>.fmu`.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
    /// Log every topic at every macro step (default: 20 Hz state, 10 Hz targets and scene).
    #[arg(long)]
    pub full_rate: bool,
}

/// The software version recorded in logs.
#[must_use]
pub fn software_version() -> String {
    format!("uavtrack {}", env!("CARGO_PKG_VERSION"))
}

/// Runs `uavtrack simulate`.
///
/// # Errors
/// Unknown scenario or key, bad value, missing file or FMU, an FMU failure, a write error.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut loaded = crate::system::load(&args.scenario, args.fmi.as_deref(), &args.sets)?;
    if let Some(s) = &args.stepping {
        loaded.scenario.set("stepping", s)?;
    }
    let scenario = &loaded.scenario;
    let options =
        SimOptions { fmu_dir: args.fmu_dir.clone(), software_version: Some(software_version()) };
    let sim = Simulation::new(scenario, &options)?;

    let partial = partial_path(&args.out);
    let mut recorder = McapRecorder::create(
        &partial,
        if args.full_rate { RecorderOptions::full_rate() } else { RecorderOptions::default() },
    )?;
    if let Some(source) = loaded.source.clone() {
        recorder = recorder.with_source(source);
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(1000);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {prefix} [{bar:40}] {percent:>3} % ({elapsed} elapsed, ~{eta} left)",
            )
            .expect("a valid template")
            .progress_chars("=> "),
        );
        bar.set_prefix(scenario.name.clone());
        bar
    });
    let started = Instant::now();
    let result = sim.run(&mut recorder, &mut |fraction| {
        if let Some(b) = &bar {
            b.set_position((fraction * 1000.0).round() as u64);
        }
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let summary = match result {
        Ok(s) => s,
        Err(e) => {
            drop(recorder);
            let _ = std::fs::remove_file(&partial);
            return Err(e).context(format!("simulating {}", scenario.name));
        }
    };
    let wall_s = started.elapsed().as_secs_f64();
    drop(recorder);
    std::fs::rename(&partial, &args.out)
        .with_context(|| format!("renaming {} to {}", partial.display(), args.out.display()))?;
    let bytes = std::fs::metadata(&args.out).map(|m| m.len()).unwrap_or(0);
    crate::outln!(
        "{}: {} samples, {} s simulated in {:.2} s wall ({:.1}x real time), {} ({:.0} kB)",
        args.out.display(),
        summary.samples,
        summary.stop_time_s,
        wall_s,
        summary.stop_time_s / wall_s.max(1e-9),
        scenario.name,
        bytes as f64 / 1000.0
    );
    Ok(ExitCode::SUCCESS)
}

fn partial_path(out: &std::path::Path) -> PathBuf {
    let mut name = out.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    name.push(".partial");
    out.with_file_name(name)
}
