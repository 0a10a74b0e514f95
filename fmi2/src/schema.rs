//! The modelDescription.xml schema (FMI 2.0, Co-Simulation part), for writing (the exporter)
//! and for reading (the master). Reading is tolerant: unknown attributes and elements (vendor
//! annotations, Model Exchange parts) are ignored.

use serde::{Deserialize, Serialize};

/// `xs:double` as FMI writes it: shortest round-trip representation, `INF`/`-INF`/`NaN`.
pub mod xs_double {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn format(v: f64) -> String {
        if v == f64::INFINITY {
            "INF".into()
        } else if v == f64::NEG_INFINITY {
            "-INF".into()
        } else if v.is_nan() {
            "NaN".into()
        } else {
            // `{:?}` is the shortest representation that round-trips.
            format!("{v:?}")
        }
    }

    pub fn parse(s: &str) -> Result<f64, String> {
        match s.trim() {
            "INF" | "+INF" | "inf" | "Infinity" => Ok(f64::INFINITY),
            "-INF" | "-inf" | "-Infinity" => Ok(f64::NEG_INFINITY),
            "NaN" | "nan" => Ok(f64::NAN),
            t => t
                .parse::<f64>()
                .map_err(|e| format!("'{t}' is not an xs:double: {e}")),
        }
    }

    pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(v) => s.serialize_str(&format(*v)),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        let s: Option<String> = Option::deserialize(d)?;
        match s {
            None => Ok(None),
            Some(s) => parse(&s).map(Some).map_err(serde::de::Error::custom),
        }
    }
}

fn is_false(b: &Option<bool>) -> bool {
    b.is_none()
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none", default)]
    pub author: Option<String>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none", default)]
    pub version: Option<String>,
    #[serde(
        rename = "@copyright",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub copyright: Option<String>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none", default)]
    pub license: Option<String>,
    #[serde(
        rename = "@generationTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub generation_tool: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variable_naming_convention: Option<String>,
    #[serde(
        rename = "@numberOfEventIndicators",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub number_of_event_indicators: Option<u32>,
    #[serde(
        rename = "CoSimulation",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub co_simulation: Option<CoSimulation>,
    #[serde(
        rename = "UnitDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(
        rename = "TypeDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(
        rename = "LogCategories",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub log_categories: Option<LogCategories>,
    #[serde(
        rename = "DefaultExperiment",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(
        rename = "@needsExecutionTool",
        skip_serializing_if = "is_false",
        default
    )]
    pub needs_execution_tool: Option<bool>,
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    #[serde(
        rename = "@canInterpolateInputs",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_interpolate_inputs: Option<bool>,
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub max_output_derivative_order: Option<u32>,
    #[serde(
        rename = "@canRunAsynchronuously",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_run_asynchronuously: Option<bool>,
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    #[serde(
        rename = "@canGetAndSetFMUstate",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    #[serde(
        rename = "@canSerializeFMUstate",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_serialize_fmu_state: Option<bool>,
    #[serde(
        rename = "@providesDirectionalDerivative",
        skip_serializing_if = "is_false",
        default
    )]
    pub provides_directional_derivative: Option<bool>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<UnitXml>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct UnitXml {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none", default)]
    pub base_unit: Option<BaseUnitXml>,
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnitXml>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none", default)]
    pub kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none", default)]
    pub m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none", default)]
    pub s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none", default)]
    pub a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none", default)]
    pub k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none", default)]
    pub mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none", default)]
    pub cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none", default)]
    pub rad: Option<i32>,
    #[serde(
        rename = "@factor",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub factor: Option<f64>,
    #[serde(
        rename = "@offset",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub offset: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct DisplayUnitXml {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@factor",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub factor: Option<f64>,
    #[serde(
        rename = "@offset",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub offset: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "Enumeration",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub enumeration: Option<EnumerationType>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<ItemXml>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ItemXml {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<CategoryXml>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct CategoryXml {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct DefaultExperiment {
    #[serde(
        rename = "@startTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start_time: Option<f64>,
    #[serde(
        rename = "@stopTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub stop_time: Option<f64>,
    #[serde(
        rename = "@tolerance",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub tolerance: Option<f64>,
    #[serde(
        rename = "@stepSize",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none", default)]
    pub real: Option<RealXml>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none", default)]
    pub integer: Option<IntegerXml>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none", default)]
    pub boolean: Option<BooleanXml>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none", default)]
    pub string: Option<StringXml>,
    #[serde(
        rename = "Enumeration",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub enumeration: Option<EnumerationXml>,
}

impl ScalarVariable {
    /// A variable of the given kind (the other type elements empty).
    pub fn new(name: String, value_reference: u32, kind: VariableKind) -> Self {
        let mut v = ScalarVariable {
            name,
            value_reference,
            description: None,
            causality: None,
            variability: None,
            initial: None,
            real: None,
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        };
        match kind {
            VariableKind::Real(x) => v.real = Some(x),
            VariableKind::Integer(x) => v.integer = Some(x),
            VariableKind::Boolean(x) => v.boolean = Some(x),
            VariableKind::String(x) => v.string = Some(x),
            VariableKind::Enumeration(x) => v.enumeration = Some(x),
        }
        v
    }
    /// The type element; `None` if the variable has none or several (an invalid file).
    pub fn kind(&self) -> Option<VariableKind> {
        let n = self.real.is_some() as u8
            + self.integer.is_some() as u8
            + self.boolean.is_some() as u8
            + self.string.is_some() as u8
            + self.enumeration.is_some() as u8;
        if n != 1 {
            return None;
        }
        Some(if let Some(x) = &self.real {
            VariableKind::Real(x.clone())
        } else if let Some(x) = &self.integer {
            VariableKind::Integer(x.clone())
        } else if let Some(x) = &self.boolean {
            VariableKind::Boolean(x.clone())
        } else if let Some(x) = &self.string {
            VariableKind::String(x.clone())
        } else {
            VariableKind::Enumeration(self.enumeration.clone()?)
        })
    }
    /// Causality with the standard's default (`local`).
    pub fn causality(&self) -> &str {
        self.causality.as_deref().unwrap_or("local")
    }
    /// Variability with the standard's default (`continuous`).
    pub fn variability(&self) -> &str {
        self.variability.as_deref().unwrap_or("continuous")
    }
}

/// The type element of a ScalarVariable (exactly one of them).
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real(RealXml),
    Integer(IntegerXml),
    Boolean(BooleanXml),
    String(StringXml),
    Enumeration(EnumerationXml),
}

impl VariableKind {
    pub fn type_name(&self) -> &'static str {
        match self {
            VariableKind::Real(_) => "Real",
            VariableKind::Integer(_) => "Integer",
            VariableKind::Boolean(_) => "Boolean",
            VariableKind::String(_) => "String",
            VariableKind::Enumeration(_) => "Enumeration",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct RealXml {
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity", skip_serializing_if = "Option::is_none", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    #[serde(
        rename = "@displayUnit",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub display_unit: Option<String>,
    #[serde(
        rename = "@min",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub min: Option<f64>,
    #[serde(
        rename = "@max",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub max: Option<f64>,
    #[serde(
        rename = "@start",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct IntegerXml {
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct BooleanXml {
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<bool>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct StringXml {
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct EnumerationXml {
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none", default)]
    pub outputs: Option<UnknownList>,
    #[serde(
        rename = "Derivatives",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivatives: Option<UnknownList>,
    #[serde(
        rename = "InitialUnknowns",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub initial_unknowns: Option<UnknownList>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct UnknownList {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: u32,
    /// Space-separated 1-based indices; absent = depends on all, empty = on none.
    #[serde(
        rename = "@dependencies",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies: Option<String>,
    #[serde(
        rename = "@dependenciesKind",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies_kind: Option<String>,
}

impl Unknown {
    /// Parsed `dependencies`: `None` = all (attribute absent), `Some(vec)` = exactly these indices.
    pub fn dependency_indices(&self) -> Result<Option<Vec<u32>>, String> {
        match &self.dependencies {
            None => Ok(None),
            Some(s) => s
                .split_whitespace()
                .map(|t| {
                    t.parse::<u32>()
                        .map_err(|e| format!("bad dependency index '{t}': {e}"))
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Some),
        }
    }
}

/// Errors of reading or writing a modelDescription.
#[derive(Debug, thiserror::Error)]
pub enum SchemaError {
    #[error("modelDescription.xml could not be parsed: {0}")]
    Parse(String),
    #[error("modelDescription.xml could not be written: {0}")]
    Write(String),
}

impl FmiModelDescription {
    /// Parse a modelDescription.xml (tolerant to vendor annotations and unknown attributes).
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        quick_xml::de::from_str(xml).map_err(|e| SchemaError::Parse(e.to_string()))
    }

    /// Write as an indented XML document with declaration.
    pub fn to_xml(&self) -> Result<String, SchemaError> {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
            .map_err(|e| SchemaError::Write(e.to_string()))?;
        ser.indent(' ', 2);
        self.serialize(ser)
            .map_err(|e| SchemaError::Write(e.to_string()))?;
        Ok(format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
        ))
    }

    /// The variable with this 1-based index.
    pub fn variable_by_index(&self, index: u32) -> Option<&ScalarVariable> {
        self.model_variables
            .variables
            .get((index as usize).checked_sub(1)?)
    }
}
