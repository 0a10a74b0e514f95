//! Hand-written FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h). No bindgen.
//!
//! The function types (`fmi3...TYPE`, named as in fmi3FunctionTypes.h) are generic over the
//! status type `S` ([`fmi3StatusRaw`] by default: the importer; [`fmi3Status`]: the exporter)
//! and, where a Boolean is written or read through a pointer, over its type `B`
//! ([`fmi3BooleanRaw`] by default, [`fmi3Boolean`] for the exporter); see the crate docs.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

/// `fmi3Instance`: the opaque instance pointer returned by `fmi3InstantiateCoSimulation`.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the importer's opaque pointer, passed back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: an opaque pointer to a saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`: the handle of a variable (an array variable has one).
pub type fmi3ValueReference = u32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean`: C `bool`.
pub type fmi3Boolean = bool;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`: a NUL-terminated C string.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`: an element of a serialized FMU state or a binary value.
pub type fmi3Byte = u8;
/// `fmi3Binary`: a pointer to bytes.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock`: C `bool`.
pub type fmi3Clock = bool;
/// `fmi3IntervalQualifier` (an enum in C).
pub type fmi3IntervalQualifier = i32;
/// `fmi3DependencyKind` (an enum in C).
pub type fmi3DependencyKind = i32;

/// `fmi3Version` as returned by `fmi3GetVersion`.
pub const VERSION: &std::ffi::CStr = c"3.0";

/// `fmi3Status`. Ordered by severity.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi3Status {
    /// The call succeeded.
    fmi3OK = 0,
    /// The call succeeded, with something for the log.
    fmi3Warning = 1,
    /// The step could not be completed; the importer may retry or stop.
    fmi3Discard = 2,
    /// The call failed; the instance can still be reset or freed.
    fmi3Error = 3,
    /// The instance is unusable; only `fmi3FreeInstance` may follow.
    fmi3Fatal = 4,
}

/// `fmi3Status` as the raw C `int`: what the importer reads from an FMU.
pub type fmi3StatusRaw = c_int;
/// `fmi3Boolean` (C `bool`) as its raw byte: what the importer reads when an FMU writes a
/// Boolean through a pointer (a byte other than 0 or 1 is not UB there).
pub type fmi3BooleanRaw = u8;

impl From<fmi3Status> for fmi3StatusRaw {
    fn from(s: fmi3Status) -> fmi3StatusRaw {
        s as fmi3StatusRaw
    }
}

/// `fmi3LogMessageCallback`: not variadic in FMI 3.0 (the message is plain text). The status
/// type is the FMU's [`fmi3Status`] by default; the importer's callback takes
/// `fmi3LogMessageCallback<fmi3StatusRaw>` (see [`fmi3InstantiateCoSimulationTYPE`]).
pub type fmi3LogMessageCallback<S = fmi3Status> =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, S, fmi3String, fmi3String)>;
/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type fmi3IntermediateUpdateCallback = Option<unsafe extern "C" fn()>;
/// `fmi3ClockUpdateCallback` and the preemption callbacks (Scheduled Execution, unsupported).
pub type fmi3OtherCallback = Option<unsafe extern "C" fn()>;
/// An unused pointer argument of an unsupported function.
pub type Unused = *const c_void;

#[cfg(feature = "fmu-core")]
impl From<fmu_core::Status> for fmi3Status {
    fn from(s: fmu_core::Status) -> Self {
        use fmu_core::Status::*;
        match s {
            Ok => fmi3Status::fmi3OK,
            Warning => fmi3Status::fmi3Warning,
            Discard => fmi3Status::fmi3Discard,
            Error => fmi3Status::fmi3Error,
            Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

/// A `const fmi3ValueReference[]` argument.
type Vr = *const fmi3ValueReference;

/// The raw default of a generic parameter of the function types.
macro_rules! raw {
    (S) => {
        fmi3StatusRaw
    };
    (B) => {
        fmi3BooleanRaw
    };
}

macro_rules! function_types {
    ($($(#[$doc:meta])* $name:ident$(<$($g:ident),*>)? = fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        $($(#[$doc])* pub type $name$(<$($g = raw!($g)),*>)? = unsafe extern "C" fn($($arg),*) $(-> $ret)?;)*
    };
}

function_types! {
    /// `fmi3GetVersionTYPE`: returns [`VERSION`].
    fmi3GetVersionTYPE = fn() -> *const c_char;
    /// `fmi3SetDebugLoggingTYPE`: (instance, loggingOn, nCategories, categories[]).
    fmi3SetDebugLoggingTYPE<S> = fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> S;
    /// `fmi3InstantiateCoSimulationTYPE`: (instanceName, instantiationToken, resourcePath,
    /// visible, loggingOn, eventModeUsed, earlyReturnAllowed, requiredIntermediateVariables[],
    /// nRequiredIntermediateVariables, instanceEnvironment, logMessage, intermediateUpdate);
    /// `S` is the status type of the log callback.
    fmi3InstantiateCoSimulationTYPE<S> = fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, Vr, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback<S>, fmi3IntermediateUpdateCallback) -> fmi3Instance;
    /// `fmi3FreeInstanceTYPE`.
    fmi3FreeInstanceTYPE = fn(fmi3Instance);
    /// `fmi3EnterInitializationModeTYPE`: (instance, toleranceDefined, tolerance, startTime,
    /// stopTimeDefined, stopTime).
    fmi3EnterInitializationModeTYPE<S> = fn(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64) -> S;
    /// `fmi3ExitInitializationModeTYPE`.
    fmi3ExitInitializationModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3EnterConfigurationModeTYPE`.
    fmi3EnterConfigurationModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3ExitConfigurationModeTYPE`.
    fmi3ExitConfigurationModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3TerminateTYPE`.
    fmi3TerminateTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3ResetTYPE`.
    fmi3ResetTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3DoStepTYPE`: (instance, currentCommunicationPoint, communicationStepSize,
    /// noSetFMUStatePriorToCurrentPoint, eventHandlingNeeded, terminateSimulation, earlyReturn,
    /// lastSuccessfulTime); the out-Booleans are `B`.
    fmi3DoStepTYPE<S, B> = fn(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, *mut B, *mut B, *mut B, *mut fmi3Float64) -> S;
    /// `fmi3GetFloat32TYPE`: (instance, valueReferences[], nValueReferences, values[], nValues).
    fmi3GetFloat32TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Float32, usize) -> S;
    /// `fmi3GetFloat64TYPE`.
    fmi3GetFloat64TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetInt8TYPE`.
    fmi3GetInt8TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Int8, usize) -> S;
    /// `fmi3GetUInt8TYPE`.
    fmi3GetUInt8TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt8, usize) -> S;
    /// `fmi3GetInt16TYPE`.
    fmi3GetInt16TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Int16, usize) -> S;
    /// `fmi3GetUInt16TYPE`.
    fmi3GetUInt16TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt16, usize) -> S;
    /// `fmi3GetInt32TYPE`.
    fmi3GetInt32TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Int32, usize) -> S;
    /// `fmi3GetUInt32TYPE`.
    fmi3GetUInt32TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt32, usize) -> S;
    /// `fmi3GetInt64TYPE`.
    fmi3GetInt64TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Int64, usize) -> S;
    /// `fmi3GetUInt64TYPE`.
    fmi3GetUInt64TYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt64, usize) -> S;
    /// `fmi3GetBooleanTYPE`: the values are `B`.
    fmi3GetBooleanTYPE<S, B> = fn(fmi3Instance, Vr, usize, *mut B, usize) -> S;
    /// `fmi3SetFloat32TYPE`: (instance, valueReferences[], nValueReferences, values[], nValues).
    fmi3SetFloat32TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Float32, usize) -> S;
    /// `fmi3SetFloat64TYPE`.
    fmi3SetFloat64TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Float64, usize) -> S;
    /// `fmi3SetInt8TYPE`.
    fmi3SetInt8TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Int8, usize) -> S;
    /// `fmi3SetUInt8TYPE`.
    fmi3SetUInt8TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt8, usize) -> S;
    /// `fmi3SetInt16TYPE`.
    fmi3SetInt16TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Int16, usize) -> S;
    /// `fmi3SetUInt16TYPE`.
    fmi3SetUInt16TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt16, usize) -> S;
    /// `fmi3SetInt32TYPE`.
    fmi3SetInt32TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Int32, usize) -> S;
    /// `fmi3SetUInt32TYPE`.
    fmi3SetUInt32TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt32, usize) -> S;
    /// `fmi3SetInt64TYPE`.
    fmi3SetInt64TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Int64, usize) -> S;
    /// `fmi3SetUInt64TYPE`.
    fmi3SetUInt64TYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt64, usize) -> S;
    /// `fmi3SetBooleanTYPE`: the values are `B`.
    fmi3SetBooleanTYPE<S, B> = fn(fmi3Instance, Vr, usize, *const B, usize) -> S;

    // The functions the importer does not call; the exporter implements all of them (most
    // answer that they are not supported), and its signatures are checked against these.
    /// `fmi3InstantiateModelExchangeTYPE`: (instanceName, instantiationToken, resourcePath,
    /// visible, loggingOn, instanceEnvironment, logMessage).
    fmi3InstantiateModelExchangeTYPE<S> = fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment, fmi3LogMessageCallback<S>) -> fmi3Instance;
    /// `fmi3InstantiateScheduledExecutionTYPE`: as Model Exchange, plus the clockUpdate,
    /// lockPreemption and unlockPreemption callbacks.
    fmi3InstantiateScheduledExecutionTYPE<S> = fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment, fmi3LogMessageCallback<S>, fmi3OtherCallback, fmi3OtherCallback, fmi3OtherCallback) -> fmi3Instance;
    /// `fmi3EnterEventModeTYPE`.
    fmi3EnterEventModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3GetStringTYPE`: (instance, valueReferences[], nValueReferences, values[], nValues).
    fmi3GetStringTYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3String, usize) -> S;
    /// `fmi3SetStringTYPE`.
    fmi3SetStringTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3String, usize) -> S;
    /// `fmi3GetBinaryTYPE`: (instance, valueReferences[], nValueReferences, valueSizes[],
    /// values[], nValues).
    fmi3GetBinaryTYPE<S> = fn(fmi3Instance, Vr, usize, *mut usize, *mut fmi3Binary, usize) -> S;
    /// `fmi3SetBinaryTYPE`.
    fmi3SetBinaryTYPE<S> = fn(fmi3Instance, Vr, usize, *const usize, *const fmi3Binary, usize) -> S;
    /// `fmi3GetClockTYPE`: (instance, valueReferences[], nValueReferences, values[]); the
    /// values are `B`.
    fmi3GetClockTYPE<S, B> = fn(fmi3Instance, Vr, usize, *mut B) -> S;
    /// `fmi3SetClockTYPE`.
    fmi3SetClockTYPE<S, B> = fn(fmi3Instance, Vr, usize, *const B) -> S;
    /// `fmi3GetNumberOfVariableDependenciesTYPE`: (instance, valueReference, nDependencies*).
    fmi3GetNumberOfVariableDependenciesTYPE<S> = fn(fmi3Instance, fmi3ValueReference, *mut usize) -> S;
    /// `fmi3GetVariableDependenciesTYPE`: (instance, dependent, elementIndicesOfDependent[],
    /// independents[], elementIndicesOfIndependents[], dependencyKinds[], nDependencies).
    fmi3GetVariableDependenciesTYPE<S> = fn(fmi3Instance, fmi3ValueReference, *mut usize, *mut fmi3ValueReference, *mut usize, *mut fmi3DependencyKind, usize) -> S;
    /// `fmi3GetFMUStateTYPE`.
    fmi3GetFMUStateTYPE<S> = fn(fmi3Instance, *mut fmi3FMUState) -> S;
    /// `fmi3SetFMUStateTYPE`.
    fmi3SetFMUStateTYPE<S> = fn(fmi3Instance, fmi3FMUState) -> S;
    /// `fmi3FreeFMUStateTYPE`.
    fmi3FreeFMUStateTYPE<S> = fn(fmi3Instance, *mut fmi3FMUState) -> S;
    /// `fmi3SerializedFMUStateSizeTYPE`: (instance, FMUState, size*).
    fmi3SerializedFMUStateSizeTYPE<S> = fn(fmi3Instance, fmi3FMUState, *mut usize) -> S;
    /// `fmi3SerializeFMUStateTYPE`: (instance, FMUState, serializedState[], size).
    fmi3SerializeFMUStateTYPE<S> = fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> S;
    /// `fmi3DeserializeFMUStateTYPE`: (instance, serializedState[], size, FMUState*).
    fmi3DeserializeFMUStateTYPE<S> = fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> S;
    /// `fmi3GetDirectionalDerivativeTYPE`: (instance, unknowns[], nUnknowns, knowns[],
    /// nKnowns, seed[], nSeed, sensitivity[], nSensitivity).
    fmi3GetDirectionalDerivativeTYPE<S> = fn(fmi3Instance, Vr, usize, Vr, usize, *const fmi3Float64, usize, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetAdjointDerivativeTYPE`: as the directional derivative.
    fmi3GetAdjointDerivativeTYPE<S> = fn(fmi3Instance, Vr, usize, Vr, usize, *const fmi3Float64, usize, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetIntervalDecimalTYPE`: (instance, valueReferences[], nValueReferences,
    /// intervals[], qualifiers[]).
    fmi3GetIntervalDecimalTYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Float64, *mut fmi3IntervalQualifier) -> S;
    /// `fmi3GetIntervalFractionTYPE`: (.., counters[], resolutions[], qualifiers[]).
    fmi3GetIntervalFractionTYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt64, *mut fmi3UInt64, *mut fmi3IntervalQualifier) -> S;
    /// `fmi3GetShiftDecimalTYPE`: (.., shifts[]).
    fmi3GetShiftDecimalTYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3Float64) -> S;
    /// `fmi3GetShiftFractionTYPE`: (.., counters[], resolutions[]).
    fmi3GetShiftFractionTYPE<S> = fn(fmi3Instance, Vr, usize, *mut fmi3UInt64, *mut fmi3UInt64) -> S;
    /// `fmi3SetIntervalDecimalTYPE`: (.., intervals[]).
    fmi3SetIntervalDecimalTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Float64) -> S;
    /// `fmi3SetIntervalFractionTYPE`: (.., counters[], resolutions[]).
    fmi3SetIntervalFractionTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt64, *const fmi3UInt64) -> S;
    /// `fmi3SetShiftDecimalTYPE`: (.., shifts[]).
    fmi3SetShiftDecimalTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Float64) -> S;
    /// `fmi3SetShiftFractionTYPE`: (.., counters[], resolutions[]).
    fmi3SetShiftFractionTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3UInt64, *const fmi3UInt64) -> S;
    /// `fmi3EvaluateDiscreteStatesTYPE`.
    fmi3EvaluateDiscreteStatesTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3UpdateDiscreteStatesTYPE`: (instance, discreteStatesNeedUpdate*,
    /// terminateSimulation*, nominalsOfContinuousStatesChanged*,
    /// valuesOfContinuousStatesChanged*, nextEventTimeDefined*, nextEventTime*); the
    /// out-Booleans are `B`.
    fmi3UpdateDiscreteStatesTYPE<S, B> = fn(fmi3Instance, *mut B, *mut B, *mut B, *mut B, *mut B, *mut fmi3Float64) -> S;
    /// `fmi3EnterContinuousTimeModeTYPE`.
    fmi3EnterContinuousTimeModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3CompletedIntegratorStepTYPE`: (instance, noSetFMUStatePriorToCurrentPoint,
    /// enterEventMode*, terminateSimulation*); the out-Booleans are `B`.
    fmi3CompletedIntegratorStepTYPE<S, B> = fn(fmi3Instance, fmi3Boolean, *mut B, *mut B) -> S;
    /// `fmi3SetTimeTYPE`.
    fmi3SetTimeTYPE<S> = fn(fmi3Instance, fmi3Float64) -> S;
    /// `fmi3SetContinuousStatesTYPE`: (instance, continuousStates[], nContinuousStates).
    fmi3SetContinuousStatesTYPE<S> = fn(fmi3Instance, *const fmi3Float64, usize) -> S;
    /// `fmi3GetContinuousStateDerivativesTYPE`: (instance, derivatives[], nContinuousStates).
    fmi3GetContinuousStateDerivativesTYPE<S> = fn(fmi3Instance, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetEventIndicatorsTYPE`: (instance, eventIndicators[], nEventIndicators).
    fmi3GetEventIndicatorsTYPE<S> = fn(fmi3Instance, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetContinuousStatesTYPE`: (instance, continuousStates[], nContinuousStates).
    fmi3GetContinuousStatesTYPE<S> = fn(fmi3Instance, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetNominalsOfContinuousStatesTYPE`: (instance, nominals[], nContinuousStates).
    fmi3GetNominalsOfContinuousStatesTYPE<S> = fn(fmi3Instance, *mut fmi3Float64, usize) -> S;
    /// `fmi3GetNumberOfEventIndicatorsTYPE`: (instance, nEventIndicators*).
    fmi3GetNumberOfEventIndicatorsTYPE<S> = fn(fmi3Instance, *mut usize) -> S;
    /// `fmi3GetNumberOfContinuousStatesTYPE`: (instance, nContinuousStates*).
    fmi3GetNumberOfContinuousStatesTYPE<S> = fn(fmi3Instance, *mut usize) -> S;
    /// `fmi3EnterStepModeTYPE`.
    fmi3EnterStepModeTYPE<S> = fn(fmi3Instance) -> S;
    /// `fmi3GetOutputDerivativesTYPE`: (instance, valueReferences[], nValueReferences,
    /// orders[], values[], nValues).
    fmi3GetOutputDerivativesTYPE<S> = fn(fmi3Instance, Vr, usize, *const fmi3Int32, *mut fmi3Float64, usize) -> S;
    /// `fmi3ActivateModelPartitionTYPE`: (instance, clockReference, activationTime).
    fmi3ActivateModelPartitionTYPE<S> = fn(fmi3Instance, fmi3ValueReference, fmi3Float64) -> S;
}
