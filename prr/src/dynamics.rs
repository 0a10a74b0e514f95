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

use nalgebra::{Matrix3, RowVector3, Vector2, Vector3};

use crate::error::KinematicsError;
use crate::geometry::{cross2, perp};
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

#[inline]
fn row2(v: &Vector2<f64>, j: &RowVector3<f64>) -> nalgebra::Matrix2x3<f64> {
    v * j
}

/// `M(X)` and `n(X, X')` by the natural orthogonal complement.
pub fn task_space(ks: &KinematicState, inertia: &Inertia, xd: &Vector3<f64>) -> TaskSpace {
    let j = ks.jacobian();
    let qd = j * xd;
    let jdxd = ks.jdot_xdot_with(xd, &qd);
    // Platform: omega = phi', v = p'.
    let mut m = Matrix3::from_diagonal(&Vector3::new(
        inertia.m_platform,
        inertia.m_platform,
        inertia.j_platform,
    ));
    let mut n = Vector3::zeros();
    let kappa = LINK_COM_FRACTION;
    for i in 0..3 {
        let ji: RowVector3<f64> = j.row(i).into();
        let u = ks.u[i];
        let w = ks.w[i];
        let rc = ks.rc[i];
        let l2 = ks.l[i] * ks.l[i];

        // Slider + reflected actuator inertia: v = q_i' u_i, accel (X''=0) = (J'X')_i u_i.
        let ms = inertia.m_slider[i] + inertia.m_act[i];
        m += ms * ji.transpose() * ji;
        n += ms * ji.transpose() * jdxd[i];

        // Link: w' = W X', W = [I2 | E R c_i] - u_i J_i.
        let mut wmat = -row2(&u, &ji);
        wmat[(0, 0)] += 1.0;
        wmat[(1, 1)] += 1.0;
        let erc = perp(&rc);
        wmat[(0, 2)] += erc.x;
        wmat[(1, 2)] += erc.y;
        // w'' at X'' = 0: -phi'^2 R c_i - (J'X')_i u_i.
        let wdd = -xd.z * xd.z * rc - jdxd[i] * u;
        // Angular: omega = (E w)^T W X' / l^2; omega' = (w x w'') / l^2 (w' x w' = 0).
        let om_row: RowVector3<f64> = perp(&w).transpose() * wmat / l2;
        let om_dot = cross2(&w, &wdd) / l2;
        m += inertia.j_link[i] * om_row.transpose() * om_row;
        n += inertia.j_link[i] * om_row.transpose() * om_dot;
        // Linear: v_G = (u J_i + kappa W) X', a_G = (J'X')_i u + kappa w''.
        let vg = row2(&u, &ji) + kappa * wmat;
        let ag = jdxd[i] * u + kappa * wdd;
        m += inertia.m_link[i] * vg.transpose() * vg;
        n += inertia.m_link[i] * vg.transpose() * ag;
    }
    TaskSpace { m, n, j, qd, jdxd }
}

/// Kinetic energy `T = 1/2 X'^T M(X) X'` of all bodies incl. actuators (J).
pub fn kinetic_energy(ks: &KinematicState, inertia: &Inertia, xd: &Vector3<f64>) -> f64 {
    let ts = task_space(ks, inertia, xd);
    0.5 * xd.dot(&(ts.m * xd))
}

/// Forward dynamics `X'' = M^-1 (J^T tau_net - n)` for net joint forces `tau_net` (N).
pub fn forward_dynamics(ts: &TaskSpace, tau_net: &Vector3<f64>) -> Vector3<f64> {
    let rhs = ts.j.transpose() * tau_net - ts.n;
    // M is positive definite (platform mass and inertia are > 0), so Cholesky succeeds;
    // LU is a fallback for pathological parameter sets.
    match ts.m.cholesky() {
        Some(ch) => ch.solve(&rhs),
        None => ts.m.lu().solve(&rhs).unwrap_or_else(Vector3::zeros),
    }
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
