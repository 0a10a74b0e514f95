//! PID and adaptive laws: hand-computed outputs, anti-windup, one adaptation step, and the
//! shared eps / e reporting.

use sync_control::laws::*;

mod common;
use common::*;

fn pid3(tau_max: f64) -> PidParams<3> {
    PidParams {
        kp: [2.0, 3.0, 4.0],
        ki: [1.4, 1.0, 0.5],
        kd: [0.016, 0.1, 1.0],
        tau_max,
        coupling: SyncCoupling::inverse_reference(1e-3),
    }
}

#[test]
fn pid_hand_computed() {
    let st = PidState {
        integral: [0.1, -0.2, 0.3],
    };
    let o = pid_output(&pid3(0.0), &st, &signals3()).unwrap();
    // tau = Kp dq + Ki I + Kd dq'
    //   j1: 2*0.1 + 1.4*0.1 + 0.016*(-0.1) = 0.2 + 0.14 - 0.0016 = 0.3384
    //   j2: 3*(-0.05) + 1*(-0.2) + 0.1*(-0.1) = -0.15 - 0.2 - 0.01 = -0.36
    //   j3: 4*0.1 + 0.5*0.3 + 1*0.1 = 0.4 + 0.15 + 0.1 = 0.65
    assert_arr("tau", &o.tau, &[0.3384, -0.36, 0.65], 1e-14);
    // eps and e as for the synchronous law (s = 1/q_ref = [2, 4, 0.5], s dq = [0.2, -0.2, 0.05]):
    // eps = [0.2+0.2, -0.2-0.05, 0.05-0.2], e = s dq
    assert_arr("eps", &o.eps, &[0.4, -0.25, -0.15], 1e-14);
    assert_arr("e", &o.e, &[0.2, -0.2, 0.05], 1e-14);
    // Saturation at 0.5 N clips joint 3 only.
    let o = pid_output(&pid3(0.5), &st, &signals3()).unwrap();
    assert_arr("tau sat", &o.tau, &[0.3384, -0.36, 0.5], 1e-14);
    // Without saturation every joint integrates: I += h dq.
    let mut s2 = st;
    pid_advance(&pid3(0.0), &mut s2, &signals3(), 0.01).unwrap();
    assert_arr("I", &s2.integral, &[0.101, -0.2005, 0.301], 1e-14);
}

#[test]
fn pid_conditional_integration_anti_windup() {
    let p = pid3(0.5);
    let x = signals3();
    let mut st = PidState {
        integral: [0.1, -0.2, 0.3],
    };
    // Joint 3: unsaturated 0.65 > 0.5 and dq_3 = 0.1 > 0 has the output's sign -> frozen.
    // Joints 1, 2 are inside the limits -> integrate.
    for _ in 0..1000 {
        pid_advance(&p, &mut st, &x, 0.001).unwrap();
    }
    assert_arr("I", &st.integral, &[0.2, -0.25, 0.3], 1e-12);
    assert_eq!(st.integral[2], 0.3, "joint 3 wound up while saturated");

    // Saturated, but dq opposes the output: integrating unwinds, so it must integrate.
    // Joint 1: I = 1 -> tau = 2*(-0.1) + 1.4*1 + 0 = 1.2 > 0.5, dq_1 = -0.1 < 0.
    let y = Signals {
        q: [0.6, 0.25, 2.0],
        v: [0.1, -0.2, 0.4],
        ..x
    };
    let mut st = PidState {
        integral: [1.0, 0.0, 0.0],
    };
    assert!(pid_unsaturated(&p, &st, &y).unwrap()[0] > 0.5);
    pid_advance(&p, &mut st, &y, 0.1).unwrap();
    assert_arr("I", &st.integral, &[0.99, 0.0, 0.0], 1e-14);
    // Negative saturation with negative dq: frozen too.
    let z = Signals {
        q: [0.8, 0.25, 2.0],
        v: [0.1, -0.2, 0.4],
        ..x
    };
    let mut st = PidState::default();
    // tau_1 = 2*(-0.3) = -0.6 < -0.5, dq_1 = -0.3
    pid_advance(&p, &mut st, &z, 0.1).unwrap();
    assert_eq!(st.integral, [0.0; 3]);
    // ... and with tau_max = 0 (no saturation) it integrates.
    pid_advance(&pid3(0.0), &mut st, &z, 0.1).unwrap();
    assert_arr("I", &st.integral, &[-0.03, 0.0, 0.0], 1e-14);
}

fn adaptive2() -> AdaptiveParams<2> {
    AdaptiveParams {
        lambda: 2.0,
        ka: [1.8, 3.0],
        gamma: [0.5, 2.0, 10.0],
        v_smooth: 0.1,
        tau_max: 0.0,
        coupling: SyncCoupling::constant([10.0, -20.0]),
    }
}

fn signals2() -> Signals<2> {
    // dq = [0.1, -0.05], dq' = [-0.1, -0.1]
    Signals {
        q_ref: [0.5, 0.25],
        v_ref: [0.1, -0.2],
        a_ref: [1.0, 0.0],
        q: [0.4, 0.3],
        v: [0.2, -0.1],
    }
}

#[test]
fn adaptive_hand_computed_output_and_step() {
    let p = adaptive2();
    let x = signals2();
    let mut st = AdaptiveState {
        theta: [[1.0, 2.0, 0.3], [0.5, 1.0, 0.0]],
    };
    let t = adaptive_terms(&p, &st, &x).unwrap();
    // q_r' = v_ref + 2 dq = [0.1+0.2, -0.2-0.1] = [0.3, -0.3]
    // q_r'' = a_ref + 2 dq' = [1-0.2, 0-0.2] = [0.8, -0.2]
    // s = dq' + 2 dq = [-0.1+0.2, -0.1-0.1] = [0.1, -0.2]
    assert_arr("q_r'", &t.vel_ref, &[0.3, -0.3], 1e-15);
    assert_arr("q_r''", &t.acc_ref, &[0.8, -0.2], 1e-15);
    assert_arr("s", &t.sliding, &[0.1, -0.2], 1e-15);
    // Y_1 = [0.8, 0.3, tanh(3)], Y_2 = [-0.2, -0.3, -tanh(3)]
    let th3 = 3.0f64.tanh(); // 0.9950547536867305
    assert_arr("Y_1", &t.y[0], &[0.8, 0.3, th3], 1e-15);
    assert_arr("Y_2", &t.y[1], &[-0.2, -0.3, -th3], 1e-15);
    // eq. (24): tau = Y theta + Ka s
    //   j1: 0.8*1 + 0.3*2 + 0.3*tanh(3) + 1.8*0.1 = 1.58 + 0.29851642610601915
    //   j2: -0.2*0.5 - 0.3*1 - tanh(3)*0 + 3*(-0.2) = -1.0
    let o = adaptive_output(&p, &st, &x).unwrap();
    assert_arr("tau", &o.tau, &[1.58 + 0.3 * th3, -1.0], 1e-14);
    // eps/e with constant s = [10, -20]: s dq = [1, 1] -> eps = [0, 0], e = [1, 1]
    assert_arr("eps", &o.eps, &[0.0, 0.0], 1e-15);
    assert_arr("e", &o.e, &[1.0, 1.0], 1e-15);
    // eq. (25), one Euler step h = 0.01: theta_k += h gamma_k Y_k s
    //   j1: [1 + 0.01*0.5*0.8*0.1, 2 + 0.01*2*0.3*0.1, 0.3 + 0.01*10*tanh(3)*0.1]
    //     = [1.0004, 2.0006, 0.3 + 0.01*tanh(3)]
    //   j2: [0.5 + 0.01*0.5*(-0.2)*(-0.2), 1 + 0.01*2*(-0.3)*(-0.2), 0 + 0.01*10*(-tanh 3)*(-0.2)]
    //     = [0.5002, 1.0012, 0.02*tanh(3)]
    adaptive_advance(&p, &mut st, &x, 0.01).unwrap();
    assert_arr(
        "theta_1",
        &st.theta[0],
        &[1.0004, 2.0006, 0.3 + 0.01 * th3],
        1e-14,
    );
    assert_arr(
        "theta_2",
        &st.theta[1],
        &[0.5002, 1.0012, 0.02 * th3],
        1e-14,
    );
    // v_smooth = 0 gives sign(q_r') in the regressor
    let ps = AdaptiveParams {
        v_smooth: 0.0,
        ..adaptive2()
    };
    let t = adaptive_terms(&ps, &AdaptiveState::default(), &x).unwrap();
    assert_eq!(t.y[0][2], 1.0);
    assert_eq!(t.y[1][2], -1.0);
    // saturation
    let ps = AdaptiveParams {
        tau_max: 0.5,
        ..adaptive2()
    };
    let o = adaptive_output(&ps, &st, &x).unwrap();
    assert_eq!(o.tau, [0.5, -0.5]);
}

/// The three laws report eps and e through the same function: same signals and coupling ->
/// same eps; e equals the synchronous e with beta = 0.
#[test]
fn eps_reported_identically_by_all_laws() {
    let x = signals3();
    let c = SyncCoupling::inverse_reference(1e-3);
    let sync = SyncParams {
        coupling: c,
        beta: 0.7,
        lambda: 2.0,
        kh: [1.0; 3],
        kc: [1.0; 3],
        kr: [1.0; 3],
        keps: 0.1,
        delta_h: 0.1,
        delta_c: 0.1,
        sat_width: 0.0,
        tau_max: 0.0,
    };
    let st = SyncState {
        integral: [0.1, 0.0, -0.1],
    };
    let so = sync_output(&sync, &st, &x).unwrap();
    let po = pid_output(&pid3(0.0), &PidState::default(), &x).unwrap();
    let ap = AdaptiveParams {
        coupling: c,
        lambda: 2.0,
        ka: [1.0; 3],
        gamma: [1.0; 3],
        v_smooth: 0.1,
        tau_max: 0.0,
    };
    let ao = adaptive_output(&ap, &AdaptiveState::default(), &x).unwrap();
    assert_eq!(so.eps, po.eps);
    assert_eq!(so.eps, ao.eps);
    assert_eq!(po.e, ao.e);
    // sync e = s dq + beta I = [0.2 + 0.07, -0.2, 0.05 - 0.07]
    assert_arr("sync e", &so.e, &[0.27, -0.2, -0.02], 1e-14);
    assert_arr("pid e", &po.e, &[0.2, -0.2, 0.05], 1e-14);
}
