//! The FMI 3.0 and FMI 2.0 export layer of uavtrack: the one crate of the workspace
//! with `unsafe` FFI. A model author writes safe Rust — a field-bound variable table
//! ([`FmuModel::FIELDS`], a `const` slice of [`Field`]s: name, explicit value
//! reference, metadata and the accessor of the model field, see [`fields`]) and an
//! [`FmuModel`] implementation without getters or setters of its own — and calls
//! [`export_fmu!`] once in a cdylib crate; the shared library then exports every C
//! function of FMI 3.0 *and* FMI 2.0 (Co-Simulation, and Model Exchange where the
//! model offers it), and [`model_description_fmi3`] / [`model_description_fmi2`]
//! generate the matching `modelDescription.xml` from the same table. Model calls fail
//! with a [`ModelError`].
//!
//! This crate must not depend on the models (`uavtrack-models`) or on anything but
//! the project's FMI C declarations (`uavtrack-fmi-abi`, checked against the official
//! headers by a drift test) and std; the FMU crates depend on it. Building it needs only
//! the Rust toolchain.
//!
//! # The state machine
//!
//! Each instance is in one [`State`]: `Instantiated` → (enter initialization)
//! `InitializationMode` → (exit initialization) `StepMode` for Co-Simulation, or
//! `EventMode` ⇄ `ContinuousTimeMode` for Model Exchange → (terminate)
//! `Terminated`. Reset returns to `Instantiated` with the start values from any
//! state. Every entry point has an allowed-state set; a call outside it logs
//! "illegal call sequence: fmi3X in state Y" and returns Error.
//!
//! **Every call that returns Error puts the instance into the `Error` state**
//! (FMI 3.0 §2.2.3: after Error only getters for diagnosis, set FMU state,
//! reset and free are allowed); from there a master can restore a saved FMU state or
//! reset. Discard (FMI 2.0 status queries without an answer, a step after which the
//! model asks to terminate) does not change the state.
//!
//! # Guarantees at the boundary
//!
//! - Each exported function is a one-line shim; its body runs under
//!   `catch_unwind`. A panic is logged with its message, puts the instance into
//!   Error and returns Error. Nothing aborts the host.
//! - Null instance pointers, null arrays with nonzero length, misaligned pointers,
//!   length mismatches, unknown value references and type mismatches are errors,
//!   never dereferenced.
//! - Setters check the state against causality/variability, finiteness and
//!   `[min, max]` for every value before storing any; on error nothing changes and
//!   the message names the variable and the value.
//! - Parameters are validated together in [`FmuModel::exit_initialization`].
//! - String getters return pointers valid until the next string getter call.
//! - Co-Simulation: `fmi3DoStep(t, h)` requires `t` to equal the FMU time within
//!   [`TIME_TOLERANCE`] (relative), refuses mismatches with a logged Error, and sets
//!   the new time to `t + h` (the master's communication point plus the step, never
//!   an FMU-side running sum); variable step sizes are accepted.
//! - FMU state: get/set clone the model and the layer state; serialization is a
//!   versioned, checksummed byte format ([`Instance::serialize_snapshot`]); garbage
//!   is refused with an Error, never a panic, and so is a state larger than
//!   [`MAX_SERIALIZED_STATE_BYTES`] (1 GiB), before any of its bytes is read. A state belongs to the instance that
//!   made it (a foreign or freed pointer is an Error, never dereferenced), and
//!   `freeInstance` frees those the master did not.
//! - No global state: many instances per process, on different threads. Nothing
//!   outlives `freeInstance` — not even a table cached in a static — since a master
//!   may unload the library after every instance (feature `leak-check` tests it).
//! - Logging: Error messages are always delivered to the callback; others only
//!   with debug logging on and their category enabled (see [`log`]).
//!
//! # Example
//!
//! See the `uavtrack-fmu-demo` crate (a first-order lag) for a complete model.

// This is the one FFI crate of the workspace: `unsafe` is confined to `ffi`,
// `ffi3`, `ffi2`, the logger call and the shims emitted by `export_fmu!`.
#![allow(unsafe_code)]

pub mod bytes;
mod description;
mod export;
pub mod ffi;
pub mod ffi2;
pub mod ffi3;
pub mod fields;
mod instance;
#[cfg(feature = "leak-check")]
pub mod leakcheck;
pub mod log;
mod model;
mod table;

pub use bytes::ByteReader;
pub use description::{
    assert_descriptions_current, committed_descriptions, describe_main, model_description_fmi2,
    model_description_fmi3, xml_escape,
};
pub use ffi::decode_file_uri;
pub use fields::{Access, Array, Field};
pub use instance::{
    Instance, MAX_SERIALIZED_STATE_BYTES, Snapshot, State, StateSet, TIME_TOLERANCE, panic_message,
};
pub use log::{LogRecord, Logger, Status};
pub use model::{
    Causality, DefaultExperiment, FmiVersion, FmuModel, Initial, InstantiateContext, InterfaceType,
    LogCategory, ModelError, ModelInfo, STANDARD_LOG_CATEGORIES, Start, StepOutcome, ValueRef,
    VarType, Variability, Variable,
};
pub use table::{KNOWN_UNITS, UnitDef, find_unit, validate_table};

#[doc(hidden)]
pub use uavtrack_fmi_abi as __sys;

#[cfg(test)]
mod tests;
