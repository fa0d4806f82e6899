//! uavtrack flight logs: the MCAP format ([`format`]), and the `uavtrack` command line
//! ([`cli`]).
//!
//! Architecture invariant: only this crate knows MCAP and polars; the log format is defined
//! once in [`format`] and used by both the recorder and the analyzer.

pub mod cli;
pub mod format;
pub mod record;
pub mod sweep;
