//! The hot path (fmi2SetReal + fmi2GetReal + fmi2DoStep) does not allocate, for every law
//! (the shared body: `common::hot_path::assert_no_allocation`, also run by SyncController2/4/6,
//! controllers/n*/tests/no_alloc.rs).
mod common {
    pub mod alloc_counter;
    pub mod hot_path;
}
use ::SyncController::*;
use common::alloc_counter::Counting;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn hot_path_does_not_allocate() {
    common::hot_path::assert_no_allocation::<3>(&fmi2::fuzz_api!());
}
