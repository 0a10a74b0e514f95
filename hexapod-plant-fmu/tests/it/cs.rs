//! Co-Simulation against `hexapod::Plant`: the same outputs bit for bit (FMI 2.0 and 3.0),
//! Discard naming the cause and rolled back outside the workspace and near a singularity,
//! FMU states that continue bit-identically, a step too long for the substep limit refused.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use crate::common::*;
use ::HexapodPlant::*;
use fmi2::testing::LogSink;
use fmi2::types::fmi2Status::*;
use fmi2::types::*;

/// The largest distance of the platform from its start over a run (m), to show it moved.
fn displacement(y: &[f64; OUTPUTS], y0: &[f64; OUTPUTS]) -> f64 {
    (18..21).map(|k| (y[k] - y0[k]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn fmi2_co_simulation_matches_the_core_bit_for_bit() {
    let sink = LogSink::default();
    let i = Inst::new(&sink, CS);
    assert_eq!(i.init(), fmi2OK, "{}", sink.text());
    let mut core = hexapod::Plant::new(hexapod::PlantParams::default()).unwrap();
    let (h, mut t, mut moved) = (1e-3, 0.0, 0.0_f64);
    let y0 = i.outputs();
    assert_eq!(y0, core_outputs(&core));
    for k in 0..500 {
        let f = forces(t);
        i.set_tau(&f);
        assert_eq!(fmi2DoStep(i.c, t, h, 1), fmi2OK, "{}", sink.text());
        core.step(t, h, f).unwrap();
        t += h;
        let y = i.outputs();
        assert_eq!(y, core_outputs(&core), "step {k}, t = {t}");
        moved = moved.max(displacement(&y, &y0));
    }
    println!(
        "FMI 2.0: 500 steps bit-identical; the platform moved up to {:.3} mm",
        moved * 1e3
    );
    assert!(moved > 1e-3, "the forces moved the platform: {moved} m");
}

#[test]
fn fmi3_co_simulation_matches_the_core_bit_for_bit() {
    let sink = fmi3::testing::LogSink::default();
    let i = Inst3::new(&sink);
    let mut core = hexapod::Plant::new(hexapod::PlantParams::default()).unwrap();
    let (h, mut t) = (1e-3, 0.0);
    for k in 0..300 {
        let f = forces(t);
        i.set_tau(&f);
        assert_eq!(
            i.step(t, h),
            fmi3::types::fmi3Status::fmi3OK,
            "{}",
            sink.text()
        );
        core.step(t, h, f).unwrap();
        t += h;
        assert_eq!(i.outputs(), core_outputs(&core), "step {k}, t = {t}");
    }
}

/// Steps with forces `f` until a step fails; returns its status, the outputs before it and
/// the time it started at.
fn step_until_failure(i: &Inst, f: [f64; 6]) -> (fmi2Status, [f64; OUTPUTS], f64) {
    i.set_tau(&f);
    let (mut t, h) = (0.0, 1e-3);
    for _ in 0..2000 {
        let before = i.outputs();
        let st = fmi2DoStep(i.c, t, h, 1);
        if st != fmi2OK {
            return (st, before, t);
        }
        t += h;
    }
    panic!("2 s without leaving the workspace: {}", i.sink.text());
}

/// Leaving the stroke (all legs pulled in), and a singularity (the condition-number bound
/// lowered to just above its value at home, then the platform pushed sideways): Discard with
/// the cause, the outputs and the last successful time those of the start of the step, no
/// NaN, not terminated; the instance can still be read.
#[test]
fn leaving_the_workspace_is_a_discard_naming_the_cause_and_rolls_back() {
    let p = hexapod::PlantParams::default();
    let ls = hexapod::LegState::new(&p.geometry, &p.initial_pose);
    let home_cond = ls.condition(hexapod::Kinematics::new(p.geometry, p.workspace).char_length);
    let hold = holding_forces();
    let cases: [(Option<f64>, [f64; 6], &str); 2] = [
        (None, hold.map(|f| f - 300.0), "is outside its stroke"),
        (
            Some(home_cond * 1.01),
            std::array::from_fn(|k| hold[k] + if k % 2 == 0 { 200.0 } else { -200.0 }),
            "near a singularity",
        ),
    ];
    for (max_condition, f, cause) in cases {
        let sink = LogSink::default();
        let i = Inst::new(&sink, CS);
        if let Some(c) = max_condition {
            assert_eq!(i.set_param("max_condition", c), fmi2OK);
        }
        assert_eq!(i.init(), fmi2OK, "{}", sink.text());
        let (st, before, t) = step_until_failure(&i, f);
        let log = sink.text();
        println!("{log}");
        assert_eq!(st, fmi2Discard, "{log}");
        assert!(
            log.contains("[logStatusDiscard]") && log.contains(cause),
            "{log}"
        );
        let after = i.outputs();
        assert!(after.iter().all(|v| v.is_finite()), "{after:?}");
        assert_eq!(after, before, "the outputs of the start of the failed step");
        let (mut term, mut last) = (1, f64::NAN);
        // SAFETY: valid out pointers.
        unsafe {
            let kind = fmi2StatusKind::fmi2Terminated as i32;
            assert_eq!(fmi2GetBooleanStatus(i.c, kind, &mut term), fmi2OK);
            let kind = fmi2StatusKind::fmi2LastSuccessfulTime as i32;
            assert_eq!(fmi2GetRealStatus(i.c, kind, &mut last), fmi2OK);
        }
        assert_eq!(term, 0, "a failure, not a request to end");
        assert!(
            (last - t).abs() < 1e-12,
            "last successful time {last} vs {t}"
        );
        let rolled = format!(
            "rolled back to the start of the step, t = {} s",
            fmu_core::time::Time(t)
        );
        assert!(log.contains(&rolled), "{log}");
    }
}

/// Serializes the state after `steps` steps of [`forces`].
fn saved(i: &Inst, steps: usize) -> Vec<u8> {
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        i.set_tau(&forces(t));
        assert_eq!(fmi2DoStep(i.c, t, 1e-3, 1), fmi2OK, "{}", i.sink.text());
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut n = 0usize;
    // SAFETY: valid out pointers; the state is freed below.
    unsafe {
        assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut n), fmi2OK);
        let mut buf = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(i.c, s, buf.as_mut_ptr().cast(), n),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK);
        buf
    }
}

/// Runs `steps` more steps from `t0`; returns the outputs after each.
fn continue_run(i: &Inst, t0: f64, steps: usize) -> Vec<[f64; OUTPUTS]> {
    (0..steps)
        .map(|k| {
            let t = t0 + k as f64 * 1e-3;
            i.set_tau(&forces(t));
            assert_eq!(fmi2DoStep(i.c, t, 1e-3, 1), fmi2OK, "{}", i.sink.text());
            i.outputs()
        })
        .collect()
}

#[test]
fn a_serialized_state_continues_bit_identically_in_a_fresh_instance() {
    let sink = LogSink::default();
    let i = Inst::new(&sink, CS);
    assert_eq!(i.init(), fmi2OK);
    let buf = saved(&i, 100);
    let t0 = 100.0 * 1e-3;
    let first = continue_run(&i, t0, 100);
    let sink2 = LogSink::default();
    let j = Inst::new(&sink2, CS);
    assert_eq!(j.init(), fmi2OK);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: the buffer and its length; the state is set and freed.
    unsafe {
        let st = fmi2DeSerializeFMUstate(j.c, buf.as_ptr().cast(), buf.len(), &mut s);
        assert_eq!(st, fmi2OK, "{}", sink2.text());
        assert_eq!(fmi2SetFMUstate(j.c, s), fmi2OK, "{}", sink2.text());
        assert_eq!(fmi2FreeFMUstate(j.c, &mut s), fmi2OK);
    }
    // Serialized again, the same bytes. (A restore that normalised the saved quaternion once
    // more broke this; this run's quaternion happens to survive that, the fmi3 fuzzer's
    // FUZZ_SEED=1798191777064457706 did not.)
    assert!(
        saved(&j, 0) == buf,
        "the restored state is the saved one bit for bit"
    );
    assert_eq!(continue_run(&j, t0, 100), first);
}

#[test]
fn a_step_beyond_the_substep_limit_is_an_error_and_changes_nothing() {
    let sink = LogSink::default();
    let i = Inst::new(&sink, CS);
    assert_eq!(i.init(), fmi2OK);
    let before = i.outputs();
    let h = 1.0001e-4 * hexapod::MAX_SUBSTEPS as f64;
    assert_eq!(fmi2DoStep(i.c, 0.0, h, 1), fmi2Error);
    assert!(sink.text().contains("RK4 substeps"), "{}", sink.text());
    assert_eq!(i.outputs(), before);
    assert_eq!(fmi2DoStep(i.c, 0.0, 1e-3, 1), fmi2OK, "{}", sink.text());
}
