//! The checked-in modelDescription/3.0/*.xml is what the table generates (`cargo xtask md`).
#[test]
fn checked_in_model_description_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let p = fmi3::description::checked_in_problems::<PrrTrajectory::fmu3::PrrTrajectory3>(&root);
    assert!(p.is_empty(), "{p:?}");
}
