//! HexapodPlant's tests, in one binary (link time): the FMU against `hexapod::Plant` in
//! Co-Simulation (FMI 2.0 and 3.0) and Model Exchange, Discard and roll-back outside the
//! workspace, FMU states, the checked-in modelDescriptions, the API fuzzers.
mod common;
mod cs;
mod description;
mod fuzz;
mod me;
