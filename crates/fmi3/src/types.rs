//! Hand-written FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h). No bindgen.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_void};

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

/// `fmi3LogMessageCallback`: not variadic in FMI 3.0 (the message is plain text).
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update).
pub type fmi3IntermediateUpdateCallback = Option<unsafe extern "C" fn()>;
/// `fmi3ClockUpdateCallback` and the preemption callbacks (Scheduled Execution, unsupported).
pub type fmi3OtherCallback = Option<unsafe extern "C" fn()>;
/// An unused pointer argument of an unsupported function.
pub type Unused = *const c_void;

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
