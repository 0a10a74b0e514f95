//! The 34 fmi2 Co-Simulation functions of one loaded binary, resolved once into fn pointers.
//!
//! Statuses and enums cross the boundary as `c_int` (not as Rust enums), so that an FMU
//! returning an out-of-range value cannot cause undefined behaviour; [`super::logger::status_from_c`]
//! converts them.

use std::ffi::{c_char, c_int};
use std::path::{Path, PathBuf};

use fmi2::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer,
    fmi2Real, fmi2String, fmi2ValueReference,
};
use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};

use super::ImportError;

type Status = c_int;
type Vr = *const fmi2ValueReference;

/// Defines a struct of fn pointers and the list of their symbols, resolved from a library.
macro_rules! functions {
    ($(#[$doc:meta])* $name:ident, $(#[$sdoc:meta])* $symbols:ident; $($field:ident: $symbol:literal => $ty:ty;)*) => {
        $(#[$doc])*
        #[derive(Clone, Copy)]
        pub(crate) struct $name {
            $(pub(crate) $field: $ty,)*
        }

        $(#[$sdoc])*
        pub const $symbols: &[&str] = &[$($symbol),*];

        impl $name {
            /// Resolve every function; the first missing one is an error naming it.
            ///
            /// # Safety
            /// The types written in this macro invocation must be the C signatures of the FMI
            /// standard headers (fmi2FunctionTypes.h, fmi3FunctionTypes.h) for the symbols of
            /// those names.
            pub(crate) unsafe fn resolve(lib: &Library, so: &Path, fmu: &Path) -> Result<$name, ImportError> {
                Ok($name {
                    $($field: {
                        // SAFETY: the caller guarantees that `$ty` is the C type of `$symbol`
                        // (fmi2FunctionTypes.h / fmi3FunctionTypes.h); libloading returns an
                        // error, never NULL.
                        let sym = unsafe { lib.get::<$ty>(concat!($symbol, "\0").as_bytes()) }
                            .map_err(|source| ImportError::MissingSymbol { symbol: $symbol, fmu: fmu.to_path_buf(), so: so.to_path_buf(), source })?;
                        *sym
                    },)*
                })
            }
        }
    };
}
pub(crate) use functions;

functions! {
    /// Fn pointers of all fmi2 Co-Simulation functions of one binary.
    Functions,
    /// The names of the 34 fmi2 Co-Simulation functions the importer resolves.
    SYMBOLS;
    get_types_platform: "fmi2GetTypesPlatform" => unsafe extern "C" fn() -> *const c_char;
    get_version: "fmi2GetVersion" => unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" => unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> Status;
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(fmi2String, c_int, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(fmi2Component);
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(fmi2Component) -> Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(fmi2Component) -> Status;
    terminate: "fmi2Terminate" => unsafe extern "C" fn(fmi2Component) -> Status;
    reset: "fmi2Reset" => unsafe extern "C" fn(fmi2Component) -> Status;
    get_real: "fmi2GetReal" => unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Real) -> Status;
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Integer) -> Status;
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Boolean) -> Status;
    get_string: "fmi2GetString" => unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2String) -> Status;
    set_real: "fmi2SetReal" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Real) -> Status;
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Integer) -> Status;
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Boolean) -> Status;
    set_string: "fmi2SetString" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2String) -> Status;
    get_fmu_state: "fmi2GetFMUstate" => unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> Status;
    set_fmu_state: "fmi2SetFMUstate" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> Status;
    free_fmu_state: "fmi2FreeFMUstate" => unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => unsafe extern "C" fn(fmi2Component, Vr, usize, Vr, usize, *const fmi2Real, *mut fmi2Real) -> Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Integer, *const fmi2Real) -> Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Integer, *mut fmi2Real) -> Status;
    do_step: "fmi2DoStep" => unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> Status;
    cancel_step: "fmi2CancelStep" => unsafe extern "C" fn(fmi2Component) -> Status;
    get_status: "fmi2GetStatus" => unsafe extern "C" fn(fmi2Component, c_int, *mut c_int) -> Status;
    get_real_status: "fmi2GetRealStatus" => unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Real) -> Status;
    get_integer_status: "fmi2GetIntegerStatus" => unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Integer) -> Status;
    get_boolean_status: "fmi2GetBooleanStatus" => unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Boolean) -> Status;
    get_string_status: "fmi2GetStringStatus" => unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2String) -> Status;
}

/// A table of FMI functions: resolved from a library, then checked (platform, version).
pub(crate) trait FunctionTable: Copy + Sized {
    /// Resolve every function.
    ///
    /// # Safety
    /// The table's field types must be the C signatures of the symbols it resolves.
    unsafe fn resolve_all(lib: &Library, so: &Path, fmu: &Path) -> Result<Self, ImportError>;
    /// The version and platform checks of the loaded binary.
    fn check(&self, so: &Path, fmu: &Path) -> Result<(), ImportError>;
}

impl FunctionTable for Functions {
    unsafe fn resolve_all(lib: &Library, so: &Path, fmu: &Path) -> Result<Self, ImportError> {
        // SAFETY: the signatures in `functions!` above are transcribed from fmi2FunctionTypes.h.
        unsafe { Functions::resolve(lib, so, fmu) }
    }

    /// fmi2GetTypesPlatform must be "default" and fmi2GetVersion "2.0".
    fn check(&self, so: &Path, fmu: &Path) -> Result<(), ImportError> {
        check_strings(
            &[
                ("fmi2GetTypesPlatform", self.get_types_platform, "default"),
                ("fmi2GetVersion", self.get_version, "2.0"),
            ],
            so,
            fmu,
        )
    }
}

/// A loaded FMU binary with its resolved functions. The fn pointers are valid while the
/// library is loaded, i.e. while this value lives; instances hold it through an `Arc`.
pub(crate) struct Binary<F: FunctionTable = Functions> {
    pub(crate) fns: F,
    pub(crate) path: PathBuf,
    /// Delete `path` after unloading (a private per-instance copy).
    remove_file: bool,
    lib: Option<Library>,
}

impl<F: FunctionTable> Binary<F> {
    /// dlopen `so` with RTLD_LOCAL | RTLD_NOW (every FMU exports the same names; unresolved
    /// symbols fail now, not in the middle of a simulation) and resolve all functions.
    /// `fmu` is the .fmu file it came from (for messages).
    pub(crate) fn load(so: &Path, fmu: &Path, remove_file: bool) -> Result<Binary<F>, ImportError> {
        // SAFETY: loading a shared object runs its initializers; an FMU binary is foreign code
        // that the user chose to load, which is the premise of importing FMUs. RTLD_LOCAL keeps
        // its symbols out of the global namespace.
        let lib = unsafe { Library::open(Some(so), RTLD_LOCAL | RTLD_NOW) }.map_err(|source| {
            ImportError::LoadLibrary {
                fmu: fmu.to_path_buf(),
                so: so.to_path_buf(),
                source,
            }
        })?;
        // SAFETY: each table's signatures are transcribed from the standard's headers.
        let fns = unsafe { F::resolve_all(&lib, so, fmu) }?;
        let binary = Binary {
            fns,
            path: so.to_path_buf(),
            remove_file,
            lib: Some(lib),
        };
        binary.fns.check(so, fmu)?;
        Ok(binary)
    }
}

/// Functions that take no argument and return a static string, with the string expected.
type StringCheck = (
    &'static str,
    unsafe extern "C" fn() -> *const c_char,
    &'static str,
);

/// Each function of `checks` must return its expected string.
pub(crate) fn check_strings(
    checks: &[StringCheck],
    so: &Path,
    fmu: &Path,
) -> Result<(), ImportError> {
    for &(function, f, expected) in checks {
        // SAFETY: the function takes no arguments and returns a static C string (or NULL,
        // which is checked before reading).
        let p = unsafe { f() };
        let found = if p.is_null() {
            "(NULL)".to_string()
        } else {
            // SAFETY: non-NULL, NUL-terminated per the standard, static in the library.
            unsafe { std::ffi::CStr::from_ptr(p) }
                .to_string_lossy()
                .into_owned()
        };
        if found != expected {
            return Err(ImportError::Platform {
                fmu: fmu.to_path_buf(),
                so: so.to_path_buf(),
                function,
                found,
                expected,
            });
        }
    }
    Ok(())
}
impl<F: FunctionTable> Drop for Binary<F> {
    fn drop(&mut self) {
        drop(self.lib.take());
        if self.remove_file {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}
