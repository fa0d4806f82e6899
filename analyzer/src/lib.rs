//! uavtrack flight logs: the MCAP format ([`format`]), reading any MCAP file in bounded
//! memory ([`read`], [`decode`], [`info`]), the analyzer that scores tracking and servo runs
//! from ground truth ([`analyze`], [`mapping`]), its tables ([`table`]) and plots ([`plot`]),
//! and the `uavtrack` command line ([`cli`]).
//!
//! Architecture invariant: only this crate knows MCAP and the table formats (its own CSV and
//! Parquet code, [`table`]); the log format is defined
//! once in [`format`] and used by both the recorder and the analyzer. The analyzer never
//! trusts a controller's claims where truth allows recomputing them.

pub mod analyze;
pub mod cli;
pub mod decode;
pub mod format;
pub mod info;
pub mod mapping;
pub mod plot;
pub mod read;
pub mod record;
pub mod sweep;
pub mod table;
pub mod testlog;
