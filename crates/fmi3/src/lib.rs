//! The FMI 3.0 Co-Simulation adapter of the project, written once for all FMUs, on the engine
//! of `fmu-core` (the same state machine, guards, time keeping and FMU state as the FMI 2.0
//! adapter `fmi2`; only this C shell differs).
//!
//! Design:
//! - A model crate implements [`Fmu3`]: its table rows, its axes ([`Axes`]: fixed, or the
//!   structural parameter `n` at value reference 0), its flat table for `n` axes and the
//!   engine for `n` (for the controller a dispatch over N = 2..=16 onto the monomorphized
//!   `SyncControllerN<N>`, so the FMI 3.0 controller runs the FMI 2.0 one's arithmetic).
//! - The engine is the core's `fmu_core::engine::Instance` of that model, built by
//!   [`engine_of`] and held behind the core's object-safe trait `fmu_core::engine::Engine`
//!   ([`DynEngine`]): one pointer whatever `n`, and no interface of the engine of its own
//!   here ([`Fmi3Instance`] calls the core's methods; FMU states are the core's type-erased
//!   `Saved`, with the `n` they were saved with).
//! - [`export_fmu3!`] emits every `fmi3*` function. Model Exchange runs on the engine's ME
//!   half for an FMU whose [`Fmu3::model_exchange`] is Some (the others refuse
//!   fmi3InstantiateModelExchange with a message); the unsupported ones (Scheduled Execution,
//!   clocks, derivatives) return fmi3Error with a message.
//! - Value references are row-based ([`layout`]): a family over the axes is one array
//!   variable (`<Dimension valueReference="0"/>` on `n`, or `<Dimension start="3"/>`), whose
//!   elements map onto the engine's flat value references; nValues is the sum of the element
//!   counts. Enumerations are accessed as Int64, `n` as UInt64, Booleans as C `bool`.
//! - ConfigurationMode (from Instantiated) sets `n`; fmi3ExitConfigurationMode builds the
//!   engine and the layout for it (the only allocation besides instantiation and FMU states).
//!   ReconfigurationMode (from StepMode) exists, but `n` is fixed, so nothing changes there.
//! - [`description`] writes the FMI 3.0 modelDescription.xml (instantiationToken = a hash of
//!   the XML written without it, like the FMI 2.0 GUID).
//!
//! The C types are [`types`] (`fmi_sys::fmi3`, re-exported: the same types and function types
//! the importer uses); every exported function the importer calls is checked at compile time
//! against its standard function type (`fmi3DoStepTYPE`, ...).
//!
//! `unsafe` lives in [`export`] and [`log`] (and the shared `fmi_sys::ffi` helpers), and in the
//! API fuzzer that calls the C functions (`fuzz`, with the feature `fuzz`), each
//! block with a `// SAFETY:` line.
#![deny(missing_docs)]

pub mod description;
pub mod engine;
pub mod export;
#[cfg(feature = "fuzz")]
pub mod fuzz;
pub mod instance;
pub mod layout;
pub mod log;
mod model;
pub mod testing;

/// The FMI 3.0 C types and the standard's function types: `fmi_sys::fmi3`, re-exported so
/// that `fmi3::types::..` keeps naming them (the importer uses the same crate).
pub use fmi_sys::fmi3 as types;

pub use engine::{DynEngine, NAMES, engine_of};
pub use instance::{Fmi3Instance, Mode};
pub use model::{Axes, Fmu3};

/// fmu-core, for the paths of [`fixed_fmu3!`] in the model crates.
#[doc(hidden)]
pub use fmu_core as __fmu_core;
