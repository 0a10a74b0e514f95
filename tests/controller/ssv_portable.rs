//! The shipped parameter sets (`systems/*.ssv`) are portable and are the FMU's start values:
//! - every parameter names an Integer or Real variable of the controller (or the plant), in
//!   its element type and within its min/max. The selectors `law` and `coupling` are Integers:
//!   the Open Simulation Platform's masters drop Enumeration variables, and OMSimulator ignored
//!   `<ssv:Enumeration>` (docs/interop.md);
//! - each law's tuned gains in `synchronous.ssv`, `pid.ssv` and `adaptive.ssv` are the
//!   controller's start values, so that a tool that reads no SSP, or applies one set at most,
//!   runs the published gains (the plant's side: plant-fmu/tests/nominal_start.rs).
use ::SyncController::SyncController as Controller;
use fmi2::{Model, VarType};

/// `(parameter name, element, value)` of every `<ssv:Parameter>` in `xml`.
fn parameters(xml: &str) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    for chunk in xml.split("<ssv:Parameter name=\"").skip(1) {
        let name = chunk.split('"').next().unwrap().to_string();
        let body = &chunk[..chunk.find("</ssv:Parameter>").expect("closed Parameter")];
        let elem_at = body.find("<ssv:").expect("a value element");
        let elem: String = body[elem_at + 5..]
            .chars()
            .take_while(|c| c.is_alphanumeric())
            .collect();
        let value = body
            .split("value=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        out.push((name, elem, value.to_string()));
    }
    out
}

fn ssv(law: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("systems")
        .join(format!("{law}.ssv"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn shipped_parameter_sets_are_typed_and_in_range() {
    let info = Controller::info();
    for law in ["synchronous", "pid", "adaptive"] {
        let xml = ssv(law);
        assert!(
            !xml.contains("<ssv:Enumeration"),
            "{law}.ssv: no Enumeration"
        );
        for (name, elem, value) in parameters(&xml) {
            let v = info
                .variables
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("{law}.ssv: '{name}' is no variable of SyncController"));
            let want = match v.ty {
                VarType::Integer => "Integer",
                VarType::Real => "Real",
                t => panic!("{law}.ssv: '{name}' is a {t:?}, not Integer or Real"),
            };
            assert_eq!(elem, want, "{law}.ssv: {name}");
            let x: f64 = value.parse().unwrap();
            assert!(
                v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m),
                "{law}.ssv: {name} = {x} outside [{:?}, {:?}]",
                v.min,
                v.max
            );
        }
    }
}

#[test]
fn the_start_values_are_the_shipped_sets() {
    let info = Controller::info();
    let law = info.variables.iter().find(|v| v.name == "law").unwrap();
    for (k, set) in ["synchronous", "pid", "adaptive"].iter().enumerate() {
        let params = parameters(&ssv(set));
        let mut compared = 0;
        for (name, _, value) in &params {
            let x: f64 = value.parse().unwrap();
            if name == "law" {
                assert_eq!(x, (k + 1) as f64, "{set}.ssv selects its own law");
                continue;
            }
            let v = info.variables.iter().find(|v| &v.name == name).unwrap();
            assert_eq!(
                v.start,
                Some(x),
                "{set}.ssv: {name} = {x}, the start value is {:?}: make src/model.rs's defaults the shipped set",
                v.start
            );
            compared += 1;
        }
        assert!(compared >= 8, "{set}.ssv: only {compared} gains");
    }
    assert_eq!(law.start, Some(1.0), "the synchronous law is the default");
}
