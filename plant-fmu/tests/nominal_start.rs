//! The plant's start values are the nominal plant of the paper's experiment, the values of
//! `systems/plant.ssv` (so that a tool that reads no SSP, or applies one parameter set at most,
//! runs the same plant as `cosim`), and its whole-number parameters are Integers with min/max.
use ::PrrPlant::PrrPlant as PlantFmu;
use fmi2::{Model, VarType};

#[test]
fn the_start_values_are_the_shipped_plant_set() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../systems/plant.ssv");
    let xml = std::fs::read_to_string(&path).unwrap();
    let info = PlantFmu::info();
    let mut compared = 0;
    for chunk in xml.split("<ssv:Parameter name=\"").skip(1) {
        let name = chunk.split('"').next().unwrap();
        let value: f64 = chunk
            .split("value=\"")
            .nth(1)
            .and_then(|v| v.split('"').next())
            .unwrap()
            .parse()
            .unwrap();
        let v = info
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("plant.ssv: '{name}' is no variable of PrrPlant"));
        assert_eq!(
            v.start,
            Some(value),
            "plant.ssv: {name} = {value}, the start value is {:?} (prr::PlantParams::nominal)",
            v.start
        );
        compared += 1;
    }
    assert_eq!(compared, 6);
}

#[test]
fn no_enumerations_the_selectors_are_integers() {
    let info = PlantFmu::info();
    assert!(info.enum_types.is_empty());
    for name in ["vel_mode", "dist_axis"] {
        let v = info.variables.iter().find(|v| v.name == name).unwrap();
        assert_eq!(v.ty, VarType::Integer, "{name}");
        assert!(v.min.is_some() && v.max.is_some(), "{name}");
    }
    let vel = info
        .variables
        .iter()
        .find(|v| v.name == "vel_mode")
        .unwrap();
    assert!(vel.description.contains("0 = ") && vel.description.contains("1 = "));
}
