//! The hot paths of every SyncController FMU do not allocate, for every law: FMI 2.0
//! (fmi2SetReal + fmi2GetReal + fmi2DoStep) for n = 2, 3, 4, 6, through each build's C
//! functions (the shared body `common::hot_path::assert_no_allocation`), and FMI 3.0
//! (fmi3SetFloat64 + fmi3GetFloat64 + fmi3DoStep) for n = 2, 3, 6 (the buffers are sized when
//! configuration mode ends).
mod common;
use test_support::alloc_counter::{Counting, allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn hot_path_does_not_allocate() {
    use ::SyncController::*;
    common::hot_path::assert_no_allocation::<3>(&fmi2::fuzz_api!());
}

#[test]
fn hot_path_of_sync_controller_2_does_not_allocate() {
    use ::SyncController::n2::*;
    common::hot_path::assert_no_allocation::<2>(&fmi2::fuzz_api!());
}

#[test]
fn hot_path_of_sync_controller_4_does_not_allocate() {
    use ::SyncController::n4::*;
    common::hot_path::assert_no_allocation::<4>(&fmi2::fuzz_api!());
}

#[test]
fn hot_path_of_sync_controller_6_does_not_allocate() {
    use ::SyncController::n6::*;
    common::hot_path::assert_no_allocation::<6>(&fmi2::fuzz_api!());
}

#[test]
fn fmi3_hot_path_does_not_allocate() {
    let a0 = allocations();
    let v = std::hint::black_box(vec![1u8; 3]);
    assert!(allocations() > a0 && v.len() == 3, "the counter counts");
    for n in [2, 3, 6] {
        for law in [1, 2, 3] {
            let sink = fmi3::testing::LogSink::default();
            let mut hot = common::hot3::Hot3::new(&sink, law, n);
            hot.period();
            let before = allocations();
            for _ in 0..10_000 {
                assert_eq!(
                    hot.period(),
                    fmi3::types::fmi3Status::fmi3OK,
                    "{}",
                    sink.text()
                );
            }
            let k = allocations() - before;
            assert_eq!(k, 0, "n = {n}, law {law}: {k} allocations in 10000 periods");
        }
    }
}
