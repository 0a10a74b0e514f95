//! One 1 ms communication step of the plant (default parameters: 20 RK4 substeps of 50 us,
//! four dynamics evaluations each), and one trajectory sample.
//!
//! `cargo bench -p prr --bench plant_step`

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use prr::*;

const H: f64 = 1e-3;

fn bench(c: &mut Criterion) {
    let params = PlantParams::default();
    let mut plant = Plant::new(params).unwrap();
    // A moving state: one step with a force first.
    plant.step(0.0, H, [200.0, -150.0, 100.0]).unwrap();
    let s0 = *plant.state();
    let substeps = (H / params.h_int).round();

    c.bench_function("plant_step_1ms", |b| {
        b.iter(|| {
            plant.set_state(s0).unwrap();
            plant
                .step(black_box(H), black_box(H), black_box([50.0, -20.0, 30.0]))
                .unwrap();
            black_box(plant.pose())
        })
    });

    // Plain timing for the per-substep figure (criterion's estimate is printed above).
    // Best of 5 runs of 2000 steps (each includes restoring the state, ~0.3 us).
    let n = 2000;
    let mut per_step = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        for _ in 0..n {
            plant.set_state(s0).unwrap();
            plant.step(H, H, black_box([50.0, -20.0, 30.0])).unwrap();
        }
        per_step = per_step.min(start.elapsed().as_secs_f64() / n as f64);
    }
    println!(
        "plant step (1 ms, h_int = {:e} s, {substeps} RK4 substeps): {:.2} us per step, {:.0} ns per RK4 substep, {:.0}x real time",
        params.h_int,
        per_step * 1e6,
        per_step / substeps * 1e9,
        H / per_step
    );

    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    c.bench_function("trajectory_sample", |b| {
        b.iter(|| tr.sample(black_box(0.1234)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
