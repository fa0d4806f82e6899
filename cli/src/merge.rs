//! `uavtrack merge`: the per-shard tables of a sweep into one (see
//! [`uavtrack_sweep::merge_csv`]).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;

use uavtrack_analyzer::table::{TableFormat, write_table};

/// Arguments of `uavtrack merge`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The shard tables (`runs-shard-K-of-N.csv`), in any order.
    #[arg(required = true)]
    pub tables: Vec<PathBuf>,
    /// The merged CSV table.
    #[arg(long, short)]
    pub out: PathBuf,
    /// Also write the merged table as Parquet here.
    #[arg(long, value_name = "FILE")]
    pub parquet: Option<PathBuf>,
    /// Draw the sweep plots into this folder.
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Succeed even when runs of the grid are missing (a shard not run yet).
    #[arg(long)]
    pub allow_missing: bool,
}

/// Runs `uavtrack merge`.
///
/// # Errors
/// Unreadable or inconsistent tables, an unwritable output.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (text, missing) = uavtrack_sweep::merge_csv(&args.tables)?;
    std::fs::write(&args.out, &text).with_context(|| format!("writing {}", args.out.display()))?;
    let rows = text.lines().count().saturating_sub(1);
    crate::outln!("{}: {rows} runs from {} tables", args.out.display(), args.tables.len());
    if args.parquet.is_some() || args.plots.is_some() {
        let table =
            uavtrack_analyzer::table::csv::from_csv(&text, &uavtrack_sweep::run::sweep_column_type)
                .with_context(|| format!("reading back {}", args.out.display()))?;
        if let Some(p) = &args.parquet {
            write_table(&table, p, TableFormat::Parquet)?;
            crate::outln!("{}", p.display());
        }
        if let Some(dir) = &args.plots {
            let plots =
                uavtrack_sweep::plot::write_sweep_plots(&table, dir).map_err(anyhow::Error::msg)?;
            crate::outln!("{} plots in {}", plots.len(), dir.display());
        }
    }
    if missing.is_empty() {
        return Ok(ExitCode::SUCCESS);
    }
    let shown: Vec<String> = missing.iter().take(20).map(u64::to_string).collect();
    eprintln!(
        "{} runs of the grid are missing: {}{}",
        missing.len(),
        shown.join(", "),
        if missing.len() > 20 { ", …" } else { "" }
    );
    Ok(if args.allow_missing { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
