//! Error behaviour: a reference near zero under the inverse-reference coupling, NaN inputs,
//! invalid parameters and overflow all give an `Err`, never a NaN, and never change state.

use sync_control::laws::*;

fn sync_p(coupling: SyncCoupling<3>) -> SyncParams<3> {
    SyncParams {
        coupling,
        beta: 0.5,
        lambda: 2.0,
        kh: [1.0; 3],
        kc: [4.0; 3],
        kr: [10.0; 3],
        keps: 0.5,
        delta_h: 0.2,
        delta_c: 0.3,
        sat_width: 0.0,
        tau_max: 0.0,
    }
}

fn pid_p(coupling: SyncCoupling<3>) -> PidParams<3> {
    PidParams {
        kp: [2.0; 3],
        ki: [1.0; 3],
        kd: [0.1; 3],
        tau_max: 0.0,
        coupling,
    }
}

fn ad_p(coupling: SyncCoupling<3>) -> AdaptiveParams<3> {
    AdaptiveParams {
        lambda: 2.0,
        ka: [2.0; 3],
        gamma: [1.0; 3],
        v_smooth: 0.01,
        tau_max: 0.0,
        coupling,
    }
}

fn signals() -> Signals<3> {
    Signals {
        q_ref: [0.05, 0.04, 0.06],
        v_ref: [0.1, -0.2, 0.4],
        a_ref: [1.0, 0.0, -2.0],
        q: [0.049, 0.041, 0.06],
        v: [0.2, -0.1, 0.3],
    }
}

/// Runs output and advance of all three laws; returns the errors (advance must leave the
/// state untouched when it fails).
fn all_laws(c: SyncCoupling<3>, x: &Signals<3>) -> [Result<LawOutput<3>, LawError>; 3] {
    let sp = sync_p(c);
    let mut ss = SyncState {
        integral: [0.1, -0.2, 0.1],
    };
    let keep = ss;
    let so = sync_output(&sp, &ss, x);
    if let Err(e) = sync_advance(&sp, &mut ss, x, 1e-3) {
        // (compare the messages: a NaN payload is never `==` to itself)
        assert_eq!(so.unwrap_err().to_string(), e.to_string());
        assert_eq!(ss, keep);
    }
    let pp = pid_p(c);
    let mut ps = PidState {
        integral: [0.1, 0.2, 0.3],
    };
    let keep = ps;
    let po = pid_output(&pp, &ps, x);
    if pid_advance(&pp, &mut ps, x, 1e-3).is_err() {
        assert_eq!(ps, keep);
    }
    let ap = ad_p(c);
    let mut a = AdaptiveState {
        theta: [[1.0, 2.0, 3.0]; 3],
    };
    let keep = a;
    let ao = adaptive_output(&ap, &a, x);
    if adaptive_advance(&ap, &mut a, x, 1e-3).is_err() {
        assert_eq!(a, keep);
    }
    [so, po, ao]
}

#[test]
fn reference_near_zero_is_an_error_for_every_law() {
    let mut x = signals();
    x.q_ref[1] = 4e-4;
    x.q[1] = 0.0;
    let c = SyncCoupling::inverse_reference(1e-3);
    for r in all_laws(c, &x) {
        assert_eq!(
            r.unwrap_err(),
            LawError::ReferenceNearZero {
                joint: 2,
                q_ref: 4e-4,
                q_ref_min: 1e-3
            }
        );
    }
    let msg = sync_output(&sync_p(c), &SyncState::default(), &x)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("joint 2"), "{msg}");
    assert!(msg.contains("away from q = 0"), "{msg}");
    assert!(msg.contains("coupling = constant"), "{msg}");
    assert!(msg.contains("lower q_ref_min"), "{msg}");
    // exactly zero, even with q_ref_min = 0
    x.q_ref[1] = 0.0;
    let c0 = SyncCoupling::inverse_reference(0.0);
    for r in all_laws(c0, &x) {
        assert!(matches!(
            r,
            Err(LawError::ReferenceNearZero { joint: 2, .. })
        ));
    }
    // the same signals are fine with a constant coupling
    for r in all_laws(SyncCoupling::constant([20.0; 3]), &x) {
        let o = r.unwrap();
        assert!(
            o.tau
                .iter()
                .chain(&o.eps)
                .chain(&o.e)
                .all(|v| v.is_finite())
        );
    }
}

#[test]
fn nan_input_gives_non_finite_error() {
    let c = SyncCoupling::inverse_reference(1e-3);
    for field in 0..5 {
        for joint in 0..3 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut x = signals();
                let slot = match field {
                    0 => &mut x.q_ref,
                    1 => &mut x.v_ref,
                    2 => &mut x.a_ref,
                    3 => &mut x.q,
                    _ => &mut x.v,
                };
                slot[joint] = bad;
                for r in all_laws(c, &x) {
                    match r {
                        Err(LawError::NonFinite { joint: j, .. }) => assert_eq!(j, joint + 1),
                        other => panic!("field {field} joint {joint} {bad}: {other:?}"),
                    }
                }
            }
        }
    }
    let mut x = signals();
    x.q[2] = f64::NAN;
    let e = sync_output(&sync_p(c), &SyncState::default(), &x).unwrap_err();
    assert_eq!(e.to_string(), "non-finite input q at joint 3: NaN");
}

#[test]
fn nan_state_and_parameters_give_errors() {
    let c = SyncCoupling::inverse_reference(1e-3);
    let x = signals();
    let st = SyncState {
        integral: [0.0, f64::NAN, 0.0],
    };
    assert!(matches!(
        sync_output(&sync_p(c), &st, &x),
        Err(LawError::NonFinite { joint: 2, .. })
    ));
    let mut a = AdaptiveState::default();
    a.theta[2][1] = f64::INFINITY;
    assert!(matches!(
        adaptive_output(&ad_p(c), &a, &x),
        Err(LawError::NonFinite { joint: 3, .. })
    ));
    let p = SyncParams {
        kr: [1.0, f64::NAN, 1.0],
        ..sync_p(c)
    };
    assert!(matches!(
        sync_output(&p, &SyncState::default(), &x),
        Err(LawError::InvalidParameter {
            name: "kr",
            joint: Some(2),
            ..
        })
    ));
    let p = SyncParams {
        beta: -1.0,
        ..sync_p(c)
    };
    assert!(sync_output(&p, &SyncState::default(), &x).is_err());
    let p = PidParams {
        tau_max: -1.0,
        ..pid_p(c)
    };
    assert!(pid_output(&p, &PidState::default(), &x).is_err());
    let p = SyncParams {
        coupling: SyncCoupling::constant([1.0, 0.0, 1.0]),
        ..sync_p(c)
    };
    assert!(matches!(
        sync_output(&p, &SyncState::default(), &x),
        Err(LawError::InvalidParameter {
            name: "s",
            joint: Some(2),
            ..
        })
    ));
}

#[test]
fn overflow_is_an_error_not_nan() {
    // q_ref = 1e-200 with q_ref_min = 0: s = 1e200, s' = -v/q^2 overflows.
    let mut x = signals();
    x.q_ref[0] = 1e-200;
    let c = SyncCoupling::inverse_reference(0.0);
    match sync_output(&sync_p(c), &SyncState::default(), &x) {
        Err(LawError::NonFinite { joint: 1, .. }) => {}
        other => panic!("{other:?}"),
    }
    // Huge but finite inputs: PID overflows in tau.
    let mut x = signals();
    x.q_ref[2] = 1e308;
    x.q[2] = -1e308;
    match pid_output(
        &pid_p(SyncCoupling::constant([1.0; 3])),
        &PidState::default(),
        &x,
    ) {
        Err(LawError::NonFinite { joint: 3, .. }) => {}
        other => panic!("{other:?}"),
    }
}

/// Wild inputs: every law either errors or returns only finite numbers.
#[test]
fn never_nan_out() {
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
        let mag = 10f64.powf(-300.0 + 600.0 * u); // 1e-300 .. 1e300
        if (seed >> 7) & 1 == 0 { mag } else { -mag }
    };
    let mut errs = 0;
    for k in 0..3000 {
        let x = Signals {
            q_ref: [rnd(), rnd(), rnd()],
            v_ref: [rnd(), rnd(), rnd()],
            a_ref: [rnd(), rnd(), rnd()],
            q: [rnd(), rnd(), rnd()],
            v: [rnd(), rnd(), rnd()],
        };
        let c = if k % 2 == 0 {
            SyncCoupling::inverse_reference(0.0)
        } else {
            SyncCoupling::constant([1e-3, 1.0, 1e3])
        };
        for r in all_laws(c, &x) {
            match r {
                Ok(o) => assert!(
                    o.tau
                        .iter()
                        .chain(&o.eps)
                        .chain(&o.e)
                        .all(|v| v.is_finite()),
                    "{o:?} for {x:?}"
                ),
                Err(_) => errs += 1,
            }
        }
    }
    assert!(errs > 0);
}
