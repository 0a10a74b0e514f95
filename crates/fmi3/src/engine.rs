//! The engine behind an FMI 3.0 instance as an object: [`Engine`] is implemented by the
//! core's `Instance<M, Callback>` for every model `M`, so that an instance can hold the one
//! for its structural parameter (`SyncControllerN<N>` for the `n` chosen in configuration
//! mode, monomorphized) behind one pointer, built when configuration mode ends. Its calls are
//! the core's, on flat value references; FMU states are type-erased.

use std::any::Any;

use fmu_core::engine::{Instance, Names, SnapshotError};
use fmu_core::variables::Accessor;
use fmu_core::{Model, ModelInfo, State, Status};

use crate::log::{Callback, Logger};

/// A saved engine state (the model's `Snapshot`, type-erased).
pub type Saved = Box<dyn Any + Send>;

/// What the FMI 3.0 adapter asks of the engine (see [`fmu_core::engine::Instance`]).
#[allow(missing_docs)] // each method is the core's method of the same name
pub trait Engine: Send {
    fn allowed(&self, func: &str, mask: u32) -> Result<(), Status>;
    fn state(&self) -> State;
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status;
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;
    fn get_real_run(&mut self, func: &str, vrs: &[u32], out: &mut [f64]) -> Status;
    fn get_ints(&mut self, func: &str, acc: Accessor, vrs: &[u32], out: &mut [i32]) -> Status;
    fn check_reals_run(&self, func: &str, vrs: &[u32], vals: &[f64]) -> Result<(), Status>;
    fn apply_reals_run(&mut self, vrs: &[u32], vals: &[f64]);
    fn check_ints(
        &self,
        func: &str,
        acc: Accessor,
        vrs: &[u32],
        vals: &[i32],
    ) -> Result<(), Status>;
    fn apply_ints(&mut self, acc: Accessor, vrs: &[u32], vals: &[i32]);
    /// DoStep, with what fmi3DoStep reports after it: terminated, the last successful time.
    fn do_step(&mut self, t: f64, h: f64) -> (Status, bool, f64);
    fn last_successful_time(&self) -> f64;
    fn time(&self) -> f64;
    fn terminated(&self) -> bool;
    /// A copy of the whole state.
    fn save(&self) -> Saved;
    /// Save into `s` (false: `s` is not a state of this engine's model).
    fn save_into(&self, s: &mut Saved) -> bool;
    /// Restore `s` (false: not a state of this engine's model).
    fn restore(&mut self, s: &Saved) -> bool;
    /// The bytes of `s` (`None`: not a state of this engine's model).
    fn serialize(&self, s: &Saved) -> Option<Vec<u8>>;
    fn deserialize(&self, bytes: &[u8]) -> Result<Saved, SnapshotError>;
    fn log(&self, status: Status, message: &str);
    fn set_fatal(&mut self);
    /// The logger, for the engine that replaces this one.
    fn into_logger(self: Box<Self>) -> Logger;
}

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

/// The engine of model `M` with the table `info` (built by the FMU's dispatch on `n`).
pub fn engine_of<M: Model>(
    logger: Logger,
    id: &'static str,
    info: ModelInfo,
    token: String,
    resource_dir: Option<std::path::PathBuf>,
) -> Box<dyn Engine> {
    Box::new(Instance::<M, Callback>::new(
        logger,
        &NAMES,
        id,
        info,
        token,
        resource_dir,
    ))
}

type Snap<M> = fmu_core::engine::Snapshot<M>;

impl<M: Model> Engine for Instance<M, Callback> {
    fn allowed(&self, func: &str, mask: u32) -> Result<(), Status> {
        Instance::allowed(self, func, mask)
    }
    fn state(&self) -> State {
        Instance::state(self)
    }
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        Instance::set_debug_logging(self, on, categories)
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        Instance::setup_experiment(self, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Status {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Status {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> Status {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> Status {
        Instance::reset(self)
    }
    fn get_real_run(&mut self, func: &str, vrs: &[u32], out: &mut [f64]) -> Status {
        Instance::get_real_run(self, func, vrs, out)
    }
    fn get_ints(&mut self, func: &str, acc: Accessor, vrs: &[u32], out: &mut [i32]) -> Status {
        Instance::get_ints(self, func, acc, vrs, out)
    }
    fn check_reals_run(&self, func: &str, vrs: &[u32], vals: &[f64]) -> Result<(), Status> {
        Instance::check_reals_run(self, func, vrs, vals)
    }
    fn apply_reals_run(&mut self, vrs: &[u32], vals: &[f64]) {
        Instance::apply_reals_run(self, vrs, vals)
    }
    fn check_ints(
        &self,
        func: &str,
        acc: Accessor,
        vrs: &[u32],
        vals: &[i32],
    ) -> Result<(), Status> {
        Instance::check_ints(self, func, acc, vrs, vals)
    }
    fn apply_ints(&mut self, acc: Accessor, vrs: &[u32], vals: &[i32]) {
        Instance::apply_ints(self, acc, vrs, vals)
    }
    fn do_step(&mut self, t: f64, h: f64) -> (Status, bool, f64) {
        let st = Instance::do_step(self, t, h);
        (st, self.terminated(), self.last_successful_time())
    }
    fn last_successful_time(&self) -> f64 {
        Instance::last_successful_time(self)
    }
    fn terminated(&self) -> bool {
        Instance::terminated(self)
    }
    fn time(&self) -> f64 {
        Instance::time(self)
    }
    fn save(&self) -> Saved {
        Box::new(self.get_fmu_state())
    }
    fn save_into(&self, s: &mut Saved) -> bool {
        match s.downcast_mut::<Snap<M>>() {
            Some(s) => {
                self.get_fmu_state_into(s);
                true
            }
            None => false,
        }
    }
    fn restore(&mut self, s: &Saved) -> bool {
        match s.downcast_ref::<Snap<M>>() {
            Some(s) => {
                self.set_fmu_state(s);
                true
            }
            None => false,
        }
    }
    fn serialize(&self, s: &Saved) -> Option<Vec<u8>> {
        s.downcast_ref::<Snap<M>>()
            .map(|s| Instance::serialize(self, s))
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<Saved, SnapshotError> {
        Instance::deserialize(self, bytes).map(|s| Box::new(s) as Saved)
    }
    fn log(&self, status: Status, message: &str) {
        self.logger().status(status, message);
    }
    fn set_fatal(&mut self) {
        Instance::set_fatal(self)
    }
    fn into_logger(self: Box<Self>) -> Logger {
        Instance::into_logger(*self)
    }
}
