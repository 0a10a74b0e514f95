//! The checked-in modelDescription/HexapodPlant.xml and modelDescription/3.0/HexapodPlant.xml
//! are what the table generates (`cargo xtask md`), and the table passes the adapter's checks.
use ::HexapodPlant::*;

#[test]
fn checked_in_model_descriptions_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let info = <HexapodPlant as fmu_core::Model>::info();
    let me = <HexapodPlant as fmu_core::Model>::model_exchange();
    let p = fmi2::description::check_table(&info, me.as_ref());
    assert!(p.is_empty(), "{p:#?}");
    let xml = std::fs::read_to_string(root.join("modelDescription/HexapodPlant.xml"));
    assert!(
        xml.ok().as_deref() == Some(fmi2::description::generate::<HexapodPlant>().as_str()),
        "modelDescription/HexapodPlant.xml is stale: run `cargo xtask md` and commit it"
    );
    let p = fmi3::description::checked_in_problems::<fmu3::HexapodPlant3>(&root);
    assert!(p.is_empty(), "{p:?}");
}

/// The parameters are the core's table, in its order, with its defaults.
#[test]
fn parameters_are_the_cores_table() {
    use hexapod::ParamTable;
    let info = <HexapodPlant as fmu_core::Model>::info();
    for (k, spec) in hexapod::PlantParams::specs().iter().enumerate() {
        let v = &info.variables[(vr::PARAMS as usize) + k];
        assert_eq!((v.name.as_str(), v.start), (spec.name, Some(spec.default)));
    }
    assert_eq!(hexapod::PlantParams::TABLE.len(), 130);
}
