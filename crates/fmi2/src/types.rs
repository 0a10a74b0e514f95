//! Hand-written FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h). No bindgen.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

/// `fmi2Component`: the opaque instance pointer returned by `fmi2Instantiate`.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's opaque pointer, passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`: the handle of a variable.
pub type fmi2ValueReference = u32;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean`: [`fmi2True`] or [`fmi2False`].
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`: a NUL-terminated C string.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`: an element of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2TypesPlatform` as returned by `fmi2GetTypesPlatform`.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` as returned by `fmi2GetVersion`.
pub const VERSION: &std::ffi::CStr = c"2.0";

/// `fmi2Status`. Ordered by severity.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    /// The call succeeded.
    fmi2OK = 0,
    /// The call succeeded, with something for the log.
    fmi2Warning = 1,
    /// Co-Simulation: the step could not be completed; the master may retry or stop.
    fmi2Discard = 2,
    /// The call failed; the instance can still be reset or freed.
    fmi2Error = 3,
    /// The instance is unusable; only `fmi2FreeInstance` may follow.
    fmi2Fatal = 4,
    /// An asynchronous `fmi2DoStep` is still running (never returned by this project's FMUs).
    fmi2Pending = 5,
}

/// `fmi2Type`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Type {
    /// Model Exchange.
    fmi2ModelExchange = 0,
    /// Co-Simulation.
    fmi2CoSimulation = 1,
}

/// `fmi2StatusKind`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2StatusKind {
    /// `fmi2GetStatus`: the status of the last (asynchronous) `fmi2DoStep`.
    fmi2DoStepStatus = 0,
    /// `fmi2GetStringStatus`: the progress of a pending `fmi2DoStep`.
    fmi2PendingStatus = 1,
    /// `fmi2GetRealStatus`: the time (s) reached by the last successful step.
    fmi2LastSuccessfulTime = 2,
    /// `fmi2GetBooleanStatus`: true if the FMU wants to stop the simulation.
    fmi2Terminated = 3,
}

/// `fmi2CallbackLogger`: a C variadic function; the message is a printf format.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`: `calloc`-like (number of objects, size of each).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`: called when an asynchronous `fmi2DoStep` ends.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// The master's logger; this project's FMUs require it.
    pub logger: fmi2CallbackLogger,
    /// Memory allocation for the FMU (unused: the FMUs allocate with Rust's allocator).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Frees memory from `allocateMemory` (unused).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Completion callback for asynchronous steps (unused).
    pub stepFinished: fmi2StepFinished,
    /// The master's pointer, passed back as the first argument of `logger`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

impl From<fmu_core::Status> for fmi2Status {
    fn from(s: fmu_core::Status) -> Self {
        use fmu_core::Status::*;
        match s {
            Ok => fmi2Status::fmi2OK,
            Warning => fmi2Status::fmi2Warning,
            Discard => fmi2Status::fmi2Discard,
            Error => fmi2Status::fmi2Error,
            Fatal => fmi2Status::fmi2Fatal,
        }
    }
}
