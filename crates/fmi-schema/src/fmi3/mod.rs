//! The modelDescription.xml schema of FMI 3.0 (fmi3ModelDescription.xsd and the files it
//! includes), for writing (the exporter `fmi3`) and for reading (the master). Reading is
//! tolerant: unknown attributes and elements (vendor annotations, `<Annotations>`, type
//! definitions and variables of later versions) are skipped; `modelName` and
//! `instantiationToken` read as empty when absent.
//!
//! Every optional attribute is an `Option` (or an empty list) that is not written when `None`:
//! the standard's default applies, and the accessors named after it ([`Variable::causality`],
//! [`Variable::variability`], ...) return it.

use serde::Serialize;
#[cfg(feature = "read")]
use serde::{Deserialize, Deserializer};

pub use crate::SchemaError;

mod variable;
pub mod xs;

pub use variable::{
    Alias, BinaryVariable, BooleanVariable, ClockVariable, Dimension, EnumerationVariable,
    Float32Variable, Float64Variable, Int8Variable, Int16Variable, Int32Variable, Int64Variable,
    ModelVariables, StartValue, StringVariable, UInt8Variable, UInt16Variable, UInt32Variable,
    UInt64Variable, Variable,
};

/// The root element `<fmiModelDescription>` of an FMI 3.0 modelDescription.xml.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct FmiModelDescription {
    /// `fmiVersion`: `"3.0"`.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// `modelName`: the name of the model as used in the modeling environment.
    #[serde(rename = "@modelName", default)]
    pub model_name: String,
    /// `instantiationToken`: the fingerprint of this description, checked again by
    /// `fmi3InstantiateCoSimulation`.
    #[serde(rename = "@instantiationToken", default)]
    pub instantiation_token: String,
    /// `description`: a one-line description of the model.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `author`: the author of the model.
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    /// `version`: the version of the model.
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// `copyright`: the copyright notice of the model.
    #[serde(
        rename = "@copyright",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub copyright: Option<String>,
    /// `license`: the license text or its name.
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    /// `generationTool`: the tool that generated the FMU.
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    /// `generationDateAndTime`: when the FMU was generated (`xs:dateTime`).
    #[serde(
        rename = "@generationDateAndTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_date_and_time: Option<String>,
    /// `variableNamingConvention`: `flat` (default) or `structured`.
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// `<ModelExchange>`: present when the FMU implements Model Exchange.
    #[serde(
        rename = "ModelExchange",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub model_exchange: Option<ModelExchange>,
    /// `<CoSimulation>`: present when the FMU implements Co-Simulation.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
    /// `<ScheduledExecution>`: present when the FMU implements Scheduled Execution.
    #[serde(
        rename = "ScheduledExecution",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub scheduled_execution: Option<ScheduledExecution>,
    /// `<UnitDefinitions>`: the units that variables and types refer to by name.
    #[serde(
        rename = "UnitDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    /// `<TypeDefinitions>`: the types that variables declare with `declaredType`.
    #[serde(
        rename = "TypeDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub type_definitions: Option<TypeDefinitions>,
    /// `<LogCategories>`: the categories `fmi3SetDebugLogging` accepts.
    #[serde(
        rename = "LogCategories",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub log_categories: Option<LogCategories>,
    /// `<DefaultExperiment>`: the suggested start/stop time, tolerance and step size.
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>`: every variable in document order.
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`: outputs, derivatives, clocked states, initial unknowns and event
    /// indicators with their dependencies.
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

impl FmiModelDescription {
    /// Parse an FMI 3.0 modelDescription.xml (tolerant to vendor annotations and unknown
    /// attributes and elements).
    #[cfg(feature = "read")]
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        crate::from_document(xml)
    }

    /// Write as an indented XML document with declaration.
    pub fn to_xml(&self) -> Result<String, SchemaError> {
        crate::to_document(self, "fmiModelDescription")
    }

    /// The variables in document order.
    pub fn variables(&self) -> &[Variable] {
        &self.model_variables.variables
    }

    /// The (first) variable with value reference `vr`.
    pub fn variable_by_vr(&self, vr: u32) -> Option<&Variable> {
        self.variables().iter().find(|v| v.value_reference() == vr)
    }

    /// The variable called `name` (aliases are not searched).
    pub fn variable_by_name(&self, name: &str) -> Option<&Variable> {
        self.variables().iter().find(|v| v.name() == name)
    }
}

/// `<ModelExchange>`: the model identifier and the capability flags of the Model Exchange
/// interface (read; the project's FMUs are Co-Simulation only).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelExchange {
    /// `modelIdentifier`: the prefix of the C symbols and the name of the binary.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_execution_tool: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `canGetAndSetFMUState`.
    #[serde(
        rename = "@canGetAndSetFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUState`.
    #[serde(
        rename = "@canSerializeFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<bool>,
    /// `providesDirectionalDerivatives`.
    #[serde(
        rename = "@providesDirectionalDerivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_directional_derivatives: Option<bool>,
    /// `providesAdjointDerivatives`.
    #[serde(
        rename = "@providesAdjointDerivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_adjoint_derivatives: Option<bool>,
    /// `providesPerElementDependencies`.
    #[serde(
        rename = "@providesPerElementDependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_per_element_dependencies: Option<bool>,
    /// `needsCompletedIntegratorStep`.
    #[serde(
        rename = "@needsCompletedIntegratorStep",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_completed_integrator_step: Option<bool>,
    /// `providesEvaluateDiscreteStates`.
    #[serde(
        rename = "@providesEvaluateDiscreteStates",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_evaluate_discrete_states: Option<bool>,
}

/// `<CoSimulation>`: the model identifier and the capability flags of the Co-Simulation
/// interface. Every flag is `false` when absent.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct CoSimulation {
    /// `modelIdentifier`: the prefix of the C symbols and the name of the binary.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `canHandleVariableCommunicationStepSize`: `fmi3DoStep` accepts a step size that changes.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    /// `canGetAndSetFMUState`: `fmi3GetFMUState`, `fmi3SetFMUState`, `fmi3FreeFMUState` work.
    #[serde(
        rename = "@canGetAndSetFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUState`: `fmi3SerializeFMUState` and `fmi3DeserializeFMUState` work.
    #[serde(
        rename = "@canSerializeFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`: at most one instance per process.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `providesDirectionalDerivatives`: `fmi3GetDirectionalDerivative` works.
    #[serde(
        rename = "@providesDirectionalDerivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_directional_derivatives: Option<bool>,
    /// `providesAdjointDerivatives`: `fmi3GetAdjointDerivative` works.
    #[serde(
        rename = "@providesAdjointDerivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_adjoint_derivatives: Option<bool>,
    /// `hasEventMode`: the FMU supports event mode in Co-Simulation.
    #[serde(
        rename = "@hasEventMode",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub has_event_mode: Option<bool>,
    /// `canReturnEarlyAfterIntermediateUpdate`: `fmi3DoStep` may end early on request.
    #[serde(
        rename = "@canReturnEarlyAfterIntermediateUpdate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_return_early_after_intermediate_update: Option<bool>,
    /// `providesIntermediateUpdate`: the FMU calls the intermediate update callback.
    #[serde(
        rename = "@providesIntermediateUpdate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_intermediate_update: Option<bool>,
    /// `needsExecutionTool`: the FMU needs the tool that generated it to run.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_execution_tool: Option<bool>,
    /// `providesPerElementDependencies`: dependencies are given per array element too.
    #[serde(
        rename = "@providesPerElementDependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_per_element_dependencies: Option<bool>,
    /// `fixedInternalStepSize`: the FMU's internal step size in s, if fixed.
    #[serde(
        rename = "@fixedInternalStepSize",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub fixed_internal_step_size: Option<f64>,
    /// `maxOutputDerivativeOrder`: the highest order `fmi3GetOutputDerivatives` provides.
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<u32>,
    /// `recommendedIntermediateInputSmoothness`.
    #[serde(
        rename = "@recommendedIntermediateInputSmoothness",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub recommended_intermediate_input_smoothness: Option<i32>,
    /// `mightReturnEarlyFromDoStep`: `fmi3DoStep` may end before the requested time.
    #[serde(
        rename = "@mightReturnEarlyFromDoStep",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub might_return_early_from_do_step: Option<bool>,
    /// `providesEvaluateDiscreteStates`: `fmi3EvaluateDiscreteStates` works.
    #[serde(
        rename = "@providesEvaluateDiscreteStates",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_evaluate_discrete_states: Option<bool>,
}

/// `<ScheduledExecution>`: the model identifier and the common capability flags (read; the
/// project's FMUs are Co-Simulation only).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ScheduledExecution {
    /// `modelIdentifier`: the prefix of the C symbols and the name of the binary.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_execution_tool: Option<bool>,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    /// `canGetAndSetFMUState`.
    #[serde(
        rename = "@canGetAndSetFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    /// `canSerializeFMUState`.
    #[serde(
        rename = "@canSerializeFMUState",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<bool>,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct UnitDefinitions {
    /// The `<Unit>` elements.
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// A `<Unit>`: its name, its SI base-unit form and its display units.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct Unit {
    /// `name`: the unit's name as variables reference it (e.g. `m/s2`).
    #[serde(rename = "@name")]
    pub name: String,
    /// `<BaseUnit>`: the unit in SI base units; absent if not given.
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    /// `<DisplayUnit>`s: units for showing values of this unit.
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnit>,
}

/// A `<BaseUnit>`: SI exponents (absent = 0), with `base_value = factor * unit_value + offset`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct BaseUnit {
    /// Exponent of kilogram.
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    pub kg: Option<i32>,
    /// Exponent of metre.
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    /// Exponent of second.
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<i32>,
    /// Exponent of ampere.
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    pub a: Option<i32>,
    /// Exponent of kelvin.
    #[serde(rename = "@K", default, skip_serializing_if = "Option::is_none")]
    pub k: Option<i32>,
    /// Exponent of mole.
    #[serde(rename = "@mol", default, skip_serializing_if = "Option::is_none")]
    pub mol: Option<i32>,
    /// Exponent of candela.
    #[serde(rename = "@cd", default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<i32>,
    /// Exponent of radian.
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    pub rad: Option<i32>,
    /// `factor` from unit to base unit (absent = 1).
    #[serde(
        rename = "@factor",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub factor: Option<f64>,
    /// `offset` from unit to base unit (absent = 0).
    #[serde(
        rename = "@offset",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub offset: Option<f64>,
}

/// A `<DisplayUnit>`, with `display_value = factor * unit_value + offset` (or its inverse).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct DisplayUnit {
    /// `name`: the display unit's name (e.g. `mm`, `deg`).
    #[serde(rename = "@name")]
    pub name: String,
    /// `factor` from unit to display unit (absent = 1).
    #[serde(
        rename = "@factor",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub factor: Option<f64>,
    /// `offset` from unit to display unit (absent = 0).
    #[serde(
        rename = "@offset",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub offset: Option<f64>,
    /// `inverse`: the display value is `1 / (factor * value + offset)` (absent = false).
    #[serde(rename = "@inverse", default, skip_serializing_if = "Option::is_none")]
    pub inverse: Option<bool>,
}

/// `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct TypeDefinitions {
    /// The type definitions in document order (an element that is none of the standard's is
    /// skipped).
    #[serde(
        rename = "$value",
        default,
        deserialize_with = "known_types",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub types: Vec<TypeDefinition>,
}

/// One type definition: the element name is the variant.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub enum TypeDefinition {
    /// `<Float32Type>`.
    Float32Type(FloatType),
    /// `<Float64Type>`.
    Float64Type(FloatType),
    /// `<Int8Type>`.
    Int8Type(IntegerType),
    /// `<UInt8Type>`.
    UInt8Type(IntegerType),
    /// `<Int16Type>`.
    Int16Type(IntegerType),
    /// `<UInt16Type>`.
    UInt16Type(IntegerType),
    /// `<Int32Type>`.
    Int32Type(IntegerType),
    /// `<UInt32Type>`.
    UInt32Type(IntegerType),
    /// `<Int64Type>`.
    Int64Type(IntegerType),
    /// `<UInt64Type>`.
    UInt64Type(IntegerType),
    /// `<BooleanType>`.
    BooleanType(SimpleType),
    /// `<StringType>`.
    StringType(SimpleType),
    /// `<BinaryType>`.
    BinaryType(BinaryType),
    /// `<EnumerationType>`.
    EnumerationType(EnumerationType),
    /// `<ClockType>`.
    ClockType(ClockType),
}

impl TypeDefinition {
    /// The type's `name`.
    pub fn name(&self) -> &str {
        match self {
            TypeDefinition::Float32Type(t) | TypeDefinition::Float64Type(t) => &t.name,
            TypeDefinition::Int8Type(t)
            | TypeDefinition::UInt8Type(t)
            | TypeDefinition::Int16Type(t)
            | TypeDefinition::UInt16Type(t)
            | TypeDefinition::Int32Type(t)
            | TypeDefinition::UInt32Type(t)
            | TypeDefinition::Int64Type(t)
            | TypeDefinition::UInt64Type(t) => &t.name,
            TypeDefinition::BooleanType(t) | TypeDefinition::StringType(t) => &t.name,
            TypeDefinition::BinaryType(t) => &t.name,
            TypeDefinition::EnumerationType(t) => &t.name,
            TypeDefinition::ClockType(t) => &t.name,
        }
    }
}

/// A type definition as read: an element that is none of the standard's is skipped.
#[cfg(feature = "read")]
#[derive(Deserialize)]
enum ReadTypeDefinition {
    Float32Type(FloatType),
    Float64Type(FloatType),
    Int8Type(IntegerType),
    UInt8Type(IntegerType),
    Int16Type(IntegerType),
    UInt16Type(IntegerType),
    Int32Type(IntegerType),
    UInt32Type(IntegerType),
    Int64Type(IntegerType),
    UInt64Type(IntegerType),
    BooleanType(SimpleType),
    StringType(SimpleType),
    BinaryType(BinaryType),
    EnumerationType(EnumerationType),
    ClockType(ClockType),
    #[serde(other)]
    Unknown,
}

#[cfg(feature = "read")]
fn known_types<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<TypeDefinition>, D::Error> {
    use ReadTypeDefinition as R;
    use TypeDefinition as T;
    Ok(Vec::<R>::deserialize(d)?
        .into_iter()
        .filter_map(|t| {
            Some(match t {
                R::Float32Type(x) => T::Float32Type(x),
                R::Float64Type(x) => T::Float64Type(x),
                R::Int8Type(x) => T::Int8Type(x),
                R::UInt8Type(x) => T::UInt8Type(x),
                R::Int16Type(x) => T::Int16Type(x),
                R::UInt16Type(x) => T::UInt16Type(x),
                R::Int32Type(x) => T::Int32Type(x),
                R::UInt32Type(x) => T::UInt32Type(x),
                R::Int64Type(x) => T::Int64Type(x),
                R::UInt64Type(x) => T::UInt64Type(x),
                R::BooleanType(x) => T::BooleanType(x),
                R::StringType(x) => T::StringType(x),
                R::BinaryType(x) => T::BinaryType(x),
                R::EnumerationType(x) => T::EnumerationType(x),
                R::ClockType(x) => T::ClockType(x),
                R::Unknown => return None,
            })
        })
        .collect())
}

/// `<Float32Type>`/`<Float64Type>`: defaults for the variables that declare it.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct FloatType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `quantity`: the physical quantity.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `unit`: the name of a `<Unit>`.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// `displayUnit`: one of the unit's `<DisplayUnit>`s.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    /// `relativeQuantity`.
    #[serde(
        rename = "@relativeQuantity",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub relative_quantity: Option<bool>,
    /// `unbounded`.
    #[serde(
        rename = "@unbounded",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unbounded: Option<bool>,
    /// `min`.
    #[serde(
        rename = "@min",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub min: Option<f64>,
    /// `max`.
    #[serde(
        rename = "@max",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max: Option<f64>,
    /// `nominal`.
    #[serde(
        rename = "@nominal",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub nominal: Option<f64>,
}

/// `<Int8Type>` ... `<UInt64Type>`: the range of the variables that declare it (as `i128`,
/// which holds every integer type's values).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct IntegerType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i128>,
    /// `max`.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i128>,
}

/// `<BooleanType>`/`<StringType>`: a name and a description.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct SimpleType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<BinaryType>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct BinaryType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `mimeType` (default `application/octet-stream`).
    #[serde(rename = "@mimeType", default, skip_serializing_if = "Option::is_none")]
    pub mime_type: Option<String>,
    /// `maxSize`: the largest number of bytes.
    #[serde(rename = "@maxSize", default, skip_serializing_if = "Option::is_none")]
    pub max_size: Option<u64>,
}

/// `<EnumerationType>`: the items of the enumeration variables that declare it.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct EnumerationType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `min`: the smallest item value allowed.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i64>,
    /// `max`: the largest item value allowed.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i64>,
    /// The `<Item>`s.
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

/// An `<Item>` of an enumeration type.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct Item {
    /// `name`: the item's name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `value`: the integer that stands for the item.
    #[serde(rename = "@value")]
    pub value: i64,
    /// `description`: what the item means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<ClockType>`: defaults for the clocks that declare it.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ClockType {
    /// `name`: the type's name, referenced by `declaredType`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the type means.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `canBeDeactivated`.
    #[serde(
        rename = "@canBeDeactivated",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_deactivated: Option<bool>,
    /// `priority`.
    #[serde(rename = "@priority", default, skip_serializing_if = "Option::is_none")]
    pub priority: Option<u32>,
    /// `intervalVariability`.
    #[serde(
        rename = "@intervalVariability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_variability: Option<String>,
    /// `intervalDecimal` in s.
    #[serde(
        rename = "@intervalDecimal",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_decimal: Option<f64>,
    /// `shiftDecimal` in s.
    #[serde(
        rename = "@shiftDecimal",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_decimal: Option<f64>,
    /// `supportsFraction`.
    #[serde(
        rename = "@supportsFraction",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub supports_fraction: Option<bool>,
    /// `resolution`.
    #[serde(
        rename = "@resolution",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub resolution: Option<u64>,
    /// `intervalCounter`.
    #[serde(
        rename = "@intervalCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub interval_counter: Option<u64>,
    /// `shiftCounter`.
    #[serde(
        rename = "@shiftCounter",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub shift_counter: Option<u64>,
}

/// `<LogCategories>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct LogCategories {
    /// The `<Category>` elements.
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// A log `<Category>`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct Category {
    /// `name`: as passed to `fmi3SetDebugLogging` and the logger callback.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`: what the category reports.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`; each value is only a suggestion to the importer.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct DefaultExperiment {
    /// `startTime` in s.
    #[serde(
        rename = "@startTime",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<f64>,
    /// `stopTime` in s.
    #[serde(
        rename = "@stopTime",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub stop_time: Option<f64>,
    /// `tolerance`: the relative tolerance for the FMU's solver.
    #[serde(
        rename = "@tolerance",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<f64>,
    /// `stepSize`: the communication step size in s.
    #[serde(
        rename = "@stepSize",
        with = "xs::opt",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub step_size: Option<f64>,
}

/// `<ModelStructure>`: the unknowns by kind, in the standard's order.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct ModelStructure {
    /// `<Output>`: one per output variable.
    #[serde(rename = "Output", default, skip_serializing_if = "Vec::is_empty")]
    pub outputs: Vec<Unknown>,
    /// `<ContinuousStateDerivative>`: one per state derivative (Model Exchange).
    #[serde(
        rename = "ContinuousStateDerivative",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub continuous_state_derivatives: Vec<Unknown>,
    /// `<ClockedState>`: one per clocked state.
    #[serde(
        rename = "ClockedState",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub clocked_states: Vec<Unknown>,
    /// `<InitialUnknown>`: the unknowns computed in initialization mode.
    #[serde(
        rename = "InitialUnknown",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub initial_unknowns: Vec<Unknown>,
    /// `<EventIndicator>`: one per event indicator (Model Exchange).
    #[serde(
        rename = "EventIndicator",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub event_indicators: Vec<Unknown>,
}

/// An unknown of the ModelStructure: a variable and the variables it depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
#[cfg_attr(feature = "read", derive(Deserialize))]
pub struct Unknown {
    /// `valueReference` of the unknown.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// `dependencies`: `None` (absent) = may depend on every known; `Some` = exactly these
    /// value references (`Some(vec![])`: on none).
    #[serde(
        rename = "@dependencies",
        with = "xs::opt_list",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<Vec<u32>>,
    /// `dependenciesKind`: one kind per dependency (`dependent`, `constant`, `fixed`,
    /// `tunable`, `discrete`).
    #[serde(
        rename = "@dependenciesKind",
        with = "xs::opt_list",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies_kind: Option<Vec<String>>,
}
