//! Helpers shared by the control-law tests.
#![allow(dead_code)]
use sync_control::laws::Signals;

pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[track_caller]
pub fn assert_arr<const N: usize>(what: &str, got: &[f64; N], want: &[f64; N], tol: f64) {
    for i in 0..N {
        assert!(
            close(got[i], want[i], tol),
            "{what}[{i}]: got {}, want {} (all: {got:?} vs {want:?})",
            got[i],
            want[i]
        );
    }
}

/// The common numbers of the N = 3 hand calculations:
/// dq = [0.1, -0.05, 0.1], dq' = [-0.1, -0.1, 0.1].
pub fn signals3() -> Signals<3> {
    Signals {
        q_ref: [0.5, 0.25, 2.0],
        v_ref: [0.1, -0.2, 0.4],
        a_ref: [1.0, 0.0, -2.0],
        q: [0.4, 0.3, 1.9],
        v: [0.2, -0.1, 0.3],
    }
}
