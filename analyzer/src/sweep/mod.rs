//! Trade-study sweeps: a grid over scenario keys ([`grid`]), run in parallel, one row per run.

pub mod grid;

pub use grid::{Axis, Grid, GridError, GridPoint, Shard};
