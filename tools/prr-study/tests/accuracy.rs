//! The accuracy bound of the study's integration substep: halving the `h_int` that
//! PrrTriangle.ssp binds (systems/plant.ssv) changes the triangle's platform position and
//! joint positions by less than 1e-6 m, for every controller, with the demo's 50 N load.
//! Exact sensing (enc_res = 0, true velocities): with the 1.5 um encoder a state change of
//! 1e-7 m can move a count, and the count the controller sees is not an integration error.
use test_support::{artifacts, require};

use cosim::results::Results;
use cosim::ssp::ParameterValue;
use cosim::system::{Options, Prepared};
use prr_study::triangle::CONTROLLERS;

fn run(p: &Prepared, set: &str, h_int: f64) -> Results {
    let plant = |var: &str, v: String| ("plant".to_string(), var.to_string(), v);
    let opts = Options {
        stop: 0.7,
        overrides: vec![
            plant("h_int", format!("{h_int:?}")),
            plant("enc_res", "0".into()),
            plant("vel_mode", "0".into()),
        ],
        ..Options::default()
    };
    let mut sim = p.simulation(&p.system(Some(set)).unwrap(), opts).unwrap();
    let (r, outcome) = sim.run_to_results();
    outcome.unwrap();
    r
}

#[test]
fn halving_the_ssps_h_int_changes_the_triangle_by_less_than_a_micrometre() {
    let ssp = require!(artifacts::triangle_ssp());
    let p = Prepared::open(&ssp).unwrap();
    let bound = p.system(None).unwrap().effective_parameters("plant");
    let h = match bound.iter().find(|(n, _)| n == "h_int") {
        Some((_, ParameterValue::Real(h))) => *h,
        other => panic!("PrrTriangle.ssp binds no Real plant.h_int: {other:?}"),
    };
    let columns = [
        "plant.x",
        "plant.y",
        "plant.q_true_1",
        "plant.q_true_2",
        "plant.q_true_3",
    ];
    for set in CONTROLLERS {
        let (a, b) = (run(&p, set, h), run(&p, set, h / 2.0));
        for c in columns {
            let (x, y) = (a.column(c).unwrap(), b.column(c).unwrap());
            let d = x
                .iter()
                .zip(&y)
                .map(|(u, v)| (u - v).abs())
                .fold(0.0, f64::max);
            println!("{set}: h_int = {h:e} s vs h_int / 2: max |d {c}| = {d:.2e} m");
            assert!(
                d < 1e-6,
                "{set}: {c} changes by {d:e} m when h_int = {h} s is halved"
            );
        }
    }
}
