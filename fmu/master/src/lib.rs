//! The project's FMI co-simulation master (import side).
//!
//! Loads `.fmu` archives (FMI 3.0 or 2.0) exactly as any FMI master would, wires outputs to
//! inputs from a scenario, sets parameters, steps each FMU at its own communication period and
//! hands every sample to a [`Sink`]. It knows FMI, not MCAP: the flight-log recorder is a
//! [`Sink`] provided by the analyzer crate.

pub mod sink;

pub use sink::{FmuInfo, RunInfo, Sink, SinkError, Snapshot, Value};
