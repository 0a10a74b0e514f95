//! The layer's C functions, driven through the symbols that `export_fmu!` emits for a small
//! test model (panic containment, Discard, FMU state buffers, logging).
#![allow(unsafe_code)] // calls the FMI C boundary / implements an allocator; each block has a `// SAFETY:` comment
mod common_model;
use common_model::*;
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use std::ffi::CString;

fmi2::export_fmu!(common_model::Gain);

fn guid() -> CString {
    let md = fmi2::schema::FmiModelDescription::from_xml(&fmi2::description::generate::<Gain>())
        .unwrap();
    CString::new(md.guid).unwrap()
}

fn new(sink: &LogSink) -> fmi2Component {
    let cb = callbacks(sink);
    let g = guid();
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        fmi2Instantiate(
            c"inst".as_ptr(),
            1,
            g.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{}", sink.text());
    c
}

fn init(c: fmi2Component) {
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
}

fn set_u(c: fmi2Component, u: f64) -> fmi2Status {
    // SAFETY: one element each.
    unsafe { fmi2SetReal(c, &U, 1, &u) }
}
fn get_y(c: fmi2Component) -> (fmi2Status, f64) {
    let mut y = f64::NAN;
    // SAFETY: one element each.
    let s = unsafe { fmi2GetReal(c, &Y, 1, &mut y) };
    (s, y)
}

#[test]
fn panic_is_contained_and_instance_becomes_unusable() {
    let sink = LogSink::default();
    let c = new(&sink);
    init(c);
    assert_eq!(set_u(c, 13.0), fmi2OK);
    assert_eq!(get_y(c).0, fmi2Fatal);
    let log = sink.text();
    assert!(
        log.contains("panic") && log.contains("forced panic for the test, 100%% intended"),
        "{log}"
    );
    assert!(log.contains("[logStatusFatal]"), "{log}");
    // Every later call answers Fatal, without touching the model.
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2Fatal);
    assert_eq!(set_u(c, 1.0), fmi2Fatal);
    // SAFETY: valid instance, freed once.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_failed_step_is_a_discard_without_terminated_and_keeps_the_last_successful_time() {
    let sink = LogSink::default();
    let c = new(&sink);
    init(c);
    assert_eq!(set_u(c, 1.0), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.25, 1), fmi2OK);
    assert_eq!(set_u(c, -1.0), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.25, 0.25, 1), fmi2Discard);
    assert!(
        sink.text().contains("[logStatusDiscard]"),
        "{}",
        sink.text()
    );
    let (mut term, mut t) = (0, 0.0);
    // SAFETY: valid out pointers.
    unsafe {
        assert_eq!(
            fmi2GetBooleanStatus(c, fmi2StatusKind::fmi2Terminated as i32, &mut term),
            fmi2OK
        );
        assert_eq!(
            fmi2GetRealStatus(c, fmi2StatusKind::fmi2LastSuccessfulTime as i32, &mut t),
            fmi2OK
        );
    }
    assert_eq!((term, t), (0, 0.25), "a failed step is no request to end");
    assert_eq!(
        fmi2DoStep(c, 0.25, 0.25, 1),
        fmi2Error,
        "no step after a discarded one"
    );
    assert_eq!(fmi2Terminate(c), fmi2OK);
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_model_that_ends_by_design_sets_terminated() {
    let sink = LogSink::default();
    let c = new(&sink);
    init(c);
    assert_eq!(set_u(c, 1.0), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.25, 1), fmi2OK);
    assert_eq!(set_u(c, -2.0), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.25, 0.25, 1), fmi2Discard);
    assert!(
        sink.text().contains("[logStatusDiscard]"),
        "{}",
        sink.text()
    );
    let (mut term, mut t) = (0, 0.0);
    // SAFETY: valid out pointers.
    unsafe {
        assert_eq!(
            fmi2GetBooleanStatus(c, fmi2StatusKind::fmi2Terminated as i32, &mut term),
            fmi2OK
        );
        assert_eq!(
            fmi2GetRealStatus(c, fmi2StatusKind::fmi2LastSuccessfulTime as i32, &mut t),
            fmi2OK
        );
    }
    assert_eq!((term, t), (1, 0.25), "the model asked to end");
    assert_eq!(
        fmi2DoStep(c, 0.25, 0.25, 1),
        fmi2Error,
        "no step after a discarded one"
    );
    assert_eq!(fmi2Terminate(c), fmi2OK);
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn serialized_state_rejects_foreign_truncated_and_corrupted_buffers() {
    let sink = LogSink::default();
    let c = new(&sink);
    init(c);
    set_u(c, 0.5);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: valid pointers; buffers sized by the FMU.
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut st), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), size), fmi2OK);
        let mut st2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut st2),
            fmi2OK
        );
        // truncated
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size - 3, &mut st2),
            fmi2Error
        );
        assert!(sink.text().contains("truncated"), "{}", sink.text());
        // corrupted payload
        let mut bad = buf.clone();
        let k = size - 12;
        bad[k] ^= 0x55;
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bad.as_ptr(), size, &mut st2),
            fmi2Error
        );
        assert!(sink.text().contains("checksum"), "{}", sink.text());
        // foreign
        let junk = [7 as fmi2Byte; 64];
        assert_eq!(
            fmi2DeSerializeFMUstate(c, junk.as_ptr(), 64, &mut st2),
            fmi2Error
        );
        assert!(sink.text().contains("bad magic"), "{}", sink.text());
        // wrong size for serialize
        assert_eq!(
            fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), size - 1),
            fmi2Error
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut st), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st2), fmi2OK);
        assert!(st.is_null() && st2.is_null());
        fmi2FreeInstance(c);
    }
}

#[test]
fn logging_categories_and_escaping() {
    let sink = LogSink::default();
    let c = new(&sink);
    let cats = [c"logEvents".as_ptr()];
    let bad = [c"logNoSuch".as_ptr()];
    // SAFETY: valid arrays.
    unsafe {
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()), fmi2OK);
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, bad.as_ptr()), fmi2Error);
    }
    assert!(sink.text().contains("unknown log category 'logNoSuch'"));
    init(c);
    assert!(
        sink.text().contains("[logEvents] initialized at t = 0"),
        "{}",
        sink.text()
    );
    // Only declared categories, never NULL.
    for (_, cat, _) in sink.lines.lock().unwrap().iter() {
        assert!(
            fmi2::log::Category::from_name(cat).is_some(),
            "undeclared category {cat}"
        );
    }
    // Turn everything off: events are no longer logged, errors still are.
    sink.clear();
    // SAFETY: n = 0 means all categories.
    unsafe { assert_eq!(fmi2SetDebugLogging(c, 0, 0, std::ptr::null()), fmi2OK) };
    assert_eq!(fmi2DoStep(c, 0.0, -1.0, 1), fmi2Error);
    let t = sink.text();
    assert!(
        t.contains("[logStatusError]") && t.contains("must be a positive"),
        "{t}"
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn types_integer_boolean_enum_and_string() {
    let sink = LogSink::default();
    let c = new(&sink);
    // SAFETY: one element each.
    unsafe {
        assert_eq!(fmi2SetInteger(c, &MODE, 1, &2), fmi2OK);
        assert_eq!(
            fmi2SetInteger(c, &MODE, 1, &7),
            fmi2Error,
            "not an item of Mode"
        );
        assert_eq!(fmi2SetInteger(c, &N, 1, &11), fmi2Error, "above max");
        assert_eq!(fmi2SetBoolean(c, &FLAG, 1, &1), fmi2OK);
        assert_eq!(
            fmi2SetReal(c, &MODE, 1, &1.0),
            fmi2Error,
            "Real setter on an Enumeration"
        );
        let vr = 99u32;
        assert_eq!(
            fmi2SetReal(c, &vr, 1, &1.0),
            fmi2Error,
            "unknown value reference"
        );
        init(c);
        let mut v = 0;
        assert_eq!(fmi2GetInteger(c, &MODE, 1, &mut v), fmi2OK);
        assert_eq!(v, 2);
        assert_eq!(fmi2GetBoolean(c, &FLAG, 1, &mut v), fmi2OK);
        assert_eq!(v, 1);
        assert_eq!(
            fmi2SetInteger(c, &MODE, 1, &1),
            fmi2Error,
            "fixed after init"
        );
        assert_eq!(
            fmi2SetBoolean(c, &FLAG, 1, &0),
            fmi2OK,
            "tunable after init"
        );
        assert_eq!(
            fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(fmi2GetString(c, &U, 1, std::ptr::null_mut()), fmi2Error);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            fmi2Error
        );
        assert_eq!(fmi2CancelStep(c), fmi2Error);
        fmi2FreeInstance(c);
    }
    let t = sink.text();
    assert!(t.contains("'mode'") && t.contains("not allowed"), "{t}");
}

#[test]
fn null_pointers_give_errors_not_crashes() {
    let sink = LogSink::default();
    // SAFETY: NULL arguments are what is tested; the FMU must check them.
    unsafe {
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null()
        );
        let cb = callbacks(&sink);
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(sink.text().contains("fmuGUID is NULL"));
        assert!(
            fmi2Instantiate(
                c"".as_ptr(),
                1,
                guid().as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                0,
                guid().as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null(),
            "Model Exchange refused"
        );
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1.0, 0), fmi2Error);
        let c = new(&sink);
        init(c);
        assert_eq!(
            fmi2GetReal(c, std::ptr::null(), 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(fmi2SetReal(c, &U, 1, std::ptr::null()), fmi2Error);
        fmi2FreeInstance(c);
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

/// The serialized state of an initialized Gain instance after one step.
fn saved_state(c: fmi2Component) -> Vec<u8> {
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: valid pointers; the buffer is sized by the FMU.
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut st), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), size), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st), fmi2OK);
        buf.iter().map(|b| *b as u8).collect()
    }
}

fn deserialize(c: fmi2Component, bytes: &[u8]) -> fmi2Status {
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `bytes` is readable; the state is freed before returning.
    unsafe {
        let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut st);
        if s == fmi2OK {
            assert_eq!(fmi2SetFMUstate(c, st), fmi2OK);
        }
        fmi2FreeFMUstate(c, &mut st);
        s
    }
}

#[test]
fn crafted_states_with_a_valid_checksum_are_rejected() {
    use fmi2::snapshot::{layout, payload_start, reseal};
    let sink = LogSink::default();
    let c = new(&sink);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    set_u(c, 0.5);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
    let good = saved_state(c);
    let p = payload_start(&good).unwrap();
    let n = 6; // variables of Gain
    let f = |off: usize, x: f64| (off, x.to_le_bytes().to_vec());
    let i = |off: usize, x: i32| (off, x.to_le_bytes().to_vec());
    let u = |off: usize, x: u32| (off, x.to_le_bytes().to_vec());
    let ints = layout::ints(n);
    let cases = [
        (
            "NaN input u",
            vec![f(layout::REALS + 8 * U as usize, f64::NAN)],
            "'u' = NaN",
        ),
        (
            "inf output y",
            vec![f(layout::REALS + 8 * Y as usize, f64::INFINITY)],
            "'y' = inf",
        ),
        (
            "NaN time",
            vec![f(layout::TIME, f64::NAN)],
            "must be finite",
        ),
        (
            "time ahead of the stop time",
            vec![f(layout::TIME, 5.0), f(layout::LAST_SUCCESSFUL_TIME, 5.0)],
            "stop time 1",
        ),
        (
            "time before the start",
            vec![f(layout::TIME, -1.0), f(layout::LAST_SUCCESSFUL_TIME, -1.0)],
            "before the start time",
        ),
        (
            "last successful time differs",
            vec![f(layout::LAST_SUCCESSFUL_TIME, 0.05)],
            "last successful time",
        ),
        ("Fatal state", vec![u(layout::STATE, 1 << 9)], "Fatal"),
        (
            "terminated without a Discard",
            vec![(layout::TERMINATED, vec![1u8])],
            "terminated = true",
        ),
        (
            "Integer above its max",
            vec![i(ints + 4 * N as usize, 11)],
            "'n' = 11",
        ),
        (
            "not an enumeration item",
            vec![i(ints + 4 * MODE as usize, 7)],
            "'mode' = 7",
        ),
        (
            "Boolean 2",
            vec![i(ints + 4 * FLAG as usize, 2)],
            "'flag' = 2",
        ),
        (
            "NaN model state",
            vec![f(layout::model(n), f64::NAN)],
            "x = NaN",
        ),
    ];
    assert_eq!(deserialize(c, &good), fmi2OK, "{}", sink.text());
    for (what, edits, expect) in cases {
        let mut b = good.clone();
        for (off, bytes) in edits {
            b[p + off..p + off + bytes.len()].copy_from_slice(&bytes);
        }
        reseal(&mut b);
        sink.clear();
        assert_eq!(deserialize(c, &b), fmi2Error, "{what} was accepted");
        let log = sink.text();
        assert!(
            log.contains("not one this FMU could have produced") && log.contains(expect),
            "{what}: {log:?} {expect:?}"
        );
    }
    // Nothing of the rejected buffers was applied: the instance continues from t = 0.1.
    assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), fmi2OK, "{}", sink.text());
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn non_finite_outputs_are_errors_naming_the_variable() {
    // y = k u: two finite values whose product overflows.
    let sink = LogSink::default();
    let c = new(&sink);
    let big = 1e308;
    // SAFETY: one element each.
    unsafe { assert_eq!(fmi2SetReal(c, &K, 1, &big), fmi2OK) };
    assert_eq!(set_u(c, 10.0), fmi2OK);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(
        fmi2ExitInitializationMode(c),
        fmi2Error,
        "initialization ends with the check of the outputs"
    );
    assert!(sink.text().contains("output 'y' = inf"), "{}", sink.text());
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };

    let sink = LogSink::default();
    let c = new(&sink);
    init(c);
    assert_eq!(get_y(c), (fmi2OK, 0.0));
    // SAFETY: one element.
    unsafe { assert_eq!(fmi2SetReal(c, &K, 1, &big), fmi2OK) };
    assert_eq!(set_u(c, -10.0), fmi2OK);
    let (s, _) = get_y(c);
    assert_eq!(s, fmi2Error, "never fmi2OK with y = -inf");
    assert!(sink.text().contains("output 'y' = -inf"), "{}", sink.text());
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn time_tolerance_does_not_scale_with_the_step_size() {
    let sink = LogSink::default();
    let c = new(&sink);
    // No stop time: only the time check stands between the FMU and a wrong time.
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    assert_eq!(fmi2DoStep(c, 1e-3, 1e6, 1), fmi2Error);
    assert_eq!(fmi2DoStep(c, 1e290, 1e300, 1), fmi2Error);
    assert!(
        sink.text().contains("does not match the FMU's time 0"),
        "{}",
        sink.text()
    );
    // A step whose end overflows, and an infinite stop time, are refused (found by the
    // fuzzer: fmi2LastSuccessfulTime became inf).
    assert_eq!(fmi2DoStep(c, 0.0, f64::MAX, 1), fmi2OK, "{}", sink.text());
    assert_eq!(fmi2DoStep(c, f64::MAX, f64::MAX, 1), fmi2Error);
    assert!(
        sink.text().contains("not a finite number"),
        "{}",
        sink.text()
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
    let c = new(&sink);
    assert_eq!(
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, f64::INFINITY),
        fmi2Error
    );
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    // A master's rounding of the communication point is still accepted.
    assert_eq!(fmi2DoStep(c, 1e-12, 0.25, 1), fmi2OK, "{}", sink.text());
    assert_eq!(
        fmi2DoStep(c, 0.25 + 2e-10, 0.25, 1),
        fmi2OK,
        "{}",
        sink.text()
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn cancel_step_says_it_is_not_supported_in_every_state() {
    let sink = LogSink::default();
    let c = new(&sink);
    assert_eq!(fmi2CancelStep(c), fmi2Error);
    init(c);
    assert_eq!(fmi2CancelStep(c), fmi2Error);
    let t = sink.text();
    assert!(
        t.contains("fmi2CancelStep: not supported: Gain completes every step synchronously"),
        "{t}"
    );
    assert!(!t.contains("illegal call sequence"), "{t}");
    // The instance is unaffected.
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}
