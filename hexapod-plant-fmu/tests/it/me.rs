//! Model Exchange against the core: the derivatives are `hexapod::Plant::acceleration` and
//! the quaternion rate bit for bit (FMI 2.0 and 3.0), an RK4 integration through the ME
//! interface follows the CS plant, a pose outside the workspace is an Error naming the cause.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use crate::common::*;
use ::HexapodPlant::*;
use fmi2::testing::LogSink;
use fmi2::types::fmi2Status::*;
use hexapod::{Plant, PlantParams, Pose};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

/// An ME instance in continuous-time mode at t = 0.
fn continuous(sink: &LogSink) -> Inst<'_> {
    let i = Inst::new(sink, ME);
    assert_eq!(i.init(), fmi2OK, "{}", sink.text());
    let mut e = fmi2::types::fmi2EventInfo::default();
    // SAFETY: a writable event info.
    assert_eq!(unsafe { fmi2NewDiscreteStates(i.c, &mut e) }, fmi2OK);
    assert_eq!(fmi2EnterContinuousTimeMode(i.c), fmi2OK);
    i
}

fn set_states(i: &Inst, x: &[f64; 13]) -> fmi2::types::fmi2Status {
    // SAFETY: 13 elements.
    unsafe { fmi2SetContinuousStates(i.c, x.as_ptr(), 13) }
}

fn derivatives(i: &Inst) -> (fmi2::types::fmi2Status, [f64; 13]) {
    let mut dx = [f64::NAN; 13];
    // SAFETY: 13 writable elements.
    let st = unsafe { fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 13) };
    (st, dx)
}

/// The states of the core plant.
fn states_of(p: &Plant) -> [f64; 13] {
    let s = p.state();
    let q = s.pose.r.quaternion();
    let mut x = [0.0; 13];
    x[..3].copy_from_slice(s.pose.p.as_slice());
    x[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    x[7..].copy_from_slice(s.twist.as_slice());
    x
}

/// The core's derivatives at the states `x` (quaternion as given) and forces `f`.
fn core_derivatives(p: &Plant, x: &[f64; 13], f: &[f64; 6]) -> [f64; 13] {
    let q = Quaternion::new(x[3], x[4], x[5], x[6]);
    let pose = Pose::new(
        Vector3::new(x[0], x[1], x[2]),
        UnitQuaternion::new_normalize(q),
    );
    let twist = Vector6::from_column_slice(&x[7..]);
    let a = p
        .acceleration(&pose, &twist, &p.saturate(f), &Vector6::zeros())
        .unwrap();
    let qd = hexapod::pose::quaternion_rate(&q, &Vector3::new(x[10], x[11], x[12]));
    let mut d = [0.0; 13];
    d[..3].copy_from_slice(&x[7..10]);
    d[3..7].copy_from_slice(&[qd.w, qd.i, qd.j, qd.k]);
    d[7..].copy_from_slice(a.as_slice());
    d
}

/// At 50 states along a CS run (moving, with forces beyond saturation at times), the ME
/// derivatives equal the core's right-hand side exactly, in FMI 2.0 and FMI 3.0.
#[test]
fn derivatives_are_the_cores_right_hand_side() {
    let sink = LogSink::default();
    let i = continuous(&sink);
    let sink3 = fmi3::testing::LogSink::default();
    let i3 = me3::Me3::new(&sink3);
    let mut core = Plant::new(PlantParams::default()).unwrap();
    let mut largest_accel = 0.0_f64;
    for k in 0..50 {
        let t = k as f64 * 4e-3;
        let f = forces(t).map(|v| 3.0 * v * (1.0 + (k % 7) as f64));
        core.step(t, 4e-3, forces(t)).unwrap();
        let x = states_of(&core);
        assert_eq!(set_states(&i, &x), fmi2OK, "{}", sink.text());
        i.set_tau(&f);
        let (st, dx) = derivatives(&i);
        assert_eq!(st, fmi2OK, "{}", sink.text());
        let want = core_derivatives(&core, &x, &f);
        assert_eq!(dx, want, "state {k}");
        assert_eq!(i3.derivatives(&x, &f), want, "FMI 3.0, state {k}");
        largest_accel = largest_accel.max(dx[7..10].iter().fold(0.0, |m, v| m.max(v.abs())));
    }
    println!(
        "ME derivatives bit-identical at 50 states; largest acceleration {largest_accel:.3} m/s2"
    );
    assert!(largest_accel > 1.0);
}

/// RK4 through the ME interface (substeps of h_int, the quaternion renormalised after each,
/// as the core does) for 0.2 s with held forces follows the CS plant to 1e-12 m.
#[test]
fn rk4_through_model_exchange_follows_the_co_simulation_plant() {
    let sink = LogSink::default();
    let i = continuous(&sink);
    let mut core = Plant::new(PlantParams::default()).unwrap();
    let mut x = states_of(&core);
    let (h, hi) = (1e-3, 1e-4);
    let mut worst = 0.0_f64;
    for k in 0..200 {
        let t = k as f64 * h;
        let f = forces(t);
        core.step(t, h, f).unwrap();
        i.set_tau(&f);
        for _ in 0..10 {
            let eval = |y: &[f64; 13]| {
                assert_eq!(set_states(&i, y), fmi2OK, "{}", sink.text());
                let (st, d) = derivatives(&i);
                assert_eq!(st, fmi2OK, "{}", sink.text());
                d
            };
            let plus = |a: &[f64; 13], s: f64, d: &[f64; 13]| -> [f64; 13] {
                std::array::from_fn(|j| a[j] + s * d[j])
            };
            let k1 = eval(&x);
            let k2 = eval(&plus(&x, 0.5 * hi, &k1));
            let k3 = eval(&plus(&x, 0.5 * hi, &k2));
            let k4 = eval(&plus(&x, hi, &k3));
            x = std::array::from_fn(|j| {
                x[j] + hi / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            });
            let n = (x[3..7].iter().map(|v| v * v).sum::<f64>()).sqrt();
            x[3..7].iter_mut().for_each(|v| *v /= n);
        }
        let c = states_of(&core);
        worst = worst.max((0..3).map(|j| (x[j] - c[j]).abs()).fold(0.0, f64::max));
    }
    println!("RK4 through ME vs the CS plant, 0.2 s: largest position difference {worst:.2e} m");
    assert!(worst < 1e-12, "{worst}");
    // The outputs follow the states: q_true is the IK of the pose.
    assert_eq!(set_states(&i, &x), fmi2OK);
    let y = i.outputs();
    let p = PlantParams::default();
    let q = Quaternion::new(x[3], x[4], x[5], x[6]);
    let pose = Pose::new(
        Vector3::new(x[0], x[1], x[2]),
        UnitQuaternion::new_normalize(q),
    );
    let ls = hexapod::LegState::new(&p.geometry, &pose);
    assert_eq!(&y[12..18], &ls.l[..]);
}

#[test]
fn a_pose_outside_the_workspace_is_an_error_naming_the_cause() {
    let sink = LogSink::default();
    let i = continuous(&sink);
    let core = Plant::new(PlantParams::default()).unwrap();
    let mut x = states_of(&core);
    x[2] -= 0.2; // 200 mm down: every leg below its shortest length
    assert_eq!(set_states(&i, &x), fmi2OK);
    let (st, _) = derivatives(&i);
    assert_eq!(st, fmi2Error, "{}", sink.text());
    assert!(
        sink.text().contains("outside its stroke"),
        "{}",
        sink.text()
    );
}

/// FMI 3.0 Model Exchange, for the comparison above.
mod me3 {
    use ::HexapodPlant::*;
    use fmi3::types::fmi3Status::*;
    use fmi3::types::*;
    use std::ffi::CString;

    pub struct Me3<'a> {
        c: fmi3Instance,
        sink: &'a fmi3::testing::LogSink,
    }

    impl<'a> Me3<'a> {
        pub fn new(sink: &'a fmi3::testing::LogSink) -> Self {
            let token = CString::new(fmi3::description::token::<fmu3::HexapodPlant3>()).unwrap();
            // SAFETY: valid strings and callback; the sink outlives the instance.
            let c = unsafe {
                fmi3InstantiateModelExchange(
                    c"hexapod".as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    false,
                    sink.env(),
                    Some(fmi3::testing::capture),
                )
            };
            assert!(!c.is_null(), "{}", sink.text());
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(c), fmi3OK, "{}", sink.text());
            assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3OK, "{}", sink.text());
            Me3 { c, sink }
        }

        pub fn derivatives(&self, x: &[f64; 13], f: &[f64; 6]) -> [f64; 13] {
            let mut dx = [f64::NAN; 13];
            // SAFETY: 13 and 6 elements, one value reference (the array tau).
            unsafe {
                assert_eq!(fmi3SetContinuousStates(self.c, x.as_ptr(), 13), fmi3OK);
                assert_eq!(fmi3SetFloat64(self.c, &1, 1, f.as_ptr(), 6), fmi3OK);
                let st = fmi3GetContinuousStateDerivatives(self.c, dx.as_mut_ptr(), 13);
                assert_eq!(st, fmi3OK, "{}", self.sink.text());
            }
            dx
        }
    }

    impl Drop for Me3<'_> {
        fn drop(&mut self) {
            // SAFETY: created above, freed once.
            unsafe { fmi3FreeInstance(self.c) };
        }
    }
}
