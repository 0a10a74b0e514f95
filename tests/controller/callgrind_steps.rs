//! The controller FMU the way a master drives it in the triangle (instantiate, setup,
//! initialize, then per step one fmi2SetReal of the 15 inputs, one fmi2GetReal of the 9
//! outputs and one fmi2DoStep), for callgrind:
//! `valgrind --tool=callgrind target/release/examples/controller_steps [steps]`.
//! The runs of 0 and N steps differ by N steps: their difference over N is the cost per
//! step. The printed digest of every output bit tells bit-identical runs.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use ::SyncController::model::vr;
use ::SyncController::*;
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::fmi2OK;
use std::ffi::CString;

fn main() {
    let steps: u32 = std::env::args().nth(1).map_or(700, |s| s.parse().unwrap());
    let xml = fmi2::description::generate::<SyncController>();
    let guid = fmi2::schema::FmiModelDescription::from_xml(&xml)
        .unwrap()
        .guid;
    let g = CString::new(guid).unwrap();
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    // SAFETY: valid strings and callbacks.
    let c =
        unsafe { fmi2Instantiate(c"ctrl".as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null(), "{}", sink.text());
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    let inputs: Vec<u32> = (0..15).map(|i| vr::Q_REF + i).collect();
    let outputs: Vec<u32> = (0..9).map(|i| vr::TAU + i).collect();
    let (mut x, mut y) = ([0.0; 15], [0.0; 9]);
    // Every output bit of every step, folded (equal digests: bit-identical outputs).
    let mut digest = 0u64;
    for k in 0..steps {
        let t = f64::from(k) * 1e-3;
        for i in 0..3 {
            x[i] = 0.05 + 0.01 * i as f64 + 0.01 * (3.0 * t).sin();
            x[3 + i] = 0.03 * (3.0 * t).cos();
            x[6 + i] = -0.09 * (3.0 * t).sin();
            x[9 + i] = x[i] - 1e-4;
            x[12 + i] = x[3 + i] - 1e-3;
        }
        // SAFETY: arrays of the given lengths; a live instance.
        unsafe {
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 15, x.as_ptr()), fmi2OK);
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), 9, y.as_mut_ptr()), fmi2OK);
        }
        digest = y.iter().fold(digest, |d, v| d.rotate_left(5) ^ v.to_bits());
        assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2OK, "{}", sink.text());
    }
    // SAFETY: an instance of this model, freed once.
    unsafe { fmi2FreeInstance(c) };
    println!("{steps} steps, digest {digest:016x}");
}
