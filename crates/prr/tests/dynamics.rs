//! Dynamics: the NOC mass matrix against an independent body-by-body kinetic energy, the NOC
//! generalized force against a Lagrangian built by finite differences of
//! `T(X, X') = 1/2 X'^T M(X) X'`, instantaneous power balance and the joint-space form.

mod common;

use common::*;
use nalgebra::{Matrix3, Vector2, Vector3};
use prr::dynamics::{LINK_COM_FRACTION, forward_dynamics};
use prr::*;

fn inertia() -> Inertia {
    Inertia::default()
}

/// `T = 1/2 X'^T M(X) X'` from the NOC mass matrix.
fn t_noc(k: &Kinematics, x: &Vector3<f64>, xd: &Vector3<f64>) -> f64 {
    let ks = KinematicState::new(&k.geometry, x).unwrap();
    let m = task_space(&ks, &inertia(), xd).m;
    0.5 * xd.dot(&(m * xd))
}

/// Body configuration from the closed-form IK only: slider positions, link mass centres,
/// link angles, platform position and angle.
fn bodies(k: &Kinematics, x: &Vector3<f64>) -> ([Vector2<f64>; 3], [Vector2<f64>; 3], [f64; 3]) {
    let ks = KinematicState::new(&k.geometry, x).unwrap();
    let mut s = [Vector2::zeros(); 3];
    let mut g = [Vector2::zeros(); 3];
    let mut th = [0.0; 3];
    for i in 0..3 {
        s[i] = k.geometry.a[i] + ks.q[i] * k.geometry.u(i);
        g[i] = s[i] + LINK_COM_FRACTION * ks.w[i];
        th[i] = ks.w[i].y.atan2(ks.w[i].x);
    }
    (s, g, th)
}

/// Kinetic energy summed body by body, velocities by 4th-order differences of positions
/// along `X + t X'` (independent of the NOC twist maps).
fn t_independent(k: &Kinematics, x: &Vector3<f64>, xd: &Vector3<f64>) -> f64 {
    let ine = inertia();
    let h = 1e-5;
    let b = |t: f64| bodies(k, &(x + t * xd));
    let (m2, m1, p1, p2) = (b(-2.0 * h), b(-h), b(h), b(2.0 * h));
    let d = |f2: f64, f1: f64, g1: f64, g2: f64| (f2 - 8.0 * f1 + 8.0 * g1 - g2) / (12.0 * h);
    let dv = |a: Vector2<f64>, bb: Vector2<f64>, c: Vector2<f64>, e: Vector2<f64>| {
        (a - 8.0 * bb + 8.0 * c - e) / (12.0 * h)
    };
    let mut t =
        0.5 * ine.m_platform * (xd.x * xd.x + xd.y * xd.y) + 0.5 * ine.j_platform * xd.z * xd.z;
    for i in 0..3 {
        let vs = dv(m2.0[i], m1.0[i], p1.0[i], p2.0[i]);
        let vg = dv(m2.1[i], m1.1[i], p1.1[i], p2.1[i]);
        let om = d(m2.2[i], m1.2[i], p1.2[i], p2.2[i]);
        t += 0.5 * (ine.m_slider[i] + ine.m_act[i]) * vs.norm_squared();
        t += 0.5 * ine.m_link[i] * vg.norm_squared() + 0.5 * ine.j_link[i] * om * om;
    }
    t
}

#[test]
fn noc_mass_matrix_matches_body_by_body_kinetic_energy() {
    let k = kin();
    let mut rng = Rng::new(11);
    let mut worst = 0.0_f64;
    for _ in 0..200 {
        let x = random_pose(&mut rng);
        let xd = random_velocity(&mut rng);
        let (a, b) = (t_noc(&k, &x, &xd), t_independent(&k, &x, &xd));
        worst = worst.max((a - b).abs() / b);
        // Symmetric positive definite.
        let m = task_space(
            &KinematicState::new(&k.geometry, &x).unwrap(),
            &inertia(),
            &xd,
        )
        .m;
        assert!((m - m.transpose()).amax() < 1e-12 * m.amax());
        assert!(m.cholesky().is_some());
    }
    println!("relative |T_NOC - T_bodies| = {worst:.2e}");
    assert!(worst < 1e-9, "{worst:.3e}");
}

/// `d/dt(dT/dX') - dT/dX` along `X(t) = X + X' t + X'' t^2/2`, all by finite differences of
/// `T(X, X') = 1/2 X'^T M(X) X'`.
fn lagrangian_force(
    k: &Kinematics,
    x: &Vector3<f64>,
    xd: &Vector3<f64>,
    xdd: &Vector3<f64>,
) -> Vector3<f64> {
    // dT/dX' (T is quadratic in X', so a central difference is exact up to rounding).
    let ev = 0.1;
    let dt_dv = |x: &Vector3<f64>, v: &Vector3<f64>| {
        Vector3::from_fn(|c, _| {
            let mut e = Vector3::zeros();
            e[c] = ev;
            (t_noc(k, x, &(v + e)) - t_noc(k, x, &(v - e))) / (2.0 * ev)
        })
    };
    let h = 1e-4;
    let p = |t: f64| dt_dv(&(x + xd * t + xdd * (0.5 * t * t)), &(xd + xdd * t));
    let ddt = (p(-2.0 * h) - 8.0 * p(-h) + 8.0 * p(h) - p(2.0 * h)) / (12.0 * h);
    let ex = 1e-4;
    let dt_dx = Vector3::from_fn(|c, _| {
        let mut e = Vector3::zeros();
        e[c] = ex;
        let t = |s: f64| t_noc(k, &(x + s * e), xd);
        (t(-2.0) - 8.0 * t(-1.0) + 8.0 * t(1.0) - t(2.0)) / (12.0 * ex)
    });
    ddt - dt_dx
}

#[test]
fn noc_generalized_force_matches_lagrangian() {
    let k = kin();
    let mut rng = Rng::new(12);
    let mut worst = 0.0_f64;
    let mut worst_n = 0.0_f64;
    for _ in 0..100 {
        let x = random_pose(&mut rng);
        let xd = random_velocity(&mut rng);
        let xdd = Vector3::new(
            rng.range(-100.0, 100.0),
            rng.range(-100.0, 100.0),
            rng.range(-500.0, 500.0),
        );
        let ks = KinematicState::new(&k.geometry, &x).unwrap();
        let ts = task_space(&ks, &inertia(), &xd);
        let noc = ts.m * xdd + ts.n;
        let lag = lagrangian_force(&k, &x, &xd, &xdd);
        let scale = (ts.m * xdd).amax() + ts.n.amax();
        worst = worst.max((noc - lag).amax() / scale);
        // The velocity term alone (X'' = 0).
        let lag0 = lagrangian_force(&k, &x, &xd, &Vector3::zeros());
        worst_n = worst_n.max((ts.n - lag0).amax() / ts.n.amax());
    }
    println!(
        "relative |M X'' + n - Lagrange| = {worst:.2e}; |n - Lagrange(X''=0)| / |n| = {worst_n:.2e}"
    );
    assert!(worst < 1e-9, "{worst:.3e}");
    assert!(worst_n < 1e-7, "{worst_n:.3e}");
}

#[test]
fn power_balance_instantaneous() {
    // With X'' from the forward dynamics for joint forces tau (no friction):
    // dT/dt = tau . q'.
    let k = kin();
    let ine = inertia();
    let mut rng = Rng::new(13);
    let mut worst = 0.0_f64;
    for _ in 0..100 {
        let x = random_pose(&mut rng);
        let xd = random_velocity(&mut rng);
        let tau = Vector3::new(
            rng.range(-500.0, 500.0),
            rng.range(-500.0, 500.0),
            rng.range(-500.0, 500.0),
        );
        let ks = KinematicState::new(&k.geometry, &x).unwrap();
        let ts = task_space(&ks, &ine, &xd);
        let xdd = forward_dynamics(&ts, &tau);
        let h = 1e-4;
        let e = |t: f64| t_noc(&k, &(x + xd * t + xdd * (0.5 * t * t)), &(xd + xdd * t));
        let de = (e(-2.0 * h) - 8.0 * e(-h) + 8.0 * e(h) - e(2.0 * h)) / (12.0 * h);
        let power = tau.dot(&ts.qd);
        worst = worst.max((de - power).abs() / (tau.abs().dot(&ts.qd.abs())));
    }
    println!("relative |dT/dt - tau.q'| = {worst:.2e}");
    assert!(worst < 1e-8, "{worst:.3e}");
}

#[test]
fn joint_space_form_and_inverse_dynamics_are_consistent() {
    let k = kin();
    let ine = inertia();
    let mut rng = Rng::new(14);
    for _ in 0..100 {
        let x = random_pose(&mut rng);
        let xd = random_velocity(&mut rng);
        let tau = Vector3::new(
            rng.range(-500.0, 500.0),
            rng.range(-500.0, 500.0),
            rng.range(-500.0, 500.0),
        );
        let ks = KinematicState::new(&k.geometry, &x).unwrap();
        let ts = task_space(&ks, &ine, &xd);
        let xdd = forward_dynamics(&ts, &tau);
        // Joint space: H q'' + C q' = tau with q'' = J X'' + J'X'.
        let js = joint_space(&ks, &ine, &xd).unwrap();
        let qdd = ts.j * xdd + ts.jdxd;
        let r = js.h * qdd + js.c_qd - tau;
        assert!(r.amax() < 1e-9 * tau.amax(), "{r}");
        assert!(js.h.cholesky().is_some());
        // Inverse dynamics returns the forces.
        let back = inverse_dynamics(&ks, &ine, &xd, &xdd).unwrap();
        assert!((back - tau).amax() < 1e-9 * tau.amax());
        // Kinetic energy is the same in both coordinates.
        let t_joint = 0.5 * ts.qd.dot(&(js.h * ts.qd));
        assert!((t_joint - kinetic_energy(&ks, &ine, &xd)).abs() < 1e-12 * (1.0 + t_joint));
    }
}

#[test]
fn joint_space_inertia_is_coupled() {
    // The true H is not diagonal (the paper's H = diag{H_i} is an approximation): with the
    // mechanism alone the off-diagonal terms are ~4 % of the diagonal at home.
    let k = kin();
    let mech = Inertia {
        m_act: [0.0; 3],
        ..inertia()
    };
    let home = Vector3::new(0.0, 0.0, 44.3_f64.to_radians());
    let ks = k.checked_state(&home).unwrap();
    let h: Matrix3<f64> = joint_space(&ks, &mech, &Vector3::zeros()).unwrap().h;
    let mut ratio = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            if i != j {
                ratio = ratio.max(h[(i, j)].abs() / h[(i, i)].min(h[(j, j)]));
            }
        }
    }
    println!("H_m at home (mechanism only): {h}max off-diagonal / diagonal = {ratio:.3}");
    assert!(ratio > 0.02 && ratio < 0.2, "{ratio}");
    // Reflected actuator inertia adds exactly diag(m_act) in joint space.
    let full = joint_space(&ks, &inertia(), &Vector3::zeros()).unwrap().h;
    let d = full - h;
    for i in 0..3 {
        assert!((d[(i, i)] - inertia().m_act[i]).abs() < 1e-12);
    }
}
