//! The hot path (fmi2SetReal + fmi2GetReal + fmi2DoStep) does not allocate, for every law.
mod common {
    pub mod alloc_counter;
    pub mod hot_path;
}
use common::alloc_counter::{Counting, allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn hot_path_does_not_allocate() {
    // The counter itself works.
    let a0 = allocations();
    let v = std::hint::black_box(vec![1u8; 3]);
    assert!(allocations() > a0 && v.len() == 3);
    for law in [1, 2, 3] {
        let sink = fmi2::testing::LogSink::default();
        let mut hot = common::hot_path::Hot::new(&sink, law);
        hot.period(); // first period may touch lazily initialised state of the test harness
        let before = allocations();
        for _ in 0..10_000 {
            assert_eq!(hot.period(), fmi2::types::fmi2Status::fmi2OK);
        }
        let n = allocations() - before;
        assert_eq!(n, 0, "law {law}: {n} allocations in 10000 periods");
    }
}
