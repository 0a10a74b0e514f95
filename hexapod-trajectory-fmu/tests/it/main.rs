//! HexapodTrajectory's tests, in one binary (link time): the outputs against
//! `hexapod::HexapodTrajectory` in Co-Simulation (FMI 2.0 and 3.0) and Model Exchange, a path
//! outside the workspace refused with its cause, the checked-in modelDescriptions, the API
//! fuzzers, no allocation per step (this binary counts allocations per thread).
mod fmu;
mod fuzz;

#[global_allocator]
static ALLOC: test_support::alloc_counter::Counting = test_support::alloc_counter::Counting;
