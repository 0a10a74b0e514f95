//! `cosim`: a co-simulation master for FMI 2.0 Co-Simulation FMUs described by SSP 1.0.
//!
//! - [`import`]: load an FMU (unzip, modelDescription, libloading, logger) as a safe instance.
//! - [`ssp`]: read and write SSP 1.0 systems (`.ssp` archive or `.ssd` + FMUs), parameter sets.
//! - [`system`]: the master algorithm (Gauss-Seidel by direct feedthrough, or Jacobi).
//! - [`results`], [`metrics`], [`plots`]: CSV, the paper's Table 2 metrics, PNG figures.

pub mod import;
pub mod metrics;
pub mod plots;
pub mod results;
pub mod ssp;
pub mod sweep;
pub mod system;
pub mod tune;
