//! The SyncController model for n joints, without FMI export: the FMU crates (the root crate
//! `SyncController` for n = 3, `controllers/n2`, `n4`, `n6`) are thin shells that export one
//! `SyncControllerN<n>` each, so that no binary carries another's `fmi2*` symbols.
//!
//! - [`laws`]: the control laws as plain Rust (synchronous eq. 6-12, PID, adaptive eq. 24-25),
//!   generic over the number of joints; they know nothing of FMI.
//! - [`model`]: the FMU's variable table (rows, families over the joints) and its mapping onto
//!   the laws.

pub mod laws;
pub mod model;

pub use model::{SyncController, SyncControllerN};
