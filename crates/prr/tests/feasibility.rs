//! Feasibility of the paper's trajectory with the default actuators: the inverse dynamics
//! (all seven bodies, reflected actuator inertia, friction) along the default triangle stays
//! within 70 % of tau_max on every axis.

use nalgebra::Vector3;
use prr::*;

fn peak_forces(p: &PlantParams) -> [f64; 3] {
    let tr = Trajectory::new(TrajectoryParams {
        geometry: p.geometry,
        ..Default::default()
    })
    .unwrap();
    let kin = Kinematics::new(p.geometry, p.limits);
    let mut peak = [0.0_f64; 3];
    let n = 20000;
    for i in 0..=n {
        let t = tr.duration() * i as f64 / n as f64;
        let s = tr.sample(t).unwrap();
        let ks = kin.checked_state(&s.x_ref).unwrap();
        let f: Vector3<f64> = required_force(p, &ks, &s.xd, &s.xdd).unwrap();
        for j in 0..3 {
            peak[j] = peak[j].max(f[j].abs());
        }
    }
    peak
}

#[test]
fn default_trajectory_is_feasible_with_margin() {
    let p = PlantParams::default();
    let peak = peak_forces(&p);
    let ratio: Vec<f64> = (0..3).map(|i| peak[i] / p.actuators.tau_max[i]).collect();
    let mech = PlantParams {
        inertia: Inertia {
            m_act: [0.0; 3],
            ..p.inertia
        },
        friction: Friction {
            fc: [0.0; 3],
            b: [0.0; 3],
            ..p.friction
        },
        ..p
    };
    let peak_mech = peak_forces(&mech);
    println!(
        "peak forces {:.1?} N (tau_max {:?} N, use {:.1?} %); mechanism only, no friction: {:.1?} N",
        peak,
        p.actuators.tau_max,
        ratio.iter().map(|r| r * 100.0).collect::<Vec<_>>(),
        peak_mech
    );
    for r in ratio {
        assert!(r <= 0.70, "trajectory needs {:.1} % of tau_max", r * 100.0);
    }
    // The actuator inertia dominates: most of the force is not the mechanism's.
    for i in 0..3 {
        assert!(peak[i] > 2.0 * peak_mech[i]);
    }
}

#[test]
fn paper_motor_reflected_inertia_would_be_infeasible() {
    // Notes: a 140 kg reflected inertia per axis (large rotor on the 6 mm lead) needs several
    // times the force such a motor gives; with the default force limit it is far beyond it.
    let p = PlantParams::default();
    let heavy = PlantParams {
        inertia: Inertia {
            m_act: [140.0; 3],
            ..p.inertia
        },
        ..p
    };
    let peak = peak_forces(&heavy);
    println!("peak forces with m_act = 140 kg: {peak:.0?} N");
    assert!(peak.iter().all(|&f| f > 10.0 * p.actuators.tau_max[0]));
}
