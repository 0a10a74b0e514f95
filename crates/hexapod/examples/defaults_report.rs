//! Prints the numbers behind `DEFAULTS.md`: the joints, the home pose, the reflected
//! actuator masses, the static leg forces and the condition number at home.
//!
//! `cargo run -p hexapod --release --example defaults_report`

use hexapod::*;

fn main() {
    let p = PlantParams::default();
    let g = &p.geometry;
    for i in 0..LEGS {
        let (a, b) = (g.base_joints[i], g.platform_joints[i]);
        println!(
            "leg {}: a = ({:9.4}, {:9.4}, {:7.4}) mm, angle {:6.1} deg; b = ({:9.4}, {:9.4}, {:7.4}) mm, angle {:6.1} deg",
            i + 1,
            a.x * 1e3,
            a.y * 1e3,
            a.z * 1e3,
            a.y.atan2(a.x).to_degrees(),
            b.x * 1e3,
            b.y * 1e3,
            b.z * 1e3,
            b.y.atan2(b.x).to_degrees()
        );
    }
    let home = p.initial_pose;
    let kin = Kinematics::new(p.geometry, p.workspace);
    let ls = kin.checked_state(&home).unwrap();
    println!(
        "home: mass centre at z = {:.4} mm, leg length {:.4} mm, leg elevation {:.2} deg",
        home.p.z * 1e3,
        ls.l[0] * 1e3,
        ls.n[0].z.asin().to_degrees()
    );
    println!(
        "condition number at home: {:.3} (bound {})",
        ls.condition(kin.char_length),
        p.workspace.max_condition
    );
    println!(
        "m_act = {:?} kg",
        p.inertia.m_act.map(|m| (m * 100.0).round() / 100.0)
    );
    let f = static_forces(&ls, &p.inertia, &p.gravity).unwrap();
    println!(
        "static leg forces at home: {:.3} N ({:.2} % of f_max)",
        f[0],
        100.0 * f[0] / p.actuators.f_max[0]
    );
    leg_space_inertia(&ls, &p);
    let total = p.inertia.m_platform
        + p.inertia.m_cylinder.iter().sum::<f64>()
        + p.inertia.m_piston.iter().sum::<f64>();
    println!("moving mass (platform + 12 leg bodies): {total:.1} kg");
}

/// The inertia the legs' actuators see at home: the effective mass of leg i, the force on it
/// per acceleration of its length with the other actuators free, `1 / (J M^-1 J^T)_ii`
/// (Khatib's effective mass along the leg; the rule of the hexapod's gain sets, docs/hexapod.md
/// "The system"), and for comparison the diagonal of the leg-space inertia `J^-T M J^-1` (the
/// other legs held) and its eigenvalues.
fn leg_space_inertia(ls: &LegState, p: &PlantParams) {
    let ts = task_space(ls, &p.inertia, &p.gravity, &nalgebra::Vector6::zeros());
    let m_inv = ts.m.try_inverse().expect("M is positive definite");
    let mobility = ts.j * m_inv * ts.j.transpose();
    let effective: Vec<f64> = (0..LEGS).map(|i| 1.0 / mobility[(i, i)]).collect();
    let lambda = mobility.try_inverse().expect("home is not singular");
    let held: Vec<f64> = (0..LEGS).map(|i| lambda[(i, i)]).collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let mut eig: Vec<f64> = lambda.symmetric_eigenvalues().iter().copied().collect();
    eig.sort_by(f64::total_cmp);
    println!(
        "leg effective mass at home, 1 / (J M^-1 J^T)_ii (other actuators free): {:.2?} kg, mean {:.2} kg",
        effective,
        mean(&effective)
    );
    println!(
        "leg-space inertia J^-T M J^-1 at home: diagonal (other legs held) {:.2?} kg, mean {:.2} kg; eigenvalues {:.2?} kg",
        held,
        mean(&held),
        eig
    );
}
