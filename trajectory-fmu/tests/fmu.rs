//! PrrTrajectory through its exported C functions: outputs equal `prr::Trajectory`, drift.
#![allow(unsafe_code)] // calls the FMI C boundary / implements an allocator; each block has a `// SAFETY:` comment
use ::PrrTrajectory::PrrTrajectory as Traj;
use ::PrrTrajectory::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2Instantiate, fmi2SetReal, fmi2SetupExperiment,
};
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::*;
use fmi2::types::{fmi2CallbackFunctions, fmi2Component};
use std::ffi::CString;

fn guid() -> CString {
    let xml = fmi2::description::generate::<Traj>();
    CString::new(
        fmi2::schema::FmiModelDescription::from_xml(&xml)
            .unwrap()
            .guid,
    )
    .unwrap()
}

/// A co-simulation instance "traj" with the model's GUID and the callbacks `cb` (which must
/// outlive it), logging into `sink`.
fn instantiate(cb: &fmi2CallbackFunctions, sink: &LogSink) -> fmi2Component {
    let g = guid();
    // SAFETY: valid strings and callbacks.
    let c = unsafe { fmi2Instantiate(c"traj".as_ptr(), 1, g.as_ptr(), std::ptr::null(), cb, 0, 0) };
    assert!(!c.is_null(), "{}", sink.text());
    c
}

#[test]
fn outputs_equal_the_core_trajectory_at_every_step() {
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    let c = instantiate(&cb, &sink);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    let core = prr::Trajectory::new(prr::TrajectoryParams::default()).unwrap();
    let vrs: Vec<u32> = (0..12).collect();
    let mut y = [0.0; 12];
    let h = 1e-3;
    let mut t = 0.0;
    for _ in 0..=700 {
        assert_eq!(
            // SAFETY: 12 elements.
            unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
            fmi2OK
        );
        let s = core.sample(t).unwrap();
        let want: Vec<f64> = s
            .q_ref
            .iter()
            .chain(s.v_ref.iter())
            .chain(s.a_ref.iter())
            .chain(s.x_ref.iter())
            .copied()
            .collect();
        assert_eq!(&y[..], &want[..], "t = {t}");
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
        t += h; // the FMU's time after the step is currentCommunicationPoint + h
    }
    // Holds the last pose after the end (0.607 s) and comes back to the first waypoint.
    assert!(
        (y[9] - 0.005).abs() < 1e-15 && (y[10] - 0.005).abs() < 1e-15,
        "{y:?}"
    );
    assert!(
        y[3..9].iter().all(|v| *v == 0.0),
        "at rest after the end: {y:?}"
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn bad_waypoint_is_an_error_with_a_message() {
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    let c = instantiate(&cb, &sink);
    let vr = ::PrrTrajectory::vr::PARAMS + prr::TrajectoryParam::Wp2X.index() as u32;
    assert_eq!(
        // SAFETY: one element.
        unsafe { fmi2SetReal(c, &vr, 1, &0.5) },
        fmi2OK,
        "fixed parameters can be set before init"
    );
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(
        fmi2ExitInitializationMode(c),
        fmi2Error,
        "a waypoint 0.5 m away is unreachable"
    );
    assert!(sink.text().contains("PrrTrajectory"), "{}", sink.text());
    println!("{}", sink.text());
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

/// The 12 outputs of `core` at `t`, in value-reference order.
fn core_outputs(core: &prr::Trajectory, t: f64) -> Vec<f64> {
    let s = core.sample(t).unwrap();
    s.q_ref
        .iter()
        .chain(s.v_ref.iter())
        .chain(s.a_ref.iter())
        .chain(s.x_ref.iter())
        .copied()
        .collect()
}

/// The trajectory is built once for each set of parameter values (a read in initialization
/// mode, `initialize` and the first output share it): a parameter set after a read in
/// initialization mode is used all the same, at that mode's next read and after it.
#[test]
fn a_parameter_set_after_a_read_in_initialization_mode_is_used() {
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    let c = instantiate(&cb, &sink);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    let vrs: Vec<u32> = (0..12).collect();
    let mut y = [0.0; 12];
    let defaults = prr::Trajectory::new(prr::TrajectoryParams::default()).unwrap();
    assert_eq!(
        // SAFETY: 12 elements.
        unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
        fmi2OK
    );
    assert_eq!(&y[..], &core_outputs(&defaults, 0.0)[..]);
    let mut p = prr::TrajectoryParams::default();
    p.set(prr::TrajectoryParam::Wp1X, 0.006).unwrap();
    let moved = prr::Trajectory::new(p).unwrap();
    let vr = ::PrrTrajectory::vr::PARAMS + prr::TrajectoryParam::Wp1X.index() as u32;
    // SAFETY: one element.
    assert_eq!(unsafe { fmi2SetReal(c, &vr, 1, &0.006) }, fmi2OK);
    assert_eq!(
        // SAFETY: 12 elements.
        unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
        fmi2OK
    );
    assert_eq!(&y[..], &core_outputs(&moved, 0.0)[..]);
    assert_ne!(&y[..], &core_outputs(&defaults, 0.0)[..]);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    let (h, mut t) = (1e-3, 0.0);
    for _ in 0..100 {
        assert_eq!(
            // SAFETY: 12 elements.
            unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
            fmi2OK
        );
        assert_eq!(&y[..], &core_outputs(&moved, t)[..], "t = {t}");
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
        t += h; // the FMU's time after the step is currentCommunicationPoint + h
    }
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn model_description_and_readme_table_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap();
    let problems = fmi2::description::checked_in_problems::<Traj>(root);
    assert!(problems.is_empty(), "{problems:#?}");
}
