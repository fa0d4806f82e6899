//! Trade-study sweeps: a grid over scenario keys ([`grid`]), run in parallel, one row per run.

pub mod grid;
pub mod plot;
pub mod run;

pub use grid::{Axis, Grid, GridError, GridPoint, Shard};
pub use run::{RunResult, SweepSpec, merge_csv, run_sweep, sweep_table};
