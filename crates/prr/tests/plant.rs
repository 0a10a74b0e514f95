//! Plant: integration accuracy (substep convergence, energy drift, power balance), sensing,
//! disturbance, saturation, error handling and state save/restore.

mod common;

use common::*;
use nalgebra::Vector3;
use prr::*;

const H: f64 = 1e-3;

#[test]
fn substep_convergence_on_triangle() {
    // Closed-loop triangle run (0.7 s, 1 ms communication step) with the default h_int and
    // with h_int / 2 (and 2 h_int for reference); exact sensing so that the comparison
    // measures integration error only.
    let base = exact_sensing(PlantParams::default());
    let h0 = base.h_int;
    let runs: Vec<Run> = [2.0 * h0, h0, 0.5 * h0]
        .into_iter()
        .map(|hi| run_triangle(PlantParams { h_int: hi, ..base }, H, 0.7))
        .collect();
    let d_coarse = max_position_diff(&runs[0].poses, &runs[1].poses);
    let d_default = max_position_diff(&runs[1].poses, &runs[2].poses);
    let dq = runs[1]
        .q
        .iter()
        .zip(&runs[2].q)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    let dphi = runs[1]
        .poses
        .iter()
        .zip(&runs[2].poses)
        .map(|(a, b)| (a.z - b.z).abs())
        .fold(0.0, f64::max);
    let emax = runs[1].err.iter().map(|e| e.amax()).fold(0.0, f64::max);
    println!(
        "h_int = {h0:e} s: max |dp| vs h_int/2 = {d_default:.2e} m, max |dq| = {dq:.2e} m, max |dphi| = {dphi:.2e} rad; \
         2 h_int vs h_int: {d_coarse:.2e} m; max tracking error {emax:.2e} m"
    );
    assert!(d_default < 1e-6, "{d_default:.3e}");
    assert!(dq < 1e-6, "{dq:.3e}");
    // Sanity: the test controller actually tracks (errors well below 1 mm).
    assert!(emax < 1e-3);
}

#[test]
fn energy_drift_without_forces_and_friction() {
    let p = no_friction(exact_sensing(PlantParams::default()));
    let mut plant = Plant::new(p).unwrap();
    let x0 = p.initial_pose + Vector3::new(0.02, 0.02, 0.0);
    plant
        .reset_to(0.0, x0, Vector3::new(0.02, 0.015, 0.1))
        .unwrap();
    let e0 = plant.kinetic_energy();
    let mut worst = 0.0_f64;
    for k in 0..1000 {
        plant.step(k as f64 * H, H, [0.0; 3]).unwrap();
        worst = worst.max((plant.kinetic_energy() - e0).abs() / e0);
    }
    let moved = (plant.pose() - x0).xy().norm();
    println!(
        "free motion 1 s: relative energy drift {worst:.2e} (E0 = {e0:.3e} J, moved {moved:.4} m)"
    );
    assert!(moved > 0.01, "the platform should really move");
    assert!(worst < 1e-12, "{worst:.3e}");
    // Fast free motion (0.32 m/s, 1 rad/s) for 0.1 s from the triangle's centre.
    let xc = Vector3::new(0.037, 0.035, 43.6_f64.to_radians());
    plant
        .reset_to(0.0, xc, Vector3::new(0.25, -0.2, 1.0))
        .unwrap();
    let e0 = plant.kinetic_energy();
    let mut worst_fast = 0.0_f64;
    for k in 0..100 {
        plant.step(k as f64 * H, H, [0.0; 3]).unwrap();
        worst_fast = worst_fast.max((plant.kinetic_energy() - e0).abs() / e0);
    }
    println!("fast free motion 0.1 s: relative energy drift {worst_fast:.2e} (E0 = {e0:.3e} J)");
    assert!(worst_fast < 1e-12, "{worst_fast:.3e}");
}

#[test]
fn power_balance_over_closed_loop_run() {
    // No friction: with tau held over each step, the work is exactly sum tau . dq, so
    // KE(t) - KE(0) must equal it up to the integration error.
    let p = no_friction(exact_sensing(PlantParams::default()));
    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    let mut plant = Plant::new(p).unwrap();
    let e0 = plant.kinetic_energy();
    let (mut work, mut worst, mut emax) = (0.0, 0.0_f64, 0.0_f64);
    for k in 0..650 {
        let t = k as f64 * H;
        let s = tr.sample(t).unwrap();
        let ks = plant.kinematics().checked_state(&s.x_ref).unwrap();
        let ff = required_force(&p, &ks, &s.xd, &s.xdd).unwrap();
        let tau = ff + KP * (s.q_ref - plant.q_measured()) + KD * (s.v_ref - plant.v_measured());
        let q_before = plant.q_true();
        plant.step(t, H, [tau.x, tau.y, tau.z]).unwrap();
        work += plant.applied_force().dot(&(plant.q_true() - q_before));
        let e = plant.kinetic_energy();
        emax = emax.max(e);
        worst = worst.max((e - e0 - work).abs());
    }
    println!(
        "power balance: max |dKE - W| = {worst:.2e} J (peak KE {emax:.3} J, relative {:.2e})",
        worst / emax
    );
    assert!(worst < 1e-8 * emax, "{worst:.3e}");
}

#[test]
fn encoder_quantization_and_velocity_modes() {
    let res = 1.5e-6;
    let mut p = PlantParams {
        sensing: Sensing {
            enc_res: res,
            velocity: VelocityMode::Differenced,
        },
        ..Default::default()
    };
    let mut diff = Plant::new(p).unwrap();
    p.sensing.velocity = VelocityMode::True;
    let mut truev = Plant::new(p).unwrap();
    let tau = [60.0, -40.0, 30.0];
    let mut q_prev = diff.q_measured();
    let mut max_err = 0.0_f64;
    let mut distinct = 0;
    for k in 0..50 {
        let t = k as f64 * H;
        diff.step(t, H, tau).unwrap();
        truev.step(t, H, tau).unwrap();
        let qm = diff.q_measured();
        for i in 0..3 {
            let counts = qm[i] / res;
            assert!(
                (counts - counts.round()).abs() < 1e-6,
                "not a whole count: {counts}"
            );
            max_err = max_err.max((qm[i] - diff.q_true()[i]).abs());
        }
        let v = (qm - q_prev) / H;
        assert_eq!(diff.v_measured(), v);
        assert_eq!(truev.v_measured(), truev.qd_true());
        if (diff.v_measured() - diff.qd_true()).amax() > 0.0 {
            distinct += 1;
        }
        q_prev = qm;
    }
    println!(
        "max |q_meas - q| = {max_err:.3e} m (half count {:.3e})",
        res / 2.0
    );
    assert!(max_err <= res / 2.0 * (1.0 + 1e-9));
    assert!(max_err > 0.1 * res, "quantization should be visible");
    assert!(distinct > 40);
    // Same physics in both sensing modes.
    assert_eq!(diff.pose(), truev.pose());
    // enc_res = 0: exact.
    let mut exact = Plant::new(exact_sensing(PlantParams::default())).unwrap();
    exact.step(0.0, H, tau).unwrap();
    assert_eq!(exact.q_measured(), exact.q_true());
}

#[test]
fn disturbance_pulse_does_the_expected_work() {
    // No friction, zero actuator force, start at rest: only the disturbance moves the plant.
    // Its work -F dq_k must appear as kinetic energy, which stays constant after the pulse.
    let mut p = no_friction(exact_sensing(PlantParams::default()));
    let (ts, dur, f) = (0.0123, 0.0207, 20.0);
    p.disturbance = Disturbance {
        axis: 2,
        force: f,
        start: ts,
        duration: dur,
    };
    let mut plant = Plant::new(p).unwrap();
    let x0 = plant.pose();
    plant.step(0.0, ts, [0.0; 3]).unwrap();
    assert_eq!(plant.pose(), x0, "nothing may happen before the pulse");
    let q_s = plant.q_true();
    plant.step(ts, dur, [0.0; 3]).unwrap();
    let q_e = plant.q_true();
    let ke = plant.kinetic_energy();
    let w = -f * (q_e[1] - q_s[1]);
    println!(
        "disturbance work {w:.6e} J, kinetic energy {ke:.6e} J, dq_2 = {:.3e} m",
        q_e[1] - q_s[1]
    );
    assert!(q_e[1] < q_s[1], "a positive force pushes axis 2 back");
    assert!((ke - w).abs() < 1e-9 * ke);
    let mut t = ts + dur;
    for _ in 0..20 {
        plant.step(t, H, [0.0; 3]).unwrap();
        t += H;
    }
    assert!((plant.kinetic_energy() - ke).abs() < 1e-9 * ke);
}

#[test]
fn disturbance_edges_inside_a_step_are_resolved() {
    // Pulse edges that fall inside communication steps give the same motion as steps that
    // end exactly at the edges.
    let mut p = exact_sensing(PlantParams::default());
    p.disturbance = Disturbance {
        axis: 3,
        force: 50.0,
        start: 0.01234,
        duration: 0.00456,
    };
    let tau = [30.0, -20.0, 10.0];
    let mut a = Plant::new(p).unwrap();
    for k in 0..30 {
        a.step(k as f64 * H, H, tau).unwrap();
    }
    let mut b = Plant::new(p).unwrap();
    let mut times = vec![0.0];
    for k in 1..=30 {
        times.push(k as f64 * H);
    }
    times.push(0.01234);
    times.push(0.01234 + 0.00456);
    times.sort_by(f64::total_cmp);
    for w in times.windows(2) {
        b.step(w[0], w[1] - w[0], tau).unwrap();
    }
    let d = (a.pose() - b.pose()).amax();
    println!("pulse edges inside steps vs at step ends: max pose difference {d:.2e}");
    assert!(d < 1e-11, "{d:.3e}");
    // And the pulse does something.
    let mut c = Plant::new(PlantParams {
        disturbance: Disturbance {
            axis: 0,
            ..p.disturbance
        },
        ..p
    })
    .unwrap();
    for k in 0..30 {
        c.step(k as f64 * H, H, tau).unwrap();
    }
    assert!((a.q_true()[2] - c.q_true()[2]) < -1e-6);
}

#[test]
fn disturbance_degrades_closed_loop_tracking_on_its_axis() {
    let base = PlantParams::default();
    let dist = PlantParams {
        disturbance: Disturbance {
            axis: 2,
            force: 100.0,
            start: 0.2,
            duration: 0.05,
        },
        ..base
    };
    let r0 = run_triangle(base, H, 0.35);
    let r1 = run_triangle(dist, H, 0.35);
    let before = r0.t.iter().position(|&t| t > 0.2).unwrap();
    assert_eq!(
        r0.poses[..before],
        r1.poses[..before],
        "identical before the disturbance"
    );
    let peak = |r: &Run, i: usize| {
        r.err[before..]
            .iter()
            .map(|e| e[i].abs())
            .fold(0.0, f64::max)
    };
    println!(
        "peak |e_2| after 0.2 s: {:.3e} m undisturbed, {:.3e} m with 100 N on axis 2 (axis 1: {:.3e} -> {:.3e})",
        peak(&r0, 1),
        peak(&r1, 1),
        peak(&r0, 0),
        peak(&r1, 0)
    );
    // Static deflection of the PD loop is F / Kp = 1 mm; the error must grow by a good part of it.
    assert!(peak(&r1, 1) > peak(&r0, 1) + 0.3 * 100.0 / KP);
}

#[test]
fn actuator_saturation() {
    let p = PlantParams::default();
    let mut a = Plant::new(p).unwrap();
    let mut b = Plant::new(p).unwrap();
    a.step(0.0, H, [1e6, -1e6, 5.0]).unwrap();
    b.step(
        0.0,
        H,
        [p.actuators.tau_max[0], -p.actuators.tau_max[1], 5.0],
    )
    .unwrap();
    assert_eq!(
        a.applied_force(),
        Vector3::new(p.actuators.tau_max[0], -p.actuators.tau_max[1], 5.0)
    );
    assert_eq!(a.pose(), b.pose());
}

#[test]
fn leaving_the_workspace_is_an_error_and_keeps_the_last_good_state() {
    let p = PlantParams::default();
    let mut plant = Plant::new(p).unwrap();
    let mut t = 0.0;
    let err = loop {
        match plant.step(t, H, [200.0, 200.0, -200.0]) {
            Ok(()) => t += H,
            Err(e) => break e,
        }
        assert!(t < 2.0, "expected to leave the workspace");
    };
    println!("error after {t:.3} s: {err}");
    let PlantError::Kinematics {
        t: t_fail,
        t_good,
        source,
    } = err
    else {
        panic!("{err:?}")
    };
    assert!(t_fail >= t && t_fail <= t + H + 1e-12);
    assert!(t_good >= t && t_good <= t_fail);
    assert!(source.leg().is_some() || matches!(source, KinematicsError::IllConditioned { .. }));
    let msg = err.to_string();
    assert!(msg.contains("pose") && msg.contains("t = "), "{msg}");
    // State is finite, consistent and at a checked pose.
    let s = *plant.state();
    assert!(s.to_array().iter().all(|v| v.is_finite()));
    assert_eq!(s.t, t_good);
    let ks = plant.kinematics().checked_state(&s.x).unwrap();
    assert_eq!(ks.q, s.q);
    // Invalid inputs are errors too.
    assert!(matches!(
        plant.step(t, 0.0, [0.0; 3]),
        Err(PlantError::InvalidInput { .. })
    ));
    assert!(matches!(
        plant.step(t, H, [f64::NAN, 0.0, 0.0]),
        Err(PlantError::InvalidInput { .. })
    ));
}

#[test]
fn state_save_restore_reproduces_the_run() {
    let mut plant = Plant::new(PlantParams::default()).unwrap();
    for k in 0..5 {
        plant.step(k as f64 * H, H, [50.0, 20.0, -30.0]).unwrap();
    }
    let saved = plant.state().to_array();
    let mut first = vec![];
    for k in 5..15 {
        plant.step(k as f64 * H, H, [-40.0, 10.0, 25.0]).unwrap();
        first.push(plant.state().to_array());
    }
    let restored = PlantState::from_slice(&saved).unwrap();
    assert_eq!(restored.to_array(), saved);
    plant.set_state(restored).unwrap();
    for (k, expect) in (5..15).zip(&first) {
        plant.step(k as f64 * H, H, [-40.0, 10.0, 25.0]).unwrap();
        assert_eq!(&plant.state().to_array(), expect);
    }
    assert!(PlantState::from_slice(&saved[..5]).is_none());
    plant.reset().unwrap();
    assert_eq!(plant.pose(), PlantParams::default().initial_pose);
    assert_eq!(plant.pose_velocity(), Vector3::zeros());
}

#[test]
fn communication_step_is_split_into_substeps() {
    // A step that is not a multiple of h_int (last substep shorter) agrees with the same
    // interval covered in two steps, and the time advances exactly.
    let p = exact_sensing(PlantParams::default());
    let tau = [80.0, -50.0, 20.0];
    let mut a = Plant::new(p).unwrap();
    a.step(0.0, 1.05e-3, tau).unwrap();
    let mut b = Plant::new(p).unwrap();
    b.step(0.0, 0.55e-3, tau).unwrap();
    b.step(0.55e-3, 0.5e-3, tau).unwrap();
    assert_eq!(a.state().t, 1.05e-3);
    // Different substep layouts: agreement to the RK4 truncation level (a skipped 0.05 ms
    // remainder would show as ~1e-6 m).
    let d = (a.pose() - b.pose()).amax();
    assert!(d < 1e-10, "{d:e}");
    // Steps shorter than h_int work too.
    let mut c = Plant::new(p).unwrap();
    for k in 0..21 {
        c.step(k as f64 * 0.05e-3, 0.05e-3, tau).unwrap();
    }
    assert!((c.pose() - a.pose()).amax() < 1e-10);
}

#[test]
fn a_huge_step_is_refused_at_once_and_changes_nothing() {
    let mut p = Plant::new(PlantParams::default()).unwrap();
    p.step(0.0, H, [10.0, 0.0, 0.0]).unwrap();
    let before = *p.state();
    let t0 = std::time::Instant::now();
    for h in [1e6, 1e300, 5.001] {
        let e = p.step(H, h, [0.0; 3]).unwrap_err();
        assert!(
            matches!(
                e,
                PlantError::TooManySubsteps {
                    limit: MAX_SUBSTEPS,
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("100000 substeps"), "{e}");
        assert_eq!(*p.state(), before, "a refused step changes nothing");
    }
    // The refusal is immediate (the substep loop of 1e6 s never started).
    assert!(t0.elapsed().as_secs_f64() < 0.1, "{:?}", t0.elapsed());
    // The longest allowed step (MAX_SUBSTEPS * h_int = 5 s) runs.
    let mut q = Plant::new(PlantParams::default()).unwrap();
    q.step(
        0.0,
        MAX_SUBSTEPS as f64 * prr::params::DEFAULT_H_INT,
        [0.0; 3],
    )
    .unwrap();
}

#[test]
fn longer_substeps_away_from_rest_cost_no_accuracy() {
    // The nominal plant's substeps (h_int near rest, up to h_max = 1 ms elsewhere) against
    // fixed substeps of h_int and of h_int / 2, on the closed-loop triangle with exact
    // sensing, at three communication steps: the longer substeps add less than 1e-9 m to the
    // integration error, which stays below 1e-6 m.
    let base = exact_sensing(PlantParams::nominal());
    assert!(base.h_max > base.h_int);
    for h in [0.25e-3, 1e-3, 2e-3] {
        let fixed = PlantParams { h_max: 0.0, ..base };
        let fine = run_triangle(
            PlantParams {
                h_int: base.h_int / 2.0,
                ..fixed
            },
            h,
            0.7,
        );
        let d_fixed = max_position_diff(&run_triangle(fixed, h, 0.7).poses, &fine.poses);
        let d_adaptive = max_position_diff(&run_triangle(base, h, 0.7).poses, &fine.poses);
        println!(
            "step {h:e} s: max |dp| vs fixed h_int / 2: fixed h_int {d_fixed:.3e} m, h_max {d_adaptive:.3e} m"
        );
        assert!(d_adaptive < 1e-6, "{d_adaptive:e}");
        assert!(
            (d_adaptive - d_fixed).abs() < 1e-9,
            "{d_adaptive:e} vs {d_fixed:e}"
        );
    }
}

#[test]
fn h_max_up_to_h_int_is_the_fixed_substep_bit_for_bit() {
    let base = PlantParams::nominal();
    let runs: Vec<Run> = [0.0, base.h_int]
        .map(|h_max| run_triangle(PlantParams { h_max, ..base }, H, 0.3))
        .into();
    assert_eq!(runs[0].poses, runs[1].poses);
    // And the longer substeps do change the bits (they are taken).
    let adaptive = run_triangle(base, H, 0.3);
    assert_ne!(adaptive.poses, runs[0].poses);
}
