//! Kinematics: J and J'X' against finite differences, FK(IK(X)) = X, singularity measures and
//! the errors for unreachable and near-singular poses.

mod common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use prr::*;

/// Fourth-order central-difference Jacobian of the closed-form IK
/// (truncation O(eps^4), rounding ~1e-16 |q| / eps).
fn fd_jacobian(k: &Kinematics, x: &Vector3<f64>, eps: f64) -> Matrix3<f64> {
    let mut j = Matrix3::zeros();
    let q = |x: Vector3<f64>| KinematicState::new(&k.geometry, &x).unwrap().q;
    for c in 0..3 {
        let mut e = Vector3::zeros();
        e[c] = eps;
        let d = (q(x - 2.0 * e) - 8.0 * q(x - e) + 8.0 * q(x + e) - q(x + 2.0 * e)) / (12.0 * eps);
        j.set_column(c, &d);
    }
    j
}

#[test]
fn jacobian_matches_finite_differences() {
    let k = kin();
    let mut rng = Rng::new(1);
    let mut worst = 0.0_f64;
    for _ in 0..200 {
        let x = random_pose(&mut rng);
        let j = k.jacobian(&x).unwrap();
        let jf = fd_jacobian(&k, &x, 1e-4);
        // Columns have different units; scale the phi column by r_p to compare lengths.
        let mut d = j - jf;
        d.column_mut(2).scale_mut(k.r_p);
        worst = worst.max(d.amax());
    }
    println!("max |J - J_fd| (phi column x r_p) = {worst:.2e}");
    assert!(worst < 1e-9, "Jacobian error {worst:.3e}");
}

#[test]
fn jdot_xdot_matches_finite_differences() {
    let k = kin();
    let mut rng = Rng::new(2);
    let (mut worst_j, mut worst_q) = (0.0_f64, 0.0_f64);
    for _ in 0..200 {
        let x = random_pose(&mut rng);
        let xd = random_velocity(&mut rng);
        let xdd = Vector3::new(
            rng.range(-100.0, 100.0),
            rng.range(-100.0, 100.0),
            rng.range(-500.0, 500.0),
        );
        let jdxd = k.jdot_xdot(&x, &xd).unwrap();
        // (a) d/dt [J(X + t X')] X' at t = 0.
        let eps = 1e-5;
        let jt = |t: f64| k.jacobian(&(x + t * xd)).unwrap();
        let fd =
            (jt(-2.0 * eps) - 8.0 * jt(-eps) + 8.0 * jt(eps) - jt(2.0 * eps)) * xd / (12.0 * eps);
        worst_j = worst_j.max(max_abs_diff(&jdxd, &fd) / (1.0 + fd.amax()));
        // (b) q'' of the curve X(t) = X + X' t + X'' t^2 / 2 by second differences of IK.
        let h = 1e-4;
        let xc = |t: f64| x + xd * t + xdd * (0.5 * t * t);
        let q = |t: f64| k.ik(&xc(t)).unwrap();
        let qdd_fd = (-q(2.0 * h) + 16.0 * q(h) - 30.0 * q(0.0) + 16.0 * q(-h) - q(-2.0 * h))
            / (12.0 * h * h);
        let qdd = k.jacobian(&x).unwrap() * xdd + jdxd;
        worst_q = worst_q.max(max_abs_diff(&qdd, &qdd_fd) / (1.0 + qdd.amax()));
    }
    println!(
        "relative error of J'X' vs FD of J: {worst_j:.2e}; q'' vs 2nd differences: {worst_q:.2e}"
    );
    assert!(worst_j < 1e-9, "J'X' error {worst_j:.3e}");
    assert!(worst_q < 1e-7, "q'' error {worst_q:.3e}");
}

#[test]
fn forward_kinematics_inverts_inverse_kinematics() {
    let k = kin();
    let mut rng = Rng::new(3);
    let mut worst = 0.0_f64;
    let mut iters_ok = 0;
    for _ in 0..500 {
        let x = random_pose(&mut rng);
        let q = k.ik(&x).unwrap();
        // Start from a perturbed pose (previous pose ~ a few mm / 1 deg away).
        let start = x + Vector3::new(
            rng.range(-3e-3, 3e-3),
            rng.range(-3e-3, 3e-3),
            rng.range(-0.02, 0.02),
        );
        let xf = k.fk(&q, &start).unwrap();
        let mut d = xf - x;
        d.z *= k.r_p;
        worst = worst.max(d.amax());
        iters_ok += 1;
    }
    println!("max |FK(IK(X)) - X| = {worst:.2e} m (phi x r_p), {iters_ok} poses");
    assert!(worst < 1e-12, "FK error {worst:.3e}");
}

#[test]
fn forward_kinematics_reports_non_convergence_without_nan() {
    let k = kin();
    // Joint values that no pose reaches (all sliders 1 m out).
    let err = k.fk(
        &Vector3::new(1.0, 1.0, 1.0),
        &Vector3::new(0.005, 0.005, 44.3_f64.to_radians()),
    );
    assert!(err.is_err(), "{err:?}");
    let err = k
        .fk(&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::zeros())
        .unwrap_err();
    assert!(matches!(err, KinematicsError::NonFinite { .. }));
}

#[test]
fn fast_condition_number_matches_svd() {
    let k = kin();
    let mut rng = Rng::new(4);
    let mut worst = 0.0_f64;
    for i in 0..2000 {
        // Triangle poses and rotations towards the type-II singularity (cond up to ~1e4).
        let x = if i % 2 == 0 {
            random_pose(&mut rng)
        } else {
            Vector3::new(
                rng.range(-0.01, 0.01),
                rng.range(-0.01, 0.01),
                rng.range(-5.0, 44.0).to_radians(),
            )
        };
        let Ok(st) = KinematicState::new(&k.geometry, &x) else {
            continue;
        };
        let (c_svd, _) = st.condition_with_leg(k.r_p);
        let c = st.condition(k.r_p);
        if c_svd < 1e4 {
            worst = worst.max((c - c_svd).abs() / c_svd);
        }
    }
    println!("closed-form vs SVD condition number: max relative difference {worst:.2e}");
    assert!(worst < 1e-12, "{worst:.3e}");
}

#[test]
fn cheap_condition_bound_is_sufficient_and_at_most_3x() {
    // `condition_surely_within(r_p, limit)` may only say "within" if the exact condition
    // number is, and must say so once the limit is 3x the exact value (the bound's slack).
    let k = kin();
    let mut rng = Rng::new(5);
    let mut n = 0;
    for i in 0..4000 {
        let x = if i % 2 == 0 {
            random_pose(&mut rng)
        } else {
            Vector3::new(
                rng.range(-0.01, 0.01),
                rng.range(-0.01, 0.01),
                rng.range(-5.0, 44.0).to_radians(),
            )
        };
        let Ok(st) = KinematicState::new(&k.geometry, &x) else {
            continue;
        };
        let c = st.condition(k.r_p);
        if c >= 1e6 {
            continue;
        }
        n += 1;
        for f in [0.5, 0.9, 0.999, 1.001, 1.5, 2.0, 2.9] {
            let within = st.condition_surely_within(k.r_p, f * c);
            assert!(!within || f >= 1.0, "bound claims cond {c} <= {}", f * c);
        }
        assert!(
            st.condition_surely_within(k.r_p, 3.0 * (1.0 + 1e-12) * c),
            "cond {c}"
        );
        assert!(!st.condition_surely_within(k.r_p, f64::NAN));
    }
    println!("{n} poses: the bound never claims a limit below the exact condition number");
    assert!(n > 3000);
}

#[test]
fn singularity_measures_on_default_triangle() {
    let k = kin();
    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    let (mut lg_min, mut cmin, mut cmax) = (f64::INFINITY, f64::INFINITY, 0.0_f64);
    for i in 0..=2000 {
        let s = tr.sample(tr.duration() * i as f64 / 2000.0).unwrap();
        let lg = k.link_guide(&s.x_ref).unwrap();
        lg_min = lg.iter().fold(lg_min, |a, &b| a.min(b));
        let c = k.condition(&s.x_ref).unwrap();
        cmin = cmin.min(c);
        cmax = cmax.max(c);
        // The cheap type-II bound alone decides the check along the whole triangle.
        let st = KinematicState::new(&k.geometry, &s.x_ref).unwrap();
        assert!(st.condition_surely_within(k.r_p, k.limits.max_condition));
    }
    println!("triangle: min link-guide measure {lg_min:.4}, cond {cmin:.4} .. {cmax:.4}");
    assert!(lg_min > 0.45 && lg_min < 1.0);
    // The notes' range "about 1.1 to 2.1".
    assert!(cmin > 1.05 && cmin < 1.2, "{cmin}");
    assert!(cmax > 2.0 && cmax < 2.2, "{cmax}");
    // Home: link-guide measure sqrt(l^2 - (h - r_p)^2) / l for every leg, symmetric cond.
    let home = Vector3::new(0.0, 0.0, 44.3_f64.to_radians());
    let lg = k.link_guide(&home).unwrap();
    let expect = (0.09_f64 - 0.19 * 0.19).sqrt() / 0.3;
    for m in lg {
        assert!((m - expect).abs() < 1e-12);
    }
}

#[test]
fn unreachable_pose_is_an_error_naming_leg_and_pose() {
    let k = kin();
    let x = Vector3::new(0.5, 0.0, 0.7);
    let err = k.ik(&x).unwrap_err();
    match err {
        KinematicsError::Unreachable {
            leg,
            pose,
            offset,
            length,
        } => {
            assert!((1..=3).contains(&leg));
            assert_eq!(pose, [0.5, 0.0, 0.7]);
            assert!(offset > length);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("leg") && msg.contains("0.500000"), "{msg}");
    assert!(k.jacobian(&x).is_err() && k.jdot_xdot(&x, &Vector3::zeros()).is_err());
    assert!(matches!(
        k.ik(&Vector3::new(f64::NAN, 0.0, 0.0)),
        Err(KinematicsError::NonFinite { .. })
    ));
}

#[test]
fn moving_away_from_guide_1_gives_type_one_then_unreachable() {
    // Move along +n_1 (away from guide 1): n_1.d_1 grows towards l, w_1.u_1 -> 0.
    let k = kin();
    let n1 = k.geometry.n(0);
    let phi = 44.3_f64.to_radians();
    let mut seen = Vec::new();
    for i in 0..=400 {
        let s = 0.2 * i as f64 / 400.0;
        let x = Vector3::new(s * n1.x, s * n1.y, phi);
        match k.ik(&x) {
            Ok(q) => {
                assert!(q.iter().all(|v| v.is_finite()));
                if seen.last() != Some(&"ok") {
                    seen.push("ok");
                }
            }
            Err(KinematicsError::LinkGuideSingular {
                leg,
                measure,
                limit,
                ..
            }) => {
                assert_eq!(leg, 1);
                assert!(measure < limit && measure >= 0.0);
                if seen.last() != Some(&"type1") {
                    seen.push("type1");
                }
            }
            Err(KinematicsError::Unreachable { leg, .. }) => {
                assert_eq!(leg, 1);
                if seen.last() != Some(&"unreachable") {
                    seen.push("unreachable");
                }
            }
            Err(e) => panic!("unexpected {e}"),
        }
    }
    assert_eq!(seen, ["ok", "type1", "unreachable"]);
}

#[test]
fn rotating_into_type_two_singularity_is_an_error() {
    // At p = 0 the three links become radial (concurrent at the centre) when the vertex
    // direction is ~46 deg off its guide normal: a type-II singularity.
    let k = kin();
    let mut found = None;
    let mut cmax = 0.0_f64;
    for i in 0..=2000 {
        let phi = (44.3_f64 + 90.0 * (i as f64 / 2000.0 - 0.5) * 2.0).to_radians();
        let x = Vector3::new(0.0, 0.0, phi);
        if let Ok(c) = k.condition(&x) {
            assert!(!c.is_nan());
            cmax = cmax.max(c.min(1e30));
        }
        match k.ik(&x) {
            Err(KinematicsError::IllConditioned {
                cond, limit, leg, ..
            }) => {
                assert!(cond > limit && (1..=3).contains(&leg));
                found.get_or_insert(phi.to_degrees());
            }
            Ok(q) => assert!(q.iter().all(|v| v.is_finite())),
            Err(_) => {}
        }
    }
    println!("type-II error first at phi = {found:?} deg; largest finite cond seen {cmax:.3e}");
    assert!(found.is_some(), "no type-II error found, max cond {cmax}");
}
