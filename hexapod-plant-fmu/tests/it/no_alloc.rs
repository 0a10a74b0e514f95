//! The hot path at the FMI boundary allocates nothing: fmi2SetReal of the forces, fmi2DoStep
//! and fmi2GetReal of the outputs, after the first step (the counting allocator of this
//! binary, per thread).
#![allow(unsafe_code)] // calls the FMI C boundary; each block has a `// SAFETY:` comment
use crate::common::*;
use ::HexapodPlant::*;
use fmi2::testing::LogSink;
use fmi2::types::fmi2Status::*;
use test_support::alloc_counter::allocations;

#[test]
fn a_co_simulation_step_allocates_nothing() {
    let sink = LogSink::default();
    let i = Inst::new(&sink, CS);
    assert_eq!(i.init(), fmi2OK, "{}", sink.text());
    let tau_vr: [u32; 6] = std::array::from_fn(|k| vr::TAU + k as u32);
    let out_vr: [u32; OUTPUTS] = std::array::from_fn(|k| vr::Q + k as u32);
    let mut y = [0.0; OUTPUTS];
    let h = 1e-3;
    // The inputs made before counting (the test's own work).
    let taus: Vec<[f64; 6]> = (0..201).map(|k| forces(k as f64 * h)).collect();
    let mut cycle = |k: usize| {
        let (t, tau) = (k as f64 * h, &taus[k]);
        // SAFETY: 6 and OUTPUTS elements; a live instance.
        unsafe {
            assert_eq!(fmi2SetReal(i.c, tau_vr.as_ptr(), 6, tau.as_ptr()), fmi2OK);
            assert_eq!(fmi2DoStep(i.c, t, h, 1), fmi2OK, "{}", sink.text());
            assert_eq!(
                fmi2GetReal(i.c, out_vr.as_ptr(), OUTPUTS, y.as_mut_ptr()),
                fmi2OK
            );
        }
    };
    cycle(0);
    let before = allocations();
    for k in 1..=200 {
        cycle(k);
    }
    assert_eq!(allocations() - before, 0, "200 steps allocated");
}
