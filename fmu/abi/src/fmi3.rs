//! FMI 3.0: the types of `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h`, the version
//! string of `fmi3Functions.h`. See the crate docs for the representation.
//!
//! Every `fmi3…TYPE` is the type of the exported C function of the same name without the
//! `TYPE` suffix (`fmi3DoStepTYPE` is the type of `fmi3DoStep`).

use core::ffi::{CStr, c_char, c_uint, c_void};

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

// ------------------------------------------------------------------ getters

/// `fmi3GetFloat32`.
pub type fmi3GetFloat32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Float32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetFloat64`.
pub type fmi3GetFloat64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt8`.
pub type fmi3GetInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt8`.
pub type fmi3GetUInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt16`.
pub type fmi3GetInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt16`.
pub type fmi3GetUInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt32`.
pub type fmi3GetInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt32`.
pub type fmi3GetUInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetInt64`.
pub type fmi3GetInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Int64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetUInt64`.
pub type fmi3GetUInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3UInt64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetBoolean`.
pub type fmi3GetBooleanTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetString`: the strings stay valid until the next call into the instance.
pub type fmi3GetStringTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3String,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetBinary`: pointers and sizes of the values.
pub type fmi3GetBinaryTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *mut usize,
        values: *mut fmi3Binary,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetClock`: one value per value reference (no `nValues`).
pub type fmi3GetClockTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Clock,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ setters

/// `fmi3SetFloat32`.
pub type fmi3SetFloat32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Float32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetFloat64`.
pub type fmi3SetFloat64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Float64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt8`.
pub type fmi3SetInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt8`.
pub type fmi3SetUInt8TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt8,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt16`.
pub type fmi3SetInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt16`.
pub type fmi3SetUInt16TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt16,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt32`.
pub type fmi3SetInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt32`.
pub type fmi3SetUInt32TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt32,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetInt64`.
pub type fmi3SetInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Int64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetUInt64`.
pub type fmi3SetUInt64TYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3UInt64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetBoolean`.
pub type fmi3SetBooleanTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetString`.
pub type fmi3SetStringTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3String,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetBinary`: pointers and sizes of the values.
pub type fmi3SetBinaryTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *const usize,
        values: *const fmi3Binary,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3SetClock`: one value per value reference (no `nValues`).
pub type fmi3SetClockTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Clock,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ dependencies

/// `fmi3GetNumberOfVariableDependencies`.
pub type fmi3GetNumberOfVariableDependenciesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReference: fmi3ValueReference,
        nDependencies: *mut usize,
    ) -> fmi3Status,
>;

/// `fmi3GetVariableDependencies`.
pub type fmi3GetVariableDependenciesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: usize,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ FMU state

/// `fmi3GetFMUState`: saves the state (allocating it when `*FMUState` is null).
pub type fmi3GetFMUStateTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status>;

/// `fmi3SetFMUState`: restores a saved state.
pub type fmi3SetFMUStateTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status>;

/// `fmi3FreeFMUState`: releases a saved state and sets the pointer to null.
pub type fmi3FreeFMUStateTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status>;

/// `fmi3SerializedFMUStateSize`.
pub type fmi3SerializedFMUStateSizeTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
        size: *mut usize,
    ) -> fmi3Status,
>;

/// `fmi3SerializeFMUState`.
pub type fmi3SerializeFMUStateTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
        serializedState: *mut fmi3Byte,
        size: usize,
    ) -> fmi3Status,
>;

/// `fmi3DeserializeFMUState`.
pub type fmi3DeserializeFMUStateTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        serializedState: *const fmi3Byte,
        size: usize,
        FMUState: *mut fmi3FMUState,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ derivatives

/// `fmi3GetDirectionalDerivative`.
pub type fmi3GetDirectionalDerivativeTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetAdjointDerivative`.
pub type fmi3GetAdjointDerivativeTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ configuration mode

/// `fmi3EnterConfigurationMode`.
pub type fmi3EnterConfigurationModeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3ExitConfigurationMode`.
pub type fmi3ExitConfigurationModeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

// ------------------------------------------------------------------ clocks

/// `fmi3GetIntervalDecimal`.
pub type fmi3GetIntervalDecimalTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) -> fmi3Status,
>;

/// `fmi3GetIntervalFraction`.
pub type fmi3GetIntervalFractionTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) -> fmi3Status,
>;

/// `fmi3GetShiftDecimal`.
pub type fmi3GetShiftDecimalTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *mut fmi3Float64,
    ) -> fmi3Status,
>;

/// `fmi3GetShiftFraction`.
pub type fmi3GetShiftFractionTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
    ) -> fmi3Status,
>;

/// `fmi3SetIntervalDecimal`.
pub type fmi3SetIntervalDecimalTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *const fmi3Float64,
    ) -> fmi3Status,
>;

/// `fmi3SetIntervalFraction`.
pub type fmi3SetIntervalFractionTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    ) -> fmi3Status,
>;

/// `fmi3SetShiftDecimal`.
pub type fmi3SetShiftDecimalTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *const fmi3Float64,
    ) -> fmi3Status,
>;

/// `fmi3SetShiftFraction`.
pub type fmi3SetShiftFractionTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    ) -> fmi3Status,
>;

/// `fmi3EvaluateDiscreteStates`.
pub type fmi3EvaluateDiscreteStatesTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3UpdateDiscreteStates`: the event iteration's flags and the next event time.
pub type fmi3UpdateDiscreteStatesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ Model Exchange

/// `fmi3EnterContinuousTimeMode`.
pub type fmi3EnterContinuousTimeModeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3CompletedIntegratorStep`.
pub type fmi3CompletedIntegratorStepTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    ) -> fmi3Status,
>;

/// `fmi3SetTime`.
pub type fmi3SetTimeTYPE =
    Option<unsafe extern "C" fn(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status>;

/// `fmi3SetContinuousStates`.
pub type fmi3SetContinuousStatesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        continuousStates: *const fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetContinuousStateDerivatives`.
pub type fmi3GetContinuousStateDerivativesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        derivatives: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetEventIndicators`.
pub type fmi3GetEventIndicatorsTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        eventIndicators: *mut fmi3Float64,
        nEventIndicators: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetContinuousStates`.
pub type fmi3GetContinuousStatesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        continuousStates: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetNominalsOfContinuousStates`.
pub type fmi3GetNominalsOfContinuousStatesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        nominals: *mut fmi3Float64,
        nContinuousStates: usize,
    ) -> fmi3Status,
>;

/// `fmi3GetNumberOfEventIndicators`.
pub type fmi3GetNumberOfEventIndicatorsTYPE = Option<
    unsafe extern "C" fn(instance: fmi3Instance, nEventIndicators: *mut usize) -> fmi3Status,
>;

/// `fmi3GetNumberOfContinuousStates`.
pub type fmi3GetNumberOfContinuousStatesTYPE = Option<
    unsafe extern "C" fn(instance: fmi3Instance, nContinuousStates: *mut usize) -> fmi3Status,
>;

// ------------------------------------------------------------------ Co-Simulation

/// `fmi3EnterStepMode`.
pub type fmi3EnterStepModeTYPE = Option<unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status>;

/// `fmi3GetOutputDerivatives`.
pub type fmi3GetOutputDerivativesTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status,
>;

/// `fmi3DoStep`: one communication step; the flags and the last successful time are
/// written through the pointers.
pub type fmi3DoStepTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        currentCommunicationPoint: fmi3Float64,
        communicationStepSize: fmi3Float64,
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        eventHandlingNeeded: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        earlyReturn: *mut fmi3Boolean,
        lastSuccessfulTime: *mut fmi3Float64,
    ) -> fmi3Status,
>;

// ------------------------------------------------------------------ Scheduled Execution

/// `fmi3ActivateModelPartition`.
pub type fmi3ActivateModelPartitionTYPE = Option<
    unsafe extern "C" fn(
        instance: fmi3Instance,
        clockReference: fmi3ValueReference,
        activationTime: fmi3Float64,
    ) -> fmi3Status,
>;
