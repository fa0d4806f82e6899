//! FMI 2.0.4: the types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`, the version
//! string of `fmi2Functions.h`. See the crate docs for the representation.
//!
//! Every `fmi2…TYPE` is the type of the exported C function of the same name without the
//! `TYPE` suffix (`fmi2DoStepTYPE` is the type of `fmi2DoStep`).

use core::ffi::{CStr, c_char, c_int, c_uint, c_void};

// ------------------------------------------------------------------ platform types

/// Pointer to an FMU instance (opaque to the importer).
pub type fmi2Component = *mut c_void;
/// Pointer to the importer's environment of an instance, handed back in every callback.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Pointer to an FMU state saved by `fmi2GetFMUstate`.
pub type fmi2FMUstate = *mut c_void;
/// Handle of the value of a variable (C `unsigned int`).
pub type fmi2ValueReference = c_uint;
/// Real (C `double`).
pub type fmi2Real = f64;
/// Integer (C `int`).
pub type fmi2Integer = c_int;
/// Boolean (C `int`); see [`fmi2True`] and [`fmi2False`].
pub type fmi2Boolean = c_int;
/// One character of a string.
pub type fmi2Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi2String = *const fmi2Char;
/// One byte of a serialized FMU state (C `char`).
pub type fmi2Byte = c_char;

/// `fmi2TypesPlatform`, what `fmi2GetTypesPlatform` returns: `"default"`.
pub const fmi2TypesPlatform: &CStr = c"default";
/// `fmi2True` (C: `1`).
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False` (C: `0`).
pub const fmi2False: fmi2Boolean = 0;
/// `fmi2Version`, what `fmi2GetVersion` returns: `"2.0"`.
pub const fmi2Version: &CStr = c"2.0";

// ------------------------------------------------------------------ enumerations

/// Status returned by the functions (C `enum`).
pub type fmi2Status = c_uint;
/// All well.
pub const fmi2OK: fmi2Status = 0;
/// Something to look at; the results are usable.
pub const fmi2Warning: fmi2Status = 1;
/// The call did not succeed (a step was not done); the instance may be used further.
pub const fmi2Discard: fmi2Status = 2;
/// The call failed; the instance must be freed or reset.
pub const fmi2Error: fmi2Status = 3;
/// Every instance of the FMU is beyond repair.
pub const fmi2Fatal: fmi2Status = 4;
/// An asynchronous `fmi2DoStep` is still running.
pub const fmi2Pending: fmi2Status = 5;

/// Interface an instance is created for (C `enum`).
pub type fmi2Type = c_uint;
/// Model Exchange.
pub const fmi2ModelExchange: fmi2Type = 0;
/// Co-Simulation.
pub const fmi2CoSimulation: fmi2Type = 1;

/// Which status `fmi2Get…Status` is asked for (C `enum`).
pub type fmi2StatusKind = c_uint;
/// The status of an asynchronous `fmi2DoStep` (`fmi2GetStatus`).
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// A text about a pending step (`fmi2GetStringStatus`).
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// End time of the last successful step (`fmi2GetRealStatus`).
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// Whether the slave wants to terminate (`fmi2GetBooleanStatus`).
pub const fmi2Terminated: fmi2StatusKind = 3;

// ------------------------------------------------------------------ callbacks and structs

/// Log message callback of the importer: environment, instance name, status, category and
/// a `printf` format followed by its arguments (C-variadic).
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;

/// Memory allocation callback (`calloc` semantics).
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;

/// Memory release callback (`free` semantics).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;

/// Co-Simulation: an asynchronous step finished.
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// The callbacks an importer hands to `fmi2Instantiate` (C struct; the FMU may keep a copy).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Log messages.
    pub logger: fmi2CallbackLogger,
    /// Allocation.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Release.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// End of an asynchronous step (may be null).
    pub stepFinished: fmi2StepFinished,
    /// Passed back as the first argument of every callback.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// What `fmi2NewDiscreteStates` reports (C struct).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct fmi2EventInfo {
    /// Another event iteration is needed.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The model asks to stop.
    pub terminateSimulation: fmi2Boolean,
    /// The nominal values of the states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The values of the states changed.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// [`fmi2EventInfo::nextEventTime`] is meaningful.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event.
    pub nextEventTime: fmi2Real,
}

// ------------------------------------------------------------------ common functions

/// `fmi2GetTypesPlatform`: [`fmi2TypesPlatform`] of the header the binary was compiled with.
pub type fmi2GetTypesPlatformTYPE = Option<unsafe extern "C" fn() -> *const c_char>;

/// `fmi2GetVersion`: [`fmi2Version`] of the header the binary was compiled with.
pub type fmi2GetVersionTYPE = Option<unsafe extern "C" fn() -> *const c_char>;

/// `fmi2SetDebugLogging`: switches debug logging on or off, for all or some categories.
pub type fmi2SetDebugLoggingTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) -> fmi2Status,
>;

/// `fmi2Instantiate`: a new instance of either interface, or null.
pub type fmi2InstantiateTYPE = Option<
    unsafe extern "C" fn(
        instanceName: fmi2String,
        fmuType: fmi2Type,
        fmuGUID: fmi2String,
        fmuResourceLocation: fmi2String,
        functions: *const fmi2CallbackFunctions,
        visible: fmi2Boolean,
        loggingOn: fmi2Boolean,
    ) -> fmi2Component,
>;

/// `fmi2FreeInstance`: releases an instance.
pub type fmi2FreeInstanceTYPE = Option<unsafe extern "C" fn(c: fmi2Component)>;

/// `fmi2SetupExperiment`: tolerance, start time and optional stop time.
pub type fmi2SetupExperimentTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) -> fmi2Status,
>;

/// `fmi2EnterInitializationMode`.
pub type fmi2EnterInitializationModeTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2ExitInitializationMode`.
pub type fmi2ExitInitializationModeTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2Terminate`.
pub type fmi2TerminateTYPE = Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2Reset`: back to the state right after instantiation.
pub type fmi2ResetTYPE = Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

// ------------------------------------------------------------------ getters and setters

/// `fmi2GetReal`.
pub type fmi2GetRealTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Real,
    ) -> fmi2Status,
>;

/// `fmi2GetInteger`.
pub type fmi2GetIntegerTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Integer,
    ) -> fmi2Status,
>;

/// `fmi2GetBoolean`.
pub type fmi2GetBooleanTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2Boolean,
    ) -> fmi2Status,
>;

/// `fmi2GetString`: the strings stay valid until the next call into the instance.
pub type fmi2GetStringTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *mut fmi2String,
    ) -> fmi2Status,
>;

/// `fmi2SetReal`.
pub type fmi2SetRealTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Real,
    ) -> fmi2Status,
>;

/// `fmi2SetInteger`.
pub type fmi2SetIntegerTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Integer,
    ) -> fmi2Status,
>;

/// `fmi2SetBoolean`.
pub type fmi2SetBooleanTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2Boolean,
    ) -> fmi2Status,
>;

/// `fmi2SetString`.
pub type fmi2SetStringTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        value: *const fmi2String,
    ) -> fmi2Status,
>;

// ------------------------------------------------------------------ FMU state

/// `fmi2GetFMUstate`: saves the state (allocating it when `*FMUstate` is null).
pub type fmi2GetFMUstateTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status>;

/// `fmi2SetFMUstate`: restores a saved state.
pub type fmi2SetFMUstateTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status>;

/// `fmi2FreeFMUstate`: releases a saved state and sets the pointer to null.
pub type fmi2FreeFMUstateTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status>;

/// `fmi2SerializedFMUstateSize`.
pub type fmi2SerializedFMUstateSizeTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status,
>;

/// `fmi2SerializeFMUstate`.
pub type fmi2SerializeFMUstateTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte,
        size: usize,
    ) -> fmi2Status,
>;

/// `fmi2DeSerializeFMUstate` (sic: capital S in the standard).
pub type fmi2DeSerializeFMUstateTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        serializedState: *const fmi2Byte,
        size: usize,
        FMUstate: *mut fmi2FMUstate,
    ) -> fmi2Status,
>;

/// `fmi2GetDirectionalDerivative`.
pub type fmi2GetDirectionalDerivativeTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) -> fmi2Status,
>;

// ------------------------------------------------------------------ Model Exchange

/// `fmi2EnterEventMode`.
pub type fmi2EnterEventModeTYPE = Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2NewDiscreteStates`: one event iteration, reported in an [`fmi2EventInfo`].
pub type fmi2NewDiscreteStatesTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status>;

/// `fmi2EnterContinuousTimeMode`.
pub type fmi2EnterContinuousTimeModeTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2CompletedIntegratorStep`.
pub type fmi2CompletedIntegratorStepTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        enterEventMode: *mut fmi2Boolean,
        terminateSimulation: *mut fmi2Boolean,
    ) -> fmi2Status,
>;

/// `fmi2SetTime`.
pub type fmi2SetTimeTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, time: fmi2Real) -> fmi2Status>;

/// `fmi2SetContinuousStates`.
pub type fmi2SetContinuousStatesTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status>;

/// `fmi2GetDerivatives`.
pub type fmi2GetDerivativesTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status,
>;

/// `fmi2GetEventIndicators`.
pub type fmi2GetEventIndicatorsTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status,
>;

/// `fmi2GetContinuousStates`.
pub type fmi2GetContinuousStatesTYPE =
    Option<unsafe extern "C" fn(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status>;

/// `fmi2GetNominalsOfContinuousStates`.
pub type fmi2GetNominalsOfContinuousStatesTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status,
>;

// ------------------------------------------------------------------ Co-Simulation

/// `fmi2SetRealInputDerivatives`.
pub type fmi2SetRealInputDerivativesTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) -> fmi2Status,
>;

/// `fmi2GetRealOutputDerivatives`.
pub type fmi2GetRealOutputDerivativesTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) -> fmi2Status,
>;

/// `fmi2DoStep`: one communication step.
pub type fmi2DoStepTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) -> fmi2Status,
>;

/// `fmi2CancelStep`: aborts an asynchronous step.
pub type fmi2CancelStepTYPE = Option<unsafe extern "C" fn(c: fmi2Component) -> fmi2Status>;

/// `fmi2GetStatus`.
pub type fmi2GetStatusTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status,
>;

/// `fmi2GetRealStatus`.
pub type fmi2GetRealStatusTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status,
>;

/// `fmi2GetIntegerStatus`.
pub type fmi2GetIntegerStatusTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Integer,
    ) -> fmi2Status,
>;

/// `fmi2GetBooleanStatus`.
pub type fmi2GetBooleanStatusTYPE = Option<
    unsafe extern "C" fn(
        c: fmi2Component,
        s: fmi2StatusKind,
        value: *mut fmi2Boolean,
    ) -> fmi2Status,
>;

/// `fmi2GetStringStatus`.
pub type fmi2GetStringStatusTYPE = Option<
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status,
>;
