//! The hot path (fmi2SetReal + fmi2GetReal + fmi2DoStep) of SyncController4 does not
//! allocate, for every law: the body every controller FMU shares
//! (`assert_no_allocation` in the root crate's tests/common/hot_path.rs).
#[path = "../../../tests/common/alloc_counter.rs"]
mod alloc_counter;
#[path = "../../../tests/common/hot_path.rs"]
mod hot_path;

use SyncController4::*;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

#[test]
fn hot_path_does_not_allocate() {
    hot_path::assert_no_allocation::<4>(&fmi2::fuzz_api!());
}
