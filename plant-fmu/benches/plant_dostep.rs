//! PrrPlant doStep with a 1 ms communication step through the FMI boundary (set tau, doStep,
//! get 12 outputs) vs `prr::Plant::step` called directly; prints the time per RK4 substep and
//! checks that the FMI path does not allocate.
use criterion::{Criterion, criterion_group};
use std::hint::black_box;
use std::time::Instant;

use test_support::alloc_counter;
use test_support::hot_plant as common_plant;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

const H: f64 = 1e-3;

fn direct_period(p: &mut prr::Plant, t: &mut f64) {
    let f = 20.0 * (40.0 * *t).sin();
    p.step(*t, H, [f, -f, 0.5 * f]).unwrap();
    *t += H;
}

fn benches(c: &mut Criterion) {
    let sink = fmi2::testing::LogSink::default();
    let mut g = c.benchmark_group("plant_1ms_step");
    let mut fmu = common_plant::HotPlant::new(&sink, H);
    g.bench_function("fmi_set3_dostep_get12", |b| {
        b.iter(|| black_box(fmu.period()))
    });
    let mut p = prr::Plant::new(prr::PlantParams::default()).unwrap();
    let mut t = 0.0;
    g.bench_function("direct_plant_step", |b| {
        b.iter(|| direct_period(&mut p, &mut t))
    });
    g.finish();
}

fn report() {
    let n = 5000;
    let substeps = (H / prr::PlantParams::default().h_int).round();
    let sink = fmi2::testing::LogSink::default();
    let mut fmu = common_plant::HotPlant::new(&sink, H);
    fmu.period();
    let a0 = alloc_counter::allocations();
    let t0 = Instant::now();
    for _ in 0..n {
        black_box(fmu.period());
    }
    let per_fmi = t0.elapsed().as_secs_f64() / n as f64;
    let allocs = alloc_counter::allocations() - a0;
    let mut p = prr::Plant::new(prr::PlantParams::default()).unwrap();
    let mut t = 0.0;
    let t0 = Instant::now();
    for _ in 0..n {
        direct_period(&mut p, &mut t);
    }
    let per_direct = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "plant 1 ms step ({substeps} RK4 substeps): FMI {:.2} us, direct {:.2} us, ratio FMI/direct = {:.3}; {:.3} us per RK4 substep; {:.0}x real time; allocations in {n} FMI steps: {allocs}",
        per_fmi * 1e6,
        per_direct * 1e6,
        per_fmi / per_direct,
        per_fmi * 1e6 / substeps,
        H / per_fmi
    );
    assert_eq!(allocs, 0, "the plant's hot path allocated");
}

criterion_group!(group, benches);

fn main() {
    group();
    report();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}
