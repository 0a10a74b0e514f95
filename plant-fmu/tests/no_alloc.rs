//! The plant's hot path (fmi2SetReal + fmi2DoStep with 20 RK4 substeps + fmi2GetReal) does
//! not allocate.
use test_support::alloc_counter;
use test_support::hot_plant as common_plant;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

#[test]
fn plant_do_step_does_not_allocate() {
    let sink = fmi2::testing::LogSink::default();
    let mut p = common_plant::HotPlant::new(&sink, 1e-3);
    p.period();
    let before = alloc_counter::allocations();
    for _ in 0..500 {
        assert_eq!(
            p.period(),
            fmi2::types::fmi2Status::fmi2OK,
            "{}",
            sink.text()
        );
    }
    assert_eq!(alloc_counter::allocations() - before, 0);
    assert!(p.y.iter().all(|v| v.is_finite()));
}
