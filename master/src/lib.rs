//! `cosim`: a co-simulation master for FMI 2.0 Co-Simulation FMUs described by SSP 1.0.
//!
//! - [`import`]: load an FMU (unzip, modelDescription, libloading, logger) as a safe instance.
//! - [`ssp`]: read SSP 1.0 systems (`.ssp` archive or `.ssd` + FMUs), parameter sets.

pub mod import;
pub mod ssp;
