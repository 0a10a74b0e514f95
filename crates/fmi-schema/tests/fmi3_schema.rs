//! The FMI 3.0 types on hand-written documents: tolerant reading, the errors that name the
//! variable, and what the writer makes of every element kind.

use fmi_schema::fmi3::{self, Dimension, FmiModelDescription, Variable};

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}" vendor:x="1" xmlns:vendor="urn:v">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="1" futureFlag="true">
    <Annotations><Annotation type="tool"><x/></Annotation></Annotations>
  </CoSimulation>
  <TypeDefinitions>
    <Float64Type name="Position" unit="m" max="INF"/>
    <FutureType name="F"/>
    <EnumerationType name="E"><Item name="a" value="1"/><Item name="b" value="-2" description="bee"/></EnumerationType>
  </TypeDefinitions>
  <ModelVariables>
    <Float64 name="x" valueReference="1" declaredType="Position" start="1 2e0 -INF" futureAttr="2"><Dimension start="3"/><Annotations/></Float64>
    <FutureVariable name="f" valueReference="2"/>
    <String name="s" valueReference="3" causality="parameter" variability="fixed"><Dimension start="2"/><Start value="a &amp; b"/><Start value=""/></String>
    <Boolean name="b" valueReference="4" start="1 false"><Dimension valueReference="5"/></Boolean>
    <UInt32 name="k" valueReference="5" causality="structuralParameter" variability="fixed" start="2"/>
    <Enumeration name="e" valueReference="6" declaredType="E" start="-2"/>
    <Clock name="c" valueReference="7" causality="input" intervalVariability="constant" intervalDecimal="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
  <Annotations/>
</fmiModelDescription>
"#;

#[test]
fn unknown_elements_and_attributes_are_skipped() {
    let md = FmiModelDescription::from_xml(XML).unwrap();
    assert_eq!(md.variables().len(), 6);
    let names: Vec<&str> = md.variables().iter().map(Variable::name).collect();
    assert_eq!(names, ["x", "s", "b", "k", "e", "c"]);
    let types = &md.type_definitions.as_ref().unwrap().types;
    let names: Vec<&str> = types.iter().map(fmi3::TypeDefinition::name).collect();
    assert_eq!(names, ["Position", "E"]);
    assert_eq!(
        md.co_simulation
            .unwrap()
            .can_handle_variable_communication_step_size,
        Some(true)
    );
}

#[test]
fn values_lists_and_children_are_read_in_their_types() {
    let md = FmiModelDescription::from_xml(XML).unwrap();
    let Some(Variable::Float64(x)) = md.variable_by_name("x") else {
        panic!()
    };
    assert_eq!(x.start, [1.0, 2.0, f64::NEG_INFINITY]);
    assert_eq!(x.dimensions, [Dimension::Start(3)]);
    assert_eq!(x.variability(), "continuous");
    let s = md.variable_by_name("s").unwrap();
    assert_eq!(s.start_values(), ["a & b", ""]);
    let b = md.variable_by_vr(4).unwrap();
    assert_eq!(b.start_values(), ["true", "false"]);
    assert_eq!((b.causality(), b.variability()), ("local", "discrete"));
    assert_eq!(b.dimensions(), [Dimension::ValueReference(5)]);
    assert_eq!(md.variable_by_vr(6).unwrap().start_values(), ["-2"]);
    let Some(Variable::Clock(c)) = md.variable_by_vr(7) else {
        panic!()
    };
    assert_eq!(c.interval_decimal, Some(0.5));
    assert!(md.variable_by_vr(7).unwrap().dimensions().is_empty());
    assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![]));
    assert_eq!(md.model_structure.initial_unknowns[0].dependencies, None);
}

#[test]
fn what_is_read_is_written_in_the_standards_form_and_reads_back() {
    let md = FmiModelDescription::from_xml(XML).unwrap();
    let xml = md.to_xml().unwrap();
    for s in [
        r#"<Float64Type name="Position" unit="m" max="INF"/>"#,
        r#"<Float64 name="x" valueReference="1" declaredType="Position" start="1 2 -INF">"#,
        r#"<Dimension start="3"/>"#,
        r#"<Start value="a &amp; b"/>"#,
        r#"<Boolean name="b" valueReference="4" start="true false">"#,
        r#"<Dimension valueReference="5"/>"#,
        r#"<Output valueReference="1" dependencies=""/>"#,
        r#"<InitialUnknown valueReference="1"/>"#,
        r#"<Item name="b" value="-2" description="bee"/>"#,
    ] {
        assert!(xml.contains(s), "{s} missing in\n{xml}");
    }
    assert!(
        !xml.contains("Future") && !xml.contains("Annotations"),
        "{xml}"
    );
    assert_eq!(FmiModelDescription::from_xml(&xml).unwrap(), md);
}

#[test]
fn a_bad_dimension_is_an_error_naming_its_variable() {
    let bad = |from: &str, to: &str| {
        let xml = XML.replace(from, to);
        assert_ne!(xml, XML);
        FmiModelDescription::from_xml(&xml).unwrap_err().to_string()
    };
    assert_eq!(
        bad(r#"<Dimension start="3"/>"#, r#"<Dimension start="x"/>"#),
        "modelDescription.xml could not be parsed: variable 'x': bad <Dimension start=\"x\">"
    );
    assert!(
        bad(
            r#"<Dimension valueReference="5"/>"#,
            r#"<Dimension valueReference="-1"/>"#
        )
        .ends_with("variable 'b': bad <Dimension valueReference=\"-1\">")
    );
    assert!(
        bad(r#"<Dimension start="2"/>"#, r#"<Dimension/>"#)
            .ends_with("variable 's': a <Dimension> needs exactly one of start and valueReference")
    );
}

#[test]
fn a_bad_value_is_an_error() {
    for (from, to) in [
        (r#"start="1 2e0 -INF""#, r#"start="1 two""#),
        (
            r#"name="k" valueReference="5""#,
            r#"name="k" valueReference="five""#,
        ),
        (r#"start="1 false""#, r#"start="yes""#),
    ] {
        let xml = XML.replacen(from, to, 1);
        assert_ne!(xml, XML);
        assert!(FmiModelDescription::from_xml(&xml).is_err(), "{to}");
    }
}
