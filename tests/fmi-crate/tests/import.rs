//! Cross-check `SyncController.fmu` with an independent FMI 2.0 importer: the
//! third-party `fmi` crate (crates.io, 0.8), which loads the shared library via
//! `libloading` and drives it through its own bindgen'd FMI 2.0 headers.
//!
//! Build the FMU first (`cargo xtask fmu` in the repository root), then:
//!
//! ```text
//! cd tests/fmi-crate && FMU_DIR=/path/to/target/fmu cargo test --release
//! ```

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement};
use fmi::traits::FmiImport;

/// `$FMU_DIR/SyncController.fmu`, `FMU_DIR` defaulting to `<repo>/target/fmu`.
fn fmu_path() -> PathBuf {
    let dir = std::env::var_os("FMU_DIR").map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu")
    });
    let path = dir.join("SyncController.fmu");
    assert!(
        path.is_file(),
        "{} not found: run `cargo xtask fmu` in the repository root first \
         (or point FMU_DIR at the directory holding SyncController.fmu)",
        path.display()
    );
    path
}

/// Value reference of `name`, checked to be of the expected kind (Real, else Integer).
fn vr(md: &Fmi2ModelDescription, name: &str, want_real: bool) -> u32 {
    let sv = md
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("model description: {e}"));
    match (&sv.elem, want_real) {
        (ScalarVariableElement::Real(_), true) | (ScalarVariableElement::Integer(_), false) => {}
        (elem, _) => panic!("{name}: unexpected type {elem:?}"),
    }
    sv.value_reference
}

#[test]
fn pid_step_through_fmi_crate() {
    let path = fmu_path();
    let import: Fmi2Import = fmi::import::from_path(&path)
        .unwrap_or_else(|e| panic!("fmi crate failed to load {}: {e}", path.display()));

    // --- 2. the model description as the fmi crate parsed it -----------------------------
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "SyncController");
    let cs = md.co_simulation.as_ref().expect("no <CoSimulation> element");
    assert_eq!(cs.model_identifier, "SyncController");
    assert!(md.model_exchange.is_none(), "SyncController is CS-only");
    for name in ["q_ref_1", "tau_1"] {
        md.model_variable_by_name(name)
            .unwrap_or_else(|_| panic!("variable {name} missing"));
    }
    assert_eq!(md.model_variable_by_name("q_ref_1").unwrap().causality, Causality::Input);
    assert_eq!(md.model_variable_by_name("tau_1").unwrap().causality, Causality::Output);

    let vr_law = vr(md, "law", false);
    let vr_gains: Vec<u32> = ["Kp_1", "Ki_1", "Kd_1"].iter().map(|n| vr(md, n, true)).collect();
    let vr_tau_1 = vr(md, "tau_1", true);
    let mut vr_in = Vec::new();
    let mut val_in = Vec::new();
    for j in 1..=3 {
        vr_in.push(vr(md, &format!("q_ref_{j}"), true));
        val_in.push(0.05);
        vr_in.push(vr(md, &format!("q_{j}"), true));
        val_in.push(if j == 1 { 0.049 } else { 0.05 });
        for v in ["v_ref", "v"] {
            vr_in.push(vr(md, &format!("{v}_{j}"), true));
            val_in.push(0.0);
        }
    }

    // --- 3. instantiate and run ------------------------------------------------------------
    let mut inst = import
        .instantiate_cs("fmi-crate-import-test", false, true)
        .expect("fmi2Instantiate failed");
    assert_eq!(inst.get_version(), "2.0");

    let h = 1e-3;
    inst.setup_experiment(None, 0.0, None).expect("fmi2SetupExperiment");
    inst.set_integer(&[vr_law], &[2]).expect("set law = pid");
    inst.set_real(&vr_gains, &[1000.0, 0.0, 0.0]).expect("set Kp_1/Ki_1/Kd_1");
    // Common::enter_initialization_mode is the bare fmi2EnterInitializationMode (the
    // FmiInstance trait's version would call fmi2SetupExperiment a second time).
    inst.enter_initialization_mode().expect("fmi2EnterInitializationMode");
    inst.exit_initialization_mode().expect("fmi2ExitInitializationMode");

    let mut tau = [f64::NAN];
    let mut t = 0.0;
    for step in 0..10 {
        inst.set_real(&vr_in, &val_in).expect("set inputs");
        inst.get_real(&[vr_tau_1], &mut tau).expect("get tau_1");
        assert!(
            (tau[0] - 1.0).abs() < 1e-12,
            "step {step}: tau_1 = {} != Kp_1 * (q_ref_1 - q_1) = 1000 * 0.001",
            tau[0]
        );
        inst.do_step(t, h, true).expect("fmi2DoStep");
        t += h;
    }
    inst.terminate().expect("fmi2Terminate");
    // fmi2FreeInstance runs in Instance's Drop.
}
