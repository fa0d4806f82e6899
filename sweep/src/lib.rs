//! Trade-study sweeps: a grid over scenario keys ([`grid`]), run in parallel, one row per run.
//!
//! Each run goes through the same master and recorder as `uavtrack simulate` and the same
//! `analyze_file` as `uavtrack analyze` ([`run`]). What it must not know: the command line
//! (no clap, anyhow or progress bars: the CLI draws progress from the `on_done` callback).

pub mod grid;
pub mod plot;
pub mod run;

pub use grid::{Axis, Grid, GridError, GridPoint, Shard};
pub use run::{RunResult, SweepSpec, merge_csv, run_sweep, sweep_table};
