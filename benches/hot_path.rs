//! Controller hot path: one period through the FMI boundary (fmi2SetReal of 15 inputs,
//! fmi2GetReal of 9 outputs, fmi2DoStep) vs the same law called directly in Rust.
//! Prints the ratio and checks that the FMI path makes no allocation.
use criterion::{Criterion, criterion_group};
use std::hint::black_box;
use std::time::Instant;

#[path = "../tests/common/alloc_counter.rs"]
mod alloc_counter;
#[path = "../tests/common/hot_path.rs"]
mod hot_path;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

use ::SyncController::laws::{
    Signals, SyncCoupling, SyncParams, SyncState, sync_advance, sync_output,
};
use ::SyncController::model::defaults as d;
use ::SyncController::*;

fn pure_setup() -> (SyncParams<3>, SyncState<3>, Signals<3>) {
    let p = SyncParams {
        coupling: SyncCoupling::inverse_reference(d::Q_REF_MIN),
        beta: d::BETA,
        lambda: d::LAMBDA,
        kh: [d::KH; 3],
        kc: [d::KC; 3],
        kr: [d::KR; 3],
        keps: d::KEPS,
        delta_h: d::DELTA_H,
        delta_c: d::DELTA_C,
        sat_width: d::SAT_WIDTH,
        tau_max: 0.0,
    };
    let x = Signals {
        q_ref: [0.05, 0.06, 0.07],
        v_ref: [0.1; 3],
        a_ref: [0.0; 3],
        q: [0.0499, 0.0599, 0.0699],
        v: [0.099; 3],
    };
    (p, SyncState::default(), x)
}

fn pure_period(p: &SyncParams<3>, st: &mut SyncState<3>, x: &Signals<3>) -> f64 {
    let out = sync_output(p, st, x).unwrap();
    sync_advance(p, st, x, 1e-3).unwrap();
    out.tau[0]
}

fn benches(c: &mut Criterion) {
    let sink = fmi2::testing::LogSink::default();
    let mut hot = hot_path::Hot::new::<3>(&fmi2::fuzz_api!(), &sink, 1);
    let (p, mut st, x) = pure_setup();
    let mut g = c.benchmark_group("controller_period");
    g.bench_function("fmi_boundary_set15_get9_dostep", |b| {
        b.iter(|| black_box(hot.period()))
    });
    g.bench_function("pure_law_output_advance", |b| {
        b.iter(|| black_box(pure_period(&p, &mut st, black_box(&x))))
    });
    g.finish();
}

fn ratio_report() {
    let n = 200_000;
    let sink = fmi2::testing::LogSink::default();
    let mut hot = hot_path::Hot::new::<3>(&fmi2::fuzz_api!(), &sink, 1);
    hot.period();
    let a0 = alloc_counter::allocations();
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(hot.period());
    }
    let fmi = t0.elapsed().as_secs_f64() / n as f64;
    let allocs = alloc_counter::allocations() - a0;
    let (p, mut st, x) = pure_setup();
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(pure_period(&p, &mut st, black_box(&x)));
    }
    let pure = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "controller period through the FMI boundary: {:.1} ns; pure law: {:.1} ns; ratio FMI/pure = {:.2}; allocations in {n} FMI periods: {allocs}",
        fmi * 1e9,
        pure * 1e9,
        fmi / pure
    );
    assert_eq!(allocs, 0, "the hot path allocated");
}

criterion_group!(group, benches);

fn main() {
    group();
    ratio_report();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}
