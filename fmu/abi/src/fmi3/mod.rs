//! FMI 3.0: the types of `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h`, the version
//! string of `fmi3Functions.h`. See the crate docs for the representation.
//!
//! Every `fmi3…TYPE` is the type of the exported C function of the same name without the
//! `TYPE` suffix (`fmi3DoStepTYPE` is the type of `fmi3DoStep`).

use core::ffi::{CStr, c_char, c_uint, c_void};

mod interfaces;
mod values;

pub use interfaces::*;
pub use values::*;

// ------------------------------------------------------------------ platform types

/// Pointer to an FMU instance (opaque to the importer).
pub type fmi3Instance = *mut c_void;
/// Pointer to the importer's environment of an instance, handed back in every callback.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Pointer to an FMU state saved by `fmi3GetFMUState`.
pub type fmi3FMUState = *mut c_void;
/// Handle of the value of a variable.
pub type fmi3ValueReference = u32;
/// Single-precision floating point.
pub type fmi3Float32 = f32;
/// Double-precision floating point.
pub type fmi3Float64 = f64;
/// 8-bit signed integer.
pub type fmi3Int8 = i8;
/// 8-bit unsigned integer.
pub type fmi3UInt8 = u8;
/// 16-bit signed integer.
pub type fmi3Int16 = i16;
/// 16-bit unsigned integer.
pub type fmi3UInt16 = u16;
/// 32-bit signed integer.
pub type fmi3Int32 = i32;
/// 32-bit unsigned integer.
pub type fmi3UInt32 = u32;
/// 64-bit signed integer.
pub type fmi3Int64 = i64;
/// 64-bit unsigned integer.
pub type fmi3UInt64 = u64;
/// C `bool`; see [`fmi3True`] and [`fmi3False`].
pub type fmi3Boolean = bool;
/// One character of a string.
pub type fmi3Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi3String = *const fmi3Char;
/// Smallest addressable unit of the machine.
pub type fmi3Byte = u8;
/// Binary data; its length travels separately.
pub type fmi3Binary = *const fmi3Byte;
/// C `bool`; see [`fmi3ClockActive`] and [`fmi3ClockInactive`].
pub type fmi3Clock = bool;

/// `fmi3True` (C: `true`).
pub const fmi3True: fmi3Boolean = true;
/// `fmi3False` (C: `false`).
pub const fmi3False: fmi3Boolean = false;
/// `fmi3ClockActive` (C: `true`).
pub const fmi3ClockActive: fmi3Clock = true;
/// `fmi3ClockInactive` (C: `false`).
pub const fmi3ClockInactive: fmi3Clock = false;

/// `fmi3Version`, what `fmi3GetVersion` returns: `"3.0"`.
pub const fmi3Version: &CStr = c"3.0";

// ------------------------------------------------------------------ enumerations

/// Status returned by the functions (C `enum`).
pub type fmi3Status = c_uint;
/// All well.
pub const fmi3OK: fmi3Status = 0;
/// Something to look at; the results are usable.
pub const fmi3Warning: fmi3Status = 1;
/// The call did not succeed; the instance is unchanged and may be used further.
pub const fmi3Discard: fmi3Status = 2;
/// The call failed; only reset, set FMU state or free are allowed afterwards.
pub const fmi3Error: fmi3Status = 3;
/// The instance (and possibly every instance of the FMU) is beyond repair.
pub const fmi3Fatal: fmi3Status = 4;

/// Kind of a dependency between variables (C `enum`).
pub type fmi3DependencyKind = c_uint;
/// Independent.
pub const fmi3Independent: fmi3DependencyKind = 0;
/// Constant factor.
pub const fmi3Constant: fmi3DependencyKind = 1;
/// Fixed factor (changes only during initialization).
pub const fmi3Fixed: fmi3DependencyKind = 2;
/// Tunable factor (changes only at events).
pub const fmi3Tunable: fmi3DependencyKind = 3;
/// Discrete factor (changes only at events).
pub const fmi3Discrete: fmi3DependencyKind = 4;
/// Any dependency.
pub const fmi3Dependent: fmi3DependencyKind = 5;

/// Qualifier of a clock interval (C `enum`).
pub type fmi3IntervalQualifier = c_uint;
/// The interval is not yet known.
pub const fmi3IntervalNotYetKnown: fmi3IntervalQualifier = 0;
/// The interval is unchanged since the last call.
pub const fmi3IntervalUnchanged: fmi3IntervalQualifier = 1;
/// The interval changed.
pub const fmi3IntervalChanged: fmi3IntervalQualifier = 2;

// ------------------------------------------------------------------ callbacks

/// Log message callback of the importer: environment, status, category, message.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// Scheduled Execution: a clock ticked.
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;

/// Co-Simulation: an intermediate update point inside a step.
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

/// Scheduled Execution: enter a critical section.
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// Scheduled Execution: leave a critical section.
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

// ------------------------------------------------------------------ common functions

/// `fmi3GetVersion`: the FMI version of the header the binary was compiled with.
pub type fmi3GetVersionTYPE = Option<unsafe extern "C" fn() -> *const c_char>;

/// `fmi3SetDebugLogging`: switches debug logging on or off, for all or some categories.
pub type fmi3SetDebugLoggingTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
    ) -> fmi3Status,
>;

/// `fmi3InstantiateModelExchange`: a new Model Exchange instance, or null.
pub type fmi3InstantiateModelExchangeTYPE = Option<
    unsafe extern "C" fn(
        instanceName: fmi3String,
        instantiationToken: fmi3String,
        resourcePath: fmi3String,
        visible: fmi3Boolean,
        loggingOn: fmi3Boolean,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: fmi3LogMessageCallback,
    ) -> fmi3Instance,
>;

/// `fmi3InstantiateCoSimulation`: a new Co-Simulation instance, or null.
pub type fmi3InstantiateCoSimulationTYPE = Option<
    unsafe extern "C" fn(
        instanceName: fmi3String,
        instantiationToken: fmi3String,
        resourcePath: fmi3String,
        visible: fmi3Boolean,
        loggingOn: fmi3Boolean,
        eventModeUsed: fmi3Boolean,
        earlyReturnAllowed: fmi3Boolean,
        requiredIntermediateVariables: *const fmi3ValueReference,
        nRequiredIntermediateVariables: usize,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: fmi3LogMessageCallback,
        intermediateUpdate: fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance,
>;

/// `fmi3InstantiateScheduledExecution`: a new Scheduled Execution instance, or null.
pub type fmi3InstantiateScheduledExecutionTYPE = Option<
    unsafe extern "C" fn(
        instanceName: fmi3String,
        instantiationToken: fmi3String,
        resourcePath: fmi3String,
        visible: fmi3Boolean,
        loggingOn: fmi3Boolean,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: fmi3LogMessageCallback,
        clockUpdate: fmi3ClockUpdateCallback,
        lockPreemption: fmi3LockPreemptionCallback,
        unlockPreemption: fmi3UnlockPreemptionCallback,
    ) -> fmi3Instance,
>;

/// `fmi3FreeInstance`: releases an instance.
pub type fmi3FreeInstanceTYPE = Option<unsafe extern "C" fn(instance: fmi3Instance)>;

/// `fmi3EnterInitializationMode`: tolerance, start time and optional stop time.
pub type fmi3EnterInitializationModeTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) -> fmi3Status,
>;

/// `fmi3ExitInitializationMode`.
pub type fmi3ExitInitializationModeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3EnterEventMode`.
pub type fmi3EnterEventModeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3Terminate`.
pub type fmi3TerminateTYPE = Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3Reset`: back to the state right after instantiation.
pub type fmi3ResetTYPE = Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;
