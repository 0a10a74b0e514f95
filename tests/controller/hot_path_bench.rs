//! Controller hot path: one period through the FMI boundary (fmi2SetReal of 15 inputs,
//! fmi2GetReal of 9 outputs, fmi2DoStep; FMI 3.0: fmi3SetFloat64 of the 5 input arrays,
//! fmi3GetFloat64 of the 3 output arrays, fmi3DoStep, n = 3) vs the same law called directly
//! in Rust. Prints both ratios, measured in the same run, and checks that neither FMI path
//! allocates. The three are timed in alternating rounds; each figure is the mean over all
//! rounds.
use criterion::{Criterion, criterion_group};
use std::hint::black_box;
use std::time::Instant;

mod common;
use common::{hot_path, hot3};
use test_support::alloc_counter;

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
    let sink3 = fmi3::testing::LogSink::default();
    let mut hot3 = hot3::Hot3::new(&sink3, 1, 3);
    g.bench_function("fmi3_boundary_set5arrays_get3arrays_dostep", |b| {
        b.iter(|| black_box(hot3.period()))
    });
    g.bench_function("pure_law_output_advance", |b| {
        b.iter(|| black_box(pure_period(&p, &mut st, black_box(&x))))
    });
    g.finish();
}

/// Seconds per call of `f` over `n` calls.
fn per_call(n: usize, mut f: impl FnMut()) -> f64 {
    let t0 = Instant::now();
    for _ in 0..n {
        f();
    }
    t0.elapsed().as_secs_f64() / n as f64
}

fn ratio_report() {
    // 20 rounds of 10,000 periods, FMI 2.0, FMI 3.0 and the pure law in turn, so that a
    // change of the machine's load during the run falls on all three alike.
    let (rounds, per_round) = (20, 10_000);
    let n = rounds * per_round;
    let sink = fmi2::testing::LogSink::default();
    let mut hot = hot_path::Hot::new::<3>(&fmi2::fuzz_api!(), &sink, 1);
    hot.period();
    let sink3 = fmi3::testing::LogSink::default();
    let mut hot3 = hot3::Hot3::new(&sink3, 1, 3);
    hot3.period();
    let (p, mut st, x) = pure_setup();
    let (mut fmi, mut fmi3, mut pure, mut allocs, mut allocs3) = (0.0, 0.0, 0.0, 0, 0);
    for _ in 0..rounds {
        let a0 = alloc_counter::allocations();
        fmi += per_call(per_round, || {
            black_box(hot.period());
        }) / rounds as f64;
        allocs += alloc_counter::allocations() - a0;
        let a0 = alloc_counter::allocations();
        fmi3 += per_call(per_round, || {
            black_box(hot3.period());
        }) / rounds as f64;
        allocs3 += alloc_counter::allocations() - a0;
        pure += per_call(per_round, || {
            black_box(pure_period(&p, &mut st, black_box(&x)));
        }) / rounds as f64;
    }
    println!(
        "controller period through the FMI boundary: {:.1} ns; pure law: {:.1} ns; ratio FMI/pure = {:.2}; allocations in {n} FMI periods: {allocs}",
        fmi * 1e9,
        pure * 1e9,
        fmi / pure
    );
    println!(
        "controller period through the FMI 3.0 boundary (n = 3, arrays): {:.1} ns; ratio FMI 3.0/pure = {:.2} (FMI 2.0: {:.2}, same run); allocations in {n} FMI 3.0 periods: {allocs3}",
        fmi3 * 1e9,
        fmi3 / pure,
        fmi / pure
    );
    assert_eq!(allocs, 0, "the hot path allocated");
    assert_eq!(allocs3, 0, "the FMI 3.0 hot path allocated");
}

criterion_group!(group, benches);

fn main() {
    group();
    ratio_report();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}
