//! The Modelica Reference FMUs' modelDescription.xml (FMI 2.0 and 3.0: Model Exchange and
//! Scheduled Execution parts, aliases, clocks, structural parameters, Binary and String start
//! values, comments) read without error, and what is read writes and reads back to the same
//! model. The archives come from `$REFERENCE_FMUS/<version>/*.fmu` (`cargo xtask
//! reference-fmus` builds them); each test skips with one line where they are absent.

use std::io::Read;
use std::path::{Path, PathBuf};

use fmi_schema::{fmi2, fmi3};

/// The archives of `$REFERENCE_FMUS/<version>`, sorted; None, with one line saying why, where
/// they were not built.
fn reference_fmus(version: &str) -> Option<Vec<PathBuf>> {
    let Some(dir) = std::env::var_os("REFERENCE_FMUS") else {
        eprintln!(
            "SKIPPED: REFERENCE_FMUS is not set (`cargo xtask reference-fmus` builds the Reference FMUs)"
        );
        return None;
    };
    let dir = Path::new(&dir).join(version);
    let mut fmus: Vec<PathBuf> = match std::fs::read_dir(&dir) {
        Ok(d) => d
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
            .collect(),
        Err(_) => Vec::new(),
    };
    if fmus.is_empty() {
        eprintln!(
            "SKIPPED: no FMUs in {} (`cargo xtask reference-fmus` builds the Reference FMUs)",
            dir.display()
        );
        return None;
    }
    fmus.sort();
    Some(fmus)
}

fn model_description(fmu: &Path) -> String {
    let file = std::fs::File::open(fmu).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    xml
}

fn name(fmu: &Path) -> String {
    fmu.file_stem().unwrap().to_string_lossy().into_owned()
}

#[test]
fn the_fmi2_reference_fmus_are_read() {
    let Some(fmus) = reference_fmus("2.0") else {
        return;
    };
    for fmu in &fmus {
        let md = fmi2::FmiModelDescription::from_xml(&model_description(fmu))
            .unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
        assert_eq!(md.fmi_version, "2.0", "{}", fmu.display());
        assert!(md.co_simulation.is_some(), "{}", fmu.display());
        assert!(
            md.model_variables
                .variables
                .iter()
                .all(|v| v.kind().is_some()),
            "{}: a variable without exactly one type element",
            fmu.display()
        );
        let again = fmi2::FmiModelDescription::from_xml(&md.to_xml().unwrap()).unwrap();
        assert_eq!(again, md, "{}", fmu.display());
    }
}

#[test]
fn the_fmi3_reference_fmus_are_read() {
    let Some(fmus) = reference_fmus("3.0") else {
        return;
    };
    for fmu in &fmus {
        let xml = model_description(fmu);
        let md = fmi3::FmiModelDescription::from_xml(&xml)
            .unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
        assert_eq!(md.fmi_version, "3.0", "{}", fmu.display());
        assert!(!md.instantiation_token.is_empty(), "{}", fmu.display());
        // Every variable element is read, none skipped.
        let elements = xml
            .split("<ModelVariables>")
            .nth(1)
            .and_then(|s| s.split("</ModelVariables>").next())
            .map_or(0, |s| {
                const TAGS: [&str; 15] = [
                    "Float32",
                    "Float64",
                    "Int8",
                    "UInt8",
                    "Int16",
                    "UInt16",
                    "Int32",
                    "UInt32",
                    "Int64",
                    "UInt64",
                    "Boolean",
                    "String",
                    "Binary",
                    "Enumeration",
                    "Clock",
                ];
                TAGS.iter()
                    .map(|t| s.matches(&format!("<{t} ")).count())
                    .sum()
            });
        assert_eq!(md.variables().len(), elements, "{}", fmu.display());
        let again = fmi3::FmiModelDescription::from_xml(&md.to_xml().unwrap()).unwrap();
        assert_eq!(again, md, "{}", fmu.display());

        match name(fmu).as_str() {
            "BouncingBall" => {
                let h = md.variable_by_name("h").unwrap();
                assert_eq!(h.aliases()[0].name, "h_ft");
                assert_eq!(h.aliases()[0].display_unit.as_deref(), Some("ft"));
                assert_eq!(h.declared_type(), Some("Position"));
                let types = &md.type_definitions.as_ref().unwrap().types;
                assert!(
                    matches!(&types[0], fmi3::TypeDefinition::Float64Type(t) if t.unit.as_deref() == Some("m"))
                );
                let s = &md.model_structure;
                assert_eq!(s.outputs[0].dependencies, Some(vec![]));
                assert_eq!(s.continuous_state_derivatives.len(), 2);
                assert_eq!(s.event_indicators.len(), 1);
                assert_eq!(
                    s.initial_unknowns[0].dependencies_kind.as_deref(),
                    Some(&["constant".to_string()][..])
                );
                let cs = md.co_simulation.as_ref().unwrap();
                assert_eq!(cs.fixed_internal_step_size, Some(1e-3));
                assert_eq!(cs.might_return_early_from_do_step, Some(true));
                assert!(md.model_exchange.is_some());
            }
            "Clocks" => {
                assert!(md.co_simulation.is_none());
                assert_eq!(
                    md.scheduled_execution.as_ref().unwrap().model_identifier,
                    "Clocks"
                );
                let c = md.variable_by_vr(1003).unwrap();
                let fmi3::Variable::Clock(c) = c else {
                    panic!("{c:?}")
                };
                assert_eq!(c.interval_variability.as_deref(), Some("countdown"));
                assert_eq!(c.clocks, [1001]);
                assert!(md.variable_by_vr(2007).unwrap().dimensions().is_empty());
            }
            "Feedthrough" => {
                let s = md.variable_by_name("String_input").unwrap();
                assert_eq!(s.start_values(), ["Set me!"]);
                let b = md.variable_by_name("Binary_input").unwrap();
                assert_eq!(
                    (b.type_name(), b.start_values()),
                    ("Binary", vec!["666f6f".to_string()])
                );
                let e = md.variable_by_name("Enumeration_input").unwrap();
                assert_eq!(
                    (e.declared_type(), e.start_values()),
                    (Some("Option"), vec!["1".to_string()])
                );
                assert_eq!(
                    md.variable_by_name("Boolean_input").unwrap().start_values(),
                    ["false"]
                );
                let types: Vec<&str> = md.variables().iter().map(|v| v.type_name()).collect();
                for t in [
                    "Float32", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
                    "UInt64",
                ] {
                    assert!(types.contains(&t), "{t} missing in {types:?}");
                }
            }
            "StateSpace" => {
                let a = md.variable_by_name("A").unwrap();
                assert_eq!(
                    a.dimensions(),
                    &[
                        fmi3::Dimension::ValueReference(2),
                        fmi3::Dimension::ValueReference(2)
                    ]
                );
                assert_eq!(a.start_values().len(), 9);
                assert_eq!(
                    md.variable_by_vr(1).unwrap().causality(),
                    "structuralParameter"
                );
            }
            _ => {}
        }
    }
}
