//! The accuracy bound of the study's integration: the substeps that PrrTriangle.ssp binds
//! (systems/plant.ssv: `h_int` where a joint is near rest, up to `h_max` elsewhere) give the
//! triangle's platform position and joint positions within 1e-6 m of fixed substeps of
//! `h_int / 2`, for every controller, with the demo's 50 N load; and the longer substeps
//! cost no accuracy: the difference is that of fixed substeps of `h_int` to 1e-9 m.
//! Exact sensing (enc_res = 0, true velocities): with the 1.5 um encoder a state change of
//! 1e-7 m can move a count, and the count the controller sees is not an integration error.
use test_support::{artifacts, require};

use cosim::results::Results;
use cosim::ssp::ParameterValue;
use cosim::system::{Options, Prepared};
use prr_study::triangle::CONTROLLERS;

/// The triangle with exact sensing and the given substeps (`h_max` 0: fixed `h_int`).
fn run(p: &Prepared, set: &str, h_int: f64, h_max: f64) -> Results {
    let plant = |var: &str, v: String| ("plant".to_string(), var.to_string(), v);
    let opts = Options {
        stop: 0.7,
        overrides: vec![
            plant("h_int", format!("{h_int:?}")),
            plant("h_max", format!("{h_max:?}")),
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

const COLUMNS: [&str; 5] = [
    "plant.x",
    "plant.y",
    "plant.q_true_1",
    "plant.q_true_2",
    "plant.q_true_3",
];

/// Largest difference of `c` between two runs (m).
fn max_diff(a: &Results, b: &Results, c: &str) -> f64 {
    let (x, y) = (a.column(c).unwrap(), b.column(c).unwrap());
    x.iter()
        .zip(&y)
        .map(|(u, v)| (u - v).abs())
        .fold(0.0, f64::max)
}

fn bound_real(p: &Prepared, name: &str) -> f64 {
    let bound = p.system(None).unwrap().effective_parameters("plant");
    match bound.iter().find(|(n, _)| n == name) {
        Some((_, ParameterValue::Real(h))) => *h,
        other => panic!("PrrTriangle.ssp binds no Real plant.{name}: {other:?}"),
    }
}

#[test]
fn the_ssps_substeps_are_within_a_micrometre_of_half_as_long_fixed_ones() {
    let ssp = require!(artifacts::triangle_ssp());
    let p = Prepared::open(&ssp).unwrap();
    let (h, h_max) = (bound_real(&p, "h_int"), bound_real(&p, "h_max"));
    assert!(
        h_max > h,
        "the SSP binds h_max = {h_max} <= h_int = {h}: fixed substeps"
    );
    for set in CONTROLLERS {
        let ssp_run = run(&p, set, h, h_max);
        let (fixed, fine) = (run(&p, set, h, 0.0), run(&p, set, h / 2.0, 0.0));
        for c in COLUMNS {
            let d = max_diff(&ssp_run, &fine, c);
            let d_fixed = max_diff(&fixed, &fine, c);
            println!(
                "{set}: max |d {c}| against fixed h_int / 2: SSP (h_int = {h:e} s, h_max = {h_max:e} s) {d:.2e} m, fixed h_int {d_fixed:.2e} m"
            );
            assert!(
                d < 1e-6,
                "{set}: {c} differs by {d:e} m from fixed substeps of h_int / 2 = {} s",
                h / 2.0
            );
            assert!(
                (d - d_fixed).abs() < 1e-9,
                "{set}: {c}: the substeps of up to h_max = {h_max} s cost accuracy: {d:e} m against {d_fixed:e} m with fixed h_int"
            );
        }
    }
}
