//! HexapodTrajectory through its exported C functions.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use ::HexapodTrajectory::HexapodTrajectory as Traj;
use ::HexapodTrajectory::*;
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use hexapod::TrajectoryParams;
use std::ffi::CString;

/// q_ref, v_ref, a_ref (6 each), the position (3) and the quaternion (4).
const OUTPUTS: usize = 25;

fn instantiate(sink: &LogSink, ty: i32) -> fmi2Component {
    let xml = fmi2::description::generate::<Traj>();
    let guid = fmi2::schema::FmiModelDescription::from_xml(&xml)
        .unwrap()
        .guid;
    let g = CString::new(guid).unwrap();
    let cb = callbacks(sink);
    // SAFETY: valid strings and callbacks; the sink outlives the instance.
    let c = unsafe {
        fmi2Instantiate(
            c"traj".as_ptr(),
            ty,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{}", sink.text());
    c
}

fn init(c: fmi2Component) -> fmi2Status {
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    fmi2ExitInitializationMode(c)
}

fn outputs(c: fmi2Component, sink: &LogSink) -> [f64; OUTPUTS] {
    let vrs: Vec<u32> = (0..OUTPUTS as u32).collect();
    let mut y = [f64::NAN; OUTPUTS];
    // SAFETY: OUTPUTS elements.
    let st = unsafe { fmi2GetReal(c, vrs.as_ptr(), OUTPUTS, y.as_mut_ptr()) };
    assert_eq!(st, fmi2OK, "{}", sink.text());
    y
}

/// The core's outputs at `t`, in value-reference order.
fn core_outputs(core: &hexapod::HexapodTrajectory, t: f64) -> [f64; OUTPUTS] {
    let s = core.sample(t).unwrap();
    let q = s.pose.r.quaternion();
    let mut y = Vec::with_capacity(OUTPUTS);
    y.extend(
        s.q_ref
            .iter()
            .chain(&s.v_ref)
            .chain(&s.a_ref)
            .chain(&s.pose.p),
    );
    y.extend([q.w, q.i, q.j, q.k]);
    y.try_into().unwrap()
}

/// Every 1 ms over the whole motion (1.25 s) and 50 ms beyond: the FMU's outputs are the
/// core's sample, bit for bit; at the end the start pose at rest.
#[test]
fn fmi2_co_simulation_outputs_are_the_core_samples() {
    let sink = LogSink::default();
    let c = instantiate(&sink, 1);
    assert_eq!(init(c), fmi2OK, "{}", sink.text());
    let core = hexapod::HexapodTrajectory::new(TrajectoryParams::default()).unwrap();
    let (h, mut t) = (1e-3, 0.0);
    let mut y = outputs(c, &sink);
    for k in 0..1300 {
        y = outputs(c, &sink);
        assert_eq!(y, core_outputs(&core, t), "step {k}, t = {t}");
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK, "{}", sink.text());
        t += h;
    }
    assert!(
        y[6..18].iter().all(|v| *v == 0.0),
        "at rest after the end: {y:?}"
    );
    let start = core_outputs(&core, 0.0);
    assert!(
        (0..6).all(|k| (y[k] - start[k]).abs() < 1e-12),
        "back at the start"
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn fmi3_co_simulation_outputs_are_the_core_samples() {
    use fmi3::types::fmi3Status::*;
    let sink = fmi3::testing::LogSink::default();
    let token = CString::new(fmi3::description::token::<fmu3::HexapodTrajectory3>()).unwrap();
    // SAFETY: valid strings and callback; the sink outlives the instance.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"traj".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            sink.env(),
            Some(fmi3::testing::capture),
            None,
        )
    };
    assert!(!c.is_null(), "{}", sink.text());
    assert_eq!(
        fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
        fmi3OK
    );
    assert_eq!(fmi3ExitInitializationMode(c), fmi3OK, "{}", sink.text());
    let core = hexapod::HexapodTrajectory::new(TrajectoryParams::default()).unwrap();
    let vrs: Vec<u32> = (1..=10).collect();
    let (h, mut t) = (1e-3, 0.0);
    for k in 0..400 {
        let mut y = [f64::NAN; OUTPUTS];
        // SAFETY: 10 value references (3 arrays of 6, 7 scalars), 25 values.
        let st = unsafe { fmi3GetFloat64(c, vrs.as_ptr(), 10, y.as_mut_ptr(), OUTPUTS) };
        assert_eq!(st, fmi3OK, "{}", sink.text());
        assert_eq!(y, core_outputs(&core, t), "step {k}, t = {t}");
        let (mut a, mut b, mut e, mut d) = (false, false, false, 0.0);
        // SAFETY: writable out-arguments.
        let st = unsafe { fmi3DoStep(c, t, h, true, &mut a, &mut b, &mut e, &mut d) };
        assert_eq!(st, fmi3OK, "{}", sink.text());
        t += h;
    }
    // SAFETY: valid instance, freed once.
    unsafe { fmi3FreeInstance(c) };
}

/// Model Exchange: no states, the outputs the core's at any time set.
#[test]
fn model_exchange_outputs_are_the_core_samples_at_any_time() {
    let sink = LogSink::default();
    let c = instantiate(&sink, 0);
    assert_eq!(init(c), fmi2OK, "{}", sink.text());
    let mut e = fmi2EventInfo::default();
    // SAFETY: a writable event info.
    assert_eq!(unsafe { fmi2NewDiscreteStates(c, &mut e) }, fmi2OK);
    assert_eq!(
        e.nextEventTimeDefined, 0,
        "no time events: the acceleration is continuous"
    );
    assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
    let core = hexapod::HexapodTrajectory::new(TrajectoryParams::default()).unwrap();
    for t in [0.0123456, 0.2, 0.33333, 0.7999, 1.2499, 3.0] {
        assert_eq!(fmi2SetTime(c, t), fmi2OK);
        assert_eq!(outputs(c, &sink), core_outputs(&core, t), "t = {t}");
    }
    // SAFETY: zero elements.
    let st = unsafe { fmi2GetDerivatives(c, std::ptr::null_mut(), 0) };
    assert_eq!(st, fmi2OK);
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

/// A radius of 0.2 m takes a leg beyond its stroke: Error at initialization naming the time,
/// the cause and the pose (the core's message).
#[test]
fn a_path_outside_the_workspace_is_an_error_naming_the_cause() {
    let sink = LogSink::default();
    let c = instantiate(&sink, 1);
    let vr = param_vr("radius").unwrap();
    // SAFETY: one element.
    assert_eq!(unsafe { fmi2SetReal(c, &vr, 1, &0.2) }, fmi2OK);
    assert_eq!(init(c), fmi2Error);
    let log = sink.text();
    println!("{log}");
    assert!(
        log.contains("HexapodTrajectory: trajectory at t = ") && log.contains("outside its stroke"),
        "{log}"
    );
    // SAFETY: valid instance.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn checked_in_model_descriptions_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let info = <Traj as fmu_core::Model>::info();
    let me = <Traj as fmu_core::Model>::model_exchange();
    let p = fmi2::description::check_table(&info, me.as_ref());
    assert!(p.is_empty(), "{p:#?}");
    let xml = std::fs::read_to_string(root.join("modelDescription/HexapodTrajectory.xml"));
    assert!(
        xml.ok().as_deref() == Some(fmi2::description::generate::<Traj>().as_str()),
        "modelDescription/HexapodTrajectory.xml is stale: run `cargo xtask md` and commit it"
    );
    let p = fmi3::description::checked_in_problems::<fmu3::HexapodTrajectory3>(&root);
    assert!(p.is_empty(), "{p:?}");
}

/// The hot path at the FMI boundary allocates nothing: fmi2DoStep and fmi2GetReal of the
/// outputs, after the first step (the counting allocator of this binary, per thread).
#[test]
fn a_co_simulation_step_allocates_nothing() {
    use test_support::alloc_counter::allocations;
    let sink = LogSink::default();
    let c = instantiate(&sink, 1);
    assert_eq!(init(c), fmi2OK, "{}", sink.text());
    let vrs: [u32; OUTPUTS] = std::array::from_fn(|k| k as u32);
    let mut y = [0.0; OUTPUTS];
    let h = 1e-3;
    let mut cycle = |k: usize| {
        assert_eq!(fmi2DoStep(c, k as f64 * h, h, 1), fmi2OK, "{}", sink.text());
        // SAFETY: OUTPUTS elements; a live instance.
        let st = unsafe { fmi2GetReal(c, vrs.as_ptr(), OUTPUTS, y.as_mut_ptr()) };
        assert_eq!(st, fmi2OK);
    };
    cycle(0);
    let before = allocations();
    for k in 1..=200 {
        cycle(k);
    }
    assert_eq!(allocations() - before, 0, "200 steps allocated");
    // SAFETY: valid instance, freed once.
    unsafe { fmi2FreeInstance(c) };
}
