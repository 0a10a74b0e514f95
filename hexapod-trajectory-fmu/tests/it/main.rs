//! HexapodTrajectory's tests, in one binary (link time): the outputs against
//! `hexapod::HexapodTrajectory` in Co-Simulation (FMI 2.0 and 3.0) and Model Exchange, a path
//! outside the workspace refused with its cause, the checked-in modelDescriptions, the API
//! fuzzers.
mod fmu;
mod fuzz;
