//! The FMI 3.0 modelDescription.xml, read as far as a Co-Simulation master needs it: the
//! `<CoSimulation>` attributes, the DefaultExperiment, every variable with its type, causality,
//! start values and `<Dimension>`s, and the ModelStructure's outputs (by value reference).
//! Unknown elements and attributes (units, type definitions, annotations) are ignored.

use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};

use fmi2::schema::{DefaultExperiment, xs_double};

/// The type element of an FMI 3.0 variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Type3 {
    /// `Float32`.
    Float32,
    /// `Float64`.
    Float64,
    /// `Int8`.
    Int8,
    /// `UInt8`.
    UInt8,
    /// `Int16`.
    Int16,
    /// `UInt16`.
    UInt16,
    /// `Int32`.
    Int32,
    /// `UInt32`.
    UInt32,
    /// `Int64`.
    Int64,
    /// `UInt64`.
    UInt64,
    /// `Boolean`.
    Boolean,
    /// `Enumeration` (an Int64 on the wire).
    Enumeration,
    /// `String`.
    String,
    /// `Binary`.
    Binary,
    /// `Clock`.
    Clock,
}

impl Type3 {
    fn from_element(name: &str) -> Option<Type3> {
        Some(match name {
            "Float32" => Type3::Float32,
            "Float64" => Type3::Float64,
            "Int8" => Type3::Int8,
            "UInt8" => Type3::UInt8,
            "Int16" => Type3::Int16,
            "UInt16" => Type3::UInt16,
            "Int32" => Type3::Int32,
            "UInt32" => Type3::UInt32,
            "Int64" => Type3::Int64,
            "UInt64" => Type3::UInt64,
            "Boolean" => Type3::Boolean,
            "Enumeration" => Type3::Enumeration,
            "String" => Type3::String,
            "Binary" => Type3::Binary,
            "Clock" => Type3::Clock,
            _ => return None,
        })
    }

    /// The element name, e.g. `Float64`.
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float32 => "Float32",
            Type3::Float64 => "Float64",
            Type3::Int8 => "Int8",
            Type3::UInt8 => "UInt8",
            Type3::Int16 => "Int16",
            Type3::UInt16 => "UInt16",
            Type3::Int32 => "Int32",
            Type3::UInt32 => "UInt32",
            Type3::Int64 => "Int64",
            Type3::UInt64 => "UInt64",
            Type3::Boolean => "Boolean",
            Type3::Enumeration => "Enumeration",
            Type3::String => "String",
            Type3::Binary => "Binary",
            Type3::Clock => "Clock",
        }
    }

    /// Whether the type is one of the integer types (not Enumeration).
    pub fn is_integer(self) -> bool {
        matches!(
            self,
            Type3::Int8
                | Type3::UInt8
                | Type3::Int16
                | Type3::UInt16
                | Type3::Int32
                | Type3::UInt32
                | Type3::Int64
                | Type3::UInt64
        )
    }
}

/// One `<Dimension>` of an array variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    /// `start="n"`: a fixed size.
    Fixed(u64),
    /// `valueReference="vr"`: the size is the value of that structural parameter (or constant).
    Variable(u32),
}

/// One variable of `<ModelVariables>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable3 {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub value_reference: u32,
    /// The type element.
    pub ty: Type3,
    /// `causality` (default `local`).
    pub causality: String,
    /// `variability` (default `continuous` for Float types, else `discrete`).
    pub variability: String,
    /// `initial`, if given.
    pub initial: Option<String>,
    /// `description`, if given.
    pub description: Option<String>,
    /// The start values: the `start` attribute split at white space, or the `<Start value>`
    /// children of String and Binary variables. Empty when there is none.
    pub start: Vec<String>,
    /// `min`, if given.
    pub min: Option<String>,
    /// `max`, if given.
    pub max: Option<String>,
    /// `unit`, if given.
    pub unit: Option<String>,
    /// The `<Dimension>`s (empty: a scalar).
    pub dimensions: Vec<Dimension>,
}

/// The `<CoSimulation>` element, as far as the master uses it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CoSimulation3 {
    /// `modelIdentifier`.
    pub model_identifier: String,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_communication_step_size: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    pub can_be_instantiated_only_once_per_process: bool,
    /// `canGetAndSetFMUState`.
    pub can_get_and_set_fmu_state: bool,
    /// `hasEventMode`.
    pub has_event_mode: bool,
}

/// An `<Output>` of the ModelStructure: its value reference and, if the attribute is given,
/// the value references it depends on directly.
#[derive(Clone, Debug, PartialEq)]
pub struct Unknown3 {
    /// The output's value reference.
    pub value_reference: u32,
    /// `dependencies` (None: absent, the output may depend on every input).
    pub dependencies: Option<Vec<u32>>,
}

/// An FMI 3.0 model description.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelDescription3 {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `instantiationToken`.
    pub instantiation_token: String,
    /// `description`.
    pub description: Option<String>,
    /// `<CoSimulation>`, if present.
    pub co_simulation: Option<CoSimulation3>,
    /// `<DefaultExperiment>`, if present.
    pub default_experiment: Option<DefaultExperiment>,
    /// The variables in declaration order.
    pub variables: Vec<Variable3>,
    /// The ModelStructure's `<Output>`s.
    pub outputs: Vec<Unknown3>,
    /// `<Alias>`es while parsing: (variable index, name, description).
    aliases: Vec<(usize, String, Option<String>)>,
}

impl ModelDescription3 {
    /// The variable with value reference `vr` (the first: not an alias).
    pub fn by_vr(&self, vr: u32) -> Option<&Variable3> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable3> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Parse `modelDescription.xml` of an FMI 3.0 FMU.
    pub fn from_xml(xml: &str) -> Result<ModelDescription3, String> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut md = ModelDescription3::default();
        let mut path: Vec<String> = Vec::new();
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("at byte {}: {e}", reader.error_position()))?;
            match ev {
                Event::Start(e) => {
                    md.element(&path, &e)?;
                    path.push(e.name().as_ref().to_string());
                }
                Event::Empty(e) => md.element(&path, &e)?,
                Event::End(_) => {
                    path.pop();
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if md.fmi_version.is_empty() {
            return Err("no <fmiModelDescription fmiVersion=...> root element".into());
        }
        // Aliases are variables of their own (the same value reference), after all others,
        // as fmpy lists them.
        for (base, name, description) in std::mem::take(&mut md.aliases) {
            let mut v = md.variables[base].clone();
            v.name = name;
            if description.is_some() {
                v.description = description;
            }
            md.variables.push(v);
        }
        Ok(md)
    }

    fn element(&mut self, path: &[String], e: &BytesStart) -> Result<(), String> {
        let name = e.name();
        let name = name.as_ref();
        let parent = path.last().map(|p| p.as_str());
        let a = attrs(e)?;
        let get = |k: &str| a.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone());
        match (parent, name) {
            (None, "fmiModelDescription") => {
                self.fmi_version = get("fmiVersion").unwrap_or_default();
                self.model_name = get("modelName").unwrap_or_default();
                self.instantiation_token = get("instantiationToken").unwrap_or_default();
                self.description = get("description");
            }
            (Some("fmiModelDescription"), "CoSimulation") => {
                let flag = |k: &str| get(k).is_some_and(|v| v == "true" || v == "1");
                self.co_simulation = Some(CoSimulation3 {
                    model_identifier: get("modelIdentifier")
                        .ok_or("<CoSimulation> has no modelIdentifier")?,
                    can_handle_variable_communication_step_size: flag(
                        "canHandleVariableCommunicationStepSize",
                    ),
                    can_be_instantiated_only_once_per_process: flag(
                        "canBeInstantiatedOnlyOncePerProcess",
                    ),
                    can_get_and_set_fmu_state: flag("canGetAndSetFMUState"),
                    has_event_mode: flag("hasEventMode"),
                });
            }
            (Some("fmiModelDescription"), "DefaultExperiment") => {
                let num = |k: &str| -> Result<Option<f64>, String> {
                    get(k)
                        .map(|v| {
                            xs_double::parse(&v).map_err(|e| format!("DefaultExperiment {k}: {e}"))
                        })
                        .transpose()
                };
                self.default_experiment = Some(DefaultExperiment {
                    start_time: num("startTime")?,
                    stop_time: num("stopTime")?,
                    tolerance: num("tolerance")?,
                    step_size: num("stepSize")?,
                });
            }
            (Some("ModelVariables"), _) => {
                let Some(ty) = Type3::from_element(name) else {
                    return Ok(());
                };
                let vname = get("name").ok_or("a variable without a name")?;
                let vr = get("valueReference")
                    .ok_or_else(|| format!("variable '{vname}' has no valueReference"))?;
                let value_reference = vr
                    .trim()
                    .parse()
                    .map_err(|_| format!("variable '{vname}': bad valueReference '{vr}'"))?;
                let default_variability = match ty {
                    Type3::Float32 | Type3::Float64 => "continuous",
                    _ => "discrete",
                };
                self.variables.push(Variable3 {
                    name: vname,
                    value_reference,
                    ty,
                    causality: get("causality").unwrap_or_else(|| "local".into()),
                    variability: get("variability").unwrap_or_else(|| default_variability.into()),
                    initial: get("initial"),
                    description: get("description"),
                    start: get("start")
                        .map(|s| s.split_whitespace().map(str::to_string).collect())
                        .unwrap_or_default(),
                    min: get("min"),
                    max: get("max"),
                    unit: get("unit"),
                    dimensions: Vec::new(),
                });
            }
            (Some(p), "Dimension") if Type3::from_element(p).is_some() => {
                let v = self
                    .variables
                    .last_mut()
                    .ok_or("<Dimension> outside a variable")?;
                let dim = match (get("start"), get("valueReference")) {
                    (Some(s), None) => Dimension::Fixed(s.trim().parse().map_err(|_| {
                        format!("variable '{}': bad <Dimension start=\"{s}\">", v.name)
                    })?),
                    (None, Some(r)) => Dimension::Variable(r.trim().parse().map_err(|_| {
                        format!(
                            "variable '{}': bad <Dimension valueReference=\"{r}\">",
                            v.name
                        )
                    })?),
                    _ => {
                        return Err(format!(
                            "variable '{}': a <Dimension> needs exactly one of start and valueReference",
                            v.name
                        ));
                    }
                };
                v.dimensions.push(dim);
            }
            (Some(p), "Alias") if Type3::from_element(p).is_some() => {
                let base = self
                    .variables
                    .len()
                    .checked_sub(1)
                    .ok_or("<Alias> outside a variable")?;
                let name = get("name").ok_or("an <Alias> without a name")?;
                self.aliases.push((base, name, get("description")));
            }
            (Some("String" | "Binary"), "Start") => {
                if let (Some(v), Some(value)) = (self.variables.last_mut(), get("value")) {
                    v.start.push(value);
                }
            }
            (Some("ModelStructure"), "Output") => {
                let vr = get("valueReference").ok_or("an <Output> without valueReference")?;
                let parse = |s: &str| -> Result<u32, String> {
                    s.trim()
                        .parse()
                        .map_err(|_| format!("ModelStructure: bad value reference '{s}'"))
                };
                self.outputs.push(Unknown3 {
                    value_reference: parse(&vr)?,
                    dependencies: get("dependencies")
                        .map(|d| d.split_whitespace().map(parse).collect())
                        .transpose()?,
                });
            }
            _ => {}
        }
        Ok(())
    }
}

fn attrs(e: &BytesStart) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| e.to_string())?;
            let key = a.key.as_ref().to_string();
            let value = a
                .normalized_value(XmlVersion::Implicit1_0)
                .map_err(|e| e.to_string())?
                .into_owned();
            Ok((key, value))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{x}">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.5"/>
  <ModelVariables>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="3" min="1" max="5"/>
    <Float64 name="u" valueReference="2" causality="input" start="1 2 3"><Dimension valueReference="1"/></Float64>
    <Float64 name="A" valueReference="3" causality="parameter" variability="fixed" start="0 0 0 0"><Dimension start="2"/><Dimension start="2"/></Float64>
    <String name="s" valueReference="4" causality="parameter" variability="fixed"><Start value="hi"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="2" dependencies=""/><InitialUnknown valueReference="2"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn variables_dimensions_and_structure_are_read() {
        let md = ModelDescription3::from_xml(XML).unwrap();
        assert_eq!(md.fmi_version, "3.0");
        assert_eq!(md.instantiation_token, "{x}");
        let cs = md.co_simulation.as_ref().unwrap();
        assert!(cs.can_handle_variable_communication_step_size);
        assert_eq!(md.default_experiment.as_ref().unwrap().step_size, Some(0.5));
        assert_eq!(md.variables.len(), 4);
        let u = md.by_name("u").unwrap();
        assert_eq!(u.dimensions, vec![Dimension::Variable(1)]);
        assert_eq!(u.start, vec!["1", "2", "3"]);
        assert_eq!(u.variability, "continuous");
        assert_eq!(
            md.by_name("A").unwrap().dimensions,
            vec![Dimension::Fixed(2), Dimension::Fixed(2)]
        );
        assert_eq!(md.by_name("s").unwrap().start, vec!["hi"]);
        assert_eq!(md.by_vr(1).unwrap().causality, "structuralParameter");
        assert_eq!(
            md.outputs,
            vec![Unknown3 {
                value_reference: 2,
                dependencies: Some(vec![])
            }]
        );
    }

    #[test]
    fn a_bad_dimension_is_an_error_naming_the_variable() {
        let bad = XML.replace(
            "<Dimension start=\"2\"/><Dimension",
            "<Dimension start=\"x\"/><Dimension",
        );
        let e = ModelDescription3::from_xml(&bad).unwrap_err();
        assert!(e.contains("variable 'A'"), "{e}");
    }
}
