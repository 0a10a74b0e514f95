//! The flat parameter tables: exact FMU names, defaults, round trips and validation.

use prr::*;

#[test]
fn plant_parameter_names_are_exact() {
    let mut expect: Vec<String> = vec![];
    for i in 1..=3 {
        expect.push(format!("A_{i}_x"));
        expect.push(format!("A_{i}_y"));
    }
    for i in 1..=3 {
        expect.push(format!("alpha_{i}"));
    }
    for i in 1..=3 {
        expect.push(format!("c_{i}_x"));
        expect.push(format!("c_{i}_y"));
    }
    for g in ["l", "m_slider", "m_link", "J_link"] {
        for i in 1..=3 {
            expect.push(format!("{g}_{i}"));
        }
    }
    expect.push("m_platform".into());
    expect.push("J_platform".into());
    for g in ["m_act", "tau_max", "Fc", "b"] {
        for i in 1..=3 {
            expect.push(format!("{g}_{i}"));
        }
    }
    for n in [
        "v_s",
        "enc_res",
        "vel_mode",
        "dist_axis",
        "dist_force",
        "dist_start",
        "dist_duration",
        "x0",
        "y0",
        "phi0",
        "h_int",
        "h_max",
    ] {
        expect.push(n.into());
    }
    let names: Vec<&str> = PlantParam::ALL.iter().map(|p| p.name()).collect();
    assert_eq!(names, expect);
    assert_eq!(PlantParam::COUNT, 53);
    for (i, p) in PlantParam::ALL.iter().enumerate() {
        assert_eq!(p.index(), i);
        assert_eq!(PlantParam::from_name(p.name()), Some(*p));
        assert_eq!(PlantParam::from_index(i), Some(*p));
        assert!(!p.unit().is_empty() && !p.description().is_empty());
    }
    let tnames: Vec<&str> = TrajectoryParam::ALL[18..]
        .iter()
        .map(|p| p.name())
        .collect();
    assert_eq!(
        tnames,
        [
            "wp_1_x", "wp_1_y", "wp_1_phi", "wp_2_x", "wp_2_y", "wp_2_phi", "wp_3_x", "wp_3_y",
            "wp_3_phi", "v_max", "a_max"
        ]
    );
}

#[test]
fn specs_defaults_and_round_trip() {
    let d = PlantParams::default();
    let specs = PlantParams::specs();
    let v = d.to_values();
    for (s, x) in specs.iter().zip(v) {
        assert_eq!(s.default, x);
    }
    let spec = |n: &str| specs.iter().find(|s| s.name == n).unwrap().default;
    assert_eq!(spec("l_2"), 0.30);
    assert_eq!(spec("tau_max_3"), 1000.0);
    assert_eq!(spec("m_act_1"), 2.4);
    assert_eq!(spec("vel_mode"), 1.0);
    assert_eq!(spec("dist_axis"), 0.0);
    assert_eq!(spec("h_int"), 5e-5);
    assert!((spec("phi0").to_degrees() - 44.3).abs() < 1e-12);
    assert_eq!(PlantParams::from_values(&v).unwrap(), d);
    // Change a few values through the slice.
    let mut v2 = v;
    v2[PlantParam::Fc2.index()] = 7.0;
    v2[PlantParam::DistAxis.index()] = 3.0;
    v2[PlantParam::VelMode.index()] = 0.0;
    let p = PlantParams::from_values(&v2).unwrap();
    assert_eq!(p.friction.fc[1], 7.0);
    assert_eq!(p.disturbance.axis, 3);
    assert_eq!(p.sensing.velocity, VelocityMode::True);
    // By name.
    let p = PlantParams::from_fn(|n| if n == "m_link_3" { 0.25 } else { spec(n) }).unwrap();
    assert_eq!(p.inertia.m_link[2], 0.25);
    let t = TrajectoryParams::default();
    assert_eq!(TrajectoryParams::from_values(&t.to_values()).unwrap(), t);
    assert_eq!(
        TrajectoryParams::specs()[TrajectoryParam::VMax.index()].default,
        0.3
    );
}

#[test]
fn invalid_values_are_rejected() {
    let v = PlantParams::default().to_values();
    let bad = |id: PlantParam, x: f64| {
        let mut w = v;
        w[id.index()] = x;
        PlantParams::from_values(&w)
    };
    assert!(bad(PlantParam::DistAxis, 4.0).is_err());
    assert!(bad(PlantParam::DistAxis, 1.5).is_err());
    assert!(bad(PlantParam::VelMode, 2.0).is_err());
    assert!(bad(PlantParam::MPlatform, 0.0).is_err());
    assert!(bad(PlantParam::MSlider2, -1.0).is_err());
    assert!(bad(PlantParam::HInt, 0.0).is_err());
    assert!(bad(PlantParam::VS, 0.0).is_err());
    assert!(bad(PlantParam::L1, 0.0).is_err());
    assert!(bad(PlantParam::TauMax1, f64::NAN).is_err());
    assert!(bad(PlantParam::EncRes, -1e-6).is_err());
    assert!(matches!(
        PlantParams::from_values(&v[..10]),
        Err(ParamError::WrongLength { .. })
    ));
    let mut p = PlantParams::default();
    assert_eq!(p.set_by_name("nope", 1.0), Err(ParamError::UnknownName));
    let err = bad(PlantParam::DistAxis, 4.0).unwrap_err();
    assert!(err.to_string().contains("dist_axis"), "{err}");
    // An initial pose outside the workspace: Plant::new fails with a kinematics error.
    let mut w = v;
    w[PlantParam::X0.index()] = 0.4;
    let p = PlantParams::from_values(&w).unwrap();
    assert!(matches!(Plant::new(p), Err(PlantError::Kinematics { .. })));
}

#[test]
fn every_parameter_has_a_range_that_holds_its_default() {
    for s in PlantParams::specs()
        .iter()
        .chain(TrajectoryParams::specs().iter())
    {
        assert!(
            s.min.is_finite() && s.max.is_finite() && s.min < s.max,
            "{}: [{}, {}]",
            s.name,
            s.min,
            s.max
        );
        assert!(
            (s.min..=s.max).contains(&s.default),
            "{}: default {} outside [{}, {}]",
            s.name,
            s.default,
            s.min,
            s.max
        );
    }
}

#[test]
fn values_outside_their_range_are_rejected_with_the_range_named() {
    let v = PlantParams::default().to_values();
    let bad = |id: PlantParam, x: f64| {
        let mut w = v;
        w[id.index()] = x;
        PlantParams::from_values(&w).unwrap_err()
    };
    // The tiny h_int (the next step never returned) and the slow 1e-9 s.
    for h_int in [1e-300, 1e-9, 0.02] {
        let e = bad(PlantParam::HInt, h_int);
        assert!(
            matches!(e, ParamError::OutOfRange { name: "h_int", .. }),
            "{e}"
        );
        assert!(e.to_string().contains("[1e-6, 0.01]"), "{e}");
    }
    // The longest substep: not negative, not NaN, at most 10 ms.
    for h_max in [-1e-3, f64::NAN, 0.02] {
        let e = bad(PlantParam::HMax, h_max);
        assert!(
            matches!(e, ParamError::OutOfRange { name: "h_max", .. }),
            "{e}"
        );
    }
    // A denormal encoder resolution (it gave q = inf at initialization).
    for enc in [1e-320, 5e-10] {
        let e = bad(PlantParam::EncRes, enc);
        assert!(e.to_string().contains("enc_res"), "{e}");
    }
    assert!(
        PlantParams::from_values(&{
            let mut w = v;
            w[PlantParam::EncRes.index()] = 0.0;
            w
        })
        .is_ok(),
        "0 = exact measurement stays allowed"
    );
    for (id, x) in [
        (PlantParam::MPlatform, 1e-300),
        (PlantParam::JPlatform, 5e-324),
        (PlantParam::VS, 1e-310),
        (PlantParam::TauMax2, 1e-320),
        (PlantParam::L3, 1e-308),
        (PlantParam::Fc1, 1e9),
        (PlantParam::X0, 1e300),
        (PlantParam::DistStart, f64::INFINITY),
    ] {
        let e = bad(id, x);
        assert!(
            matches!(e, ParamError::OutOfRange { name, .. } if name == id.name()),
            "{e}"
        );
    }
    let t = TrajectoryParams::default().to_values();
    for (id, x) in [
        (TrajectoryParam::VMax, 1e-320),
        (TrajectoryParam::AMax, 0.0),
        (TrajectoryParam::Wp2Phi, 1e3),
    ] {
        let mut w = t;
        w[id.index()] = x;
        let e = TrajectoryParams::from_values(&w).unwrap_err();
        assert!(e.to_string().contains(id.name()), "{e}");
    }
}
