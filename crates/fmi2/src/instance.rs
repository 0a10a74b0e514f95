//! The FMI 2.0 side of one FMU instance: the engine ([`fmu_core::engine::Instance`], state
//! machine, guards, time keeping, FMU state; see there for what it guarantees) under this
//! adapter's function names and log callback, the allowed-state mask of each fmi2 function
//! (FMI 2.0, section 4.2.4), and fmi2Instantiate's checks (GUID, fmuType). Safe Rust; the C
//! boundary is in `export`.

use crate::description::{guid, model_description};
use crate::log::{Callback, Logger};
use crate::model::Model;

/// States of the Co-Simulation state machine (the core's lifecycle; each a bit of a mask).
pub use fmu_core::State;
pub use fmu_core::engine::{Engine, Names, Snapshot, TIME_RTOL, time_tolerance};

/// One instance of model `M`: the engine with the FMI 2.0 logger (its operations are the
/// core's [`Engine`] trait, called here on the concrete type: static dispatch).
pub type Fmi2Instance<M> = fmu_core::engine::Instance<M, Callback>;

/// The fmi2 function names in the engine's messages.
pub static NAMES: Names = Names {
    prefix: "fmi2",
    free_instance: "fmi2FreeInstance",
    reset: "fmi2Reset",
    set_fmu_state: "fmi2SetFMUstate",
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    do_step: "fmi2DoStep",
};

/// Allowed-state masks (after Reference-FMUs' fmi2Functions.c, Co-Simulation subset).
pub mod mask {
    use super::State::*;
    const fn m(s: &[super::State]) -> u32 {
        let mut r = 0;
        let mut i = 0;
        while i < s.len() {
            r |= s[i] as u32;
            i += 1;
        }
        r
    }
    /// Every state except `Fatal`.
    pub const ANY: u32 = m(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    /// `fmi2SetDebugLogging`.
    pub const SET_DEBUG_LOGGING: u32 = ANY;
    /// `fmi2SetupExperiment`.
    pub const SETUP_EXPERIMENT: u32 = m(&[Instantiated]);
    /// `fmi2EnterInitializationMode`.
    pub const ENTER_INITIALIZATION_MODE: u32 = m(&[Instantiated]);
    /// `fmi2ExitInitializationMode`.
    pub const EXIT_INITIALIZATION_MODE: u32 = m(&[InitializationMode]);
    /// `fmi2Terminate`.
    pub const TERMINATE: u32 = m(&[StepComplete, StepFailed]);
    /// `fmi2Reset`.
    pub const RESET: u32 = ANY;
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    pub const GET: u32 = m(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    /// `fmi2SetReal` (which variables may be set in each state is checked separately).
    pub const SET_REAL: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    /// `fmi2SetInteger`.
    pub const SET_INTEGER: u32 = SET_REAL;
    /// `fmi2SetBoolean`.
    pub const SET_BOOLEAN: u32 = SET_REAL;
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and their serialization.
    pub const FMU_STATE: u32 = ANY;
    /// `fmi2DoStep`.
    pub const DO_STEP: u32 = m(&[StepComplete]);
    /// Answered in every state (with "not supported"), not with "illegal call sequence".
    pub const CANCEL_STEP: u32 = ANY;
    /// `fmi2GetStatus` and its typed variants.
    pub const GET_STATUS: u32 = m(&[StepComplete, StepFailed, Terminated]);
    /// `fmi2GetDirectionalDerivative` (not supported; the mask picks the error message).
    pub const DIRECTIONAL_DERIVATIVE: u32 = m(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    /// `fmi2SetRealInputDerivatives` (not supported).
    pub const INPUT_DERIVATIVES: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    /// `fmi2GetRealOutputDerivatives` (not supported).
    pub const OUTPUT_DERIVATIVES: u32 = m(&[StepComplete, StepFailed, Terminated, Error]);
}

/// fmi2Instantiate's checks, with the C strings already converted: the GUID must be this
/// binary's, the fmuType Co-Simulation. `Err` carries the message to log (the caller returns
/// NULL).
pub fn instantiate<M: Model>(
    logger: Logger,
    guid_given: &str,
    cosimulation: bool,
    resource_location: Option<&str>,
) -> Result<Fmi2Instance<M>, (Logger, String)> {
    let info = M::info();
    let expected = guid(&model_description::<M>(&info, ""));
    if guid_given != expected {
        return Err((
            logger,
            format!(
                "fmi2Instantiate: GUID '{guid_given}' does not match this binary's GUID '{expected}' of {}: the modelDescription.xml and the binary come from different builds; rebuild the FMU",
                M::MODEL_IDENTIFIER
            ),
        ));
    }
    if !cosimulation {
        return Err((
            logger,
            format!(
                "fmi2Instantiate: {} supports only fmuType fmi2CoSimulation, not Model Exchange",
                M::MODEL_IDENTIFIER
            ),
        ));
    }
    let resource_dir = resource_location.and_then(crate::uri::file_uri_to_path);
    Ok(Fmi2Instance::new(
        logger,
        &NAMES,
        M::MODEL_IDENTIFIER,
        info,
        expected,
        resource_dir,
    ))
}
