//! Today's dynamics evaluation against the frozen baseline (`test_support::baseline_dynamics`,
//! the body-by-body NOC code before issue 12): equal to round-off on many random states, and
//! an RK4 integration with each stays equal to round-off over a second of closed-loop motion.

mod common;

use test_support::baseline_dynamics;

use common::*;
use nalgebra::{Matrix3, Vector3};
use prr::dynamics::{forward_dynamics, task_space};
use prr::*;

use baseline_dynamics as base;

const EPS: f64 = f64::EPSILON;

/// Poses in the triangle (`random_pose`) and anywhere in a 0.2 m x 0.2 m x 100 deg box
/// around it (most reachable, some not: both codes must then agree on the failure).
fn pose(rng: &mut Rng, k: usize) -> Vector3<f64> {
    if k % 2 == 0 {
        random_pose(rng)
    } else {
        Vector3::new(
            rng.range(-0.07, 0.13),
            rng.range(-0.07, 0.13),
            rng.range(-5.0, 95.0).to_radians(),
        )
    }
}

/// Today's `Plant::accel` composition (the plant's own is private).
fn accel_new(
    p: &PlantParams,
    kin: &Kinematics,
    x: &Vector3<f64>,
    xd: &Vector3<f64>,
    tau: &Vector3<f64>,
) -> Option<Vector3<f64>> {
    let ks = kin.state(x).ok()?;
    let ts = task_space(&ks, &p.inertia, xd);
    let xdd = forward_dynamics(&ts, &(tau - friction_force(&p.friction, &ts.qd)));
    xdd.iter().all(|v| v.is_finite()).then_some(xdd)
}

#[test]
fn dynamics_equal_frozen_baseline_to_round_off() {
    let p = PlantParams::default();
    let kin = Kinematics::new(p.geometry, p.limits);
    let mut rng = Rng::new(21);
    let (mut n_ok, mut n_err) = (0, 0);
    let [mut d_m, mut d_n, mut d_j, mut d_qd, mut d_jd, mut d_xdd] = [0.0_f64; 6];
    let mut cond_max = 0.0_f64;
    for k in 0..20_000 {
        let x = pose(&mut rng, k);
        // Up to 10x the path speed (|p'| 5 m/s, |phi'| 30 rad/s) in every tenth state.
        let scale = if k % 10 == 0 { 10.0 } else { 1.0 };
        let xd = scale * random_velocity(&mut rng);
        let tau = Vector3::from_fn(|_, _| rng.range(-1000.0, 1000.0));
        // Kinematics with the cached guide directions: bit for bit the baseline's.
        let (st, st_base) = (kin.state(&x).ok(), base::state(&kin, &x));
        assert_eq!(st, st_base, "kinematic state at {x:?}");
        let Some(ks) = st else {
            n_err += 1;
            continue;
        };
        n_ok += 1;
        let (ts, tb) = (
            task_space(&ks, &p.inertia, &xd),
            base::task_space(&ks, &p.inertia, &xd),
        );
        assert_eq!(ts.m, ts.m.transpose(), "M is exactly symmetric");
        // Each quantity relative to the size of its terms: M and J entrywise to their
        // largest entry, q' to |J| |X'|, J'X' to its terms `(|w_i'|^2 + phi'^2 l_i |R c_i|)
        // / s_i`, n to |M| times that acceleration scale.
        let acc_scale = (0..3)
            .map(|i| {
                let wd = ks.link_velocity(i, &xd, tb.qd[i]);
                (wd.norm_squared() + xd.z * xd.z * ks.l[i] * ks.rc[i].norm()) / ks.wu[i]
            })
            .fold(0.0, f64::max);
        d_m = d_m.max((ts.m - tb.m).amax() / tb.m.amax());
        d_j = d_j.max((ts.j - tb.j).amax() / tb.j.amax());
        d_n = d_n.max((ts.n - tb.n).amax() / (tb.m.amax() * acc_scale));
        d_jd = d_jd.max((ts.jdxd - tb.jdxd).amax() / acc_scale);
        d_qd = d_qd.max((ts.qd - tb.qd).amax() / (tb.j.amax() * xd.amax()));
        // Whole evaluation with the solve (LDL^T vs Cholesky), relative to |X''| cond(M_h).
        // Without friction: friction is the same function of q' in both, but its slope
        // Fc / v_s = 25 kN s/m turns the few-ulp difference of q' into a larger one of X''
        // where |q'| ~ v_s (that is the model's conditioning, not the new code's error).
        let pf = no_friction(p);
        let (a, b) = (
            accel_new(&pf, &kin, &x, &xd, &tau).unwrap(),
            base::accel(&pf, &kin, &x, &xd, &tau, &Vector3::zeros()).unwrap(),
        );
        // In homogenised coordinates (x, y, r_p phi), where cond(M) compares like units.
        let sc = Vector3::new(1.0, 1.0, kin.r_p);
        let s_inv = Matrix3::from_diagonal(&sc.map(|v| 1.0 / v));
        let ev = (s_inv * tb.m * s_inv).symmetric_eigenvalues();
        let cond_m = ev.max() / ev.min();
        cond_max = cond_max.max(cond_m);
        let (a, b) = (a.component_mul(&sc), b.component_mul(&sc));
        d_xdd = d_xdd.max((a - b).amax() / (b.amax() * cond_m));
    }
    println!(
        "{n_ok} states ({n_err} unreachable or type I, rejected by both): max relative \
         difference new vs baseline: M {:.1} eps, J {:.1} eps, q' {:.1} eps, n {:.1} eps, \
         J'X' {:.1} eps, X'' {:.2} eps cond(M_h) (cond(M_h) up to {cond_max:.0})",
        d_m / EPS,
        d_j / EPS,
        d_qd / EPS,
        d_n / EPS,
        d_jd / EPS,
        d_xdd / EPS
    );
    assert!(n_ok > 15_000 && n_err > 100, "{n_ok} {n_err}");
    // Round-off: a few ulps of the terms' size (observed: M 4.3, J 2.0, q' 2.7, n 3.2,
    // J'X' 10.9, X'' 5.0 cond(M_h)); the bounds leave ~3x margin.
    assert!(d_m < 16.0 * EPS, "M: {:.1} eps", d_m / EPS);
    assert!(d_j < 8.0 * EPS, "J: {:.1} eps", d_j / EPS);
    assert!(d_qd < 8.0 * EPS, "q': {:.1} eps", d_qd / EPS);
    assert!(d_n < 16.0 * EPS, "n: {:.1} eps", d_n / EPS);
    assert!(d_jd < 32.0 * EPS, "J'X': {:.1} eps", d_jd / EPS);
    assert!(d_xdd < 32.0 * EPS, "X'': {:.1} eps cond(M_h)", d_xdd / EPS);
}

/// RK4 substeps of `h` as in `Plant::substep` with evaluation `f`, from `(x, v)`.
fn rk4(
    f: impl Fn(&Vector3<f64>, &Vector3<f64>) -> Vector3<f64>,
    x: Vector3<f64>,
    v: Vector3<f64>,
    h: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let a1 = f(&x, &v);
    let (x2, v2) = (x + 0.5 * h * v, v + 0.5 * h * a1);
    let a2 = f(&x2, &v2);
    let (x3, v3) = (x + 0.5 * h * v2, v + 0.5 * h * a2);
    let a3 = f(&x3, &v3);
    let (x4, v4) = (x + h * v3, v + h * a3);
    let a4 = f(&x4, &v4);
    (
        x + (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4),
        v + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
    )
}

#[test]
fn rk4_motion_equals_frozen_baseline_to_round_off() {
    // One second of the triangle under joint PD + feedforward with a 1 ms zero-order hold
    // (20 RK4 substeps each), integrated with the new and with the baseline evaluation.
    let p = PlantParams::default();
    let kin = Kinematics::new(p.geometry, p.limits);
    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    let h = 1e-3;
    let n_sub = (h / p.h_int).round() as usize;
    let start = kin.checked_state(&tr.sample(0.0).unwrap().x_ref).unwrap();
    let mut new = (tr.sample(0.0).unwrap().x_ref, Vector3::zeros(), start.q);
    let mut old = new;
    let (mut worst_x, mut worst_phi, mut moved) = (0.0_f64, 0.0_f64, 0.0_f64);
    for k in 0..1000 {
        let s = tr.sample(k as f64 * h).unwrap();
        let ff = required_force(&p, &kin.checked_state(&s.x_ref).unwrap(), &s.xd, &s.xdd);
        let control = |q: &Vector3<f64>, x: &Vector3<f64>, v: &Vector3<f64>| {
            let qd = kin.jacobian(x).unwrap() * v;
            let tau = ff.unwrap() + KP * (s.q_ref - q) + KD * (s.v_ref - qd);
            tau.map(|t| t.clamp(-1000.0, 1000.0))
        };
        let (tau_new, tau_old) = (
            control(&new.2, &new.0, &new.1),
            control(&old.2, &old.0, &old.1),
        );
        for _ in 0..n_sub {
            let f_new =
                |x: &Vector3<f64>, v: &Vector3<f64>| accel_new(&p, &kin, x, v, &tau_new).unwrap();
            let f_old = |x: &Vector3<f64>, v: &Vector3<f64>| {
                base::accel(&p, &kin, x, v, &tau_old, &Vector3::zeros()).unwrap()
            };
            (new.0, new.1) = rk4(f_new, new.0, new.1, p.h_int);
            (old.0, old.1) = rk4(f_old, old.0, old.1, p.h_int);
        }
        new.2 = kin.ik(&new.0).unwrap();
        old.2 = base::state(&kin, &old.0).unwrap().q;
        worst_x = worst_x.max((new.0.xy() - old.0.xy()).amax());
        worst_phi = worst_phi.max((new.0.z - old.0.z).abs());
        moved = moved.max((new.0.xy() - start.pose.xy()).norm());
    }
    println!(
        "1 s closed loop (moved up to {moved:.3} m): max |x_new - x_baseline| = {worst_x:.2e} m, \
         |phi_new - phi_baseline| = {worst_phi:.2e} rad"
    );
    assert!(moved > 0.05, "the platform should follow the triangle");
    // Round-off of positions ~0.1 m is ~1e-17 m; allow 1000x for accumulation.
    assert!(worst_x < 1e-14, "{worst_x:.3e}");
    assert!(worst_phi < 1e-13, "{worst_phi:.3e}");
}

#[test]
fn cached_guide_directions_follow_a_changed_geometry() {
    // `Kinematics::geometry` is public: changing `alpha_i` after construction must not leave
    // the IK on the old guide directions.
    let x = prr::trajectory::default_waypoints()[1];
    let mut changed = kin();
    changed.geometry.alpha[1] += 0.01;
    let st = changed.state(&x).unwrap();
    assert_eq!(st, KinematicState::new(&changed.geometry, &x).unwrap());
    assert_eq!(Some(st), base::state(&changed, &x));
    assert_ne!(st, kin().state(&x).unwrap());
}
