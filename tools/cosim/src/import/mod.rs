//! FMU import: load an FMI 2.0 or FMI 3.0 Co-Simulation FMU and drive it through a safe
//! [`Instance`] (FMI 2.0), [`Instance3`] (FMI 3.0) or [`Slave`] (either: what the master uses).
//!
//! - [`Fmu::load`] unzips the archive into a temporary directory (removed when the last
//!   [`Fmu`]/[`Instance`] using it is dropped), reads `modelDescription.xml` with the project's
//!   [`fmi2::schema`] types, loads `binaries/linux64/<modelIdentifier>.so` with
//!   `RTLD_LOCAL | RTLD_NOW` and resolves all 34 fmi2 Co-Simulation functions once.
//! - [`Instance::instantiate`] creates an instance; every FMI call is a method returning
//!   `Result<_, FmiCallError>`, whose error names the function, the status, the instance and
//!   carries the FMU's own log messages of that call.
//! - The logger callback is C (`logger.c`: a variadic function, which stable Rust cannot
//!   define); it formats the message and hands it to `logger`, which forwards it to `tracing`
//!   and keeps the last [`LOG_CAPACITY`] messages of each instance.
//! - FMI 3.0 ([`md3`], [`Layout`], [`Instance3`]): the modelDescription is read with
//!   [`fmi_schema::fmi3`], arrays and structural parameters included, into the master's view
//!   ([`md3::ModelDescription3`]); `binaries/x86_64-linux/<modelIdentifier>.so` is loaded and the
//!   fmi3 functions the master calls are resolved; every scalar and array element is one flat
//!   variable of an FMI 2.0-style description, so SSP validation, connections, recording and
//!   `--set` work on both versions alike. Its logger callback is not variadic: plain Rust.
//!
//! All `unsafe` code of the master lives in this module.
#![allow(unsafe_code)] // the FMI boundary: every unsafe block has a `// SAFETY:` comment

mod error;
mod fmu;
mod functions;
mod functions3;
mod instance;
mod instance3;
mod layout;
mod logger;
pub mod md3;
mod slave;

pub use error::{FmiCallError, ImportError};
pub use fmi_sys::fmi2::{fmi2Status as Status, fmi2StatusKind as StatusKind};
pub use fmu::{Fmu, PLATFORM, PLATFORM3};
pub use functions::SYMBOLS;
pub use functions3::SYMBOLS3;
pub use instance::{FmuState, Instance, StepOutcome};
pub use instance3::{Instance3, Scalar};
pub use layout::Layout;
pub use logger::{LOG_CAPACITY, LogMessage};
pub use slave::Slave;
