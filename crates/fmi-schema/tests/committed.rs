//! The committed modelDescriptions (`modelDescription/*.xml`, FMI 2.0, and
//! `modelDescription/3.0/*.xml`, FMI 3.0: what the exporters write) read and write back to the
//! same bytes.

use std::path::{Path, PathBuf};

use fmi_schema::{fmi2, fmi3};

fn committed(dir: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    files
}

#[test]
fn the_fmi2_descriptions_round_trip_byte_for_byte() {
    let files = committed("modelDescription");
    assert_eq!(files.len(), 8, "{files:?}");
    for p in files {
        let xml = std::fs::read_to_string(&p).unwrap();
        let md = fmi2::FmiModelDescription::from_xml(&xml)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert_eq!(md.fmi_version, "2.0");
        assert!(!md.model_variables.variables.is_empty());
        assert_eq!(md.to_xml().unwrap(), xml, "{}", p.display());
    }
}

#[test]
fn the_fmi3_descriptions_round_trip_byte_for_byte() {
    let files = committed("modelDescription/3.0");
    assert_eq!(files.len(), 5, "{files:?}");
    for p in files {
        let xml = std::fs::read_to_string(&p).unwrap();
        let md = fmi3::FmiModelDescription::from_xml(&xml)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert_eq!(md.fmi_version, "3.0");
        let written = md.to_xml().unwrap();
        if written != xml {
            let line = written
                .lines()
                .zip(xml.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            panic!(
                "{}: line {} differs:\nwritten:   {}\ncommitted: {}",
                p.display(),
                line + 1,
                written.lines().nth(line).unwrap_or(""),
                xml.lines().nth(line).unwrap_or("")
            );
        }
    }
}

#[test]
fn the_controller_reads_as_written() {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/3.0/SyncController.xml");
    let md = fmi3::FmiModelDescription::from_xml(&std::fs::read_to_string(p).unwrap()).unwrap();
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "SyncController");
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    let n = md.variable_by_vr(0).unwrap();
    assert_eq!(
        (n.name(), n.type_name(), n.causality()),
        ("n", "UInt64", "structuralParameter")
    );
    let fmi3::Variable::UInt64(n) = n else {
        panic!("{n:?}")
    };
    assert_eq!(
        (n.start.as_slice(), n.min, n.max),
        (&[3][..], Some(2), Some(16))
    );
    let q_ref = md.variable_by_name("q_ref").unwrap();
    assert_eq!(q_ref.dimensions(), &[fmi3::Dimension::ValueReference(0)]);
    assert_eq!(q_ref.start_values(), ["0.02"]);
    assert_eq!(q_ref.variability(), "continuous");
    // The selectors are Int32 with min/max, no Enumeration (docs/interop.md).
    assert!(
        md.type_definitions
            .as_ref()
            .is_none_or(|t| t.types.is_empty())
    );
    let law = md.variable_by_name("law").unwrap();
    assert!(matches!(law, fmi3::Variable::Int32(_)), "{law:?}");
    let s = &md.model_structure;
    assert_eq!(s.outputs.len(), 3);
    assert_eq!(s.outputs[1].dependencies, Some(vec![1, 4]));
    assert_eq!(s.initial_unknowns.len(), 3);
}
