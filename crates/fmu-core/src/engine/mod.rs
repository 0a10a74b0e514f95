//! The engine every adapter drives: one instance of a model with the Co-Simulation state
//! machine, guards, time keeping and FMU state ([`Instance`]), the serialized-state format
//! ([`snapshot`]) and the version-neutral half of logging ([`log`]: categories and enable
//! flags in front of the adapter's [`Sink`]).
//!
//! It works on flat stores (one value reference per scalar, FMI 2.0 numbering) and reports the
//! core [`crate::Status`]. An adapter (`fmi2`, `fmi3`) is a thin C shell on top: it checks the
//! GUID or instantiation token, names its functions in the messages ([`Names`]), maps the
//! status onto its C enum, implements the [`Sink`] with its callback, and (FMI 3.0) maps
//! array variables onto the flat value references.

pub mod instance;
pub mod log;
pub mod snapshot;

pub use instance::{Instance, Names};
pub use log::{Category, Logger, Silent, Sink};
pub use snapshot::{Snapshot, SnapshotError, TIME_RTOL, time_tolerance};
