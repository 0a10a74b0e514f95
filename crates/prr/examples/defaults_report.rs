//! Prints the numbers behind the default parameters: joint ranges on the triangle for zero
//! stroke offsets (from which the offsets are chosen), singularity measures, peak joint
//! speeds/accelerations and the inverse-dynamics peak forces.
//!
//! `cargo run -p prr --release --example defaults_report`

use nalgebra::Vector3;
use prr::geometry::SymmetricDesign;
use prr::*;

fn main() {
    // 1. Zero offsets: where would q be?
    let design0 = SymmetricDesign {
        stroke_offset: [0.0; 3],
        ..Default::default()
    };
    let g0 = design0.geometry();
    let tp = TrajectoryParams {
        geometry: g0,
        ..Default::default()
    };
    let tr = Trajectory::new(tp).expect("trajectory");
    let n = 20000;
    let mut qmin = [f64::INFINITY; 3];
    let mut qmax = [f64::NEG_INFINITY; 3];
    for k in 0..=n {
        let t = tr.duration() * k as f64 / n as f64;
        let s = tr.sample(t).unwrap();
        for i in 0..3 {
            qmin[i] = qmin[i].min(s.q_ref[i]);
            qmax[i] = qmax[i].max(s.q_ref[i]);
        }
    }
    println!(
        "zero offsets: q range (mm): {:?}",
        (0..3)
            .map(|i| (qmin[i] * 1e3, qmax[i] * 1e3))
            .collect::<Vec<_>>()
    );
    println!(
        "offset for min q = 20 mm (mm): {:?}",
        (0..3).map(|i| (0.020 - qmin[i]) * 1e3).collect::<Vec<_>>()
    );

    // 2. Defaults.
    let pp = PlantParams::default();
    let tr = Trajectory::new(TrajectoryParams::default()).unwrap();
    let kin = Kinematics::new(pp.geometry, pp.limits);
    println!(
        "duration = {:.6} s, vertex times {:?}",
        tr.duration(),
        tr.vertex_times()
    );
    let mut qmin = [f64::INFINITY; 3];
    let (mut lg_min, mut c_min, mut c_max) = (f64::INFINITY, f64::INFINITY, 0.0_f64);
    let mut vmax = [0.0_f64; 3];
    let mut amax = [0.0_f64; 3];
    let mut fmax = [0.0_f64; 3];
    let mut fmech = [0.0_f64; 3];
    let mech = Inertia {
        m_act: [0.0; 3],
        ..pp.inertia
    };
    let pmech = PlantParams {
        inertia: mech,
        friction: Friction {
            fc: [0.0; 3],
            b: [0.0; 3],
            ..pp.friction
        },
        ..pp
    };
    for k in 0..=n {
        let t = tr.duration() * k as f64 / n as f64;
        let s = tr.sample(t).unwrap();
        let ks = kin.checked_state(&s.x_ref).unwrap();
        for i in 0..3 {
            qmin[i] = qmin[i].min(s.q_ref[i]);
            vmax[i] = vmax[i].max(s.v_ref[i].abs());
            amax[i] = amax[i].max(s.a_ref[i].abs());
        }
        let lg = ks.link_guide();
        lg_min = lg_min.min(lg.iter().cloned().fold(f64::INFINITY, f64::min));
        let c = ks.condition_with_leg(kin.r_p).0;
        c_min = c_min.min(c);
        c_max = c_max.max(c);
        let f = required_force(&pp, &ks, &s.xd, &s.xdd).unwrap();
        let fm = required_force(&pmech, &ks, &s.xd, &s.xdd).unwrap();
        for i in 0..3 {
            fmax[i] = fmax[i].max(f[i].abs());
            fmech[i] = fmech[i].max(fm[i].abs());
        }
    }
    println!("A = {:?}", pp.geometry.a);
    println!("c = {:?}", pp.geometry.c);
    println!("min q_ref (mm) = {:?}", qmin.map(|v| v * 1e3));
    println!("min link-guide = {lg_min:.4}, cond range = {c_min:.4} .. {c_max:.4}");
    println!("peak |v_ref| = {vmax:?} m/s, peak |a_ref| = {amax:?} m/s^2");
    println!("peak force (mechanism only, no friction) = {fmech:?} N");
    println!(
        "peak force (full) = {fmax:?} N, tau_max = {:?}",
        pp.actuators.tau_max
    );
    println!(
        "ratio = {:?}",
        (0..3)
            .map(|i| fmax[i] / pp.actuators.tau_max[i])
            .collect::<Vec<_>>()
    );
    let ks = kin
        .checked_state(&Vector3::new(0.0, 0.0, 44.3_f64.to_radians()))
        .unwrap();
    let js = joint_space(&ks, &mech, &Vector3::zeros()).unwrap();
    println!("H_m at home (mechanism only):\n{}", js.h);
}
