//! Synchronous law, eq. (6)-(12): hand-computed values, ring boundary, analytic derivatives,
//! the uncoupled special case and advance semantics.

use sync_control::laws::*;

mod common;
use common::*;

fn params3(coupling: SyncCoupling<3>, sat_width: f64) -> SyncParams<3> {
    SyncParams {
        coupling,
        beta: 0.5,
        lambda: 2.0,
        kh: [1.0, 2.0, 3.0],
        kc: [4.0, 5.0, 6.0],
        kr: [10.0, 20.0, 30.0],
        keps: 0.5,
        delta_h: 0.2,
        delta_c: 0.3,
        sat_width,
        tau_max: 0.0,
    }
}

const STATE3: SyncState<3> = SyncState {
    integral: [0.1, -0.2, 0.1],
};

#[test]
fn hand_computed_inverse_reference_sign() {
    let p = params3(SyncCoupling::inverse_reference(1e-3), 0.0);
    let t = sync_terms(&p, &STATE3, &signals3()).unwrap();
    // eq. (23): s = 1/q_ref = [1/0.5, 1/0.25, 1/2] = [2, 4, 0.5]
    assert_arr("s", &t.k.s, &[2.0, 4.0, 0.5], 1e-15);
    // s' = -v_ref/q_ref^2 = [-0.1/0.25, 0.2/0.0625, -0.4/4] = [-0.4, 3.2, -0.1]
    assert_arr("s'", &t.k.ds, &[-0.4, 3.2, -0.1], 1e-15);
    // s'' = -a_ref/q_ref^2 + 2 v_ref^2/q_ref^3
    //     = [-1/0.25 + 0.02/0.125, 0 + 0.08/0.015625, 2/4 + 0.32/8] = [-3.84, 5.12, 0.54]
    assert_arr("s''", &t.k.dds, &[-3.84, 5.12, 0.54], 1e-14);
    // dq = q_ref - q = [0.1, -0.05, 0.1]; dq' = v_ref - v = [-0.1, -0.1, 0.1]
    // x = s dq = [0.2, -0.2, 0.05]; x' = s' dq + s dq' = [-0.04-0.2, -0.16-0.4, -0.01+0.05]
    //   = [-0.24, -0.56, 0.04]
    // eq. (6): eps = [x1-x2, x2-x3, x3-x1] = [0.4, -0.25, -0.15]
    assert_arr("eps", &t.eps, &[0.4, -0.25, -0.15], 1e-14);
    // eps' = [x1'-x2', x2'-x3', x3'-x1'] = [-0.24+0.56, -0.56-0.04, 0.04+0.24] = [0.32, -0.6, 0.28]
    assert_arr("eps'", &t.deps, &[0.32, -0.6, 0.28], 1e-14);
    // D = eps_i - eps_{i-1} = [0.4+0.15, -0.25-0.4, -0.15+0.25] = [0.55, -0.65, 0.1]
    // D' = [0.32-0.28, -0.6-0.32, 0.28+0.6] = [0.04, -0.92, 0.88]
    // eq. (7): e = x + beta I = [0.2+0.05, -0.2-0.1, 0.05+0.05] = [0.25, -0.3, 0.1]
    assert_arr("e", &t.e, &[0.25, -0.3, 0.1], 1e-14);
    // eq. (8): e' = x' + beta D = [-0.24+0.275, -0.56-0.325, 0.04+0.05] = [0.035, -0.885, 0.09]
    assert_arr("e'", &t.de, &[0.035, -0.885, 0.09], 1e-13);
    // eq. (9): u = s v_ref + s' dq + beta D + Lambda e
    //   = [0.2-0.04+0.275+0.5, -0.8-0.16-0.325-0.6, 0.2-0.01+0.05+0.2] = [0.935, -1.885, 0.44]
    assert_arr("u", &t.u, &[0.935, -1.885, 0.44], 1e-14);
    // u' = s' v_ref + s a_ref + s'' dq + s' dq' + beta D' + Lambda e'
    //   j1: -0.04 + 2 - 0.384 + 0.04 + 0.02 + 0.07 = 1.706
    //   j2: -0.64 + 0 - 0.256 - 0.32 - 0.46 - 1.77 = -3.446
    //   j3: -0.04 - 1 + 0.054 - 0.01 + 0.44 + 0.18 = -0.376
    assert_arr("u'", &t.du, &[1.706, -3.446, -0.376], 1e-13);
    // eq. (10): r = u - s v = [0.935-0.4, -1.885+0.4, 0.44-0.15] = [0.535, -1.485, 0.29]
    assert_arr("r", &t.r, &[0.535, -1.485, 0.29], 1e-14);
    // and r = e' + Lambda e = [0.035+0.5, -0.885-0.6, 0.09+0.2]
    let r2: [f64; 3] = core::array::from_fn(|i| t.de[i] + 2.0 * t.e[i]);
    assert_arr("e'+Lambda e", &r2, &t.r, 1e-13);
    // s^-1 (u' - s' v) = [(1.706+0.08)/2, (-3.446+0.32)/4, (-0.376+0.03)/0.5]
    //                  = [0.893, -0.7815, -0.692]
    assert_arr("acc_cmd", &t.acc_cmd, &[0.893, -0.7815, -0.692], 1e-13);
    // s^-1 u = [0.4675, -0.47125, 0.88]; s^-1 r = [0.2675, -0.37125, 0.58]
    assert_arr("vel_cmd", &t.vel_cmd, &[0.4675, -0.47125, 0.88], 1e-14);
    assert_arr("sigma", &t.sigma, &[0.2675, -0.37125, 0.58], 1e-14);
    // eq. (12): K^N = 0.2 |acc_cmd| + 0.3 |vel_cmd|
    //   = [0.1786+0.14025, 0.1563+0.141375, 0.1384+0.264] = [0.31885, 0.297675, 0.4024]
    assert_arr("K^N", &t.kn, &[0.31885, 0.297675, 0.4024], 1e-13);
    // eq. (11): tau = KH acc + KC vel + Kr sigma + sign(sigma) K^N + s Keps D
    //   j1: 0.893 + 1.87 + 2.675 + 0.31885 + 2*0.5*0.55 = 6.30685
    //   j2: -1.563 - 2.35625 - 7.425 - 0.297675 + 4*0.5*(-0.65) = -12.941925
    //   j3: -2.076 + 5.28 + 17.4 + 0.4024 + 0.5*0.5*0.1 = 21.0314
    let want = [6.30685, -12.941925, 21.0314];
    assert_arr("tau", &t.tau, &want, 1e-13);
    let out = sync_output(&p, &STATE3, &signals3()).unwrap();
    assert_eq!(out.tau, t.tau);
    assert_eq!(out.eps, t.eps);
    assert_eq!(out.e, t.e);

    // Output saturation at 10 N clips joints 2 and 3 only.
    let ps = SyncParams { tau_max: 10.0, ..p };
    let o = sync_output(&ps, &STATE3, &signals3()).unwrap();
    assert_arr("tau sat", &o.tau, &[6.30685, -10.0, 10.0], 1e-13);
}

#[test]
fn hand_computed_inverse_reference_tanh() {
    let w = 0.1;
    let p = params3(SyncCoupling::inverse_reference(1e-3), w);
    let t = sync_terms(&p, &STATE3, &signals3()).unwrap();
    // Same as the sign case with sign(sigma) K^N replaced by tanh(sigma / 0.1) K^N:
    // tau without the robust term = [5.988, -12.64425, 20.629]
    let base = [5.988, -12.64425, 20.629];
    let sigma = [0.2675, -0.37125, 0.58];
    let kn = [0.31885, 0.297675, 0.4024];
    let want: [f64; 3] = core::array::from_fn(|i| base[i] + (sigma[i] / w).tanh() * kn[i]);
    // = [6.303836413073453, -12.941570287088027, 21.031392623200208]
    assert_arr("tau", &t.tau, &want, 1e-13);
    assert!(close(want[0], 6.303836413073453, 1e-14));
}

#[test]
fn hand_computed_constant_coupling() {
    // Constant s = [10, -20, 5] (a negative coefficient is allowed), s' = s'' = 0.
    let p = params3(SyncCoupling::constant([10.0, -20.0, 5.0]), 0.0);
    let t = sync_terms(&p, &STATE3, &signals3()).unwrap();
    assert_eq!(t.k.ds, [0.0; 3]);
    assert_eq!(t.k.dds, [0.0; 3]);
    // x = s dq = [1, 1, 0.5]; x' = s dq' = [-1, 2, 0.5]
    // eps = [1-1, 1-0.5, 0.5-1] = [0, 0.5, -0.5]; eps' = [-3, 1.5, 1.5]
    assert_arr("eps", &t.eps, &[0.0, 0.5, -0.5], 1e-14);
    assert_arr("eps'", &t.deps, &[-3.0, 1.5, 1.5], 1e-14);
    // D = [0+0.5, 0.5-0, -0.5-0.5] = [0.5, 0.5, -1]; D' = [-3-1.5, 1.5+3, 0] = [-4.5, 4.5, 0]
    // e = x + 0.5 I = [1.05, 0.9, 0.55]; e' = x' + 0.5 D = [-0.75, 2.25, 0]
    assert_arr("e", &t.e, &[1.05, 0.9, 0.55], 1e-14);
    assert_arr("e'", &t.de, &[-0.75, 2.25, 0.0], 1e-14);
    // u = s v_ref + 0.5 D + 2 e = [1+0.25+2.1, 4+0.25+1.8, 2-0.5+1.1] = [3.35, 6.05, 2.6]
    assert_arr("u", &t.u, &[3.35, 6.05, 2.6], 1e-14);
    // u' = s a_ref + 0.5 D' + 2 e' = [10-2.25-1.5, 0+2.25+4.5, -10+0+0] = [6.25, 6.75, -10]
    assert_arr("u'", &t.du, &[6.25, 6.75, -10.0], 1e-14);
    // r = u - s v = [3.35-2, 6.05-2, 2.6-1.5] = [1.35, 4.05, 1.1]
    assert_arr("r", &t.r, &[1.35, 4.05, 1.1], 1e-14);
    // acc = u'/s = [0.625, -0.3375, -2]; vel = u/s = [0.335, -0.3025, 0.52];
    // sigma = r/s = [0.135, -0.2025, 0.22]
    assert_arr("acc_cmd", &t.acc_cmd, &[0.625, -0.3375, -2.0], 1e-14);
    assert_arr("vel_cmd", &t.vel_cmd, &[0.335, -0.3025, 0.52], 1e-14);
    assert_arr("sigma", &t.sigma, &[0.135, -0.2025, 0.22], 1e-14);
    // K^N = 0.2|acc| + 0.3|vel| = [0.125+0.1005, 0.0675+0.09075, 0.4+0.156]
    //     = [0.2255, 0.15825, 0.556]
    assert_arr("K^N", &t.kn, &[0.2255, 0.15825, 0.556], 1e-14);
    // tau: j1: 0.625 + 1.34 + 1.35 + 0.2255 + 10*0.5*0.5 = 6.0405
    //      j2: -0.675 - 1.5125 - 4.05 - 0.15825 + (-20)*0.5*0.5 = -11.39575
    //      j3: -6 + 3.12 + 6.6 + 0.556 + 5*0.5*(-1) = 1.776
    assert_arr("tau", &t.tau, &[6.0405, -11.39575, 1.776], 1e-13);
}

#[test]
fn ring_boundary_n2() {
    // s = [1, 1], dq = [0.3, 0.1]: eps_1 = 0.3-0.1 = 0.2, eps_2 = s_2 dq_2 - s_1 dq_1 = -0.2
    // D_1 = eps_1 - eps_2 = 0.4 (i - 1 = n at i = 1), D_2 = eps_2 - eps_1 = -0.4
    let x = Signals::<2> {
        q_ref: [0.3, 0.1],
        ..Default::default()
    };
    let p = SyncParams {
        coupling: SyncCoupling::constant([1.0, 1.0]),
        beta: 0.0,
        lambda: 0.0,
        kh: [0.0; 2],
        kc: [0.0; 2],
        kr: [0.0; 2],
        keps: 3.0,
        delta_h: 0.0,
        delta_c: 0.0,
        sat_width: 0.0,
        tau_max: 0.0,
    };
    let mut st = SyncState::default();
    let o = sync_output(&p, &st, &x).unwrap();
    assert_arr("eps", &o.eps, &[0.2, -0.2], 1e-15);
    // only the coupling term of eq. (11): tau = s Keps D = [3*0.4, 3*(-0.4)]
    assert_arr("tau", &o.tau, &[1.2, -1.2], 1e-15);
    sync_advance(&p, &mut st, &x, 0.5).unwrap();
    assert_arr("I", &st.integral, &[0.2, -0.2], 1e-15);
}

#[test]
fn ring_boundary_n4() {
    // s = [1, 2, 3, 4], dq = [0.1, 0.2, 0.3, 0.4]: x = s dq = [0.1, 0.4, 0.9, 1.6]
    // eps = [0.1-0.4, 0.4-0.9, 0.9-1.6, 1.6-0.1] = [-0.3, -0.5, -0.7, 1.5]
    // D = [eps1-eps4, eps2-eps1, eps3-eps2, eps4-eps3] = [-1.8, -0.2, -0.2, 2.2]
    let x = Signals::<4> {
        q_ref: [0.1, 0.2, 0.3, 0.4],
        ..Default::default()
    };
    let p = SyncParams {
        coupling: SyncCoupling::constant([1.0, 2.0, 3.0, 4.0]),
        beta: 0.0,
        lambda: 0.0,
        kh: [0.0; 4],
        kc: [0.0; 4],
        kr: [0.0; 4],
        keps: 1.0,
        delta_h: 0.0,
        delta_c: 0.0,
        sat_width: 0.0,
        tau_max: 0.0,
    };
    let mut st = SyncState::default();
    let o = sync_output(&p, &st, &x).unwrap();
    assert_arr("eps", &o.eps, &[-0.3, -0.5, -0.7, 1.5], 1e-14);
    // tau = s Keps D = [-1.8, -0.4, -0.6, 8.8]
    assert_arr("tau", &o.tau, &[-1.8, -0.4, -0.6, 8.8], 1e-14);
    // I += h D with h = 0.5
    sync_advance(&p, &mut st, &x, 0.5).unwrap();
    assert_arr("I", &st.integral, &[-0.9, -0.1, -0.1, 1.1], 1e-14);
    // the ring integral always sums to zero
    assert!(st.integral.iter().sum::<f64>().abs() < 1e-15);
}

/// Straightforward, independent implementation of eq. (6)-(12) on slices, ring indices
/// spelled out, coefficients from eq. (23) written as q-quotients.
#[allow(clippy::too_many_arguments)]
fn reference_tau(
    inverse: bool,
    s_const: &[f64],
    qd: &[f64],
    vd: &[f64],
    ad: &[f64],
    q: &[f64],
    v: &[f64],
    integral: &[f64],
    beta: f64,
    lam: f64,
    kh: &[f64],
    kc: &[f64],
    kr: &[f64],
    keps: f64,
    dh: f64,
    dc: f64,
    width: f64,
) -> Vec<f64> {
    let n = qd.len();
    let nx = |i: usize| if i == n - 1 { 0 } else { i + 1 };
    let pv = |i: usize| if i == 0 { n - 1 } else { i - 1 };
    let (s, sd, sdd): (Vec<f64>, Vec<f64>, Vec<f64>) = if inverse {
        (
            qd.iter().map(|x| 1.0 / x).collect(),
            (0..n).map(|i| -vd[i] / (qd[i] * qd[i])).collect(),
            (0..n)
                .map(|i| -ad[i] / qd[i].powi(2) + 2.0 * vd[i].powi(2) / qd[i].powi(3))
                .collect(),
        )
    } else {
        (s_const.to_vec(), vec![0.0; n], vec![0.0; n])
    };
    let dq: Vec<f64> = (0..n).map(|i| qd[i] - q[i]).collect();
    let dv: Vec<f64> = (0..n).map(|i| vd[i] - v[i]).collect();
    let eps: Vec<f64> = (0..n)
        .map(|i| s[i] * dq[i] - s[nx(i)] * dq[nx(i)])
        .collect();
    let epsd: Vec<f64> = (0..n)
        .map(|i| {
            let j = nx(i);
            sd[i] * dq[i] + s[i] * dv[i] - sd[j] * dq[j] - s[j] * dv[j]
        })
        .collect();
    let mut tau = vec![0.0; n];
    for i in 0..n {
        let d = eps[i] - eps[pv(i)];
        let dd = epsd[i] - epsd[pv(i)];
        let e = s[i] * dq[i] + beta * integral[i];
        let ed = sd[i] * dq[i] + s[i] * dv[i] + beta * d;
        let u = s[i] * vd[i] + sd[i] * dq[i] + beta * d + lam * e;
        let ud =
            sd[i] * vd[i] + s[i] * ad[i] + sdd[i] * dq[i] + sd[i] * dv[i] + beta * dd + lam * ed;
        let r = u - s[i] * v[i];
        let a = (ud - sd[i] * v[i]) / s[i];
        let kn = dh * a.abs() + dc * (u / s[i]).abs();
        let sg = if width > 0.0 {
            (r / s[i] / width).tanh()
        } else {
            (r / s[i]).signum() * if r == 0.0 { 0.0 } else { 1.0 }
        };
        tau[i] = kh[i] * a + kc[i] * u / s[i] + kr[i] * r / s[i] + sg * kn + s[i] * keps * d;
    }
    tau
}

/// Deterministic pseudo-random numbers in [lo, hi).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn arr<const N: usize>(&mut self, lo: f64, hi: f64) -> [f64; N] {
        core::array::from_fn(|_| self.next(lo, hi))
    }
}

fn compare_with_reference<const N: usize>(seed: u64) {
    let mut g = Lcg(seed);
    for case in 0..50 {
        let inverse = case % 2 == 0;
        let width = if case % 4 < 2 { 0.0 } else { 0.05 };
        let qd: [f64; N] = core::array::from_fn(|_| {
            let m = g.next(0.02, 0.2);
            if g.next(0.0, 1.0) < 0.3 { -m } else { m }
        });
        let x = Signals {
            q_ref: qd,
            v_ref: g.arr(-0.3, 0.3),
            a_ref: g.arr(-5.0, 5.0),
            q: core::array::from_fn(|i| qd[i] + g.next(-0.01, 0.01)),
            v: g.arr(-0.3, 0.3),
        };
        let st = SyncState {
            integral: g.arr(-0.5, 0.5),
        };
        let s_const: [f64; N] = g.arr(5.0, 50.0);
        let p = SyncParams {
            coupling: if inverse {
                SyncCoupling::inverse_reference(1e-3)
            } else {
                SyncCoupling::constant(s_const)
            },
            beta: g.next(0.0, 3.0),
            lambda: g.next(0.0, 10.0),
            kh: g.arr(0.0, 2.0),
            kc: g.arr(0.0, 10.0),
            kr: g.arr(0.0, 50.0),
            keps: g.next(0.0, 0.1),
            delta_h: g.next(0.0, 1.0),
            delta_c: g.next(0.0, 5.0),
            sat_width: width,
            tau_max: 0.0,
        };
        let got = sync_output(&p, &st, &x).unwrap().tau;
        let want = reference_tau(
            inverse,
            &s_const,
            &x.q_ref,
            &x.v_ref,
            &x.a_ref,
            &x.q,
            &x.v,
            &st.integral,
            p.beta,
            p.lambda,
            &p.kh,
            &p.kc,
            &p.kr,
            p.keps,
            p.delta_h,
            p.delta_c,
            width,
        );
        for i in 0..N {
            assert!(
                close(got[i], want[i], 1e-11),
                "N={N} case {case} joint {i}: {} vs {}",
                got[i],
                want[i]
            );
        }
    }
}

#[test]
fn matches_independent_implementation_n2_n3_n4_n6() {
    compare_with_reference::<2>(1);
    compare_with_reference::<3>(2);
    compare_with_reference::<4>(3);
    compare_with_reference::<6>(4);
}

/// A smooth reference q^d(t) = 0.05 + 0.02 sin(3 t + 0.4).
fn qd(t: f64) -> (f64, f64, f64) {
    let w = 3.0;
    let ph = w * t + 0.4;
    (
        0.05 + 0.02 * ph.sin(),
        0.02 * w * ph.cos(),
        -0.02 * w * w * ph.sin(),
    )
}

#[test]
fn coupling_derivatives_match_finite_differences() {
    let h = 1e-4;
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..200 {
        let t = 0.013 * k as f64;
        let (q, v, a) = qd(t);
        let (s, ds, dds) = inverse_reference_coefficients(q, v, a);
        assert_eq!(s, 1.0 / q);
        let f = |t: f64| 1.0 / qd(t).0;
        let fd1 = (f(t + h) - f(t - h)) / (2.0 * h);
        let fd2 = (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h);
        // central differences: O(h^2) truncation, s''' ~ 1e4 1/(m s^3) here -> ~1e-4 abs.
        let e1 = (ds - fd1).abs() / ds.abs().max(1.0);
        let e2 = (dds - fd2).abs() / dds.abs().max(1.0);
        worst = (worst.0.max(e1), worst.1.max(e2));
    }
    assert!(worst.0 < 1e-6, "s' vs FD rel error {}", worst.0);
    assert!(worst.1 < 1e-5, "s'' vs FD rel error {}", worst.1);
}

/// u' of eq. (9) is the exact time derivative of u along a consistent trajectory
/// (q' = v, I' = eps_i - eps_{i-1}); no measured acceleration enters.
#[test]
fn command_vector_rate_is_time_derivative_of_u() {
    let p = params3(SyncCoupling::inverse_reference(1e-3), 0.0);
    let phase = [0.0, 2.0, 4.0];
    let sig = |t: f64| -> Signals<3> {
        let mut x = Signals::default();
        for (i, ph_i) in phase.iter().enumerate() {
            let (q, v, a) = qd(t + ph_i);
            x.q_ref[i] = q;
            x.v_ref[i] = v;
            x.a_ref[i] = a;
            // actual motion: lags by an offset and a different oscillation
            let ph = 5.0 * t + i as f64;
            x.q[i] = q - 0.003 * ph.sin() - 0.001;
            x.v[i] = v - 0.015 * ph.cos();
        }
        x
    };
    let h = 1e-5;
    for k in 0..20 {
        let t = 0.1 * k as f64;
        let st = SyncState {
            integral: [0.02, -0.05, 0.03],
        };
        let now = sync_terms(&p, &st, &sig(t)).unwrap();
        // I(t ± h) = I(t) ± h D(t): its contribution to the central difference is exact.
        let d: [f64; 3] = core::array::from_fn(|i| now.eps[i] - now.eps[(i + 2) % 3]);
        let shifted = |sgn: f64| SyncState {
            integral: core::array::from_fn(|i| st.integral[i] + sgn * h * d[i]),
        };
        let up = sync_terms(&p, &shifted(1.0), &sig(t + h)).unwrap();
        let dn = sync_terms(&p, &shifted(-1.0), &sig(t - h)).unwrap();
        for i in 0..3 {
            let fd = (up.u[i] - dn.u[i]) / (2.0 * h);
            assert!(
                close(now.du[i], fd, 1e-6),
                "t={t} joint {i}: u' = {} vs FD {fd}",
                now.du[i]
            );
            let fde = (up.e[i] - dn.e[i]) / (2.0 * h);
            assert!(close(now.de[i], fde, 1e-6), "e' vs FD at joint {i}");
            let fdeps = (up.eps[i] - dn.eps[i]) / (2.0 * h);
            assert!(close(now.deps[i], fdeps, 1e-6), "eps' vs FD at joint {i}");
        }
    }
}

/// beta = K_eps = 0: joint i's force does not depend on the other joints and equals the
/// plain (Slotine-Li-like) formula with q_r' = s^-1 u = v_ref + (Lambda - v_ref/q_ref) dq.
#[test]
fn uncoupled_when_beta_and_keps_are_zero() {
    for width in [0.0, 0.05] {
        let p = SyncParams {
            beta: 0.0,
            keps: 0.0,
            ..params3(SyncCoupling::inverse_reference(1e-3), width)
        };
        let st = SyncState {
            integral: [0.3, -0.1, -0.2], // must not matter with beta = 0
        };
        let x = signals3();
        let base = sync_output(&p, &st, &x).unwrap().tau;
        for i in 0..3 {
            for (dq_other, dv_other) in [(0.01, 0.0), (-0.02, 0.3), (0.0, -1.0)] {
                let mut y = x;
                for j in (0..3).filter(|&j| j != i) {
                    y.q[j] += dq_other;
                    y.v[j] += dv_other;
                }
                let t = sync_output(&p, &st, &y).unwrap().tau;
                assert_eq!(t[i], base[i], "joint {i} depends on other joints");
                for j in (0..3).filter(|&j| j != i) {
                    if dq_other != 0.0 {
                        assert_ne!(t[j], base[j], "perturbation had no effect");
                    }
                }
            }
            // Closed form without coupling terms (s = 1/q_ref, s'/s = -v_ref/q_ref):
            let (qd, vd, ad) = (x.q_ref[i], x.v_ref[i], x.a_ref[i]);
            let (dq, dv) = (qd - x.q[i], vd - x.v[i]);
            let lam = p.lambda;
            let c = lam - vd / qd;
            let qr_v = vd + c * dq; // s^-1 u
            // d/dt qr_v, with d/dt (v_ref/q_ref) = a_ref/q_ref - v_ref^2/q_ref^2
            let qr_a = ad + c * dv - (ad / qd - vd * vd / (qd * qd)) * dq;
            let sigma = qr_v - x.v[i]; // s^-1 r
            let acc = qr_a - (vd / qd) * sigma; // s^-1 (u' - s' q') = q_r'' + (s'/s) sigma
            let kn = p.delta_h * acc.abs() + p.delta_c * qr_v.abs();
            let sg = if width > 0.0 {
                (sigma / width).tanh()
            } else {
                sigma.signum()
            };
            let want = p.kh[i] * acc + p.kc[i] * qr_v + p.kr[i] * sigma + sg * kn;
            assert!(
                close(base[i], want, 1e-12),
                "joint {i}: {} vs closed form {want}",
                base[i]
            );
        }
    }
}

#[test]
fn advance_is_explicit_euler_and_output_is_pure() {
    let p = params3(SyncCoupling::inverse_reference(1e-3), 0.0);
    let mut st = STATE3;
    let x = signals3();
    let before = st;
    let o1 = sync_output(&p, &st, &x).unwrap();
    let o2 = sync_output(&p, &st, &x).unwrap();
    assert_eq!(o1, o2);
    assert_eq!(st, before);
    // D = [0.55, -0.65, 0.1] (see hand_computed_inverse_reference_sign), h = 0.01
    sync_advance(&p, &mut st, &x, 0.01).unwrap();
    assert_arr("I", &st.integral, &[0.1055, -0.2065, 0.101], 1e-14);
    // h = 0 is a no-op; invalid steps leave the state unchanged.
    let keep = st;
    sync_advance(&p, &mut st, &x, 0.0).unwrap();
    assert_eq!(st, keep);
    for h in [-1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            sync_advance(&p, &mut st, &x, h),
            Err(LawError::InvalidStep { .. })
        ));
        assert_eq!(st, keep);
    }
}
