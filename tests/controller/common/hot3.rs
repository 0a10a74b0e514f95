//! The FMI 3.0 controller's hot path through its exported C functions: fmi3SetFloat64 of the
//! five input arrays, fmi3GetFloat64 of tau, eps and e, fmi3DoStep (for the no-allocation test
//! and the benchmark next to the FMI 2.0 one).
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use ::SyncController::{
    fmi3DoStep, fmi3EnterConfigurationMode, fmi3EnterInitializationMode, fmi3ExitConfigurationMode,
    fmi3ExitInitializationMode, fmi3FreeInstance, fmi3GetFloat64, fmi3InstantiateCoSimulation,
    fmi3SetFloat64, fmi3SetInt32, fmi3SetUInt64,
};
use fmi3::testing::{LogSink, capture};
use fmi3::types::fmi3Status::{self, fmi3OK};
use fmi3::types::*;
use std::ffi::CString;

/// The FMI 3.0 value references of the rows (VR 0 is n): q_ref .. v, then tau, eps, e, and
/// the law selector (`law`, Int32).
const INPUTS: [u32; 5] = [1, 2, 3, 4, 5];
const OUTPUTS: [u32; 3] = [6, 7, 8];
const LAW: u32 = 9;

pub struct Hot3 {
    pub c: fmi3Instance,
    pub t: f64,
    pub h: f64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

impl Hot3 {
    pub fn new(sink: &LogSink, law: i32, n: u64) -> Self {
        let token = CString::new(fmi3::description::token::<
            ::SyncController::fmu3::SyncController3,
        >())
        .unwrap();
        // SAFETY: valid strings and callback; the sink outlives the instance.
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"hot3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                sink.env(),
                Some(capture),
                None,
            )
        };
        assert!(!c.is_null(), "{}", sink.text());
        assert_eq!(fmi3EnterConfigurationMode(c), fmi3OK);
        // SAFETY: one value reference, one value each.
        unsafe {
            assert_eq!(fmi3SetUInt64(c, &0, 1, &n, 1), fmi3OK);
        }
        assert_eq!(fmi3ExitConfigurationMode(c), fmi3OK);
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        // SAFETY: as above.
        unsafe { assert_eq!(fmi3SetInt32(c, &LAW, 1, &law, 1), fmi3OK) };
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK, "{}", sink.text());
        let n = n as usize;
        let mut x = vec![0.0; 5 * n];
        for i in 0..n {
            x[i] = 0.05 + 0.01 * i as f64;
            x[3 * n + i] = x[i] - 1e-4;
            x[n + i] = 0.1;
            x[4 * n + i] = 0.099;
        }
        Hot3 {
            c,
            t: 0.0,
            h: 1e-3,
            x,
            y: vec![0.0; 3 * n],
        }
    }

    /// One sampled-controller period: set the 5 input arrays, read the 3 output arrays, step.
    #[inline]
    pub fn period(&mut self) -> fmi3Status {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: arrays of the given lengths; instance valid; out-pointers writable.
        let s = unsafe {
            fmi3SetFloat64(self.c, INPUTS.as_ptr(), 5, self.x.as_ptr(), self.x.len());
            fmi3GetFloat64(
                self.c,
                OUTPUTS.as_ptr(),
                3,
                self.y.as_mut_ptr(),
                self.y.len(),
            );
            fmi3DoStep(
                self.c, self.t, self.h, true, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        self.t += self.h;
        s
    }
}

impl Drop for Hot3 {
    fn drop(&mut self) {
        // SAFETY: created by fmi3InstantiateCoSimulation, freed once.
        unsafe { fmi3FreeInstance(self.c) };
    }
}
