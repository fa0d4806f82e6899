//! Binary checks: the shared library of this platform loads and exports every function the
//! interfaces it declares require (the standard has every function of an interface
//! exported, capability flags only decide whether it may return an error).

use std::path::{Path, PathBuf};

use crate::ffi::Lib;
use crate::model::Model;
use crate::statics::clause;
use crate::{Category, Check, Status};

const COMMON3: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];
const ME3: &[&str] = &[
    "fmi3InstantiateModelExchange",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];
const CS3: &[&str] =
    &["fmi3InstantiateCoSimulation", "fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep"];
const SE3: &[&str] = &["fmi3InstantiateScheduledExecution", "fmi3ActivateModelPartition"];

const COMMON2: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];
const ME2: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];
const CS2: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The shared library of an interface in an extracted archive.
#[must_use]
pub fn library_path(dir: &Path, m: &Model, model_identifier: &str) -> Option<PathBuf> {
    let v = if m.v3 { uavtrack_master::FmiVersion::V3 } else { uavtrack_master::FmiVersion::V2 };
    let ext = if cfg!(target_os = "macos") {
        "dylib"
    } else if cfg!(windows) {
        "dll"
    } else {
        "so"
    };
    let p = dir
        .join("binaries")
        .join(uavtrack_master::fmu::platform_dir(v)?)
        .join(format!("{model_identifier}.{ext}"));
    p.is_file().then_some(p)
}

/// Runs the binary checks on the extracted archive in `dir`.
#[must_use]
pub fn run(dir: &Path, m: &Model) -> Vec<Check> {
    let mut checks = Vec::new();
    let ifaces = [
        ("CoSimulation", &m.cs, CS3, CS2),
        ("ModelExchange", &m.me, ME3, ME2),
        ("ScheduledExecution", &m.se, SE3, &[][..]),
    ];
    for (what, i, f3, f2) in ifaces {
        let Some(i) = i else { continue };
        let id = format!("binary.{}", what.to_lowercase());
        let mk = |status, message: String| Check {
            id: id.clone(),
            category: Category::Binary,
            status,
            clause: clause(m.v3, "api"),
            message,
        };
        let Some(path) = library_path(dir, m, &i.model_identifier) else {
            checks.push(mk(
                Status::Fail,
                format!(
                    "{what}: no binary {}.<so|dylib|dll> for this platform",
                    i.model_identifier
                ),
            ));
            continue;
        };
        let lib = match Lib::open(&path, m.v3) {
            Ok(l) => l,
            Err(e) => {
                checks.push(mk(Status::Fail, format!("{what}: the binary does not load: {e}")));
                continue;
            }
        };
        let required: Vec<&str> = if m.v3 {
            COMMON3.iter().chain(f3).copied().collect()
        } else {
            COMMON2.iter().chain(f2).copied().collect()
        };
        let missing: Vec<&str> = required.iter().copied().filter(|f| !lib.has(f)).collect();
        checks.push(if missing.is_empty() {
            mk(Status::Pass, format!("{what}: loads, exports all {} functions", required.len()))
        } else {
            mk(
                Status::Fail,
                format!(
                    "{what}: missing {} of {} functions: {}",
                    missing.len(),
                    required.len(),
                    missing.join(", ")
                ),
            )
        });
    }
    checks
}
