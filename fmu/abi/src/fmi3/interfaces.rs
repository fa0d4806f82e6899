//! FMI 3.0 dependencies, FMU state, derivatives, configuration mode, clocks and the
//! functions of each interface (Model Exchange, Co-Simulation, Scheduled Execution).

use super::*;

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
