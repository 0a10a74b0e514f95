//! The controller's hot path through the exported C functions: set inputs, get outputs, doStep,
//! for the SyncController of any n (its `fmi2*` symbols given as an [`Api`]). Shared by the
//! no-allocation tests of every controller FMU (tests/controller/no_alloc.rs: n = 2, 3, 4, 6) and
//! the benchmark.
#![allow(unsafe_code)] // calls the FMI C boundary / implements an allocator; each block has a `// SAFETY:` comment

use ::SyncController::model::{SyncControllerN, Vr};
use fmi2::fuzz::Api;
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::*;
use std::ffi::CString;

pub struct Hot {
    pub c: fmi2Component,
    pub t: f64,
    pub h: f64,
    /// q_ref, v_ref, a_ref, q, v of every joint.
    pub inputs: Vec<u32>,
    /// tau, eps, e of every joint.
    pub outputs: Vec<u32>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    set_real: unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status,
    get_real: unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status,
    do_step: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status,
    free_instance: unsafe extern "C" fn(fmi2Component),
}

impl Hot {
    /// An initialized instance of the `N`-joint controller behind `api` with law `law`.
    pub fn new<const N: usize>(api: &Api, sink: &LogSink, law: i32) -> Self {
        type R<const N: usize> = Vr<N>;
        let xml = fmi2::description::generate::<SyncControllerN<N>>();
        let g = CString::new(
            fmi2::schema::FmiModelDescription::from_xml(&xml)
                .unwrap()
                .guid,
        )
        .unwrap();
        let cb = callbacks(sink);
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.instantiate)(c"hot".as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0)
        };
        assert!(!c.is_null());
        let vr = R::<N>::LAW;
        // SAFETY: one element; a live instance.
        unsafe {
            (api.set_integer)(c, &vr, 1, &law);
            (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0);
            (api.enter_initialization_mode)(c);
            assert_eq!((api.exit_initialization_mode)(c), fmi2Status::fmi2OK);
        }
        let inputs: Vec<u32> = [
            R::<N>::Q_REF,
            R::<N>::V_REF,
            R::<N>::A_REF,
            R::<N>::Q,
            R::<N>::V,
        ]
        .iter()
        .flat_map(|f| f.vrs())
        .collect();
        let outputs: Vec<u32> = [R::<N>::TAU, R::<N>::EPS, R::<N>::E]
            .iter()
            .flat_map(|f| f.vrs())
            .collect();
        // a_ref = 0; q slightly behind q_ref, v slightly behind v_ref.
        let mut x = vec![0.0; 5 * N];
        for i in 0..N {
            x[i] = 0.05 + 0.01 * i as f64;
            x[3 * N + i] = x[i] - 1e-4;
            x[N + i] = 0.1;
            x[4 * N + i] = 0.099;
        }
        Hot {
            c,
            t: 0.0,
            h: 1e-3,
            inputs,
            y: vec![0.0; outputs.len()],
            outputs,
            x,
            set_real: api.set_real,
            get_real: api.get_real,
            do_step: api.do_step,
            free_instance: api.free_instance,
        }
    }

    /// One sampled-controller period: set the 5n inputs, read the 3n outputs, step.
    #[inline]
    pub fn period(&mut self) -> fmi2Status {
        // SAFETY: arrays of the given lengths; instance valid.
        let s = unsafe {
            (self.set_real)(
                self.c,
                self.inputs.as_ptr(),
                self.inputs.len(),
                self.x.as_ptr(),
            );
            (self.get_real)(
                self.c,
                self.outputs.as_ptr(),
                self.outputs.len(),
                self.y.as_mut_ptr(),
            );
            (self.do_step)(self.c, self.t, self.h, 1)
        };
        self.t += self.h;
        s
    }
}

impl Drop for Hot {
    fn drop(&mut self) {
        // SAFETY: created by fmi2Instantiate, freed once.
        unsafe { (self.free_instance)(self.c) };
    }
}

/// The no-allocation test of the `N`-joint controller behind `api`: 10,000 periods of every law
/// make no allocation on this thread (the counting allocator of `alloc_counter` must be the
/// test binary's global allocator).
pub fn assert_no_allocation<const N: usize>(api: &Api) {
    use test_support::alloc_counter::allocations;
    // The counter itself works.
    let a0 = allocations();
    let v = std::hint::black_box(vec![1u8; 3]);
    assert!(
        allocations() > a0 && v.len() == 3,
        "the counting allocator is not installed"
    );
    for law in [1, 2, 3] {
        let sink = LogSink::default();
        let mut hot = Hot::new::<N>(api, &sink, law);
        hot.period(); // first period may touch lazily initialised state of the test harness
        let before = allocations();
        for _ in 0..10_000 {
            assert_eq!(
                hot.period(),
                fmi2Status::fmi2OK,
                "n = {N}, law {law}: {}",
                sink.text()
            );
        }
        let n = allocations() - before;
        assert_eq!(n, 0, "n = {N}, law {law}: {n} allocations in 10000 periods");
        assert!(
            hot.y.iter().any(|&t| t != 0.0),
            "n = {N}, law {law}: outputs all 0"
        );
    }
}
