//! The engine behind an FMI 3.0 instance: the core's [`Instance`] of the model for the current
//! `n`, behind the core's object-safe [`Engine`] ([`DynEngine`]; one monomorphized model type
//! per `n`, chosen when configuration mode ends), under the fmi3 function names.

use fmu_core::engine::{Engine, Instance, Names};
use fmu_core::{Model, ModelInfo};

use crate::log::{Callback, Logger};

/// The fmi3 function names in the engine's messages.
pub static NAMES: Names = Names {
    prefix: "fmi3",
    free_instance: "fmi3FreeInstance",
    reset: "fmi3Reset",
    set_fmu_state: "fmi3SetFMUState",
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    do_step: "fmi3DoStep",
};

/// The engine of an instance: the core's [`Instance`] of the model for the current `n`, behind
/// the core's object-safe [`Engine`] (one monomorphized model type per `n`, chosen at run time).
pub type DynEngine = Box<dyn Engine<Callback>>;

/// The engine of model `M` with the table `info` (for the FMU's dispatch on `n`,
/// [`Fmu3::engine`](crate::Fmu3::engine)): the core's instance under the fmi3 function names.
pub fn engine_of<M: Model>(
    logger: Logger,
    id: &'static str,
    info: ModelInfo,
    token: String,
    resource_dir: Option<std::path::PathBuf>,
) -> DynEngine {
    Box::new(Instance::<M, Callback>::new(
        logger,
        &NAMES,
        id,
        info,
        token,
        resource_dir,
    ))
}
