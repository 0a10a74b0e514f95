//! The shipped parameter sets (`systems/*.ssv`) are portable: enumeration parameters are
//! written as `<ssv:Integer>` with the item's value, never as `<ssv:Enumeration>` (which
//! OMSimulator ignores silently, so that `pid.ssv` ran the synchronous law, and which its
//! newest version refuses to parse). `cosim` reads both forms.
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

#[test]
fn shipped_parameter_sets_write_enumerations_as_integers() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("systems");
    let info = Controller::info();
    let mut enum_params = 0;
    for e in std::fs::read_dir(&dir).unwrap().flatten() {
        let path = e.path();
        if path.extension().is_none_or(|x| x != "ssv") {
            continue;
        }
        let xml = std::fs::read_to_string(&path).unwrap();
        assert!(
            !xml.contains("<ssv:Enumeration"),
            "{}: write enumeration parameters as <ssv:Integer value=\"N\"/>",
            path.display()
        );
        for (name, elem, value) in parameters(&xml) {
            let Some(v) = info.variables.iter().find(|v| v.name == name) else {
                continue; // a plant parameter
            };
            if let VarType::Enumeration(t) = v.ty {
                enum_params += 1;
                assert_eq!(elem, "Integer", "{}: {name}", path.display());
                let n: i32 = value.parse().unwrap();
                let ty = info.enum_types.iter().find(|e| e.name == t).unwrap();
                assert!(
                    ty.contains(n),
                    "{}: {name} = {n} is no item of {t}",
                    path.display()
                );
            }
        }
    }
    // controller and coupling in each of synchronous.ssv, pid.ssv, adaptive.ssv.
    assert_eq!(enum_params, 6);
}
