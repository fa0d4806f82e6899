//! `uavtrack sweep`: a grid over scenario keys, run in parallel through the FMUs, one row per
//! run (see [`uavtrack_sweep`]).

use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context as _;
use uavtrack_master::SimOptions;

use uavtrack_analyzer::analyze::AnalyzeOptions;
use uavtrack_analyzer::table::{TableFormat, write_table};
use uavtrack_sweep::run::{log_name, table_name};
use uavtrack_sweep::{Axis, Grid, Shard, SweepSpec, run_sweep, sweep_table};

const AFTER_HELP: &str = "\
Examples:
  uavtrack sweep tracking-gimbaled --grid tracker.fov_deg=40:100:20 --grid camera=gimbaled,fixed --out sweeps/fov
  uavtrack sweep tracking-rogue --grid tracker.rejection=on,off --grid seed=1:5:1 --out sweeps/rejection

A grid value list may hold ranges start:stop:step (inclusive). Runs are numbered with the last
--grid varying fastest; --shard K/N runs the runs i with i mod N = K-1, and writes
runs-shard-K-of-N.csv. On a cluster (Slurm job array, 1-based task ids):
  #SBATCH --array=1-8
  uavtrack sweep tracking-gimbaled --grid ... --out sweeps/fov --shard ${SLURM_ARRAY_TASK_ID}/8 --jobs ${SLURM_CPUS_PER_TASK:-1}
then `uavtrack merge sweeps/fov/runs-shard-*.csv --out sweeps/fov/runs.csv --plots sweeps/fov/plots`.
A key named seed (or *seed) is averaged over in the plots.";

/// Arguments of `uavtrack sweep`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = AFTER_HELP)]
pub struct Args {
    /// The base scenario: a built-in name (`uavtrack scenarios`), a TOML file or an SSP
    /// system (`.ssp`).
    pub scenario: String,
    /// One grid axis, `key=v1,v2,…` or `key=start:stop:step` (repeatable; keys as for --set).
    #[arg(long = "grid", value_name = "KEY=VALUES")]
    pub grid: Vec<String>,
    /// Override a base-scenario setting for every run, `key=value` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Output folder (tables, plots, kept logs).
    #[arg(long, short)]
    pub out: PathBuf,
    /// Run only shard K of N of the grid (1 ≤ K ≤ N).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Worker threads (default: all cores).
    #[arg(long, short)]
    pub jobs: Option<usize>,
    /// Keep each run's MCAP log in `<out>/logs/` (default: deleted once scored).
    #[arg(long)]
    pub keep_logs: bool,
    /// Also write the table as Parquet.
    #[arg(long)]
    pub parquet: bool,
    /// Do not draw plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Score from this time on, s (skips the initial climb).
    #[arg(long = "from", value_name = "S", default_value_t = 10.0)]
    pub from_s: f64,
    /// Acquisition grace of a target that has just become valid, s.
    #[arg(long = "grace", value_name = "S", default_value_t = 2.0)]
    pub grace_s: f64,
    /// Shrink the image by this margin for the in-view rule, px.
    #[arg(long = "margin", value_name = "PX", default_value_t = 0.0)]
    pub margin_px: f64,
    /// FMI version of the archives (default: the scenario's).
    #[arg(long, value_parser = ["2", "3"])]
    pub fmi: Option<String>,
    /// Directory holding `fmi3/<id>.fmu` and `fmi2/<id>.fmu`.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
}

/// Builds the spec from the arguments (everything checked before any run starts).
///
/// # Errors
/// Unknown scenario or key, bad grid or shard, a grid value the scenario refuses.
pub fn spec_of(args: &Args) -> anyhow::Result<SweepSpec> {
    let (spec, _) = spec_and_system(args)?;
    Ok(spec)
}

/// [`spec_of`], and what loaded the base scenario (for an SSP: the extracted archive,
/// which must outlive the sweep).
///
/// # Errors
/// As [`spec_of`].
pub fn spec_and_system(args: &Args) -> anyhow::Result<(SweepSpec, crate::system::Loaded)> {
    let loaded = crate::system::load(&args.scenario, args.fmi.as_deref(), &args.sets)?;
    let base = loaded.scenario.clone();
    let axes = args.grid.iter().map(|g| Axis::parse(g)).collect::<Result<Vec<_>, _>>()?;
    let grid = Grid::new(axes)?;
    // Every value of every axis must be accepted by the scenario (fail now, not at run 731).
    for axis in &grid.axes {
        for v in &axis.values {
            base.clone()
                .set(&axis.key, v)
                .with_context(|| format!("grid axis {}: value {v:?}", axis.key))?;
        }
    }
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?.unwrap_or(Shard::ALL);
    let analyze = AnalyzeOptions {
        from_s: args.from_s,
        grace_s: args.grace_s,
        margin_px: args.margin_px,
        ..AnalyzeOptions::default()
    };
    analyze.validate()?;
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZero::get));
    anyhow::ensure!(jobs >= 1, "--jobs must be at least 1");
    let spec = SweepSpec {
        base,
        grid,
        shard,
        jobs,
        sim: SimOptions {
            fmu_dir: args.fmu_dir.clone(),
            software_version: Some(super::simulate::software_version()),
        },
        analyze,
        log_dir: args.out.join("logs"),
        keep_logs: args.keep_logs,
    };
    Ok((spec, loaded))
}

/// Runs `uavtrack sweep`.
///
/// # Errors
/// A bad specification, an unwritable output folder.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (spec, _system) = spec_and_system(&args)?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let n = spec.grid.shard(spec.shard).count() as u64;
    let terminal = std::io::stderr().is_terminal();
    eprintln!(
        "sweep of {}: {} runs in the grid, {} in shard {}/{}, {} worker(s); output {}",
        spec.base.name,
        spec.grid.len(),
        n,
        spec.shard.index,
        spec.shard.count,
        spec.jobs,
        args.out.display()
    );
    let bar = terminal.then(|| {
        let bar = indicatif::ProgressBar::new(n);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{bar:40}] {pos}/{len} runs ({elapsed} elapsed, ~{eta} left) {msg}",
            )
            .expect("a valid template")
            .progress_chars("=> "),
        );
        bar
    });
    let started = Instant::now();
    let results = run_sweep(&spec, &|r| {
        if let Some(b) = &bar {
            b.inc(1);
            if r.status != "ok" {
                b.println(format!("{}: {}", r.point, r.status));
            }
        } else if r.status != "ok" {
            eprintln!("{}: {}", r.point, r.status);
        }
    })
    .with_context(|| format!("creating {}", spec.log_dir.display()))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if !spec.keep_logs {
        let _ = std::fs::remove_dir(&spec.log_dir);
    }
    let wall = started.elapsed().as_secs_f64();
    let simulated: f64 = results.iter().map(|r| r.simulated_s).sum();
    let failed = results.iter().filter(|r| r.status != "ok").count();

    let table = sweep_table(&spec.base, &spec.grid, &results)?;
    let csv = args.out.join(table_name(spec.shard, "csv"));
    write_table(&table, &csv, TableFormat::Csv)?;
    let mut written = vec![csv.display().to_string()];
    if args.parquet {
        let pq = args.out.join(table_name(spec.shard, "parquet"));
        write_table(&table, &pq, TableFormat::Parquet)?;
        written.push(pq.display().to_string());
    }
    if spec.keep_logs {
        written.push(format!("{}/{}…", spec.log_dir.display(), log_name(0)));
    }
    if !args.no_plots && spec.shard == Shard::ALL {
        let plots = uavtrack_sweep::plot::write_sweep_plots(&table, &args.out.join("plots"))
            .map_err(anyhow::Error::msg)?;
        if !plots.is_empty() {
            written.push(format!("{} plots in {}/plots", plots.len(), args.out.display()));
        }
    }
    crate::outln!(
        "{} runs ({} failed) in {:.1} s wall, {:.0} s simulated ({:.0}x real time overall); wrote {}",
        results.len(),
        failed,
        wall,
        simulated,
        simulated / wall.max(1e-9),
        written.join(", ")
    );
    Ok(if failed == 0 { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
