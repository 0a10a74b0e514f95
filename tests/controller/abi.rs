//! The SyncController through its exported C functions (the same symbols a master loads):
//! GUID, state machine, parameter guards, NaN, time checks, reset, FMU state, threads.
#![allow(unsafe_code)] // calls the FMI C boundary / implements an allocator; each block has a `// SAFETY:` comment
use ::SyncController::SyncController as Controller;
use ::SyncController::model::vr;
use ::SyncController::{
    fmi2DeSerializeFMUstate, fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode,
    fmi2FreeFMUstate, fmi2FreeInstance, fmi2GetFMUstate, fmi2GetInteger, fmi2GetReal,
    fmi2Instantiate, fmi2Reset, fmi2SerializeFMUstate, fmi2SerializedFMUstateSize, fmi2SetFMUstate,
    fmi2SetInteger, fmi2SetReal, fmi2SetupExperiment, fmi2Terminate,
};
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use std::ffi::CString;

fn guid() -> CString {
    let xml = fmi2::description::generate::<Controller>();
    CString::new(
        fmi2::schema::FmiModelDescription::from_xml(&xml)
            .unwrap()
            .guid,
    )
    .unwrap()
}

struct Inst<'a> {
    c: fmi2Component,
    _sink: &'a LogSink,
}

impl<'a> Inst<'a> {
    fn new(sink: &'a LogSink) -> Self {
        let cb = callbacks(sink);
        let g = guid();
        // SAFETY: valid strings and callbacks; `sink` outlives the instance.
        let c = unsafe {
            fmi2Instantiate(
                c"ctrl".as_ptr(),
                1,
                g.as_ptr(),
                c"file:///tmp/res%20dir".as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{}", sink.text());
        Inst { c, _sink: sink }
    }
    fn set(&self, vrs: &[u32], v: &[f64]) -> fmi2Status {
        // SAFETY: equal lengths.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    fn set_int(&self, vr: u32, v: i32) -> fmi2Status {
        // SAFETY: one element.
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    fn get(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: equal lengths.
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    fn init(&self) {
        assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK);
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // SAFETY: created by fmi2Instantiate, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

const INPUTS: [u32; 15] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14];
const OUTPUTS: [u32; 9] = [15, 16, 17, 18, 19, 20, 21, 22, 23];
const H: f64 = 1e-3;

/// Deterministic inputs at step k: references away from zero, measured values near them.
fn inputs(k: usize) -> [f64; 15] {
    let t = k as f64 * H;
    let mut x = [0.0; 15];
    for i in 0..3 {
        let w = 3.0 + i as f64;
        x[i] = 0.05 + 0.02 * (w * t).sin();
        x[3 + i] = 0.02 * w * (w * t).cos();
        x[6 + i] = -0.02 * w * w * (w * t).sin();
        x[9 + i] = x[i] - 1e-3 * (1.0 + i as f64) * (7.0 * t).cos();
        x[12 + i] = x[3 + i] + 0.01 * (5.0 * t).sin();
    }
    x
}

/// Steps k0..k1 from the instance's current state; the bits of every output at every step.
fn run(inst: &Inst, k0: usize, k1: usize) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in k0..k1 {
        assert_eq!(inst.set(&INPUTS, &inputs(k)), fmi2OK);
        let (s, y) = inst.get(&OUTPUTS);
        assert_eq!(s, fmi2OK);
        bits.extend(y.iter().map(|v| v.to_bits()));
        assert_eq!(fmi2DoStep(inst.c, k as f64 * H, H, 1), fmi2OK);
    }
    bits
}

#[test]
fn wrong_guid_is_refused_with_a_message() {
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    // SAFETY: valid arguments, wrong GUID.
    let c = unsafe {
        fmi2Instantiate(
            c"ctrl".as_ptr(),
            1,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let t = sink.text();
    assert!(
        t.contains("GUID") && t.contains("does not match") && t.contains("rebuild"),
        "{t}"
    );
}

#[test]
fn illegal_call_sequences_return_error() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    assert_eq!(
        fmi2DoStep(i.c, 0.0, H, 1),
        fmi2Error,
        "doStep before initialization"
    );
    assert!(
        sink.text().contains("fmi2DoStep: illegal call sequence"),
        "{}",
        sink.text()
    );
    assert_eq!(fmi2ExitInitializationMode(i.c), fmi2Error);
    let (s, _) = i.get(&OUTPUTS);
    assert_eq!(
        s, fmi2Error,
        "outputs are not defined before initialization mode"
    );
    i.init();
    assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
    assert_eq!(fmi2EnterInitializationMode(i.c), fmi2Error);
    assert_eq!(fmi2Terminate(i.c), fmi2OK);
    assert_eq!(
        fmi2DoStep(i.c, 0.0, H, 1),
        fmi2Error,
        "doStep after terminate"
    );
    assert_eq!(
        i.set(&[vr::Q_REF], &[0.1]),
        fmi2Error,
        "no set in terminated"
    );
    let (s, y) = i.get(&OUTPUTS);
    assert_eq!(s, fmi2OK, "outputs can be read after terminate");
    assert!(y.iter().all(|v| v.is_finite()));
}

#[test]
fn parameter_guards_by_causality_and_variability() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    assert_eq!(i.set_int(vr::LAW, 2), fmi2OK, "fixed parameter before init");
    assert_eq!(
        i.set_int(vr::LAW, 4),
        fmi2Error,
        "outside law's declared range [1, 3]"
    );
    assert_eq!(
        i.set(&[vr::TAU], &[1.0]),
        fmi2Error,
        "outputs cannot be set"
    );
    assert_eq!(
        i.set(&[vr::BETA], &[-1.0]),
        fmi2Error,
        "beta >= 0 (declared min)"
    );
    i.init();
    assert_eq!(
        i.set_int(vr::LAW, 1),
        fmi2Error,
        "fixed parameter after init"
    );
    assert!(
        sink.text().contains("'law'")
            && sink.text().contains("cannot be set in state StepComplete"),
        "{}",
        sink.text()
    );
    assert_eq!(
        i.set(&[vr::KP], &[1234.0]),
        fmi2OK,
        "tunable parameter after init"
    );
    let mut v = 0;
    assert_eq!(
        // SAFETY: one element.
        unsafe { fmi2GetInteger(i.c, &vr::LAW, 1, &mut v) },
        fmi2OK
    );
    assert_eq!(v, 2, "the rejected set changed nothing");
}

#[test]
fn nan_and_inf_inputs_are_rejected_and_not_applied() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    i.init();
    run(&i, 0, 3);
    let before = i.get(&OUTPUTS).1;
    assert_eq!(i.set(&[vr::Q, vr::Q + 1], &[0.05, f64::NAN]), fmi2Error);
    assert!(
        sink.text().contains("'q_2'") && sink.text().contains("not a finite number"),
        "{}",
        sink.text()
    );
    assert_eq!(i.set(&[vr::V_REF + 2], &[f64::INFINITY]), fmi2Error);
    let after = i.get(&OUTPUTS);
    assert_eq!(after.0, fmi2OK, "the instance stays usable");
    assert_eq!(
        before, after.1,
        "nothing of the rejected call was applied (q_1 included)"
    );
}

#[test]
fn step_size_and_time_are_checked() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    i.init();
    assert_eq!(fmi2DoStep(i.c, 0.0, 0.0, 1), fmi2Error);
    assert_eq!(fmi2DoStep(i.c, 0.0, -H, 1), fmi2Error);
    assert_eq!(fmi2DoStep(i.c, 0.0, f64::NAN, 1), fmi2Error);
    assert_eq!(fmi2DoStep(i.c, 0.5, H, 1), fmi2Error, "a jump in time");
    assert!(
        sink.text().contains("does not match the FMU's time 0"),
        "{}",
        sink.text()
    );
    assert_eq!(fmi2DoStep(i.c, 0.0, H, 1), fmi2OK);
    // Masters send time with round-off: 2.95000000000300 for 2.95 is accepted.
    assert_eq!(fmi2DoStep(i.c, H * (1.0 + 1e-12), H, 1), fmi2OK);
    let sink2 = LogSink::default();
    let j = Inst::new(&sink2);
    assert_eq!(fmi2SetupExperiment(j.c, 0, 0.0, 0.0, 1, 2.5 * H), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(j.c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(j.c), fmi2OK);
    assert_eq!(fmi2DoStep(j.c, 0.0, H, 1), fmi2OK);
    assert_eq!(fmi2DoStep(j.c, H, H, 1), fmi2OK);
    assert_eq!(
        fmi2DoStep(j.c, 2.0 * H, H, 1),
        fmi2Error,
        "past the stop time"
    );
    assert!(
        sink2.text().contains("past the stop time"),
        "{}",
        sink2.text()
    );
}

#[test]
fn reference_near_zero_gives_a_clear_error_not_nan() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    i.init();
    assert_eq!(i.set(&[vr::Q_REF + 1], &[2e-4]), fmi2OK);
    let (s, y) = i.get(&OUTPUTS);
    assert_eq!(s, fmi2Error);
    assert!(
        y.iter().all(|v| v.is_nan()),
        "outputs are not written on error (NaN is the test's fill value)"
    );
    let t = sink.text();
    assert!(
        t.contains("joint 2") && t.contains("q_ref_min") && t.contains("coupling = constant"),
        "{t}"
    );
    // The instance is in the error state: reset makes it usable again.
    assert_eq!(fmi2DoStep(i.c, 0.0, H, 1), fmi2Error);
    assert_eq!(fmi2Reset(i.c), fmi2OK);
    i.init();
    assert_eq!(i.get(&OUTPUTS).0, fmi2OK);
}

#[test]
fn reset_restores_start_values_and_gives_the_same_run() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    i.init();
    let first = run(&i, 0, 50);
    assert_eq!(fmi2Reset(i.c), fmi2OK);
    let (s, _) = i.get(&OUTPUTS);
    assert_eq!(
        s, fmi2Error,
        "after reset the instance is instantiated again"
    );
    i.init();
    assert_eq!(run(&i, 0, 50), first);
}

/// Under PID eps and e are only reported: a reference at which they cannot be formed
/// (s_2 = 1/q_ref_2 with q_ref_2 near 0) does not block tau (issue 11); they read 0, the log
/// says why once, and the step goes on.
#[test]
fn a_diagnostic_never_blocks_the_control_output() {
    let sink = LogSink::default();
    let i = Inst::new(&sink);
    assert_eq!(i.set_int(vr::LAW, 2), fmi2OK);
    i.init();
    assert_eq!(i.set(&[vr::Q_REF + 1, vr::Q + 1], &[2e-4, 1.2e-3]), fmi2OK);
    for _ in 0..2 {
        let (s, y) = i.get(&OUTPUTS);
        assert_eq!(s, fmi2OK);
        let kp = ::SyncController::model::defaults::KP;
        assert_eq!(
            y[1],
            kp * (2e-4 - 1.2e-3),
            "tau_2 = Kp dq_2 (no integral yet)"
        );
        assert!(y[3..].iter().all(|&v| v == 0.0), "eps, e read 0: {y:?}");
    }
    let t = sink.text();
    assert_eq!(t.matches("eps and e cannot be formed").count(), 1, "{t}");
    assert!(t.contains("joint 2") && t.contains("tau is output"), "{t}");
    assert_eq!(fmi2DoStep(i.c, 0.0, H, 1), fmi2OK);
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    for law in [1, 2, 3] {
        let sink = LogSink::default();
        let i = Inst::new(&sink);
        assert_eq!(i.set_int(vr::LAW, law), fmi2OK);
        i.init();
        run(&i, 0, 40);
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: valid pointer.
        assert_eq!(unsafe { fmi2GetFMUstate(i.c, &mut st) }, fmi2OK);
        let reference = run(&i, 40, 100);
        // SAFETY: a state of this instance.
        assert_eq!(unsafe { fmi2SetFMUstate(i.c, st) }, fmi2OK);
        assert_eq!(
            run(&i, 40, 100),
            reference,
            "law {law}: continuation after SetFMUstate"
        );
        // Reuse of the buffer (*FMUstate != NULL): overwritten in place.
        let old = st;
        // SAFETY: valid pointer to our state.
        assert_eq!(unsafe { fmi2GetFMUstate(i.c, &mut st) }, fmi2OK);
        assert_eq!(old, st);

        // Serialized, restored into a fresh instance.
        let mut size = 0;
        // SAFETY: buffers sized by the FMU.
        let bytes = unsafe {
            assert_eq!(fmi2SerializedFMUstateSize(i.c, st, &mut size), fmi2OK);
            let mut b = vec![0 as fmi2Byte; size];
            assert_eq!(fmi2SerializeFMUstate(i.c, st, b.as_mut_ptr(), size), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(i.c, &mut st), fmi2OK);
            b
        };
        let after = run(&i, 100, 150);
        let sink2 = LogSink::default();
        let j = Inst::new(&sink2);
        let mut st2: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: bytes from SerializeFMUstate of the same model.
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(j.c, bytes.as_ptr(), size, &mut st2),
                fmi2OK
            );
            assert_eq!(fmi2SetFMUstate(j.c, st2), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(j.c, &mut st2), fmi2OK);
        }
        assert_eq!(
            run(&j, 100, 150),
            after,
            "law {law}: fresh instance from serialized state"
        );
    }
}

#[test]
fn two_instances_in_two_threads_match_one_alone() {
    let alone = {
        let sink = LogSink::default();
        let i = Inst::new(&sink);
        i.init();
        run(&i, 0, 2000)
    };
    let threads: Vec<_> = (0..2)
        .map(|_| {
            std::thread::spawn(|| {
                let sink = LogSink::default();
                let i = Inst::new(&sink);
                i.init();
                run(&i, 0, 2000)
            })
        })
        .collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), alone);
    }
}

#[test]
fn model_description_and_readme_table_are_current() {
    let problems = fmi2::description::checked_in_problems::<Controller>(std::path::Path::new(
        env!("CARGO_MANIFEST_DIR"),
    ));
    assert!(problems.is_empty(), "{problems:#?}");
}

#[test]
fn initial_unknowns_declare_the_true_dependencies() {
    let md =
        fmi2::schema::FmiModelDescription::from_xml(&fmi2::description::generate::<Controller>())
            .unwrap();
    let vars = &md.model_variables.variables;
    let name = |i: u32| vars[i as usize - 1].name.as_str();
    let outputs = &md.model_structure.outputs.as_ref().unwrap().unknowns;
    let initial = &md
        .model_structure
        .initial_unknowns
        .as_ref()
        .unwrap()
        .unknowns;
    assert_eq!(initial.len(), 9);
    for (o, u) in outputs.iter().zip(initial) {
        assert_eq!(o.index, u.index);
        let direct = o.dependency_indices().unwrap().unwrap();
        let init = u.dependency_indices().unwrap().expect("declared");
        // In initialization: the same inputs as at communication points, plus parameters.
        let inputs: Vec<u32> = init
            .iter()
            .copied()
            .filter(|&i| vars[i as usize - 1].causality.as_deref() == Some("input"))
            .collect();
        assert_eq!(inputs, direct, "{}", name(u.index));
        assert!(
            init.iter().all(|&i| matches!(
                vars[i as usize - 1].causality.as_deref(),
                Some("input") | Some("parameter")
            )),
            "{}",
            name(u.index)
        );
        // Not every input: the loop OMSimulator built from the missing attribute is gone.
        assert!(inputs.len() < 15, "{}", name(u.index));
    }
    let tau1 = initial[0].dependency_indices().unwrap().unwrap();
    assert!(tau1.iter().any(|&i| name(i) == "law") && tau1.iter().any(|&i| name(i) == "Kp_1"));
    let e1 = initial[6].dependency_indices().unwrap().unwrap();
    let e1: Vec<&str> = e1.iter().map(|&i| name(i)).collect();
    assert_eq!(e1, ["q_ref_1", "q_1", "coupling", "s_1", "beta"]);
}
