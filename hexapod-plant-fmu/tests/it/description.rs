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

/// systems/hexapod/plant.ssv, the nominal plant of the hexapod's system, is the plant's start
/// values: a master that applies only the named law set (Ecos) runs the same plant as cosim
/// (docs/hexapod.md, "The system").
#[test]
fn the_systems_plant_set_is_the_start_values() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../systems/hexapod/plant.ssv");
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let info = <HexapodPlant as fmu_core::Model>::info();
    let mut compared = 0;
    for chunk in xml.split("<ssv:Parameter name=\"").skip(1) {
        let name = chunk.split('"').next().unwrap();
        let text = chunk
            .split("value=\"")
            .nth(1)
            .and_then(|v| v.split('"').next())
            .unwrap();
        let value = match text {
            "false" => 0.0,
            "true" => 1.0,
            t => t
                .parse::<f64>()
                .unwrap_or_else(|e| panic!("plant.ssv: {name} = {t}: {e}")),
        };
        let v = info
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("plant.ssv: '{name}' is no variable of HexapodPlant"));
        assert_eq!(
            v.start,
            Some(value),
            "plant.ssv: {name}, the start value is {:?}",
            v.start
        );
        compared += 1;
    }
    assert_eq!(compared, 3);
}
