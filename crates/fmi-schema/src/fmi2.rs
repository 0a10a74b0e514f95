//! The modelDescription.xml schema of FMI 2.0 (Co-Simulation part), for writing (the exporter
//! `fmi2`) and for reading (the master). Reading is tolerant: unknown attributes and elements
//! (vendor annotations, Model Exchange parts) are ignored.

#[cfg(feature = "read")]
use serde::Deserialize;
use serde::Serialize;

pub use crate::SchemaError;
pub use crate::xs_double;

fn is_false(b: &Option<bool>) -> bool {
    b.is_none()
}

/// The root element `<fmiModelDescription>` of an FMI 2.0 modelDescription.xml.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct FmiModelDescription {
    /// `fmiVersion`: the FMI version of the description, `"2.0"`.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// `modelName`: the name of the model as used in the modeling environment.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// `guid`: the fingerprint of this description, checked again by `fmi2Instantiate`.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// `description`: a one-line description of the model.
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    /// `author`: the author of the model.
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none", default)]
    pub author: Option<String>,
    /// `version`: the version of the model.
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none", default)]
    pub version: Option<String>,
    /// `copyright`: the copyright notice of the model.
    #[serde(
        rename = "@copyright",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub copyright: Option<String>,
    /// `license`: the license text or its name.
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none", default)]
    pub license: Option<String>,
    /// `generationTool`: the tool that generated the FMU.
    #[serde(
        rename = "@generationTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub generation_tool: Option<String>,
    /// `variableNamingConvention`: `flat` (default) or `structured` variable names.
    #[serde(
        rename = "@variableNamingConvention",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variable_naming_convention: Option<String>,
    /// `numberOfEventIndicators`: only meaningful for Model Exchange; read and ignored here.
    #[serde(
        rename = "@numberOfEventIndicators",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub number_of_event_indicators: Option<u32>,
    /// `<ModelExchange>`: present when the FMU implements the Model Exchange interface.
    #[serde(
        rename = "ModelExchange",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub model_exchange: Option<ModelExchange>,
    /// `<CoSimulation>`: present when the FMU implements the Co-Simulation interface.
    #[serde(
        rename = "CoSimulation",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub co_simulation: Option<CoSimulation>,
    /// `<UnitDefinitions>`: the units that variables refer to by name.
    #[serde(
        rename = "UnitDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    /// `<TypeDefinitions>`: the simple types (enumerations) that variables declare.
    #[serde(
        rename = "TypeDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub type_definitions: Option<TypeDefinitions>,
    /// `<LogCategories>`: the log categories the FMU accepts in `fmi2SetDebugLogging`.
    #[serde(
        rename = "LogCategories",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub log_categories: Option<LogCategories>,
    /// `<DefaultExperiment>`: the suggested start/stop time, tolerance and step size.
    #[serde(
        rename = "DefaultExperiment",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>`: all scalar variables, in the order of their 1-based indices.
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`: outputs, derivatives and initial unknowns with their dependencies.
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// The `<ModelExchange>` element: the model identifier and the capability flags of the
/// Model Exchange interface.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelExchange {
    /// `modelIdentifier`: the prefix of the C symbols and the name of the shared library.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`.
    #[serde(
        rename = "@needsExecutionTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub needs_execution_tool: Option<bool>,
    /// `completedIntegratorStepNotNeeded`: the FMU needs no fmi2CompletedIntegratorStep.
    #[serde(
        rename = "@completedIntegratorStepNotNeeded",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub completed_integrator_step_not_needed: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `canNotUseMemoryManagementFunctions`.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    /// `canGetAndSetFMUstate`.
    #[serde(
        rename = "@canGetAndSetFMUstate",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUstate`.
    #[serde(
        rename = "@canSerializeFMUstate",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub can_serialize_fmu_state: Option<bool>,
    /// `providesDirectionalDerivative`.
    #[serde(
        rename = "@providesDirectionalDerivative",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub provides_directional_derivative: Option<bool>,
}

/// The `<CoSimulation>` element: the model identifier and the capability flags of the FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct CoSimulation {
    /// `modelIdentifier`: the prefix of the C symbols and the name of the shared library in
    /// `binaries/`.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`: the FMU needs the tool that generated it to run.
    #[serde(
        rename = "@needsExecutionTool",
        skip_serializing_if = "is_false",
        default
    )]
    pub needs_execution_tool: Option<bool>,
    /// `canHandleVariableCommunicationStepSize`: `fmi2DoStep` accepts a step size that changes.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    /// `canInterpolateInputs`: the FMU uses input derivatives set by `fmi2SetRealInputDerivatives`.
    #[serde(
        rename = "@canInterpolateInputs",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_interpolate_inputs: Option<bool>,
    /// `maxOutputDerivativeOrder`: the highest order `fmi2GetRealOutputDerivatives` provides.
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub max_output_derivative_order: Option<u32>,
    /// `canRunAsynchronuously` (the standard's spelling): `fmi2DoStep` may return `fmi2Pending`.
    #[serde(
        rename = "@canRunAsynchronuously",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_run_asynchronuously: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`: at most one instance per process.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `canNotUseMemoryManagementFunctions`: the FMU ignores `allocateMemory`/`freeMemory`.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    /// `canGetAndSetFMUstate`: `fmi2GetFMUstate`, `fmi2SetFMUstate` and `fmi2FreeFMUstate` work.
    #[serde(
        rename = "@canGetAndSetFMUstate",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUstate`: `fmi2SerializeFMUstate` and `fmi2DeSerializeFMUstate` work.
    #[serde(
        rename = "@canSerializeFMUstate",
        skip_serializing_if = "is_false",
        default
    )]
    pub can_serialize_fmu_state: Option<bool>,
    /// `providesDirectionalDerivative`: `fmi2GetDirectionalDerivative` works.
    #[serde(
        rename = "@providesDirectionalDerivative",
        skip_serializing_if = "is_false",
        default
    )]
    pub provides_directional_derivative: Option<bool>,
}

/// The `<UnitDefinitions>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct UnitDefinitions {
    /// The `<Unit>` elements.
    #[serde(rename = "Unit", default)]
    pub units: Vec<UnitXml>,
}

/// A `<Unit>` element: a unit name, its SI base-unit form and its display units.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct UnitXml {
    /// `name`: the unit's name as variables reference it (e.g. `m/s2`).
    #[serde(rename = "@name")]
    pub name: String,
    /// `<BaseUnit>`: the unit in SI base units; absent if not given.
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none", default)]
    pub base_unit: Option<BaseUnitXml>,
    /// `<DisplayUnit>` elements: units for showing values of this unit.
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnitXml>,
}

/// A `<BaseUnit>` element: SI exponents, with `base_value = factor * unit_value + offset`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct BaseUnitXml {
    /// Exponent of kilogram (`kg`); absent means 0.
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none", default)]
    pub kg: Option<i32>,
    /// Exponent of metre (`m`); absent means 0.
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none", default)]
    pub m: Option<i32>,
    /// Exponent of second (`s`); absent means 0.
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none", default)]
    pub s: Option<i32>,
    /// Exponent of ampere (`A`); absent means 0.
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none", default)]
    pub a: Option<i32>,
    /// Exponent of kelvin (`K`); absent means 0.
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none", default)]
    pub k: Option<i32>,
    /// Exponent of mole (`mol`); absent means 0.
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none", default)]
    pub mol: Option<i32>,
    /// Exponent of candela (`cd`); absent means 0.
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none", default)]
    pub cd: Option<i32>,
    /// Exponent of radian (`rad`); absent means 0.
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none", default)]
    pub rad: Option<i32>,
    /// `factor` from unit to base unit; absent means 1.
    #[serde(
        rename = "@factor",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub factor: Option<f64>,
    /// `offset` from unit to base unit; absent means 0.
    #[serde(
        rename = "@offset",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub offset: Option<f64>,
}

/// A `<DisplayUnit>` element, with `display_value = factor * unit_value + offset`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct DisplayUnitXml {
    /// `name`: the display unit's name (e.g. `mm`, `deg`).
    #[serde(rename = "@name")]
    pub name: String,
    /// `factor` from unit to display unit; absent means 1.
    #[serde(
        rename = "@factor",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub factor: Option<f64>,
    /// `offset` from unit to display unit; absent means 0.
    #[serde(
        rename = "@offset",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub offset: Option<f64>,
}

/// The `<TypeDefinitions>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct TypeDefinitions {
    /// The `<SimpleType>` elements.
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

/// A `<SimpleType>` element: a named type that variables declare with `declaredType`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct SimpleType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    /// `<Enumeration>`: the items, if this is an enumeration type (the only kind this project
    /// uses).
    #[serde(
        rename = "Enumeration",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub enumeration: Option<EnumerationType>,
}

/// The `<Enumeration>` element of a simple type.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct EnumerationType {
    /// The `<Item>` elements.
    #[serde(rename = "Item", default)]
    pub items: Vec<ItemXml>,
}

/// An `<Item>` of an enumeration type.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ItemXml {
    /// `name`: the item's name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `value`: the integer that stands for the item.
    #[serde(rename = "@value")]
    pub value: i32,
    /// `description`: what the item means.
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
}

/// The `<LogCategories>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct LogCategories {
    /// The `<Category>` elements.
    #[serde(rename = "Category", default)]
    pub categories: Vec<CategoryXml>,
}

/// A log `<Category>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct CategoryXml {
    /// `name`: the category's name, as passed to `fmi2SetDebugLogging` and the logger callback.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the category reports.
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
}

/// The `<DefaultExperiment>` element; each value is only a suggestion to the importer.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct DefaultExperiment {
    /// `startTime` in s.
    #[serde(
        rename = "@startTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start_time: Option<f64>,
    /// `stopTime` in s.
    #[serde(
        rename = "@stopTime",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub stop_time: Option<f64>,
    /// `tolerance`: the relative tolerance for the FMU's solver.
    #[serde(
        rename = "@tolerance",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub tolerance: Option<f64>,
    /// `stepSize`: the communication step size in s.
    #[serde(
        rename = "@stepSize",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub step_size: Option<f64>,
}

/// The `<ModelVariables>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelVariables {
    /// The `<ScalarVariable>` elements; the first has index 1.
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// A `<ScalarVariable>` element: one variable, with exactly one type element (`Real`, ...).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ScalarVariable {
    /// `name`: the variable's unique name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `valueReference`: the handle passed to `fmi2Get*`/`fmi2Set*`.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `description`: what the variable means.
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    /// `causality` as written; see [`ScalarVariable::causality()`] for the default.
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    /// `variability` as written; see [`ScalarVariable::variability()`] for the default.
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    /// `initial`: `exact`, `approx` or `calculated`; absent means the default of its causality and
    /// variability.
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    /// `<Real>` type element.
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none", default)]
    pub real: Option<RealXml>,
    /// `<Integer>` type element.
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none", default)]
    pub integer: Option<IntegerXml>,
    /// `<Boolean>` type element.
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none", default)]
    pub boolean: Option<BooleanXml>,
    /// `<String>` type element.
    #[serde(rename = "String", skip_serializing_if = "Option::is_none", default)]
    pub string: Option<StringXml>,
    /// `<Enumeration>` type element.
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
    /// `<Real>`.
    Real(RealXml),
    /// `<Integer>`.
    Integer(IntegerXml),
    /// `<Boolean>`.
    Boolean(BooleanXml),
    /// `<String>`.
    String(StringXml),
    /// `<Enumeration>`.
    Enumeration(EnumerationXml),
}

impl VariableKind {
    /// The element name (`"Real"`, `"Integer"`, ...), for messages.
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

/// The `<Real>` type element of a variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct RealXml {
    /// `declaredType`: the name of a `<SimpleType>` this variable uses.
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    /// `quantity`: the physical quantity (e.g. `Angle`).
    #[serde(rename = "@quantity", skip_serializing_if = "Option::is_none", default)]
    pub quantity: Option<String>,
    /// `unit`: the name of a `<Unit>`; values passed through `fmi2Get/SetReal` are in it.
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    /// `displayUnit`: the name of one of the unit's `<DisplayUnit>`s, for showing values.
    #[serde(
        rename = "@displayUnit",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub display_unit: Option<String>,
    /// `min`: the smallest allowed value, in `unit`.
    #[serde(
        rename = "@min",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub min: Option<f64>,
    /// `max`: the largest allowed value, in `unit`.
    #[serde(
        rename = "@max",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub max: Option<f64>,
    /// `nominal`: the magnitude of the value (Model Exchange: the state's scaling).
    #[serde(
        rename = "@nominal",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub nominal: Option<f64>,
    /// `start`: the initial value, in `unit`.
    #[serde(
        rename = "@start",
        with = "xs_double",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub start: Option<f64>,
    /// `derivative`: the 1-based index of the state this variable is the derivative of.
    #[serde(
        rename = "@derivative",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivative: Option<u32>,
}

/// The `<Integer>` type element of a variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct IntegerXml {
    /// `declaredType`: the name of a `<SimpleType>` this variable uses.
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    /// `min`: the smallest allowed value.
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    /// `max`: the largest allowed value.
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    /// `start`: the initial value.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

/// The `<Boolean>` type element of a variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct BooleanXml {
    /// `declaredType`: the name of a `<SimpleType>` this variable uses.
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    /// `start`: the initial value.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<bool>,
}

/// The `<String>` type element of a variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct StringXml {
    /// `declaredType`: the name of a `<SimpleType>` this variable uses.
    #[serde(
        rename = "@declaredType",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub declared_type: Option<String>,
    /// `start`: the initial value.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
}

/// The `<Enumeration>` type element of a variable.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct EnumerationXml {
    /// `declaredType`: the name of the enumeration `<SimpleType>` (required).
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    /// `min`: the smallest allowed item value.
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    /// `max`: the largest allowed item value.
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    /// `start`: the initial item value.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
}

/// The `<ModelStructure>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelStructure {
    /// `<Outputs>`: one `<Unknown>` per output variable.
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none", default)]
    pub outputs: Option<UnknownList>,
    /// `<Derivatives>`: state derivatives (Model Exchange); read and ignored here.
    #[serde(
        rename = "Derivatives",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivatives: Option<UnknownList>,
    /// `<InitialUnknowns>`: the unknowns computed in initialization mode.
    #[serde(
        rename = "InitialUnknowns",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub initial_unknowns: Option<UnknownList>,
}

/// A list of `<Unknown>` elements (`<Outputs>`, `<Derivatives>` or `<InitialUnknowns>`).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct UnknownList {
    /// The `<Unknown>` elements.
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// An `<Unknown>`: a variable of the model structure and the variables it depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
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
    /// `dependenciesKind`: one kind per dependency (`dependent`, `constant`, `fixed`, `tunable`,
    /// `discrete`).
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

impl FmiModelDescription {
    /// Parse a modelDescription.xml (tolerant to vendor annotations and unknown attributes).
    #[cfg(feature = "read")]
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        crate::from_document(xml)
    }

    /// Write as an indented XML document with declaration.
    pub fn to_xml(&self) -> Result<String, SchemaError> {
        crate::to_document(self, "fmiModelDescription")
    }

    /// The variable with this 1-based index.
    pub fn variable_by_index(&self, index: u32) -> Option<&ScalarVariable> {
        self.model_variables
            .variables
            .get((index as usize).checked_sub(1)?)
    }
}
