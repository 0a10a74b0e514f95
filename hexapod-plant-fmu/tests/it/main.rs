//! HexapodPlant's tests, in one binary (link time): the FMU against `hexapod::Plant` in
//! Co-Simulation (FMI 2.0 and 3.0) and Model Exchange, Discard and roll-back outside the
//! workspace, FMU states, the checked-in modelDescriptions, the API fuzzers, no allocation per
//! step (this binary counts allocations per thread).
mod common;
mod cs;
mod description;
mod fuzz;
mod me;
mod no_alloc;

#[global_allocator]
static ALLOC: test_support::alloc_counter::Counting = test_support::alloc_counter::Counting;
