//! The trajectory FMU the way `cosim` drives it (instantiate, setup, initialization mode with
//! one fmi2GetReal of the outputs, then per step one fmi2GetReal of all 12 outputs and one
//! fmi2DoStep), for callgrind:
//! `valgrind --tool=callgrind target/release/examples/callgrind_steps [steps]`.
//! The runs of 0 and N steps differ by N steps: their difference over N is the cost per
//! step. The printed digest of every output bit tells bit-identical runs.
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use ::PrrTrajectory::PrrTrajectory as Traj;
use ::PrrTrajectory::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2Instantiate, fmi2SetupExperiment,
};
use fmi2::testing::{LogSink, callbacks};
use fmi2::types::fmi2Status::fmi2OK;
use std::ffi::CString;

fn main() {
    let steps: u32 = std::env::args().nth(1).map_or(700, |s| s.parse().unwrap());
    let xml = fmi2::description::generate::<Traj>();
    let guid = fmi2::schema::FmiModelDescription::from_xml(&xml)
        .unwrap()
        .guid;
    let g = CString::new(guid).unwrap();
    let sink = LogSink::default();
    let cb = callbacks(&sink);
    // SAFETY: valid strings and callbacks.
    let c =
        unsafe { fmi2Instantiate(c"traj".as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null(), "{}", sink.text());
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    let vrs: Vec<u32> = (0..12).collect();
    let mut y = [0.0; 12];
    // The master's propagation of the initial outputs, in initialization mode.
    assert_eq!(
        // SAFETY: 12 elements each.
        unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
        fmi2OK
    );
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    // Every output bit of every step, folded (equal digests: bit-identical outputs).
    let mut digest = 0u64;
    for k in 0..steps {
        assert_eq!(
            // SAFETY: 12 elements each.
            unsafe { fmi2GetReal(c, vrs.as_ptr(), 12, y.as_mut_ptr()) },
            fmi2OK
        );
        digest = y.iter().fold(digest, |d, v| d.rotate_left(5) ^ v.to_bits());
        assert_eq!(
            fmi2DoStep(c, f64::from(k) * 1e-3, 1e-3, 1),
            fmi2OK,
            "{}",
            sink.text()
        );
    }
    // SAFETY: an instance of this model, freed once.
    unsafe { fmi2FreeInstance(c) };
    println!("{steps} steps, digest {digest:016x}");
}
