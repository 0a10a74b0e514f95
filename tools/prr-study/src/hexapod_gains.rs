//! The hexapod's gain sets (systems/hexapod/<law>.ssv) follow their one stated rule
//! (docs/hexapod.md, "The system"): the P-R-R tuner's hand-picked start point of each law
//! (`tune::gains`, `tune::coupling_gains`), designed for a 5 kg axis (docs/study.md), with the
//! rates kept and every other gain scaled by m_leg / 5 kg, m_leg the mean effective mass of a
//! hexapod leg at home, `1 / (J M^-1 J^T)_ii`, computed here from `crates/hexapod`; `tau_max`
//! the plant's `f_max`.
use crate::tune::{coupling_gains, gains};
use hexapod::{LEGS, PlantParams, task_space};

/// The axis mass the start point was picked for (docs/study.md, "Fair tuning").
const M_AXIS: f64 = 5.0;

/// The start point's gains in 1/s: a bandwidth, kept as it is.
const RATES: [&str; 3] = ["Lambda", "Lambda_a", "beta"];

/// The mean effective leg mass at the home pose, kg.
fn effective_leg_mass() -> f64 {
    let p = PlantParams::default();
    let kin = hexapod::Kinematics::new(p.geometry, p.workspace);
    let ls = kin.checked_state(&p.initial_pose).unwrap();
    let ts = task_space(&ls, &p.inertia, &p.gravity, &nalgebra::Vector6::zeros());
    let mobility = ts.j * ts.m.try_inverse().unwrap() * ts.j.transpose();
    (0..LEGS).map(|i| 1.0 / mobility[(i, i)]).sum::<f64>() / LEGS as f64
}

/// The value of parameter `name` in the .ssv text (the first, for a family `name_1`).
fn value(ssv: &str, law: &str, name: &str) -> f64 {
    let key = format!("<ssv:Parameter name=\"{name}\">");
    let rest = ssv
        .split(&key)
        .nth(1)
        .unwrap_or_else(|| panic!("{law}.ssv: no {name}"));
    let v = rest
        .split("value=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    v.parse()
        .unwrap_or_else(|e| panic!("{law}.ssv: {name} = {v}: {e}"))
}

#[test]
fn the_hexapod_sets_are_the_start_points_scaled_to_the_leg_mass() {
    let m_leg = effective_leg_mass();
    // The sets state m_leg to 0.01 kg.
    let k = (m_leg * 100.0).round() / 100.0 / M_AXIS;
    eprintln!("m_leg = {m_leg:.4} kg, factor {k:.4}");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../systems/hexapod");
    let f_max = PlantParams::default().actuators.f_max[0];
    for law in ["synchronous", "pid", "adaptive"] {
        let ssv = std::fs::read_to_string(root.join(format!("{law}.ssv"))).unwrap();
        let mut all = gains(law).unwrap();
        if law == "synchronous" {
            all.extend(coupling_gains());
        }
        for g in all {
            let want = if RATES.contains(&g.name) {
                g.start
            } else {
                g.start * k
            };
            let names: Vec<String> = if g.per_joint {
                (1..=LEGS).map(|i| format!("{}_{i}", g.name)).collect()
            } else {
                vec![g.name.to_string()]
            };
            for n in names {
                let got = value(&ssv, law, &n);
                assert!(
                    (got - want).abs() <= 1e-9 * want,
                    "{law}.ssv: {n} = {got}, the rule gives {want}"
                );
            }
        }
        assert_eq!(value(&ssv, law, "tau_max"), f_max, "{law}.ssv: tau_max");
    }
}
