//! The SSD / SSV XML documents as serde structs (quick-xml), and their conversion to and from
//! the data model.
//!
//! Reading matches local names (quick-xml drops namespace prefixes), so `ssd:`, another prefix or
//! a default namespace all work; the root element's namespace is checked separately. Unknown
//! attributes and elements (`ssc:Annotations`, geometry, vendor extensions) are ignored.
//! Writing uses the prefixes `ssd:`, `ssc:`, `ssv:` declared on the root element, in the element
//! order of the SSP 1.0 XSDs.

use serde::{Deserialize, Serialize};

use super::SspError;
use super::model::*;
use fmi_schema::xs_double;

/// XML namespace of SSP 1.0 System Structure Description (`.ssd`) elements (`ssd:`).
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// XML namespace of SSP 1.0 common elements (`ssc:`), e.g. `ssc:Real`.
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// XML namespace of SSP 1.0 parameter value files (`.ssv`, `ssv:`).
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The SSP version this implementation reads and writes.
pub const SSP_VERSION: &str = "1.0";
const GENERATION_TOOL: &str = concat!("cosim (Rust) ", env!("CARGO_PKG_VERSION"));

// ---------------------------------------------------------------------------------------------
// SSD

#[derive(Debug, Serialize, Deserialize, Default)]
struct SsdXml {
    #[serde(
        rename = "@xmlns:ssd",
        skip_deserializing,
        skip_serializing_if = "Option::is_none"
    )]
    xmlns_ssd: Option<&'static str>,
    #[serde(
        rename = "@xmlns:ssc",
        skip_deserializing,
        skip_serializing_if = "Option::is_none"
    )]
    xmlns_ssc: Option<&'static str>,
    #[serde(
        rename = "@xmlns:ssv",
        skip_deserializing,
        skip_serializing_if = "Option::is_none"
    )]
    xmlns_ssv: Option<&'static str>,
    #[serde(rename = "@version", default)]
    version: String,
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    description: Option<String>,
    #[serde(
        rename = "@generationTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    generation_tool: Option<String>,
    #[serde(rename(serialize = "ssd:System", deserialize = "System"))]
    system: SystemXml,
    #[serde(
        rename(serialize = "ssd:DefaultExperiment", deserialize = "DefaultExperiment"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    default_experiment: Option<DefaultExperimentXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct DefaultExperimentXml {
    #[serde(
        rename = "@startTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    start_time: Option<f64>,
    #[serde(
        rename = "@stopTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    stop_time: Option<f64>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct SystemXml {
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    description: Option<String>,
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    connectors: Option<ConnectorsXml>,
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    parameter_bindings: Option<ParameterBindingsXml>,
    #[serde(
        rename(serialize = "ssd:Elements", deserialize = "Elements"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    elements: Option<ElementsXml>,
    #[serde(
        rename(serialize = "ssd:Connections", deserialize = "Connections"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    connections: Option<ConnectionsXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ElementsXml {
    #[serde(rename = "$value", default)]
    items: Vec<ElementXml>,
}

/// The `xs:choice` of `ssd:Elements` (interleaved in any order).
#[derive(Debug, Serialize, Deserialize)]
enum ElementXml {
    #[serde(rename(serialize = "ssd:Component", deserialize = "Component"))]
    Component(ComponentXml),
    #[serde(rename(serialize = "ssd:System", deserialize = "System"))]
    System(Box<SystemXml>),
    #[serde(rename(
        serialize = "ssd:SignalDictionaryReference",
        deserialize = "SignalDictionaryReference"
    ))]
    SignalDictionaryReference(NamedXml),
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct NamedXml {
    #[serde(rename = "@name", default)]
    name: String,
}

/// An element whose contents are ignored (only its presence matters).
#[derive(Debug, Serialize, Deserialize, Default)]
struct PresentXml {}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ComponentXml {
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    description: Option<String>,
    #[serde(rename = "@type", skip_serializing_if = "Option::is_none", default)]
    component_type: Option<String>,
    #[serde(rename = "@source", default)]
    source: String,
    #[serde(
        rename = "@implementation",
        skip_serializing_if = "Option::is_none",
        default
    )]
    implementation: Option<String>,
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    connectors: Option<ConnectorsXml>,
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    parameter_bindings: Option<ParameterBindingsXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ConnectorsXml {
    #[serde(
        rename(serialize = "ssd:Connector", deserialize = "Connector"),
        default
    )]
    connectors: Vec<ConnectorXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ConnectorXml {
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    description: Option<String>,
    #[serde(rename = "@kind", default)]
    kind: String,
    #[serde(
        rename(serialize = "ssc:Real", deserialize = "Real"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    real: Option<RealTypeXml>,
    #[serde(
        rename(serialize = "ssc:Integer", deserialize = "Integer"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    integer: Option<PresentXml>,
    #[serde(
        rename(serialize = "ssc:Boolean", deserialize = "Boolean"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    boolean: Option<PresentXml>,
    #[serde(
        rename(serialize = "ssc:String", deserialize = "String"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    string: Option<PresentXml>,
    #[serde(
        rename(serialize = "ssc:Enumeration", deserialize = "Enumeration"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    enumeration: Option<NamedXml>,
    #[serde(
        rename(serialize = "ssc:Binary", deserialize = "Binary"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    binary: Option<BinaryTypeXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct RealTypeXml {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    unit: Option<String>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct BinaryTypeXml {
    #[serde(
        rename = "@mime-type",
        skip_serializing_if = "Option::is_none",
        default
    )]
    mime_type: Option<String>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParameterBindingsXml {
    #[serde(
        rename(serialize = "ssd:ParameterBinding", deserialize = "ParameterBinding"),
        default
    )]
    bindings: Vec<ParameterBindingXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParameterBindingXml {
    #[serde(rename = "@type", skip_serializing_if = "Option::is_none", default)]
    binding_type: Option<String>,
    #[serde(rename = "@source", skip_serializing_if = "Option::is_none", default)]
    source: Option<String>,
    #[serde(
        rename = "@sourceBase",
        skip_serializing_if = "Option::is_none",
        default
    )]
    source_base: Option<String>,
    #[serde(rename = "@prefix", skip_serializing_if = "Option::is_none", default)]
    prefix: Option<String>,
    #[serde(
        rename(serialize = "ssd:ParameterValues", deserialize = "ParameterValues"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    values: Option<ParameterValuesXml>,
    #[serde(rename = "ParameterMapping", skip_serializing, default)]
    mapping: Option<PresentXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParameterValuesXml {
    #[serde(
        rename(serialize = "ssv:ParameterSet", deserialize = "ParameterSet"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    set: Option<ParameterSetXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ConnectionsXml {
    #[serde(
        rename(serialize = "ssd:Connection", deserialize = "Connection"),
        default
    )]
    connections: Vec<ConnectionXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ConnectionXml {
    #[serde(
        rename = "@startElement",
        skip_serializing_if = "Option::is_none",
        default
    )]
    start_element: Option<String>,
    #[serde(rename = "@startConnector", default)]
    start_connector: String,
    #[serde(
        rename = "@endElement",
        skip_serializing_if = "Option::is_none",
        default
    )]
    end_element: Option<String>,
    #[serde(rename = "@endConnector", default)]
    end_connector: String,
    #[serde(
        rename(
            serialize = "ssc:LinearTransformation",
            deserialize = "LinearTransformation"
        ),
        skip_serializing_if = "Option::is_none",
        default
    )]
    linear: Option<LinearXml>,
    #[serde(rename = "BooleanMappingTransformation", skip_serializing, default)]
    boolean_mapping: Option<PresentXml>,
    #[serde(rename = "IntegerMappingTransformation", skip_serializing, default)]
    integer_mapping: Option<PresentXml>,
    #[serde(rename = "EnumerationMappingTransformation", skip_serializing, default)]
    enumeration_mapping: Option<PresentXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct LinearXml {
    #[serde(
        rename = "@factor",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    factor: Option<f64>,
    #[serde(
        rename = "@offset",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    offset: Option<f64>,
}

// ---------------------------------------------------------------------------------------------
// SSV

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParameterSetXml {
    #[serde(
        rename = "@xmlns:ssv",
        skip_deserializing,
        skip_serializing_if = "Option::is_none"
    )]
    xmlns_ssv: Option<&'static str>,
    #[serde(
        rename = "@xmlns:ssc",
        skip_deserializing,
        skip_serializing_if = "Option::is_none"
    )]
    xmlns_ssc: Option<&'static str>,
    #[serde(rename = "@version", default)]
    version: String,
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    description: Option<String>,
    #[serde(
        rename = "@generationTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    generation_tool: Option<String>,
    #[serde(
        rename(serialize = "ssv:Parameters", deserialize = "Parameters"),
        default
    )]
    parameters: ParametersXml,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParametersXml {
    #[serde(
        rename(serialize = "ssv:Parameter", deserialize = "Parameter"),
        default
    )]
    parameters: Vec<ParameterXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ParameterXml {
    #[serde(rename = "@name", default)]
    name: String,
    #[serde(
        rename(serialize = "ssv:Real", deserialize = "Real"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    real: Option<ValueXml>,
    #[serde(
        rename(serialize = "ssv:Integer", deserialize = "Integer"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    integer: Option<ValueXml>,
    #[serde(
        rename(serialize = "ssv:Boolean", deserialize = "Boolean"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    boolean: Option<ValueXml>,
    #[serde(
        rename(serialize = "ssv:String", deserialize = "String"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    string: Option<ValueXml>,
    #[serde(
        rename(serialize = "ssv:Enumeration", deserialize = "Enumeration"),
        skip_serializing_if = "Option::is_none",
        default
    )]
    enumeration: Option<ValueXml>,
    #[serde(rename = "Binary", skip_serializing, default)]
    binary: Option<PresentXml>,
}

#[derive(Debug, Serialize, Deserialize, Default)]
struct ValueXml {
    #[serde(rename = "@value", default)]
    value: Option<String>,
}

// ---------------------------------------------------------------------------------------------
// Reading

/// Check the root element's local name and namespace before deserializing (quick-xml's serde
/// layer ignores namespaces).
fn check_root(xml: &str, what: &str, local: &str, ns: &str) -> Result<(), SspError> {
    use quick_xml::events::Event;
    use quick_xml::name::ResolveResult;
    let mut reader = quick_xml::NsReader::from_str(xml);
    loop {
        let (res, event) = reader.read_resolved_event().map_err(|e| SspError::Parse {
            what: what.into(),
            message: e.to_string(),
        })?;
        match event {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.local_name().as_ref().to_string();
                let found_ns = match res {
                    ResolveResult::Bound(n) => n.as_ref().to_string(),
                    _ => String::new(),
                };
                if name != local || found_ns != ns {
                    return Err(SspError::Parse {
                        what: what.into(),
                        message: format!(
                            "root element is <{name}> in namespace '{found_ns}', expected <{local}> in namespace '{ns}'"
                        ),
                    });
                }
                return Ok(());
            }
            Event::Eof => {
                return Err(SspError::Parse {
                    what: what.into(),
                    message: "no root element".into(),
                });
            }
            _ => {}
        }
    }
}

fn parse_err(what: &str, message: impl Into<String>) -> SspError {
    SspError::Parse {
        what: what.into(),
        message: message.into(),
    }
}

fn check_version(what: &str, version: &str) -> Result<(), SspError> {
    // XSD pattern 1[.][0-9]+(-.*)?
    let ok = version
        .strip_prefix("1.")
        .map(|rest| {
            let digits = rest.split('-').next().unwrap_or("");
            !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit())
        })
        .unwrap_or(false);
    if ok {
        Ok(())
    } else {
        Err(parse_err(
            what,
            format!("version '{version}' is not an SSP 1.x version"),
        ))
    }
}

/// Parse a `SystemStructure.ssd`. Source bindings are not resolved (see `SspArchive`).
pub fn parse_ssd(xml: &str, what: &str) -> Result<System, SspError> {
    super::wellformed::check(xml, what)?;
    check_root(xml, what, "SystemStructureDescription", NS_SSD)?;
    let doc: SsdXml = quick_xml::de::from_str(xml).map_err(|e| parse_err(what, e.to_string()))?;
    check_version(what, &doc.version)?;
    let mut system = system_from_xml(doc.system, what)?;
    if system.description.is_none() {
        system.description = doc.description;
    }
    system.default_experiment = doc.default_experiment.map(|d| DefaultExperiment {
        start_time: d.start_time,
        stop_time: d.stop_time,
    });
    Ok(system)
}

fn system_from_xml(x: SystemXml, what: &str) -> Result<System, SspError> {
    let mut components = Vec::new();
    for item in x.elements.map(|e| e.items).unwrap_or_default() {
        match item {
            ElementXml::Component(c) => components.push(component_from_xml(c, what)?),
            ElementXml::System(s) => {
                return Err(SspError::Unsupported(format!(
                    "{what}: sub-system '{}' in system '{}' (only flat systems of FMU components are supported)",
                    s.name, x.name
                )));
            }
            ElementXml::SignalDictionaryReference(r) => {
                return Err(SspError::Unsupported(format!(
                    "{what}: signal dictionary reference '{}' in system '{}'",
                    r.name, x.name
                )));
            }
        }
    }
    let connections = x
        .connections
        .map(|c| c.connections)
        .unwrap_or_default()
        .into_iter()
        .map(|c| connection_from_xml(c, what))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(System {
        connectors: connectors_from_xml(x.connectors, what, &x.name)?,
        parameter_bindings: bindings_from_xml(x.parameter_bindings, what, &x.name)?,
        name: x.name,
        description: x.description,
        components,
        connections,
        default_experiment: None,
    })
}

fn component_from_xml(c: ComponentXml, what: &str) -> Result<Component, SspError> {
    if c.name.is_empty() {
        return Err(parse_err(what, "a Component has no name"));
    }
    if c.source.is_empty() {
        return Err(parse_err(
            what,
            format!("component '{}' has no source", c.name),
        ));
    }
    Ok(Component {
        connectors: connectors_from_xml(c.connectors, what, &c.name)?,
        parameter_bindings: bindings_from_xml(c.parameter_bindings, what, &c.name)?,
        component_type: c.component_type.unwrap_or_else(|| FMU_MIME_TYPE.into()),
        implementation: c.implementation.filter(|i| i != "any"),
        description: c.description,
        source: c.source,
        name: c.name,
    })
}

fn connectors_from_xml(
    x: Option<ConnectorsXml>,
    what: &str,
    owner: &str,
) -> Result<Vec<Connector>, SspError> {
    x.map(|c| c.connectors)
        .unwrap_or_default()
        .into_iter()
        .map(|c| {
            let kind = ConnectorKind::parse(&c.kind).ok_or_else(|| {
                parse_err(
                    what,
                    format!("{owner}.{}: unknown connector kind '{}'", c.name, c.kind),
                )
            })?;
            let mut types = Vec::new();
            if let Some(r) = c.real {
                types.push(ConnectorType::Real { unit: r.unit });
            }
            if c.integer.is_some() {
                types.push(ConnectorType::Integer);
            }
            if c.boolean.is_some() {
                types.push(ConnectorType::Boolean);
            }
            if c.string.is_some() {
                types.push(ConnectorType::String);
            }
            if let Some(e) = c.enumeration {
                types.push(ConnectorType::Enumeration { name: e.name });
            }
            if let Some(b) = c.binary {
                types.push(ConnectorType::Binary {
                    mime_type: b.mime_type,
                });
            }
            if types.len() > 1 {
                return Err(parse_err(
                    what,
                    format!("{owner}.{}: connector has several type elements", c.name),
                ));
            }
            Ok(Connector {
                name: c.name,
                kind,
                connector_type: types.pop(),
                description: c.description,
            })
        })
        .collect()
}

fn bindings_from_xml(
    x: Option<ParameterBindingsXml>,
    what: &str,
    owner: &str,
) -> Result<Vec<ParameterBinding>, SspError> {
    x.map(|b| b.bindings)
        .unwrap_or_default()
        .into_iter()
        .map(|b| {
            if let Some(t) = &b.binding_type {
                if t != PARAMETER_SET_MIME_TYPE {
                    return Err(SspError::Unsupported(format!(
                        "{what}: {owner}: parameter binding of type '{t}' (only {PARAMETER_SET_MIME_TYPE})"
                    )));
                }
            }
            if b.source_base.as_deref().is_some_and(|s| s != "SSD") {
                return Err(SspError::Unsupported(format!(
                    "{what}: {owner}: parameter binding with sourceBase='component'"
                )));
            }
            if b.mapping.is_some() {
                return Err(SspError::Unsupported(format!(
                    "{what}: {owner}: parameter binding with a ParameterMapping"
                )));
            }
            let inline = b.values.and_then(|v| v.set);
            if b.source.is_some() && inline.is_some() {
                return Err(parse_err(
                    what,
                    format!("{owner}: a parameter binding has both a source and inline ParameterValues"),
                ));
            }
            let values = inline.map(|s| parameter_set_from_xml(s, what)).transpose()?;
            Ok(ParameterBinding { source: b.source, prefix: b.prefix.unwrap_or_default(), values })
        })
        .collect()
}

fn connection_from_xml(c: ConnectionXml, what: &str) -> Result<Connection, SspError> {
    let conn = Connection {
        start_element: c.start_element.filter(|s| !s.is_empty()),
        start_connector: c.start_connector,
        end_element: c.end_element.filter(|s| !s.is_empty()),
        end_connector: c.end_connector,
        linear_transformation: c.linear.map(|l| LinearTransformation {
            factor: l.factor.unwrap_or(1.0),
            offset: l.offset.unwrap_or(0.0),
        }),
    };
    if conn.start_connector.is_empty() || conn.end_connector.is_empty() {
        return Err(parse_err(
            what,
            format!("connection {conn}: startConnector and endConnector are required"),
        ));
    }
    if c.boolean_mapping.is_some() || c.integer_mapping.is_some() || c.enumeration_mapping.is_some()
    {
        return Err(SspError::Unsupported(format!(
            "{what}: connection {conn}: mapping transformations (only LinearTransformation)"
        )));
    }
    Ok(conn)
}

/// Parse an `.ssv` document.
pub fn parse_ssv(xml: &str, what: &str) -> Result<ParameterSet, SspError> {
    super::wellformed::check(xml, what)?;
    check_root(xml, what, "ParameterSet", NS_SSV)?;
    let doc: ParameterSetXml =
        quick_xml::de::from_str(xml).map_err(|e| parse_err(what, e.to_string()))?;
    parameter_set_from_xml(doc, what)
}

fn parameter_set_from_xml(x: ParameterSetXml, what: &str) -> Result<ParameterSet, SspError> {
    check_version(what, &x.version)?;
    let set_name = x.name;
    let parameters = x
        .parameters
        .parameters
        .into_iter()
        .map(|p| {
            let ctx = || format!("parameter '{}' of set '{}'", p.name, set_name);
            let value = |v: &ValueXml| {
                v.value
                    .clone()
                    .ok_or_else(|| parse_err(what, format!("{}: no value", ctx())))
            };
            let mut values = Vec::new();
            if let Some(v) = &p.real {
                let s = value(v)?;
                let x =
                    xs_double::parse(&s).map_err(|e| parse_err(what, format!("{}: {e}", ctx())))?;
                values.push(ParameterValue::Real(x));
            }
            if let Some(v) = &p.integer {
                let s = value(v)?;
                let i = s.trim().parse::<i64>().map_err(|e| {
                    parse_err(what, format!("{}: '{s}' is not an integer: {e}", ctx()))
                })?;
                values.push(ParameterValue::Integer(i));
            }
            if let Some(v) = &p.boolean {
                let s = value(v)?;
                let b = match s.trim() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    t => {
                        return Err(parse_err(
                            what,
                            format!("{}: '{t}' is not an xs:boolean", ctx()),
                        ));
                    }
                };
                values.push(ParameterValue::Boolean(b));
            }
            if let Some(v) = &p.string {
                values.push(ParameterValue::String(value(v)?));
            }
            if let Some(v) = &p.enumeration {
                values.push(ParameterValue::Enumeration(value(v)?.trim().to_string()));
            }
            if p.binary.is_some() {
                return Err(SspError::Unsupported(format!(
                    "{what}: {}: Binary parameter values",
                    ctx()
                )));
            }
            match values.len() {
                1 => Ok((p.name.clone(), values.pop().unwrap())),
                0 => Err(parse_err(
                    what,
                    format!("{}: no value element (Real, Integer, ...)", ctx()),
                )),
                _ => Err(parse_err(
                    what,
                    format!("{}: several value elements", ctx()),
                )),
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ParameterSet {
        name: set_name,
        description: x.description,
        parameters,
    })
}

// ---------------------------------------------------------------------------------------------
// Writing

fn serialize_root<T: Serialize>(value: &T, root: &str, what: &str) -> Result<String, SspError> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some(root)).map_err(|e| {
        SspError::Write {
            what: what.into(),
            message: e.to_string(),
        }
    })?;
    ser.indent(' ', 2);
    value.serialize(ser).map_err(|e| SspError::Write {
        what: what.into(),
        message: e.to_string(),
    })?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

fn connectors_to_xml(cs: &[Connector]) -> Option<ConnectorsXml> {
    if cs.is_empty() {
        return None;
    }
    Some(ConnectorsXml {
        connectors: cs
            .iter()
            .map(|c| {
                let mut x = ConnectorXml {
                    name: c.name.clone(),
                    description: c.description.clone(),
                    kind: c.kind.as_str().into(),
                    ..Default::default()
                };
                match &c.connector_type {
                    None => {}
                    Some(ConnectorType::Real { unit }) => {
                        x.real = Some(RealTypeXml { unit: unit.clone() })
                    }
                    Some(ConnectorType::Integer) => x.integer = Some(PresentXml {}),
                    Some(ConnectorType::Boolean) => x.boolean = Some(PresentXml {}),
                    Some(ConnectorType::String) => x.string = Some(PresentXml {}),
                    Some(ConnectorType::Enumeration { name }) => {
                        x.enumeration = Some(NamedXml { name: name.clone() })
                    }
                    Some(ConnectorType::Binary { mime_type }) => {
                        x.binary = Some(BinaryTypeXml {
                            mime_type: mime_type.clone(),
                        })
                    }
                }
                x
            })
            .collect(),
    })
}

fn bindings_to_xml(bs: &[ParameterBinding]) -> Option<ParameterBindingsXml> {
    if bs.is_empty() {
        return None;
    }
    Some(ParameterBindingsXml {
        bindings: bs
            .iter()
            .map(|b| ParameterBindingXml {
                binding_type: None,
                source: b.source.clone(),
                source_base: None,
                prefix: Some(b.prefix.clone()).filter(|p| !p.is_empty()),
                values: match (&b.source, &b.values) {
                    (None, Some(set)) => Some(ParameterValuesXml {
                        set: Some(parameter_set_to_xml(set, false)),
                    }),
                    _ => None,
                },
                mapping: None,
            })
            .collect(),
    })
}

fn parameter_set_to_xml(set: &ParameterSet, standalone: bool) -> ParameterSetXml {
    ParameterSetXml {
        xmlns_ssv: standalone.then_some(NS_SSV),
        xmlns_ssc: standalone.then_some(NS_SSC),
        version: SSP_VERSION.into(),
        name: set.name.clone(),
        description: set.description.clone(),
        generation_tool: standalone.then(|| GENERATION_TOOL.to_string()),
        parameters: ParametersXml {
            parameters: set
                .parameters
                .iter()
                .map(|(name, v)| {
                    let mut p = ParameterXml {
                        name: name.clone(),
                        ..Default::default()
                    };
                    let val = |s: String| Some(ValueXml { value: Some(s) });
                    match v {
                        ParameterValue::Real(x) => p.real = val(xs_double::format(*x)),
                        ParameterValue::Integer(i) => p.integer = val(i.to_string()),
                        ParameterValue::Boolean(b) => p.boolean = val(b.to_string()),
                        ParameterValue::String(s) => p.string = val(s.clone()),
                        ParameterValue::Enumeration(s) => p.enumeration = val(s.clone()),
                    }
                    p
                })
                .collect(),
        },
    }
}

/// Write an SSD document.
pub fn write_ssd(system: &System) -> Result<String, SspError> {
    let what = "SystemStructure.ssd";
    if system.name.is_empty() {
        return Err(SspError::Write {
            what: what.into(),
            message: "the system has no name".into(),
        });
    }
    for c in &system.components {
        if c.name.is_empty() || c.source.is_empty() {
            return Err(SspError::Write {
                what: what.into(),
                message: format!("component '{}' needs a name and a source", c.name),
            });
        }
    }
    let doc = SsdXml {
        xmlns_ssd: Some(NS_SSD),
        xmlns_ssc: Some(NS_SSC),
        xmlns_ssv: Some(NS_SSV),
        version: SSP_VERSION.into(),
        name: system.name.clone(),
        description: None,
        generation_tool: Some(GENERATION_TOOL.into()),
        system: SystemXml {
            name: system.name.clone(),
            description: system.description.clone(),
            connectors: connectors_to_xml(&system.connectors),
            parameter_bindings: bindings_to_xml(&system.parameter_bindings),
            elements: (!system.components.is_empty()).then(|| ElementsXml {
                items: system
                    .components
                    .iter()
                    .map(|c| {
                        ElementXml::Component(ComponentXml {
                            name: c.name.clone(),
                            description: c.description.clone(),
                            component_type: Some(c.component_type.clone()),
                            source: c.source.clone(),
                            implementation: c.implementation.clone(),
                            connectors: connectors_to_xml(&c.connectors),
                            parameter_bindings: bindings_to_xml(&c.parameter_bindings),
                        })
                    })
                    .collect(),
            }),
            connections: (!system.connections.is_empty()).then(|| ConnectionsXml {
                connections: system
                    .connections
                    .iter()
                    .map(|c| ConnectionXml {
                        start_element: c.start_element.clone().filter(|s| !s.is_empty()),
                        start_connector: c.start_connector.clone(),
                        end_element: c.end_element.clone().filter(|s| !s.is_empty()),
                        end_connector: c.end_connector.clone(),
                        linear: c.linear_transformation.map(|l| LinearXml {
                            factor: Some(l.factor),
                            offset: Some(l.offset),
                        }),
                        ..Default::default()
                    })
                    .collect(),
            }),
        },
        default_experiment: system.default_experiment.map(|d| DefaultExperimentXml {
            start_time: d.start_time,
            stop_time: d.stop_time,
        }),
    };
    serialize_root(&doc, "ssd:SystemStructureDescription", what)
}

/// Write an `.ssv` document.
pub fn write_ssv(set: &ParameterSet) -> Result<String, SspError> {
    serialize_root(
        &parameter_set_to_xml(set, true),
        "ssv:ParameterSet",
        &format!("{}.ssv", set.name),
    )
}
