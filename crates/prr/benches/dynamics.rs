//! One PrrPlant dynamics evaluation `X''(X, X')` (IK + type-I check, mass matrix, bias
//! forces, friction, solve) and one RK4 substep (four evaluations + the checked end pose):
//! the current code ("new") against the frozen baseline (`baseline_dynamics.rs`, the code
//! before issue 12), on the same 512 states, measured in the same run.
//!
//! `cargo bench -p prr --bench dynamics` prints criterion's estimates and then, from
//! interleaved rounds (best of each, robust to other load on the machine), ns per evaluation
//! and per substep for both and the ratio new / baseline.
//!
//! Instruction counts (deterministic, independent of machine load):
//! `prr/benches/callgrind.sh` runs this binary under `valgrind --tool=callgrind` with
//! `PRR_CALLGRIND=<eval|substep>-<baseline|new>` (collection only inside the counted loop).

use test_support::baseline_dynamics;

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, Throughput};
use nalgebra::Vector3;
use prr::dynamics::{forward_dynamics, task_space};
use prr::*;

/// States per timed iteration.
const N_STATES: usize = 512;

/// One input of a dynamics evaluation.
#[derive(Clone, Copy)]
struct Input {
    x: Vector3<f64>,
    xd: Vector3<f64>,
    tau: Vector3<f64>,
    dist: Vector3<f64>,
}

/// xorshift64*, uniform in [a, b).
struct Rng(u64);
impl Rng {
    fn range(&mut self, a: f64, b: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        a + (b - a) * u
    }
}

/// Poses in and around the paper's triangle, speeds up to the path's (0.3 m/s, ~3 rad/s),
/// forces up to the actuator limit, a disturbance on one axis in every fourth state.
fn inputs() -> Vec<Input> {
    let w = prr::trajectory::default_waypoints();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    (0..N_STATES)
        .map(|k| {
            let (a, b) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
            let (a, b) = if a + b > 1.0 {
                (1.0 - a, 1.0 - b)
            } else {
                (a, b)
            };
            let x = w[0] + a * (w[1] - w[0]) + b * (w[2] - w[0]);
            let mut dist = Vector3::zeros();
            if k % 4 == 0 {
                dist[k / 4 % 3] = 20.0;
            }
            Input {
                x: x + Vector3::new(rng.range(-5e-3, 5e-3), rng.range(-5e-3, 5e-3), 0.0),
                xd: Vector3::new(
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                    rng.range(-3.0, 3.0),
                ),
                tau: Vector3::from_fn(|_, _| rng.range(-1000.0, 1000.0)),
                dist,
            }
        })
        .collect()
}

/// The current evaluation: the same composition as `Plant::accel` (private), from the
/// public functions the plant calls.
#[inline]
fn accel_new(
    p: &PlantParams,
    kin: &Kinematics,
    x: &Vector3<f64>,
    xd: &Vector3<f64>,
    tau_sat: &Vector3<f64>,
    dist: &Vector3<f64>,
) -> Option<Vector3<f64>> {
    let ks = kin.state(x).ok()?;
    let ts = task_space(&ks, &p.inertia, xd);
    let tau_net = tau_sat - friction_force(&p.friction, &ts.qd) - dist;
    let xdd = forward_dynamics(&ts, &tau_net);
    xdd.iter().all(|v| v.is_finite()).then_some(xdd)
}

/// An evaluation `X''(X, X', tau_sat, dist)`.
type Accel = fn(
    &PlantParams,
    &Kinematics,
    &Vector3<f64>,
    &Vector3<f64>,
    &Vector3<f64>,
    &Vector3<f64>,
) -> Option<Vector3<f64>>;

/// The checked end pose of a substep: `Some(J X')` if the pose passes all checks.
type EndCheck = fn(&Kinematics, &Vector3<f64>, &Vector3<f64>) -> Option<Vector3<f64>>;

/// End-of-substep check and joint velocities, baseline: IK, type I, type II, `J X'`.
fn end_baseline(kin: &Kinematics, x: &Vector3<f64>, v: &Vector3<f64>) -> Option<Vector3<f64>> {
    let ks = baseline_dynamics::state(kin, x)?;
    (ks.condition(kin.r_p) <= kin.limits.max_condition)
        .then(|| baseline_dynamics::jacobian(&ks) * v)
}

/// End-of-substep check and joint velocities with today's kinematics.
fn end_new(kin: &Kinematics, x: &Vector3<f64>, v: &Vector3<f64>) -> Option<Vector3<f64>> {
    let ks = kin.checked_state(x).ok()?;
    Some(ks.jacobian() * v)
}

/// One RK4 substep as in `Plant::substep`: four evaluations, then the checked end pose.
#[inline(always)]
fn rk4_substep(
    accel: Accel,
    end: EndCheck,
    p: &PlantParams,
    kin: &Kinematics,
    s: &Input,
) -> Option<(Vector3<f64>, Vector3<f64>, Vector3<f64>)> {
    let (x, v, h) = (s.x, s.xd, p.h_int);
    let a1 = accel(p, kin, &x, &v, &s.tau, &s.dist)?;
    let (x2, v2) = (x + 0.5 * h * v, v + 0.5 * h * a1);
    let a2 = accel(p, kin, &x2, &v2, &s.tau, &s.dist)?;
    let (x3, v3) = (x + 0.5 * h * v2, v + 0.5 * h * a2);
    let a3 = accel(p, kin, &x3, &v3, &s.tau, &s.dist)?;
    let (x4, v4) = (x + h * v3, v + h * a3);
    let a4 = accel(p, kin, &x4, &v4, &s.tau, &s.dist)?;
    let xn = x + (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
    let vn = v + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    let qd = end(kin, &xn, &vn)?;
    Some((xn, vn, qd))
}

/// The four timed loops; each runs once over all states and returns a checksum.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Case {
    EvalBaseline,
    EvalNew,
    SubstepBaseline,
    SubstepNew,
}

impl Case {
    const ALL: [Case; 4] = [
        Case::EvalBaseline,
        Case::EvalNew,
        Case::SubstepBaseline,
        Case::SubstepNew,
    ];
    fn name(self) -> &'static str {
        match self {
            Case::EvalBaseline => "eval-baseline",
            Case::EvalNew => "eval-new",
            Case::SubstepBaseline => "substep-baseline",
            Case::SubstepNew => "substep-new",
        }
    }
}

#[inline(never)]
fn counted_loop(case: Case, p: &PlantParams, kin: &Kinematics, states: &[Input]) -> f64 {
    let mut sum = 0.0;
    for s in states {
        let s = black_box(s);
        let r = match case {
            Case::EvalBaseline => baseline_dynamics::accel(p, kin, &s.x, &s.xd, &s.tau, &s.dist),
            Case::EvalNew => accel_new(p, kin, &s.x, &s.xd, &s.tau, &s.dist),
            Case::SubstepBaseline => {
                rk4_substep(baseline_dynamics::accel, end_baseline, p, kin, s).map(|r| r.1)
            }
            Case::SubstepNew => rk4_substep(accel_new, end_new, p, kin, s).map(|r| r.1),
        };
        sum += black_box(r).map_or(f64::NAN, |a| a.x);
    }
    sum
}

/// Best time per state (ns) of each case over interleaved rounds.
fn interleaved(p: &PlantParams, kin: &Kinematics, states: &[Input]) -> [f64; 4] {
    let mut best = [f64::INFINITY; 4];
    for _ in 0..100 {
        for (k, case) in Case::ALL.into_iter().enumerate() {
            let reps = 4;
            let start = Instant::now();
            for _ in 0..reps {
                black_box(counted_loop(case, p, kin, states));
            }
            let ns = start.elapsed().as_secs_f64() * 1e9 / (reps * states.len()) as f64;
            best[k] = best[k].min(ns);
        }
    }
    best
}

fn main() {
    let p = PlantParams::default();
    let kin = Kinematics::new(p.geometry, p.limits);
    let states = inputs();
    if let Ok(which) = std::env::var("PRR_CALLGRIND") {
        let case = Case::ALL.into_iter().find(|c| c.name() == which);
        let case = case.unwrap_or_else(|| panic!("PRR_CALLGRIND={which}: not a case name"));
        assert!(black_box(counted_loop(case, &p, &kin, &states)).is_finite());
        return;
    }
    // Every state is valid for both codes (else the comparison would time error paths).
    for case in Case::ALL {
        assert!(
            counted_loop(case, &p, &kin, &states).is_finite(),
            "{case:?}"
        );
    }

    let mut c = Criterion::default().configure_from_args();
    let mut group = c.benchmark_group("prr_dynamics");
    group.throughput(Throughput::Elements(N_STATES as u64));
    for case in Case::ALL {
        group.bench_function(case.name(), |b| {
            b.iter(|| counted_loop(case, &p, &kin, black_box(&states)))
        });
    }
    group.finish();
    c.final_summary();

    let [eb, en, sb, sn] = interleaved(&p, &kin, &states);
    println!(
        "dynamics evaluation: baseline {eb:.1} ns, new {en:.1} ns, new/baseline = {:.3}",
        en / eb
    );
    println!(
        "RK4 substep:         baseline {sb:.1} ns, new {sn:.1} ns, new/baseline = {:.3}",
        sn / sb
    );
}
