//! The FMI 3.0 hot path (fmi3SetFloat64 + fmi3GetFloat64 + fmi3DoStep) does not allocate, for
//! every law and for n = 2, 3, 6 (the buffers are sized when configuration mode ends).
mod common {
    pub mod hot3;
}
#[path = "../../../tests/common/alloc_counter.rs"]
mod alloc_counter;
use alloc_counter::{Counting, allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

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
