//! Closed loop (Theorem 1): each law in a sampled-data loop around a per-joint mass-damper
//! plant m_i q'' + b_i q' = tau_i whose m_i, b_i the controller does not know.
//!
//! The controller runs at T = 1 ms (output at t, force held, advance over T), the plant is
//! integrated by RK4 with 10 substeps per sample.

use sync_control::laws::*;

const N: usize = 3;
const T: f64 = 1e-3;
const SUBSTEPS: usize = 10;
/// True plant: different per joint, not equal to any controller gain.
const M: [f64; N] = [1.2, 0.8, 1.5]; // kg
const B: [f64; N] = [3.0, 5.0, 2.0]; // N s/m

#[derive(Clone, Copy)]
enum Reference {
    /// q^d_i constant
    Constant([f64; N]),
    /// q^d_i = 0.05 + 0.02 sin(w t + 2 pi i / 3), in [0.03, 0.07] m: never near zero
    Moving { w: f64 },
}

impl Reference {
    fn at(self, t: f64) -> ([f64; N], [f64; N], [f64; N]) {
        match self {
            Reference::Constant(q) => (q, [0.0; N], [0.0; N]),
            Reference::Moving { w } => {
                let mut q = [0.0; N];
                let mut v = [0.0; N];
                let mut a = [0.0; N];
                for i in 0..N {
                    let ph = w * t + 2.0 * std::f64::consts::PI * i as f64 / 3.0;
                    q[i] = 0.05 + 0.02 * ph.sin();
                    v[i] = 0.02 * w * ph.cos();
                    a[i] = -0.02 * w * w * ph.sin();
                }
                (q, v, a)
            }
        }
    }
}

enum Ctl {
    Sync(SyncParams<N>, SyncState<N>),
    Adaptive(AdaptiveParams<N>, AdaptiveState<N>),
    Pid(PidParams<N>, PidState<N>),
}

impl Ctl {
    fn output(&self, x: &Signals<N>) -> LawOutput<N> {
        match self {
            Ctl::Sync(p, s) => sync_output(p, s, x),
            Ctl::Adaptive(p, s) => adaptive_output(p, s, x),
            Ctl::Pid(p, s) => pid_output(p, s, x),
        }
        .expect("law failed")
    }
    fn advance(&mut self, x: &Signals<N>, dt: f64) {
        match self {
            Ctl::Sync(p, s) => sync_advance(p, s, x, dt),
            Ctl::Adaptive(p, s) => adaptive_advance(p, s, x, dt),
            Ctl::Pid(p, s) => pid_advance(p, s, x, dt),
        }
        .expect("advance failed")
    }
}

struct Run {
    /// max |dq_i| over all joints in the first 10 ms
    dq_start: f64,
    /// max |eps_i| in the first 10 ms
    eps_start: f64,
    /// max |dq_i| over the last `tail` seconds
    dq_end: f64,
    /// max |eps_i| over the last `tail` seconds
    eps_end: f64,
    /// max |tau_i| over the whole run
    tau_peak: f64,
    ctl: Ctl,
}

/// Plant derivative for one joint: (q, v)' = (v, (tau - b v) / m).
fn f(i: usize, v: f64, tau: f64) -> (f64, f64) {
    (v, (tau - B[i] * v) / M[i])
}

fn simulate(ctl: Ctl, r: Reference, dq0: [f64; N], t_end: f64, tail: f64) -> Run {
    simulate_dt(ctl, r, dq0, t_end, tail, T)
}

fn simulate_dt(mut ctl: Ctl, r: Reference, dq0: [f64; N], t_end: f64, tail: f64, dt: f64) -> Run {
    let (q0, v0, _) = r.at(0.0);
    let mut q: [f64; N] = core::array::from_fn(|i| q0[i] - dq0[i]);
    let mut v = v0;
    let steps = (t_end / dt).round() as usize;
    let (mut dq_start, mut eps_start, mut dq_end, mut eps_end, mut tau_peak) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..steps {
        let t = k as f64 * dt;
        let (q_ref, v_ref, a_ref) = r.at(t);
        let x = Signals {
            q_ref,
            v_ref,
            a_ref,
            q,
            v,
        };
        let out = ctl.output(&x);
        let dq = x
            .position_error()
            .iter()
            .fold(0.0f64, |m, d| m.max(d.abs()));
        let eps = out.eps.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        if t < 0.01 {
            dq_start = dq_start.max(dq);
            eps_start = eps_start.max(eps);
        }
        if t >= t_end - tail {
            dq_end = dq_end.max(dq);
            eps_end = eps_end.max(eps);
        }
        tau_peak = out.tau.iter().fold(tau_peak, |m, d| m.max(d.abs()));
        ctl.advance(&x, dt);
        // plant: RK4 with the force held over the sample
        let h = dt / SUBSTEPS as f64;
        for _ in 0..SUBSTEPS {
            for i in 0..N {
                let tau = out.tau[i];
                let (k1q, k1v) = f(i, v[i], tau);
                let (k2q, k2v) = f(i, v[i] + 0.5 * h * k1v, tau);
                let (k3q, k3v) = f(i, v[i] + 0.5 * h * k2v, tau);
                let (k4q, k4v) = f(i, v[i] + h * k3v, tau);
                q[i] += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
                v[i] += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
        }
    }
    Run {
        dq_start,
        eps_start,
        dq_end,
        eps_end,
        tau_peak,
        ctl,
    }
}

/// Gains chosen for the plant class m in [0.8, 1.5] kg, b in [2, 5] N s/m:
/// K^H = 1 kg, K^C = 4 N s/m (deliberately not the true values), Delta^H = 0.8 >= max|K^H - m|
/// = 0.5 and Delta^C = 3 >= max|K^C - b| = 2 (condition 1 of Theorem 1);
/// K_r = 40 N s/m >> max m |(s^-1)' s| = 1.5 * 0.04/0.03 = 2 (condition 2, moving reference).
fn sync_params(coupling: SyncCoupling<N>, sat_width: f64) -> SyncParams<N> {
    SyncParams {
        coupling,
        beta: 2.0,
        lambda: 5.0,
        kh: [1.0; N],
        kc: [4.0; N],
        kr: [40.0; N],
        keps: 0.05,
        delta_h: 0.8,
        delta_c: 3.0,
        sat_width,
        tau_max: 0.0,
    }
}

const DQ0: [f64; N] = [0.005, -0.003, 0.002]; // initial errors [m], 5 mm max

fn report(name: &str, r: &Run) {
    eprintln!(
        "{name}: max|dq| {:.3e} -> {:.3e} m, max|eps| {:.3e} -> {:.3e}, peak |tau| {:.3} N",
        r.dq_start, r.dq_end, r.eps_start, r.eps_end, r.tau_peak
    );
}

/// Constant reference, sign switching. Once r ~ 0 the coupled errors obey e' = -Lambda e
/// and the ring integral relaxes at 3 beta (eigenvalue 3 of the N = 3 ring Laplacian); the
/// K_eps term forces eq. (13), so r is not exactly 0 and the measured decay of max |dq| is
/// ~3/s (it is ~5/s = Lambda with K_eps = 0): 5 mm -> ~1.1e-6 m at t = 2.5 s, ~3e-7 m at
/// t = 3 s. K^N -> 0 with the errors (q_r', q_r'' vanish), so sign does not chatter here.
/// Bounds (max over the last 0.5 s): |dq| < 3e-6 m, |eps| < 1.5e-4, about 3x the measured.
#[test]
fn synchronous_constant_reference_converges() {
    let q_ref = [0.05, 0.04, 0.06];
    for (name, c) in [
        ("inverse", SyncCoupling::inverse_reference(1e-3)),
        ("constant", SyncCoupling::constant([20.0, 25.0, 16.0])),
    ] {
        let r = simulate(
            Ctl::Sync(sync_params(c, 0.0), SyncState::default()),
            Reference::Constant(q_ref),
            DQ0,
            3.0,
            0.5,
        );
        report(&format!("sync const ref ({name})"), &r);
        assert!(r.dq_start > 0.0049);
        assert!(r.dq_end < 3e-6, "{name}: max |dq| at end {}", r.dq_end);
        assert!(r.eps_end < 1.5e-4, "{name}: max |eps| at end {}", r.eps_end);
        assert!(r.eps_end < 1e-3 * r.eps_start);
        // and at the very end (last 10 ms), below the 1e-5 m target by a wide margin
        let r = simulate(
            Ctl::Sync(sync_params(c, 0.0), SyncState::default()),
            Reference::Constant(q_ref),
            DQ0,
            3.0,
            0.01,
        );
        assert!(r.dq_end < 1e-6, "{name}: |dq(3 s)| = {}", r.dq_end);
        if let Ctl::Sync(_, st) = &r.ctl {
            // ring integral sums to zero (eq. (22))
            assert!(st.integral.iter().sum::<f64>().abs() < 1e-12);
        }
    }
}

/// Moving reference 0.05 + 0.02 sin(2 t + phase_i) (|v| <= 0.04 m/s, |a| <= 0.08 m/s^2).
/// Theorem 1 is a continuous-time result; sampled at T = 1 ms the sliding mode has a
/// boundary layer. Measured plateau of max |dq| over t in [3, 5] s:
/// * sign: ~9e-6 m, proportional to T (T = 0.25 ms gives ~2.3e-6 m, checked below);
/// * tanh, sat_width = 1e-4 m/s: ~1e-5 m, set by the width, independent of T.
///
/// Bounds: |dq| < 3e-5 m (a factor > 150 below the 5 mm start), |eps| < 5e-4 (measured
/// <= 1.6e-4).
#[test]
fn synchronous_moving_reference_converges() {
    for (name, c, width) in [
        ("inverse, tanh", SyncCoupling::inverse_reference(1e-3), 1e-4),
        ("inverse, sign", SyncCoupling::inverse_reference(1e-3), 0.0),
        ("constant, tanh", SyncCoupling::constant([20.0; N]), 1e-4),
    ] {
        let r = simulate(
            Ctl::Sync(sync_params(c, width), SyncState::default()),
            Reference::Moving { w: 2.0 },
            DQ0,
            5.0,
            2.0,
        );
        report(&format!("sync moving ref ({name})"), &r);
        assert!(r.dq_end < 3e-5, "{name}: max |dq| at end {}", r.dq_end);
        assert!(r.eps_end < 5e-4, "{name}: max |eps| at end {}", r.eps_end);
        assert!(r.dq_end < 1e-2 * r.dq_start);
        assert!(r.eps_end < 1e-2 * r.eps_start);
    }
    // With sign the residual is a sampling effect: 4x faster sampling, ~4x smaller error.
    let run = |dt| {
        simulate_dt(
            Ctl::Sync(
                sync_params(SyncCoupling::inverse_reference(1e-3), 0.0),
                SyncState::default(),
            ),
            Reference::Moving { w: 2.0 },
            DQ0,
            5.0,
            2.0,
            dt,
        )
    };
    let (slow, fast) = (run(1e-3), run(2.5e-4));
    eprintln!(
        "sign, moving ref: max|dq| {:.3e} m at T = 1 ms, {:.3e} m at T = 0.25 ms",
        slow.dq_end, fast.dq_end
    );
    assert!(fast.dq_end < 0.4 * slow.dq_end);
}

/// Slotine-Li adaptive law on the same plant, starting from theta = 0. Constant reference:
/// PD-like. Moving reference (persistently exciting): the mass and damping estimates
/// converge to the true plant values and the error to the 1e-8 m level (measured ~8e-9 m over
/// t in [15, 20] s). With Coulomb adaptation switched on (the plant has none), the estimate
/// stays small and the error at the ~8e-6 m level (measured).
#[test]
fn adaptive_converges() {
    let p = AdaptiveParams {
        lambda: 5.0,
        ka: [40.0; N],
        gamma: [1e5, 1e5, 0.0],
        v_smooth: 1e-2,
        tau_max: 0.0,
        coupling: SyncCoupling::inverse_reference(1e-3),
    };
    let r = simulate(
        Ctl::Adaptive(p, AdaptiveState::default()),
        Reference::Constant([0.05, 0.04, 0.06]),
        DQ0,
        3.0,
        0.5,
    );
    report("adaptive const ref", &r);
    assert!(r.dq_end < 1e-6, "max |dq| at end {}", r.dq_end);

    let r = simulate(
        Ctl::Adaptive(p, AdaptiveState::default()),
        Reference::Moving { w: 2.0 },
        DQ0,
        20.0,
        5.0,
    );
    report("adaptive moving ref", &r);
    assert!(r.dq_end < 1e-7, "max |dq| at end {}", r.dq_end);
    assert!(r.eps_end < 3e-6, "max |eps| at end {}", r.eps_end);
    let Ctl::Adaptive(_, st) = &r.ctl else {
        unreachable!()
    };
    eprintln!("theta = {:?}", st.theta);
    for i in 0..N {
        assert!(
            (st.theta[i][0] - M[i]).abs() < 0.01 * M[i],
            "mass {i}: {:?}",
            st.theta[i]
        );
        assert!(
            (st.theta[i][1] - B[i]).abs() < 0.01 * B[i],
            "damping {i}: {:?}",
            st.theta[i]
        );
    }

    let pc = AdaptiveParams {
        gamma: [1e5, 1e5, 10.0],
        ..p
    };
    let r = simulate(
        Ctl::Adaptive(pc, AdaptiveState::default()),
        Reference::Moving { w: 2.0 },
        DQ0,
        20.0,
        5.0,
    );
    report("adaptive moving ref, Coulomb adaptation on", &r);
    assert!(r.dq_end < 2e-5, "max |dq| at end {}", r.dq_end);
    let Ctl::Adaptive(_, st) = &r.ctl else {
        unreachable!()
    };
    assert!(st.theta.iter().all(|t| t[2].abs() < 0.05), "{:?}", st.theta);
}

/// PID baseline (not a claim of the paper): converges on a constant reference.
#[test]
fn pid_constant_reference_converges() {
    let p = PidParams {
        kp: [400.0; N],
        ki: [800.0; N],
        kd: [40.0; N],
        tau_max: 0.0,
        coupling: SyncCoupling::inverse_reference(1e-3),
    };
    let r = simulate(
        Ctl::Pid(p, PidState::default()),
        Reference::Constant([0.05, 0.04, 0.06]),
        DQ0,
        3.0,
        0.5,
    );
    report("pid const ref", &r);
    assert!(r.dq_end < 1e-5, "max |dq| at end {}", r.dq_end);
}
