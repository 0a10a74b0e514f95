//! Closed loop for n = 2, 4 and 6 actuators (Theorem 1): the synchronous law around a coupled
//! n-axis plant the controller does not know,
//!
//!   (diag(m) + m_c L) q'' + (diag(b) + d_c L) q' + f_c tanh(q' / v_f) = tau,
//!
//! with L the ring Laplacian (axis i is coupled to i - 1 and i + 1, axis n to axis 1: a load
//! shared by neighbouring actuators), so the inertia and damping the law's diagonal
//! feedforward (K^H, K^C) assumes are wrong off the diagonal too, and Coulomb friction it does
//! not model at all. Sampled-data loop as in laws_closed_loop.rs: controller at T = 1 ms
//! (output at t, force held, advance over T), plant by RK4 with 10 substeps.
//!
//! The ring boundary: the initial error sits on the last axis and the first (opposite signs),
//! so eps_n = s_n dq_n - s_1 dq_1 (the wrap-around term of eq. 6) is the largest error at the
//! start; it must converge with the others.

use sync_control::laws::*;

const T: f64 = 1e-3;
const SUBSTEPS: usize = 10;

/// The true plant for `N` axes: per-axis values differ and match no controller gain.
struct Plant<const N: usize> {
    m: [f64; N],
    b: [f64; N],
    m_c: f64,
    d_c: f64,
    f_c: f64,
    v_f: f64,
}

impl<const N: usize> Plant<N> {
    fn new() -> Self {
        Plant {
            m: std::array::from_fn(|i| 0.8 + 0.7 * ((i * 5 + 2) % 7) as f64 / 6.0), // [0.8, 1.5] kg
            b: std::array::from_fn(|i| 2.0 + 3.0 * ((i * 3 + 1) % 5) as f64 / 4.0), // [2, 5] N s/m
            m_c: 0.1,                                                               // kg
            d_c: 0.5,                                                               // N s/m
            f_c: 0.3,                                                               // N
            v_f: 1e-3,                                                              // m/s
        }
    }

    /// (L x)_i = 2 x_i - x_{i-1} - x_{i+1} (for n = 2 the two neighbours are the same axis:
    /// the ring then counts the one coupling twice, as eq. 6 counts eps_1 and eps_2).
    fn laplacian(x: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|i| 2.0 * x[i] - x[(i + N - 1) % N] - x[(i + 1) % N])
    }

    /// q'' from q', tau: solves (diag(m) + m_c L) a = tau - (diag(b) + d_c L) v - friction.
    fn accel(&self, v: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let lv = Self::laplacian(v);
        let rhs: [f64; N] = std::array::from_fn(|i| {
            tau[i] - self.b[i] * v[i] - self.d_c * lv[i] - self.f_c * (v[i] / self.v_f).tanh()
        });
        let mut a = [[0.0; N]; N];
        for (i, row) in a.iter_mut().enumerate() {
            let e: [f64; N] = std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 });
            let le = Self::laplacian(&e); // column i of L = row i (L is symmetric)
            for j in 0..N {
                row[j] = self.m_c * le[j] + if i == j { self.m[i] } else { 0.0 };
            }
        }
        solve(a, rhs)
    }
}

/// Gaussian elimination with partial pivoting (the mass matrix is SPD, n <= 6).
fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> [f64; N] {
    for c in 0..N {
        let p = (c..N)
            .max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..N {
            let f = a[r][c] / a[c][c];
            let pivot = a[c];
            for (x, p) in a[r][c..].iter_mut().zip(&pivot[c..]) {
                *x -= f * p;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; N];
    for r in (0..N).rev() {
        let s: f64 = (r + 1..N).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

struct Run {
    dq_start: f64,
    eps_start: f64,
    eps_wrap_start: f64,
    dq_end: f64,
    eps_end: f64,
    eps_wrap_end: f64,
}

/// The paper's law with gains for the plant class m in [0.8, 1.5] kg, b in [2, 5] N s/m (as in
/// laws_closed_loop.rs): K^H = 1 kg, K^C = 4 N s/m, Delta^H = 0.8, Delta^C = 3 (condition 1
/// of Theorem 1 for the diagonal), K_r = 40 N s/m.
fn params<const N: usize>() -> SyncParams<N> {
    SyncParams {
        coupling: SyncCoupling::inverse_reference(1e-3),
        beta: 2.0,
        lambda: 5.0,
        kh: [1.0; N],
        kc: [4.0; N],
        kr: [40.0; N],
        keps: 0.05,
        delta_h: 0.8,
        delta_c: 3.0,
        sat_width: 0.0,
        tau_max: 0.0,
    }
}

fn simulate<const N: usize>(t_end: f64, tail: f64) -> Run {
    let plant = Plant::<N>::new();
    let p = params::<N>();
    let mut st = SyncState::<N>::default();
    // Distinct constant references in [0.04, 0.06] m (never near 0: s_i = 1/q_ref_i).
    let q_ref: [f64; N] = std::array::from_fn(|i| 0.04 + 0.02 * i as f64 / (N - 1) as f64);
    let mut q = q_ref;
    q[N - 1] -= 0.005; // 5 mm on the last axis,
    q[0] += 0.003; // -3 mm on the first: eps_n (the wrap) is the largest at the start
    let mut v = [0.0; N];
    let mut r = Run {
        dq_start: 0.0,
        eps_start: 0.0,
        eps_wrap_start: 0.0,
        dq_end: 0.0,
        eps_end: 0.0,
        eps_wrap_end: 0.0,
    };
    let max_abs = |a: &[f64; N]| a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for k in 0..(t_end / T).round() as usize {
        let t = k as f64 * T;
        let x = Signals {
            q_ref,
            v_ref: [0.0; N],
            a_ref: [0.0; N],
            q,
            v,
        };
        let out = sync_output(&p, &st, &x).expect("law output");
        let (dq, eps, wrap) = (
            max_abs(&x.position_error()),
            max_abs(&out.eps),
            out.eps[N - 1].abs(),
        );
        if t < 0.01 {
            r.dq_start = r.dq_start.max(dq);
            r.eps_start = r.eps_start.max(eps);
            r.eps_wrap_start = r.eps_wrap_start.max(wrap);
        }
        if t >= t_end - tail {
            r.dq_end = r.dq_end.max(dq);
            r.eps_end = r.eps_end.max(eps);
            r.eps_wrap_end = r.eps_wrap_end.max(wrap);
        }
        sync_advance(&p, &mut st, &x, T).expect("law advance");
        let h = T / SUBSTEPS as f64;
        let tau = out.tau;
        let add = |a: &[f64; N], b: &[f64; N], s: f64| -> [f64; N] {
            std::array::from_fn(|i| a[i] + s * b[i])
        };
        for _ in 0..SUBSTEPS {
            let k1v = plant.accel(&v, &tau);
            let v2 = add(&v, &k1v, 0.5 * h);
            let k2v = plant.accel(&v2, &tau);
            let v3 = add(&v, &k2v, 0.5 * h);
            let k3v = plant.accel(&v3, &tau);
            let v4 = add(&v, &k3v, h);
            let k4v = plant.accel(&v4, &tau);
            for i in 0..N {
                q[i] += h / 6.0 * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
                v[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
        }
        assert!(
            q.iter().chain(&v).all(|x| x.is_finite()),
            "plant diverged at t = {t}"
        );
    }
    eprintln!(
        "n = {N}: max|dq| {:.3e} -> {:.3e} m, max|eps| {:.3e} -> {:.3e}, |eps_n| (ring wrap) {:.3e} -> {:.3e}",
        r.dq_start, r.dq_end, r.eps_start, r.eps_end, r.eps_wrap_start, r.eps_wrap_end
    );
    r
}

/// Theorem 1 for each n: position and synchronization errors (the wrap-around one included)
/// go from their initial values (5 mm, 0.16) to below the bounds at t = 3 s (max over the last
/// 0.5 s; about 3x the largest measured over n = 2, 4, 6: 8.6e-5 m and 2.5e-3), and keep
/// decreasing: at t = 6 s they are below a quarter of the t = 3 s values (measured: 5x to 26x
/// smaller; the Coulomb friction slows the approach, it does not stop it). The numbers are
/// printed by `cargo test --test laws_closed_loop_n -- --nocapture`.
fn converges<const N: usize>() {
    let r = simulate::<N>(3.0, 0.5);
    assert!(
        r.dq_start >= 0.005 - 1e-12,
        "n = {N}: initial error {}",
        r.dq_start
    );
    assert!(
        r.eps_wrap_start >= r.eps_start - 1e-12,
        "n = {N}: the wrap term is the largest at the start"
    );
    assert!(
        r.dq_end < 2.5e-4,
        "n = {N}: max |dq| at t = 3 s: {}",
        r.dq_end
    );
    assert!(
        r.eps_end < 8e-3,
        "n = {N}: max |eps| at t = 3 s: {}",
        r.eps_end
    );
    let r6 = simulate::<N>(6.0, 0.5);
    assert!(
        r6.dq_end < r.dq_end / 4.0,
        "n = {N}: max |dq| at t = 6 s: {}",
        r6.dq_end
    );
    assert!(
        r6.eps_end < r.eps_end / 4.0,
        "n = {N}: max |eps| at t = 6 s: {}",
        r6.eps_end
    );
    assert!(
        r6.eps_wrap_end < r.eps_wrap_end / 4.0,
        "n = {N}: |eps_n| at t = 6 s: {}",
        r6.eps_wrap_end
    );
}

#[test]
fn two_axes_converge() {
    converges::<2>();
}

#[test]
fn four_axes_converge() {
    converges::<4>();
}

#[test]
fn six_axes_converge() {
    converges::<6>();
}
