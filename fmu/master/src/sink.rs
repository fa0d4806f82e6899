//! The contract between the master and whatever records a run (the MCAP recorder of the
//! `uavtrack-recorder` crate, a CSV writer, a test's collector).
//!
//! Call order: [`Sink::start`] once after every FMU is initialized, then [`Sink::sample`] at
//! t = 0 and after every macro step (strictly increasing times), then [`Sink::finish`] once.
//! An error from the sink stops the run and is reported with the time it happened.

use std::collections::BTreeMap;

use crate::fmu::FmiVersion;

/// One variable value as read from an FMU (FMI 3.0 Float64/Int32/Boolean/String, FMI 2.0
/// Real/Integer/Boolean/String).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A real (Float64 / Real).
    Real(f64),
    /// An integer (Int32 / Integer / Enumeration).
    Int(i64),
    /// A boolean.
    Bool(bool),
    /// A string.
    Str(String),
}

impl Value {
    /// The value as f64 (booleans 0/1, integers converted); `None` for strings.
    #[must_use]
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Real(v) => Some(*v),
            Value::Int(v) => Some(*v as f64),
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::Str(_) => None,
        }
    }

    /// The value as bool (non-zero numbers are true); `None` for strings.
    #[must_use]
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Bool(b) => Some(*b),
            Value::Int(v) => Some(*v != 0),
            Value::Real(v) => Some(*v != 0.0),
            Value::Str(_) => None,
        }
    }

    /// The value as i64 (booleans 0/1; reals only when integral); `None` otherwise.
    #[must_use]
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Value::Int(v) => Some(*v),
            Value::Bool(b) => Some(i64::from(*b)),
            Value::Real(v) if v.fract() == 0.0 && v.abs() < 9.0e15 => Some(*v as i64),
            _ => None,
        }
    }

    /// The value in the text form used in logs and scenario files (reals in Rust's shortest
    /// round-trip form, booleans `true`/`false`).
    #[must_use]
    pub fn to_text(&self) -> String {
        match self {
            Value::Real(v) => format!("{v:?}"),
            Value::Int(v) => v.to_string(),
            Value::Bool(b) => b.to_string(),
            Value::Str(s) => s.clone(),
        }
    }
}

/// One loaded FMU instance, as the log's metadata describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuInfo {
    /// Instance name in the scenario (e.g. `vehicle`, `tracker`, `teach`).
    pub instance: String,
    /// The FMU's model identifier / model name (e.g. `multirotor`).
    pub model_identifier: String,
    /// The FMI version of the archive loaded.
    pub fmi_version: FmiVersion,
    /// FMI 3.0 instantiationToken or FMI 2.0 guid.
    pub instantiation_token: String,
    /// Path of the `.fmu` archive that was loaded.
    pub path: String,
    /// Communication step of this instance, s.
    pub step_s: f64,
    /// Every parameter value set (and every parameter's start value otherwise), by name,
    /// after initialization.
    pub parameters: BTreeMap<String, Value>,
    /// Every input variable, by name, with where its value comes from during the run.
    pub inputs: BTreeMap<String, InputSource>,
}

/// Where an input of an instance gets its value during a run.
#[derive(Clone, Debug, PartialEq)]
pub enum InputSource {
    /// A constant input of the scenario, set before initialization and never changed.
    Constant(Value),
    /// Driven by an output, `instance.variable`, at every step.
    Connection(String),
    /// Neither: the FMU keeps its start value, as the modelDescription writes it (`None`:
    /// the modelDescription gives none).
    Start(Option<String>),
}

/// What a sink learns before the first sample.
#[derive(Clone, Debug, PartialEq)]
pub struct RunInfo {
    /// Scenario name (built-in name or the file's stem).
    pub scenario_name: String,
    /// Scenario kind, as the scenario names it (the master does not interpret it; a
    /// recorder may choose its channels from it).
    pub scenario_kind: String,
    /// The resolved scenario (after every `--set`) as TOML text; attached to the log.
    pub scenario_toml: String,
    /// Master seed of the scenario.
    pub seed: u64,
    /// Start and stop time, s.
    pub start_time_s: f64,
    /// Stop time, s.
    pub stop_time_s: f64,
    /// Macro step of the master, s.
    pub step_s: f64,
    /// Version of the software that ran the simulation.
    pub software_version: String,
    /// Every FMU instance, in stepping order.
    pub fmus: Vec<FmuInfo>,
}

/// The outputs of every instance at one communication point.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// Simulation time, s.
    pub time_s: f64,
    /// instance name → (output variable name → value). Every output variable of every
    /// instance is present.
    pub outputs: BTreeMap<String, BTreeMap<String, Value>>,
}

impl Snapshot {
    /// One output of one instance.
    #[must_use]
    pub fn get(&self, instance: &str, variable: &str) -> Option<&Value> {
        self.outputs.get(instance)?.get(variable)
    }

    /// One real (or integer/boolean) output as f64.
    #[must_use]
    pub fn real(&self, instance: &str, variable: &str) -> Option<f64> {
        self.get(instance, variable)?.as_f64()
    }
}

/// A sink's error: a message (the sink's own typed error, formatted) and whether the run
/// should stop (always, for now).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct SinkError(pub String);

/// Receives a run: see the module docs for the call order.
pub trait Sink {
    /// Called once, after every FMU is initialized and before the first sample.
    ///
    /// # Errors
    /// Whatever the sink cannot do (e.g. the output file cannot be written).
    fn start(&mut self, info: &RunInfo) -> Result<(), SinkError>;
    /// Called at t = start and after each macro step.
    ///
    /// # Errors
    /// A write failure, or a snapshot the sink cannot record (missing variable).
    fn sample(&mut self, snapshot: &Snapshot) -> Result<(), SinkError>;
    /// Called once at the end of a successful run (flush, write the summary).
    ///
    /// # Errors
    /// A write failure.
    fn finish(&mut self) -> Result<(), SinkError>;
}
