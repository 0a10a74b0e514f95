//! The fmi3 Co-Simulation functions the master calls, resolved once into fn pointers.
//!
//! As for FMI 2.0, statuses cross the boundary as `c_int`. `fmi3Boolean` (C `bool`) is passed
//! by value as Rust `bool` (the same ABI) and read back from the FMU as `u8` (out-arguments
//! and value arrays), so that an FMU writing a byte other than 0 or 1 cannot cause undefined
//! behaviour.

use std::ffi::{c_char, c_int, c_void};
use std::path::Path;

use libloading::os::unix::Library;

use super::ImportError;
use super::functions::{Binary, FunctionTable, check_strings, functions};

type Status = c_int;
type Inst = *mut c_void;
type Vr = *const u32;

/// fmi3LogMessageCallback.
pub(crate) type LogMessage3 =
    unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// fmi3Get<Type>: (instance, vrs, nvr, values, nValues).
pub(crate) type Get3<T> = unsafe extern "C" fn(Inst, Vr, usize, *mut T, usize) -> Status;
/// fmi3Set<Type>: (instance, vrs, nvr, values, nValues).
pub(crate) type Set3<T> = unsafe extern "C" fn(Inst, Vr, usize, *const T, usize) -> Status;

functions! {
    /// Fn pointers of the fmi3 Co-Simulation functions the master calls.
    Functions3,
    /// The names of the fmi3 functions the importer resolves.
    SYMBOLS3;
    get_version: "fmi3GetVersion" => unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi3SetDebugLogging" => unsafe extern "C" fn(Inst, bool, usize, *const *const c_char) -> Status;
    instantiate: "fmi3InstantiateCoSimulation" => unsafe extern "C" fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, Vr, usize, *mut c_void, Option<LogMessage3>, Option<unsafe extern "C" fn()>) -> Inst;
    free_instance: "fmi3FreeInstance" => unsafe extern "C" fn(Inst);
    enter_initialization_mode: "fmi3EnterInitializationMode" => unsafe extern "C" fn(Inst, bool, f64, f64, bool, f64) -> Status;
    exit_initialization_mode: "fmi3ExitInitializationMode" => unsafe extern "C" fn(Inst) -> Status;
    enter_configuration_mode: "fmi3EnterConfigurationMode" => unsafe extern "C" fn(Inst) -> Status;
    exit_configuration_mode: "fmi3ExitConfigurationMode" => unsafe extern "C" fn(Inst) -> Status;
    terminate: "fmi3Terminate" => unsafe extern "C" fn(Inst) -> Status;
    reset: "fmi3Reset" => unsafe extern "C" fn(Inst) -> Status;
    do_step: "fmi3DoStep" => unsafe extern "C" fn(Inst, f64, f64, bool, *mut u8, *mut u8, *mut u8, *mut f64) -> Status;
    get_float32: "fmi3GetFloat32" => Get3<f32>;
    get_float64: "fmi3GetFloat64" => Get3<f64>;
    get_int8: "fmi3GetInt8" => Get3<i8>;
    get_uint8: "fmi3GetUInt8" => Get3<u8>;
    get_int16: "fmi3GetInt16" => Get3<i16>;
    get_uint16: "fmi3GetUInt16" => Get3<u16>;
    get_int32: "fmi3GetInt32" => Get3<i32>;
    get_uint32: "fmi3GetUInt32" => Get3<u32>;
    get_int64: "fmi3GetInt64" => Get3<i64>;
    get_uint64: "fmi3GetUInt64" => Get3<u64>;
    get_boolean: "fmi3GetBoolean" => Get3<u8>;
    set_float32: "fmi3SetFloat32" => Set3<f32>;
    set_float64: "fmi3SetFloat64" => Set3<f64>;
    set_int8: "fmi3SetInt8" => Set3<i8>;
    set_uint8: "fmi3SetUInt8" => Set3<u8>;
    set_int16: "fmi3SetInt16" => Set3<i16>;
    set_uint16: "fmi3SetUInt16" => Set3<u16>;
    set_int32: "fmi3SetInt32" => Set3<i32>;
    set_uint32: "fmi3SetUInt32" => Set3<u32>;
    set_int64: "fmi3SetInt64" => Set3<i64>;
    set_uint64: "fmi3SetUInt64" => Set3<u64>;
    set_boolean: "fmi3SetBoolean" => Set3<u8>;
}

/// A loaded FMI 3.0 binary and its function table.
pub(crate) type Binary3 = Binary<Functions3>;

impl FunctionTable for Functions3 {
    unsafe fn resolve_all(lib: &Library, so: &Path, fmu: &Path) -> Result<Self, ImportError> {
        // SAFETY: the signatures above are transcribed from fmi3FunctionTypes.h (fmi3Boolean
        // arrays and out-arguments as u8, see the module docs).
        unsafe { Functions3::resolve(lib, so, fmu) }
    }

    /// fmi3GetVersion must be "3.0".
    fn check(&self, so: &Path, fmu: &Path) -> Result<(), ImportError> {
        check_strings(&[("fmi3GetVersion", self.get_version, "3.0")], so, fmu)
    }
}
