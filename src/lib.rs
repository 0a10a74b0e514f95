//! SyncController: synchronized control of parallel manipulators as an FMI 2.0 Co-Simulation FMU.
#![allow(non_snake_case)]

pub mod laws;
