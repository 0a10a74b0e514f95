//! Rigid-body dynamics of the seven bodies (three sliders, three links, platform) by the
//! natural orthogonal complement (notes, "Dynamics"), plus the reflected actuator inertia.
//!
//! Each body's twist `t_b = [omega_b; v_b]` (v at the body mass centre) is linear in `X'`,
//! `t_b = T_b(X) X'`, with `M_b = diag(I_b, m_b, m_b)`:
//! - slider i: `omega = 0`, `v = q_i' u_i`;
//! - link i: `omega = (w_i x w_i') / l_i^2`, `v_G = q_i' u_i + kappa w_i'` (kappa = 1/2);
//! - platform: `omega = phi'`, `v = p'`.
//!
//! Task space: `M(X) = sum T_b^T M_b T_b`, `n(X, X') = sum T_b^T M_b (T_b' X')`
//! (the planar gyroscopic terms vanish), `M X'' + n = J^T tau_net`.
//! The actuator (rotor + screw + coupling) adds kinetic energy `1/2 m_act_i q_i'^2`, i.e.
//! `J^T diag(m_act) J` to `M` and `J^T diag(m_act) J'X'` to `n`.
//! Joint space (notes): `H_m = J^-T M J^-1`, `C q' = J^-T (n - M J^-1 J'X')`.
//!
//! [`task_space`] evaluates these sums in closed form, leg by leg in the leg's guide frame
//! ([`LegFrame`]): the same `M` and `n` to round-off, at about a third of the cost of
//! multiplying out the seven twist maps (`benches/dynamics.rs`, `tests/dynamics_baseline.rs`).

use nalgebra::{Matrix3, Vector3};

use crate::error::KinematicsError;
use crate::geometry::cross2;
use crate::kinematics::KinematicState;
use crate::params::Inertia;

/// Position of the link mass centre along the link, from the slider joint (kappa = 0.5:
/// uniform link, notes).
pub const LINK_COM_FRACTION: f64 = 0.5;

/// Task-space dynamics `M(X) X'' + n(X, X') = J^T tau_net`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSpace {
    /// Mass matrix `M(X)` (incl. reflected actuator inertia), symmetric positive definite.
    pub m: Matrix3<f64>,
    /// Velocity-product term `n(X, X')`.
    pub n: Vector3<f64>,
    /// `J(X)`.
    pub j: Matrix3<f64>,
    /// `q' = J X'`.
    pub qd: Vector3<f64>,
    /// `J'X'`.
    pub jdxd: Vector3<f64>,
}

/// Joint-space dynamics `H q'' + C q' = tau_net` with `H = H_m + M_rot`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointSpace {
    /// `H = J^-T M J^-1` (M incl. actuators, so this is `H_m + diag(m_act)`).
    pub h: Matrix3<f64>,
    /// `C q' = J^-T (n - M J^-1 J'X')`.
    pub c_qd: Vector3<f64>,
}

/// The constant inertia of leg i in its guide-frame form (see [`LegFrame`]), `kappa` =
/// [`LINK_COM_FRACTION`], `m_s` = slider + reflected actuator mass, `m_l`, `j_l` the link's.
#[derive(Debug, Clone, Copy)]
struct LegInertia {
    /// `m_s + m_l`: all of the leg moves with the vertex along the guide.
    m_u: f64,
    /// `m_s + (1 - kappa) m_l`.
    m_q: f64,
    /// `m_s + (1 - kappa)^2 m_l`.
    alpha: f64,
    /// `kappa (1 - kappa) m_l`.
    beta: f64,
    /// `kappa^2 m_l`.
    m_c: f64,
    /// `j_l`.
    j_l: f64,
}

impl LegInertia {
    #[inline]
    fn new(inertia: &Inertia, i: usize) -> Self {
        let kappa = LINK_COM_FRACTION;
        let (m_s, m_l) = (inertia.m_slider[i] + inertia.m_act[i], inertia.m_link[i]);
        Self {
            m_u: m_s + m_l,
            m_q: m_s + (1.0 - kappa) * m_l,
            alpha: m_s + (1.0 - kappa) * (1.0 - kappa) * m_l,
            beta: kappa * (1.0 - kappa) * m_l,
            m_c: kappa * kappa * m_l,
            j_l: inertia.j_link[i],
        }
    }
}

/// Leg i in its guide frame `(u_i, n_i)`. The vertex velocity `v_C = p' + phi' E R c_i` in
/// guide coordinates, `nu = (u_i.v_C, n_i.v_C) = Q^T X'` with `Q = P^T [u_i n_i]` (3x2,
/// `P = [I_2 | E R c_i]`, so `Q`'s third row is `((R c_i) x u_i, u_i.R c_i)`), fixes the
/// whole leg's motion. With `w_i = s u_i + e n_i` (`s = w_i.u_i`) and `t = e / s`:
/// - slider: `q_i' = nu_u + t nu_n` (from `w_i.w_i' = 0`), so row i of `J` is `Q (1, t)`;
/// - link: `omega_i = nu_n / s`, mass centre `v_G = (1 - kappa) q_i' u_i + kappa v_C`.
///
/// Kinetic energy `2 T_i = m_s q_i'^2 + m_l |v_G|^2 + j_l omega_i^2 = nu^T K nu`, so the
/// leg adds `M_i = Q K Q^T` with `K = [[m_u, m_q t], [m_q t, alpha t^2 + m_c + j_l / s^2]]`.
/// Velocity term `n_i = Q eta`, `eta = sum_b S_b^T M_b a_b` over slider and link
/// (`S_b = d(twist_b)/d(nu)`, accelerations `a_b` at `X'' = 0`):
/// `eta_u = m_q q_i'' + kappa m_l u_i.a_C`,
/// `eta_n = t (alpha q_i'' + beta u_i.a_C) + m_c n_i.a_C + j_l omega_i' / s`, where at
/// `X'' = 0`: `a_C = -phi'^2 R c_i`, and from `s' = -t nu_n`, `e' = nu_n`:
/// `q_i'' = (J'X')_i = u_i.a_C + t n_i.a_C + (1 + t^2) s omega_i^2`,
/// `omega_i' = n_i.a_C / s + t omega_i^2`.
#[derive(Debug, Clone, Copy)]
struct LegFrame {
    /// Rows of `Q`.
    q: [[f64; 2]; 3],
    /// `K` as `[K_uu, K_un, K_nn]`.
    k: [f64; 3],
    /// `eta`.
    eta: [f64; 2],
    /// `t = e / s`.
    t: f64,
    /// `q_i'`.
    qd: f64,
    /// `(J'X')_i = q_i''` at `X'' = 0`.
    jdxd: f64,
}

impl LegFrame {
    #[inline]
    fn new(ks: &KinematicState, i: usize, li: &LegInertia, xd: &Vector3<f64>) -> Self {
        let (u, w, rc) = (ks.u[i], ks.w[i], ks.rc[i]);
        let (u_rc, n_rc) = (u.dot(&rc), cross2(&u, &rc)); // u.Rc, n.Rc
        let q = [[u.x, -u.y], [u.y, u.x], [-n_rc, u_rc]];
        let s = ks.wu[i];
        let inv_s = 1.0 / s;
        let t = cross2(&u, &w) * inv_s; // e = n.w
        // nu = Q^T X', q' = nu_u + t nu_n, omega = nu_n / s.
        let nu_u = q[0][0] * xd.x + q[1][0] * xd.y + q[2][0] * xd.z;
        let nu_n = q[0][1] * xd.x + q[1][1] * xd.y + q[2][1] * xd.z;
        let omega = nu_n * inv_s;
        // Accelerations at X'' = 0.
        let phid2 = xd.z * xd.z;
        let (ua_c, na_c) = (-phid2 * u_rc, -phid2 * n_rc);
        let qdd = ua_c + t * na_c + (1.0 + t * t) * s * (omega * omega);
        let omega_d = na_c * inv_s + t * (omega * omega);
        Self {
            q,
            k: [
                li.m_u,
                li.m_q * t,
                li.alpha * t * t + li.m_c + li.j_l * inv_s * inv_s,
            ],
            eta: [
                li.m_q * qdd + (li.beta + li.m_c) * ua_c, // beta + m_c = kappa m_l
                t * (li.alpha * qdd + li.beta * ua_c) + li.m_c * na_c + li.j_l * omega_d * inv_s,
            ],
            t,
            qd: nu_u + t * nu_n,
            jdxd: qdd,
        }
    }

    /// Row i of `J`, `Q (1, t)`.
    #[inline]
    fn jacobian_row(&self) -> [f64; 3] {
        self.q.map(|r| r[0] + self.t * r[1])
    }

    /// `M += Q K Q^T` (upper triangle `[m00, m01, m02, m11, m12, m22]`) and `n += Q eta`.
    #[inline]
    fn add_to(&self, m: &mut [f64; 6], n: &mut Vector3<f64>) {
        let [k_uu, k_un, k_nn] = self.k;
        let y = self
            .q
            .map(|r| [r[0] * k_uu + r[1] * k_un, r[0] * k_un + r[1] * k_nn]);
        let dot = |a: &[f64; 2], b: &[f64; 2]| a[0] * b[0] + a[1] * b[1];
        let q = &self.q;
        m[0] += dot(&y[0], &q[0]);
        m[1] += dot(&y[0], &q[1]);
        m[2] += dot(&y[0], &q[2]);
        m[3] += dot(&y[1], &q[1]);
        m[4] += dot(&y[1], &q[2]);
        m[5] += dot(&y[2], &q[2]);
        for (nr, r) in n.iter_mut().zip(q) {
            *nr += dot(r, &self.eta);
        }
    }
}

/// `M(X)` and `n(X, X')` by the natural orthogonal complement, summed leg by leg in each
/// leg's guide frame ([`LegFrame`]); the platform adds `diag(m_p, m_p, j_p)` and no velocity
/// term. Equal to the body-by-body sum `sum T_b^T M_b T_b` to round-off (tests/dynamics.rs
/// against kinetic energy and a Lagrangian, tests/dynamics_baseline.rs against the previous
/// body-by-body code).
#[inline]
pub fn task_space(ks: &KinematicState, inertia: &Inertia, xd: &Vector3<f64>) -> TaskSpace {
    let mp = inertia.m_platform;
    let mut m = [mp, 0.0, 0.0, mp, 0.0, inertia.j_platform];
    let mut n = Vector3::zeros();
    let (mut j, mut qd, mut jdxd) = (Matrix3::zeros(), Vector3::zeros(), Vector3::zeros());
    for i in 0..3 {
        let leg = LegFrame::new(ks, i, &LegInertia::new(inertia, i), xd);
        leg.add_to(&mut m, &mut n);
        let [j0, j1, j2] = leg.jacobian_row();
        (j[(i, 0)], j[(i, 1)], j[(i, 2)]) = (j0, j1, j2);
        qd[i] = leg.qd;
        jdxd[i] = leg.jdxd;
    }
    let [m00, m01, m02, m11, m12, m22] = m;
    TaskSpace {
        m: Matrix3::new(m00, m01, m02, m01, m11, m12, m02, m12, m22),
        n,
        j,
        qd,
        jdxd,
    }
}

/// Kinetic energy `T = 1/2 X'^T M(X) X'` of all bodies incl. actuators (J).
pub fn kinetic_energy(ks: &KinematicState, inertia: &Inertia, xd: &Vector3<f64>) -> f64 {
    let ts = task_space(ks, inertia, xd);
    0.5 * xd.dot(&(ts.m * xd))
}

/// Forward dynamics `X'' = M^-1 (J^T tau_net - n)` for net joint forces `tau_net` (N).
#[inline]
pub fn forward_dynamics(ts: &TaskSpace, tau_net: &Vector3<f64>) -> Vector3<f64> {
    let rhs = ts.j.tr_mul(tau_net) - ts.n;
    // M is positive definite (platform mass and inertia are > 0), so LDL^T succeeds;
    // LU is a fallback for pathological parameter sets.
    ldlt_solve(&ts.m, &rhs).unwrap_or_else(|| ts.m.lu().solve(&rhs).unwrap_or_else(Vector3::zeros))
}

/// Solve `M x = r` for symmetric `M` (upper triangle read) by `M = L D L^T` (unit lower
/// `L`, no square roots). `None` unless every pivot `d_k` is positive and finite (i.e. `M`
/// is numerically positive definite).
#[inline]
fn ldlt_solve(m: &Matrix3<f64>, r: &Vector3<f64>) -> Option<Vector3<f64>> {
    let (m00, m01, m02) = (m[(0, 0)], m[(0, 1)], m[(0, 2)]);
    let (m11, m12, m22) = (m[(1, 1)], m[(1, 2)], m[(2, 2)]);
    // Factor: d0 = m00, l10 = m01/d0, l20 = m02/d0, d1 = m11 - l10 m01,
    // l21 = (m12 - l20 m01)/d1, d2 = m22 - l20 m02 - l21 (m12 - l20 m01).
    let d0 = m00;
    let inv_d0 = 1.0 / d0;
    let (l10, l20) = (m01 * inv_d0, m02 * inv_d0);
    let d1 = m11 - l10 * m01;
    let inv_d1 = 1.0 / d1;
    let m12r = m12 - l20 * m01;
    let l21 = m12r * inv_d1;
    let d2 = m22 - l20 * m02 - l21 * m12r;
    let pivots_ok = |d: f64| d > 0.0 && d.is_finite();
    if !(pivots_ok(d0) && pivots_ok(d1) && pivots_ok(d2)) {
        return None;
    }
    // L z = r, then L^T x = D^-1 z.
    let z1 = r.y - l10 * r.x;
    let z2 = r.z - l20 * r.x - l21 * z1;
    let x2 = z2 / d2;
    let x1 = z1 * inv_d1 - l21 * x2;
    let x0 = r.x * inv_d0 - l10 * x1 - l20 * x2;
    Some(Vector3::new(x0, x1, x2))
}

fn type2(ks: &KinematicState) -> KinematicsError {
    KinematicsError::IllConditioned {
        leg: 1,
        pose: [ks.pose.x, ks.pose.y, ks.pose.z],
        cond: f64::INFINITY,
        limit: f64::INFINITY,
    }
}

/// Inverse dynamics: net joint forces `tau_net = J^-T (M X'' + n)` (N) that produce `X''`
/// (without friction or disturbance). Fails only at an exact type-II singularity.
pub fn inverse_dynamics(
    ks: &KinematicState,
    inertia: &Inertia,
    xd: &Vector3<f64>,
    xdd: &Vector3<f64>,
) -> Result<Vector3<f64>, KinematicsError> {
    let ts = task_space(ks, inertia, xd);
    ts.j.transpose()
        .lu()
        .solve(&(ts.m * xdd + ts.n))
        .ok_or_else(|| type2(ks))
}

/// Joint-space form `H q'' + C q' = tau_net` (notes). Fails only at an exact type-II
/// singularity (J not invertible).
pub fn joint_space(
    ks: &KinematicState,
    inertia: &Inertia,
    xd: &Vector3<f64>,
) -> Result<JointSpace, KinematicsError> {
    let ts = task_space(ks, inertia, xd);
    let jinv = ts.j.try_inverse().ok_or_else(|| type2(ks))?;
    let jinv_t = jinv.transpose();
    let h = jinv_t * ts.m * jinv;
    let c_qd = jinv_t * (ts.n - ts.m * (jinv * ts.jdxd));
    Ok(JointSpace {
        h: 0.5 * (h + h.transpose()),
        c_qd,
    })
}
