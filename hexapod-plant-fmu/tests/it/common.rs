//! Instances through the exported C functions, FMI 2.0 and FMI 3.0.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use ::HexapodPlant::*;
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use fmi3::types::fmi3Status::*;
use fmi3::types::*;
use std::ffi::CString;

/// FMI 2.0 `fmuType`s.
pub const ME: i32 = 0;
pub const CS: i32 = 1;

/// The outputs compared with the core: q, v, q_true (6 each), x, y, z, the quaternion (4),
/// the twist (6), tilt, yaw.
pub const OUTPUTS: usize = 33;

/// An FMI 2.0 instance.
pub struct Inst<'a> {
    pub c: fmi2Component,
    pub sink: &'a LogSink,
}

impl<'a> Inst<'a> {
    pub fn new(sink: &'a LogSink, ty: i32) -> Self {
        let xml = fmi2::description::generate::<HexapodPlant>();
        let guid = fmi2::schema::FmiModelDescription::from_xml(&xml)
            .unwrap()
            .guid;
        let g = CString::new(guid).unwrap();
        let cb = callbacks(sink);
        // SAFETY: valid strings and callbacks; the sink outlives the instance.
        let c = unsafe {
            fmi2Instantiate(
                c"hexapod".as_ptr(),
                ty,
                g.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{}", sink.text());
        Inst { c, sink }
    }
    pub fn set_param(&self, name: &str, x: f64) -> fmi2Status {
        let vr = param_vr(name).unwrap();
        // SAFETY: one element.
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }
    pub fn init(&self) -> fmi2Status {
        assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
        fmi2ExitInitializationMode(self.c)
    }
    pub fn set_tau(&self, tau: &[f64; 6]) {
        let vrs: Vec<u32> = (vr::TAU..vr::TAU + 6).collect();
        // SAFETY: 6 elements.
        let st = unsafe { fmi2SetReal(self.c, vrs.as_ptr(), 6, tau.as_ptr()) };
        assert_eq!(st, fmi2OK, "{}", self.sink.text());
    }
    pub fn reals<const N: usize>(&self, first: u32) -> [f64; N] {
        let vrs: Vec<u32> = (first..first + N as u32).collect();
        let mut y = [f64::NAN; N];
        // SAFETY: N elements.
        let st = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), N, y.as_mut_ptr()) };
        assert_eq!(st, fmi2OK, "{}", self.sink.text());
        y
    }
    pub fn outputs(&self) -> [f64; OUTPUTS] {
        self.reals(vr::Q)
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // SAFETY: created by fmi2Instantiate, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// The core's outputs in value-reference order (see [`OUTPUTS`]).
pub fn core_outputs(p: &hexapod::Plant) -> [f64; OUTPUTS] {
    let s = p.state();
    let q = s.pose.r.quaternion();
    let mut y = Vec::with_capacity(OUTPUTS);
    y.extend(
        s.l_meas
            .iter()
            .chain(&s.v_meas)
            .chain(&s.l)
            .chain(&s.pose.p),
    );
    y.extend([q.w, q.i, q.j, q.k]);
    y.extend(s.twist.iter());
    y.extend([s.pose.tilt(), s.pose.yaw()]);
    y.try_into().unwrap()
}

/// Forces that move the platform about its rest pose: the holding forces plus 40 N
/// sinusoids of 2-4 Hz, different per leg.
pub fn forces(t: f64) -> [f64; 6] {
    let hold = holding_forces();
    std::array::from_fn(|i| {
        let w = 2.0 * std::f64::consts::PI * (2.0 + 0.4 * i as f64);
        hold[i] + 40.0 * (w * t + i as f64).sin()
    })
}

/// An FMI 3.0 Co-Simulation instance.
pub struct Inst3<'a> {
    pub c: fmi3Instance,
    pub sink: &'a fmi3::testing::LogSink,
}

impl<'a> Inst3<'a> {
    pub fn new(sink: &'a fmi3::testing::LogSink) -> Self {
        let token = fmi3::description::token::<fmu3::HexapodPlant3>();
        let token = CString::new(token).unwrap();
        // SAFETY: valid strings and callback; the sink outlives the instance.
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"hexapod".as_ptr(),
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
        Inst3 { c, sink }
    }
    pub fn set_tau(&self, tau: &[f64; 6]) {
        // SAFETY: one value reference (the array tau), 6 values.
        let st = unsafe { fmi3SetFloat64(self.c, &1, 1, tau.as_ptr(), 6) };
        assert_eq!(st, fmi3OK, "{}", self.sink.text());
    }
    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        // SAFETY: the out-arguments are writable.
        unsafe { fmi3DoStep(self.c, t, h, true, &mut a, &mut b, &mut c, &mut d) }
    }
    /// q[6], v[6], q_true[6] and the 15 scalars (value references 2..=19).
    pub fn outputs(&self) -> [f64; OUTPUTS] {
        let vrs: Vec<u32> = (2..=19).collect();
        let mut y = [f64::NAN; OUTPUTS];
        // SAFETY: 18 value references, 33 values.
        let st = unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), 18, y.as_mut_ptr(), OUTPUTS) };
        assert_eq!(st, fmi3OK, "{}", self.sink.text());
        y
    }
}

impl Drop for Inst3<'_> {
    fn drop(&mut self) {
        // SAFETY: created by fmi3InstantiateCoSimulation, freed once.
        unsafe { fmi3FreeInstance(self.c) };
    }
}
