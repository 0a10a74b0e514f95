//! Issue 32, the hexapod's system: `cosim run` runs every hexapod SSP of `cargo xtask ssp`
//! (HexapodCircle, its FMI 3.0 form HexapodCircle3, each law) to the end in both loop orderings
//! (the default, ordered: no delay; `--method jacobi`: a one-step delay), with every leg
//! within a bound of its reference and no force near the actuators' limit (docs/hexapod.md,
//! "The system"). The FMI 3.0 runs give the FMI 2.0 runs' numbers bit for bit.
use super::fmi3_triangle::run;
use std::collections::BTreeMap;
use test_support::{artifacts, require};

/// The bound on the largest leg error |q_ref_i - q_true_i| of each law over the run, m: 1.25x
/// the largest measured over both orderings (synchronous 0.098 mm, pid 0.088 mm, adaptive
/// 0.171 mm, each in the one-step-delay run), rounded up to 0.01 mm. The runs are
/// deterministic, so the margin only absorbs small changes of the models. Measured against
/// it: the synchronous law without its mass feedforward (`KH_i` = 0) 0.137 mm, the PID without
/// its integral (`Ki_i` = 0) 0.175 mm, the rule's first candidate (the gains scaled to the
/// 73.4 kg diagonal of the leg-space inertia) 0.29-0.80 mm in a saturated limit cycle under the
/// delay; the adaptive law with its adaptation off (`Gamma_*` = 0) gives 0.173 mm, inside the
/// bound: in 1.5 s the untuned adaptation gains do almost nothing (docs/hexapod.md).
const LEG_ERROR_BOUND: [(&str, f64); 3] = [
    ("synchronous", 0.13e-3),
    ("pid", 0.11e-3),
    ("adaptive", 0.22e-3),
];

/// No force may come near the actuators' limit (2000 N, the controllers' `tau_max`): the
/// inverse dynamics of the path needs 253 N (docs/hexapod.md, The trajectory), the runs 281 N
/// at most; a loop driven into saturation reaches 2000 N.
const FORCE_BOUND: f64 = 1000.0;

/// The stop time of the systems (their DefaultExperiment): the 1.25 s circle and 0.25 s at rest.
const STOP: f64 = 1.5;

/// One run's columns by name, as raw bits.
type Columns = BTreeMap<String, Vec<u64>>;

/// Largest leg error (m) and largest force (N) of one run's columns.
fn leg_error_and_peak_force(cols: &Columns) -> (f64, f64) {
    let col = |name: String| -> Vec<f64> {
        let bits = cols
            .get(&name)
            .unwrap_or_else(|| panic!("no column {name}"));
        bits.iter().map(|b| f64::from_bits(*b)).collect()
    };
    let (mut err, mut force) = (0.0f64, 0.0f64);
    for i in 1..=6 {
        let (r, q) = (
            col(format!("trajectory.q_ref_{i}")),
            col(format!("plant.q_true_{i}")),
        );
        err = r.iter().zip(&q).fold(err, |m, (r, q)| m.max((r - q).abs()));
        force = col(format!("controller.tau_{i}"))
            .iter()
            .fold(force, |m, f| m.max(f.abs()));
    }
    (err, force)
}

/// Run the system `name` (FMI 2.0 `HexapodCircle` or 3.0 `HexapodCircle3`) for each law and
/// ordering; check the bounds; the results by (law, method).
fn run_each_law(name: &str) -> Option<BTreeMap<(String, String), Columns>> {
    let dir = tempfile::tempdir().unwrap();
    let mut out = BTreeMap::new();
    for (law, bound) in LEG_ERROR_BOUND {
        let file = if law == "synchronous" {
            name.to_string()
        } else {
            format!("{name}_{law}")
        };
        let ssp = artifacts::ssp(&file)?;
        for method in ["ordered", "jacobi"] {
            let args = [
                "--method",
                method,
                "--output",
                "plant.*,trajectory.q_ref*,controller.tau*",
            ];
            let cols = run(&ssp, &dir.path().join("out.csv"), &args);
            let t = f64::from_bits(*cols["time"].last().unwrap());
            assert!(
                (t - STOP).abs() < 1e-9,
                "{file}, {method}: ended at {t} s, not {STOP} s"
            );
            let (err, force) = leg_error_and_peak_force(&cols);
            eprintln!(
                "{file}, {method}: largest leg error {:.4} mm, peak force {force:.0} N",
                err * 1e3
            );
            assert!(
                err < bound,
                "{file}, {method}: leg error {err:e} m >= {bound:e} m"
            );
            assert!(
                force < FORCE_BOUND,
                "{file}, {method}: peak force {force} N"
            );
            out.insert((law.to_string(), method.to_string()), cols);
        }
    }
    Some(out)
}

#[test]
fn every_law_tracks_the_circle_in_both_orderings() {
    // The FMI 2.0 and 3.0 systems in two threads (each runs its six co-simulations in turn).
    let (two, three) = std::thread::scope(|s| {
        let two = s.spawn(|| run_each_law("HexapodCircle"));
        let three = s.spawn(|| run_each_law("HexapodCircle3"));
        (two.join().unwrap(), three.join().unwrap())
    });
    let (two, three) = (require!(two), require!(three));
    for (key, cols3) in &three {
        for name in [
            "plant.q_true_1",
            "plant.x",
            "plant.quat_x",
            "controller.tau_6",
        ] {
            assert!(
                two[key][name] == cols3[name],
                "{key:?}: {name} of the FMI 3.0 run differs from the FMI 2.0 run's"
            );
        }
    }
}
