//! The paper's figures as PNG: three synthetic runs, files written, valid PNG of the expected
//! size and not blank; a missing column is an error naming it and the run.

use std::path::Path;

use prr_study::plots::{PlotError, write_figures};
use prr_study::triangle::Roles;

fn roles() -> Roles {
    Roles {
        trajectory: "trajectory".into(),
        controller: "controller".into(),
        plant: "plant".into(),
        axes: 3,
    }
}
use cosim::results::Results;

const COLUMNS: [&str; 17] = [
    "time",
    "trajectory.x_ref",
    "trajectory.y_ref",
    "trajectory.phi_ref",
    "trajectory.q_ref_1",
    "trajectory.q_ref_2",
    "trajectory.q_ref_3",
    "plant.x",
    "plant.y",
    "plant.phi",
    "plant.q_true_1",
    "plant.q_true_2",
    "plant.q_true_3",
    "controller.eps_1",
    "controller.eps_2",
    "controller.eps_3",
    "controller.tau_1",
];

/// A circle of radius 50 mm tracked with an error of amplitude `a` (m), decaying.
fn synthetic(a: f64, phase: f64, skip: Option<&str>) -> Results {
    let names: Vec<String> = COLUMNS
        .iter()
        .filter(|&&c| Some(c) != skip)
        .map(|c| c.to_string())
        .collect();
    let n = 2001;
    let mut r = Results::new(names.clone(), n);
    let w = 2.0 * std::f64::consts::PI;
    for k in 0..n {
        let t = k as f64 * 1e-3 * 2.0; // 0..4 s
        let e = a * (-t).exp() * (5.0 * t + phase).sin();
        let value = |name: &str| -> f64 {
            match name {
                "time" => t,
                "trajectory.x_ref" => 0.05 * (w * t / 4.0).cos(),
                "trajectory.y_ref" => 0.05 * (w * t / 4.0).sin(),
                "trajectory.phi_ref" => 0.1 * (w * t / 4.0).sin(),
                "plant.x" => 0.05 * (w * t / 4.0).cos() + e,
                "plant.y" => 0.05 * (w * t / 4.0).sin() - 0.5 * e,
                "plant.phi" => 0.1 * (w * t / 4.0).sin() + 2.0 * e,
                s if s.starts_with("trajectory.q_ref_") => 0.3 + 0.02 * (w * t / 4.0).sin(),
                s if s.starts_with("plant.q_true_") => {
                    let i: f64 = s[s.len() - 1..].parse().unwrap();
                    0.3 + 0.02 * (w * t / 4.0).sin() + e * i / 3.0
                }
                s if s.starts_with("controller.eps_") => {
                    let i: f64 = s[s.len() - 1..].parse().unwrap();
                    1e3 * e * (i - 2.0)
                }
                _ => 0.0,
            }
        };
        let row: Vec<f64> = names.iter().map(|c| value(c)).collect();
        r.push_row(&row);
    }
    r
}

/// Width and height from the IHDR chunk, after checking the PNG signature.
fn png_size(path: &Path) -> (u32, u32) {
    let b = std::fs::read(path).unwrap();
    assert!(b.len() > 33, "{}: too short for a PNG", path.display());
    assert_eq!(
        &b[..8],
        b"\x89PNG\r\n\x1a\n",
        "{}: not a PNG signature",
        path.display()
    );
    assert_eq!(
        &b[12..16],
        b"IHDR",
        "{}: first chunk is not IHDR",
        path.display()
    );
    let w = u32::from_be_bytes(b[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(b[20..24].try_into().unwrap());
    (w, h)
}

#[test]
fn writes_four_readable_figures() {
    let sync = synthetic(0.001, 0.0, None);
    let pid = synthetic(0.003, 1.0, None);
    let adaptive = synthetic(0.002, 2.0, None);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figures"); // created by write_figures
    let runs = [
        ("synchronous", &sync),
        ("pid", &pid),
        ("adaptive", &adaptive),
    ];
    let paths = write_figures(&runs, &roles(), &out).unwrap();

    let names: Vec<String> = paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "fig3_path.png",
            "fig4_joint_trajectories.png",
            "fig5_attitude_errors.png",
            "fig6_joint_errors.png",
            "fig7_sync_errors.png"
        ]
    );
    for p in &paths {
        assert!(
            p.starts_with(&out),
            "{} not in {}",
            p.display(),
            out.display()
        );
        assert!(p.is_file(), "{} missing", p.display());
        let expected = if p.ends_with("fig3_path.png") {
            (800, 800)
        } else {
            (1000, 800)
        };
        assert_eq!(png_size(p), expected, "{}", p.display());
        // A blank white PNG of this size compresses to a few KB; lines, text and legend do not.
        let len = std::fs::metadata(p).unwrap().len();
        assert!(
            len > 20_000,
            "{}: only {len} bytes, looks blank",
            p.display()
        );
    }

    // Writing again over the same files works (font registration is idempotent).
    let again = write_figures(&runs[..1], &roles(), &out).unwrap();
    assert_eq!(again, paths);

    // Keep a copy for looking at, when asked.
    if let Ok(keep) = std::env::var("COSIM_PLOTS_KEEP") {
        std::fs::create_dir_all(&keep).unwrap();
        let paths = write_figures(&runs, &roles(), Path::new(&keep)).unwrap();
        assert_eq!(paths.len(), 5);
    }
}

#[test]
fn missing_column_is_named() {
    let full = synthetic(0.001, 0.0, None);
    let lacking = synthetic(0.001, 0.0, Some("plant.q_true_2"));
    let dir = tempfile::tempdir().unwrap();
    let err = write_figures(
        &[("synchronous", &full), ("pid", &lacking)],
        &roles(),
        dir.path(),
    )
    .unwrap_err();
    match &err {
        PlotError::MissingColumn { run, column } => {
            assert_eq!(run, "pid");
            assert_eq!(column, "plant.q_true_2");
        }
        other => panic!("expected MissingColumn, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("plant.q_true_2") && msg.contains("pid"),
        "{msg}"
    );
    // Nothing is written when a run is incomplete.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);

    let err = write_figures(&[], &roles(), dir.path()).unwrap_err();
    assert!(matches!(err, PlotError::NoRuns), "{err:?}");
}
