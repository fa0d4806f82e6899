//! The project's FMI co-simulation master (import side).
//!
//! Loads `.fmu` archives (FMI 3.0 or 2.0) exactly as any FMI master would, wires outputs to
//! inputs from a scenario, sets parameters, steps each FMU at its own communication period and
//! hands every sample to a [`Sink`]. It knows FMI, not MCAP: the flight-log recorder is a
//! [`Sink`] provided by the `uavtrack-recorder` crate. It never links an FMU crate.
//!
//! - [`scenario`]: the TOML scenario format, its own `--set` keys and the [`scenario::KeyHook`]
//!   that adds a project's, seeds.
//! - [`locate`]: where an instance's `.fmu` is found.
//! - [`fmu`]: one instance through the master's own importer (the archive extracted with
//!   `zip`, the modelDescription read with `roxmltree`, the binary loaded with `libloading`,
//!   the functions typed by `uavtrack-fmi-abi`), typed errors with the FMU's log messages.
//!   Its `ffi` submodule is the master's only `unsafe` code.
//! - [`sim`]: building and stepping (the documented Gauss–Seidel or Jacobi order),
//!   [`Simulation`].
//! - [`sink`]: the contract with recorders; [`csv`]: a CSV sink and an in-memory sink.
//!
//! ```no_run
//! use uavtrack_master::{Scenario, SimOptions, Simulation, csv::CsvSink};
//! let text = std::fs::read_to_string("my-scenario.toml")?;
//! let mut scenario = Scenario::from_toml(&text, "my-scenario.toml", None, None)?;
//! scenario.apply_sets(&["duration_s=10", "vehicle.mass_kg=1.2"])?;
//! let sim = Simulation::new(&scenario, &SimOptions::default())?;
//! let mut sink = CsvSink::new(std::io::stdout().lock());
//! sim.run(&mut sink, &mut |fraction| eprint!("\r{:.0} %", 100.0 * fraction))?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # What the master must not know
//!
//! The project's FMUs, their variable names, its scenarios and its shortcut keys: those are
//! data of `uavtrack-scenarios`, which hands its keys to the scenario parser through a
//! [`scenario::KeyHook`]. The master knows FMI and its own scenario format only.

pub mod csv;
pub mod fmu;
pub mod locate;
pub mod scenario;
pub mod sim;
pub mod sink;

pub use fmu::{FmiVersion, FmuError, LogMessage};
pub use scenario::{KeyHook, Keys, ParameterScale, Scenario, ScenarioError, Stepping};
pub use sim::{
    MasterError, RunSummary, SimOptions, Simulation, expand_connection, resolved_parameters, run,
};
pub use sink::{FmuInfo, InputSource, RunInfo, Sink, SinkError, Snapshot, Value};
