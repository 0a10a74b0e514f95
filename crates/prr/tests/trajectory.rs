//! Trajectory: vertices, speed and acceleration limits, analytic derivatives against finite
//! differences, duration, joint-reference clearance and hold behaviour.

use nalgebra::Vector3;
use prr::trajectory::{SpeedProfile, default_waypoints};
use prr::*;

fn traj() -> Trajectory {
    Trajectory::new(TrajectoryParams::default()).unwrap()
}

#[test]
fn duration_matches_hand_computation() {
    // Segment lengths sqrt(40^2 + 65^2), sqrt(15^2 + 40^2), sqrt(55^2 + 25^2) mm, all longer
    // than v^2/a = 0.9 mm, so trapezoids: T = sum L / v + 3 v / a.
    let l: f64 = [5825.0_f64, 1825.0, 3650.0]
        .iter()
        .map(|v| v.sqrt() * 1e-3)
        .sum();
    let expect = l / 0.3 + 3.0 * 0.3 / 100.0;
    let tr = traj();
    println!(
        "duration {:.9} s (hand: {expect:.9} s), vertex times {:?}",
        tr.duration(),
        tr.vertex_times()
    );
    assert!((tr.duration() - expect).abs() < 1e-12);
    assert!((expect - 0.607190).abs() < 1e-6);
    for k in 0..3 {
        let p = tr.profile(k);
        assert_eq!(p.v_peak, 0.3);
        assert!((p.t_acc - 0.003).abs() < 1e-15);
    }
}

#[test]
fn vertices_are_reached_exactly_at_rest() {
    let tr = traj();
    let w = default_waypoints();
    let times = tr.vertex_times();
    for (k, &t) in times.iter().enumerate() {
        let s = tr.sample(t).unwrap();
        assert_eq!(s.x_ref, w[k % 3], "vertex {k} at t = {t}");
        assert_eq!(s.xd, Vector3::zeros());
        assert_eq!(s.v_ref, Vector3::zeros());
        // Just before the vertex the pose is within v t of it and slowing down.
        let s0 = tr.sample(t - 1e-6).unwrap();
        if k > 0 {
            assert!((s0.x_ref - w[k % 3]).xy().norm() < 1e-9);
        }
    }
}

#[test]
fn speed_and_acceleration_limits_hold() {
    let tr = traj();
    let (mut vmax, mut amax) = (0.0_f64, 0.0_f64);
    let n = 60000;
    for i in 0..=n {
        let s = tr.sample(tr.duration() * i as f64 / n as f64).unwrap();
        vmax = vmax.max(s.xd.xy().norm());
        amax = amax.max(s.xdd.xy().norm());
        // phi moves with the same normalised profile: (phi - phi_k) / (p - p_k) const.
    }
    println!("peak path speed {vmax:.6} m/s, peak path acceleration {amax:.6} m/s^2");
    assert!(vmax <= 0.3 * (1.0 + 1e-12) && vmax > 0.3 * (1.0 - 1e-9));
    assert!(amax <= 100.0 * (1.0 + 1e-12) && amax > 99.0);
}

#[test]
fn attitude_follows_the_same_normalised_profile() {
    let tr = traj();
    let w = default_waypoints();
    let times = tr.vertex_times();
    for k in 0..3 {
        let (a, b) = (w[k], w[(k + 1) % 3]);
        for j in 1..50 {
            let t = times[k] + (times[k + 1] - times[k]) * j as f64 / 50.0;
            let s = tr.sample(t).unwrap();
            let sigma = (s.x_ref.xy() - a.xy()).norm() / (b.xy() - a.xy()).norm();
            assert!((s.x_ref.z - (a.z + sigma * (b.z - a.z))).abs() < 1e-12);
            // Straight line: the position stays on the segment.
            let d = b.xy() - a.xy();
            let off = (s.x_ref.xy() - a.xy()).perp(&d) / d.norm();
            assert!(off.abs() < 1e-15);
        }
    }
}

#[test]
fn analytic_derivatives_match_finite_differences() {
    let tr = traj();
    let h = 1e-6;
    let (mut ex, mut eq, mut n) = (0.0_f64, 0.0_f64, 0);
    for i in 1..2000 {
        let t = tr.duration() * i as f64 / 2000.0;
        // Skip samples within h of a profile switching time (derivatives jump there).
        let near_switch = (0..3).any(|k| {
            let t0 = tr.vertex_times()[k];
            let p = tr.profile(k);
            [t0, t0 + p.t_acc, t0 + p.duration - p.t_acc, t0 + p.duration]
                .iter()
                .any(|&ts| (t - ts).abs() < 3.0 * h)
        });
        if near_switch {
            continue;
        }
        n += 1;
        let (sm, s0, sp) = (
            tr.sample(t - h).unwrap(),
            tr.sample(t).unwrap(),
            tr.sample(t + h).unwrap(),
        );
        let xd = (sp.x_ref - sm.x_ref) / (2.0 * h);
        let xdd = (sp.xd - sm.xd) / (2.0 * h);
        let qd = (sp.q_ref - sm.q_ref) / (2.0 * h);
        let qdd = (sp.v_ref - sm.v_ref) / (2.0 * h);
        ex = ex
            .max((xd - s0.xd).amax() / 0.3)
            .max((xdd - s0.xdd).amax() / 100.0);
        eq = eq
            .max((qd - s0.v_ref).amax() / 0.5)
            .max((qdd - s0.a_ref).amax() / 170.0);
    }
    println!("{n} samples: relative FD error of X', X'' {ex:.2e}; of q', q'' {eq:.2e}");
    assert!(ex < 1e-7, "{ex:.3e}");
    assert!(eq < 1e-6, "{eq:.3e}");
}

#[test]
fn joint_references_keep_clear_of_zero() {
    let tr = traj();
    let mut qmin = [f64::INFINITY; 3];
    let (mut vmax, mut amax) = ([0.0_f64; 3], [0.0_f64; 3]);
    for i in 0..=20000 {
        let s = tr.sample(tr.duration() * i as f64 / 20000.0).unwrap();
        for j in 0..3 {
            qmin[j] = qmin[j].min(s.q_ref[j]);
            vmax[j] = vmax[j].max(s.v_ref[j].abs());
            amax[j] = amax[j].max(s.a_ref[j].abs());
        }
    }
    println!(
        "min q_ref = {:.3?} mm, peak |v_ref| = {:.3?} m/s, peak |a_ref| = {:.1?} m/s^2",
        qmin.map(|v| v * 1e3),
        vmax,
        amax
    );
    for q in qmin {
        assert!(q >= 0.010, "q_ref too close to zero: {q}");
        assert!(
            q > 0.019 && q < 0.022,
            "stroke offsets should give ~20 mm: {q}"
        );
    }
}

#[test]
fn holds_first_waypoint_before_and_after() {
    let tr = traj();
    let w0 = default_waypoints()[0];
    for t in [
        -1.0,
        0.0,
        tr.duration(),
        tr.duration() + 1e-9,
        tr.duration() + 10.0,
    ] {
        let s = tr.sample(t).unwrap();
        assert_eq!(s.x_ref, w0);
        assert_eq!(
            (s.xd, s.xdd, s.v_ref, s.a_ref),
            (
                Vector3::zeros(),
                Vector3::zeros(),
                Vector3::zeros(),
                Vector3::zeros()
            )
        );
        assert_eq!(s.q_ref, tr.sample(0.0).unwrap().q_ref);
    }
    assert_eq!(tr.sample(tr.duration() + 1.0).unwrap().segment, 3);
}

#[test]
fn short_segment_gets_triangular_profile() {
    let p = SpeedProfile::new(0.0004, 0.3, 100.0);
    assert!((p.v_peak - (0.0004_f64 * 100.0).sqrt()).abs() < 1e-15);
    assert!((p.duration - 2.0 * p.v_peak / 100.0).abs() < 1e-15);
    assert_eq!(p.eval(p.duration).0, 0.0004);
    let mut params = TrajectoryParams::default();
    params.waypoints[1] = params.waypoints[0] + Vector3::new(0.0003, 0.0, 0.0);
    let tr = Trajectory::new(params).unwrap();
    assert!(tr.profile(0).v_peak < 0.3);
    // Pure rotation uses r_p |dphi| as the path length.
    let mut params = TrajectoryParams::default();
    params.waypoints[1] = params.waypoints[0] + Vector3::new(0.0, 0.0, 0.02);
    let tr = Trajectory::new(params).unwrap();
    assert!((tr.profile(0).length - 0.06 * 0.02).abs() < 1e-12);
}

#[test]
fn unreachable_waypoint_is_rejected() {
    let mut params = TrajectoryParams::default();
    params.waypoints[1] = Vector3::new(0.3, 0.3, 0.7);
    let err = Trajectory::new(params).unwrap_err();
    assert!(matches!(err, TrajectoryError::Kinematics { .. }), "{err}");
    let params = TrajectoryParams {
        v_max: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        Trajectory::new(params),
        Err(TrajectoryError::Param(_))
    ));
}
