//! The FMI 3.0 controller with n = 3 runs exactly the FMI 2.0 SyncController's arithmetic:
//! the same inputs through both C boundaries give bit-identical tau, eps and e, step after
//! step, for every law.
#![allow(unsafe_code)]
mod common;

use ::SyncController::*;

#[test]
fn fmi3_n3_outputs_equal_fmi2_bit_for_bit() {
    for law in [1, 2, 3] {
        let (s2, s3) = (
            fmi2::testing::LogSink::default(),
            fmi3::testing::LogSink::default(),
        );
        let mut a = common::hot_path::Hot::new::<3>(&fmi2::fuzz_api!(), &s2, law);
        let mut b = common::hot3::Hot3::new(&s3, law, 3);
        for k in 0..2000 {
            // Inputs that change every period (flat order = array order: q_ref_1..v_3).
            let w = (k as f64 * 0.37).sin();
            for i in 0..15 {
                a.x[i] += 1e-6 * w * (i as f64 + 1.0);
            }
            b.x.copy_from_slice(&a.x);
            assert_eq!(a.period(), fmi2::types::fmi2Status::fmi2OK, "{}", s2.text());
            assert_eq!(b.period(), fmi3::types::fmi3Status::fmi3OK, "{}", s3.text());
            let bits = |y: &[f64]| y.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a.y), bits(&b.y), "law {law}, period {k}");
        }
    }
}
