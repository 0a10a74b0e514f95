//! The default geometry: construction from the notes' design numbers and the choice of the
//! stroke offsets (A_i shifted back along u_i).

use nalgebra::Vector3;
use prr::geometry::{DEFAULT_STROKE_OFFSET, SymmetricDesign, rot};
use prr::*;

#[test]
fn default_geometry_matches_the_design() {
    let d = SymmetricDesign::default();
    let g = Geometry::default();
    assert_eq!(g, d.geometry());
    let home = Vector3::new(0.0, 0.0, 44.3_f64.to_radians());
    for i in 0..3 {
        // Guide line i at distance h from the base centre.
        assert!((g.n(i).dot(&g.a[i]) + 0.25).abs() < 1e-15);
        // Vertices on the circumradius, pointing at their guides at home.
        assert!((g.c[i].norm() - 0.06).abs() < 1e-15);
        assert!((rot(home.z) * g.c[i] + 0.06 * g.n(i)).norm() < 1e-15);
        assert_eq!(g.l[i], 0.30);
        assert!((g.alpha[i].to_degrees() - [60.0, 180.0, 300.0][i]).abs() < 1e-12);
    }
    // With zero offsets q = 0 at home; with the defaults q_i = delta_i at home.
    let k0 = Kinematics::new(
        SymmetricDesign {
            stroke_offset: [0.0; 3],
            ..d
        }
        .geometry(),
        SingularityLimits::default(),
    );
    assert!(k0.ik(&home).unwrap().amax() < 1e-15);
    let k = Kinematics::new(g, SingularityLimits::default());
    let q = k.ik(&home).unwrap();
    for i in 0..3 {
        assert!((q[i] - DEFAULT_STROKE_OFFSET[i]).abs() < 1e-15);
    }
}

#[test]
fn stroke_offsets_give_20mm_clearance() {
    // Offsets = 20 mm minus the smallest q_i on the triangle with zero offsets, rounded up
    // to whole millimetres.
    let d = SymmetricDesign {
        stroke_offset: [0.0; 3],
        ..Default::default()
    };
    let tr = Trajectory::new(TrajectoryParams {
        geometry: d.geometry(),
        ..Default::default()
    })
    .unwrap();
    let mut qmin = [f64::INFINITY; 3];
    let mut qmax = [f64::NEG_INFINITY; 3];
    for i in 0..=20000 {
        let s = tr.sample(tr.duration() * i as f64 / 20000.0).unwrap();
        for j in 0..3 {
            qmin[j] = qmin[j].min(s.q_ref[j]);
            qmax[j] = qmax[j].max(s.q_ref[j]);
        }
    }
    let offsets = qmin.map(|q| ((0.020 - q) * 1e3).ceil() * 1e-3);
    println!(
        "zero-offset q range (mm): {:.2?} .. {:.2?}; offsets for 20 mm: {:.0?} mm",
        qmin.map(|v| v * 1e3),
        qmax.map(|v| v * 1e3),
        offsets.map(|v| v * 1e3)
    );
    for i in 0..3 {
        assert!(
            (offsets[i] - DEFAULT_STROKE_OFFSET[i]).abs() < 1e-12,
            "{offsets:?}"
        );
    }
}

#[test]
fn plant_and_trajectory_share_the_geometry_defaults() {
    assert_eq!(
        PlantParams::default().geometry,
        TrajectoryParams::default().geometry
    );
    let pv = PlantParams::default().to_values();
    let tv = TrajectoryParams::default().to_values();
    for i in 0..prr::params::GEOMETRY_PARAM_COUNT {
        assert_eq!(PlantParam::ALL[i].name(), TrajectoryParam::ALL[i].name());
        assert_eq!(PlantParam::ALL[i].unit(), TrajectoryParam::ALL[i].unit());
        assert_eq!(pv[i], tv[i]);
    }
    // Initial pose = first waypoint.
    let p = PlantParams::default();
    assert_eq!(p.initial_pose, TrajectoryParams::default().waypoints[0]);
}
