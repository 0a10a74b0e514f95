//! The data model of an SSP 1.0 system: one flat system of FMU components, their connectors, the
//! connections between them and the parameter bindings. This is what the master needs; the parts
//! of SSP it cannot execute (sub-systems, parameter mappings, non-linear transformations) are
//! rejected by the reader instead of being silently dropped.

use std::fmt;

/// MIME type of an FMU component (the SSD default for `ssd:Component/@type`).
pub const FMU_MIME_TYPE: &str = "application/x-fmu-sharedlibrary";
/// MIME type of a parameter set (the SSD default for `ssd:ParameterBinding/@type`).
pub const PARAMETER_SET_MIME_TYPE: &str = "application/x-ssp-parameter-set";

/// `ssd:System` (with the few top-level facts of its `ssd:SystemStructureDescription`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct System {
    /// `ssd:System/@name` (also written as the SSD's `name`).
    pub name: String,
    /// `ssd:System/@description`.
    pub description: Option<String>,
    /// The system's own interface (connections to it have no element).
    pub connectors: Vec<Connector>,
    /// `ssd:Elements`: the FMU components.
    pub components: Vec<Component>,
    /// `ssd:Connections`.
    pub connections: Vec<Connection>,
    /// System-level bindings: parameter names are hierarchical (`Component.variable`) once the
    /// binding's prefix is prepended. They take precedence over component-level bindings.
    pub parameter_bindings: Vec<ParameterBinding>,
    /// `ssd:DefaultExperiment` of the SSD, if present.
    pub default_experiment: Option<DefaultExperiment>,
}

/// `ssd:DefaultExperiment` (SSP 1.0 has only start and stop time).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    /// `startTime` in s.
    pub start_time: Option<f64>,
    /// `stopTime` in s.
    pub stop_time: Option<f64>,
}

/// `ssd:Component`.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// `@name`: unique in the system; connections refer to it.
    pub name: String,
    /// URI of the implementation relative to the SSD, e.g. `resources/PrrPlant.fmu`.
    pub source: String,
    /// MIME type, [`FMU_MIME_TYPE`] for FMUs.
    pub component_type: String,
    /// `any` (absent), `CoSimulation` or `ModelExchange`.
    pub implementation: Option<String>,
    /// `@description`.
    pub description: Option<String>,
    /// `ssd:Connectors`: the FMU variables the system uses.
    pub connectors: Vec<Connector>,
    /// Component-level bindings: parameter names are the FMU's variable names (after the prefix).
    pub parameter_bindings: Vec<ParameterBinding>,
}

impl Component {
    /// An FMU component without connectors and bindings.
    pub fn fmu(name: impl Into<String>, source: impl Into<String>) -> Self {
        Component {
            name: name.into(),
            source: source.into(),
            component_type: FMU_MIME_TYPE.into(),
            implementation: None,
            description: None,
            connectors: Vec::new(),
            parameter_bindings: Vec::new(),
        }
    }

    /// The connector with this name.
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

/// `ssd:Connector/@kind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ConnectorKind {
    /// `input`: the value is set from a connection.
    Input,
    /// `output`: the value is read for connections.
    Output,
    /// `parameter`: set by a parameter binding before initialization.
    Parameter,
    /// `calculatedParameter`: computed by the component during initialization.
    CalculatedParameter,
    /// Only meaningful on signal dictionary references.
    Inout,
}

impl ConnectorKind {
    /// The SSP name of the kind (`input`, `calculatedParameter`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
        }
    }

    /// The kind for an SSP name; `None` if `s` is not one.
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::Inout,
            _ => return None,
        })
    }
}

impl fmt::Display for ConnectorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The optional type element of a connector (`ssc:Real`, `ssc:Integer`, ...).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConnectorType {
    /// `ssc:Real`, with its optional unit.
    Real {
        /// `@unit`: the name of an `ssc:Unit` of the SSD.
        unit: Option<String>,
    },
    /// `ssc:Integer`.
    Integer,
    /// `ssc:Boolean`.
    Boolean,
    /// `ssc:String`.
    String,
    /// `name` refers to an `ssc:Enumeration` of the SSD (or the FMU's declared type).
    Enumeration {
        /// The enumeration's name.
        name: String,
    },
    /// `ssc:Binary`, with its optional MIME type.
    Binary {
        /// `@mime-type`.
        mime_type: Option<String>,
    },
}

impl ConnectorType {
    /// The FMI type name (`Real`, `Integer`, ...), comparable with `VariableKind::type_name`.
    pub fn type_name(&self) -> &'static str {
        match self {
            ConnectorType::Real { .. } => "Real",
            ConnectorType::Integer => "Integer",
            ConnectorType::Boolean => "Boolean",
            ConnectorType::String => "String",
            ConnectorType::Enumeration { .. } => "Enumeration",
            ConnectorType::Binary { .. } => "Binary",
        }
    }
}

/// `ssd:Connector`.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// For a component: the FMU variable's name.
    pub name: String,
    /// `@kind`.
    pub kind: ConnectorKind,
    /// Optional in SSP 1.0; the writer emits it when known.
    pub connector_type: Option<ConnectorType>,
    /// `@description`.
    pub description: Option<String>,
}

impl Connector {
    /// A connector of the given kind and type, without description.
    pub fn new(
        name: impl Into<String>,
        kind: ConnectorKind,
        connector_type: Option<ConnectorType>,
    ) -> Self {
        Connector {
            name: name.into(),
            kind,
            connector_type,
            description: None,
        }
    }

    /// A `Real` connector without unit.
    pub fn real(name: impl Into<String>, kind: ConnectorKind) -> Self {
        Self::new(name, kind, Some(ConnectorType::Real { unit: None }))
    }
}

/// `ssc:LinearTransformation` on a connection: `end = factor * start + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTransformation {
    /// `@factor`.
    pub factor: f64,
    /// `@offset`.
    pub offset: f64,
}

/// `ssd:Connection`. `None` as element means the system itself (a system connector).
/// The master (and fmu-manipulation-toolbox) read `start` as the source of the data flow: the
/// validator requires start = output / system input, end = input / system output.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Connection {
    /// `@startElement`: the component the value comes from; `None` for the system.
    pub start_element: Option<String>,
    /// `@startConnector`.
    pub start_connector: String,
    /// `@endElement`: the component the value goes to; `None` for the system.
    pub end_element: Option<String>,
    /// `@endConnector`.
    pub end_connector: String,
    /// Applied by the importer to the transported value (only `LinearTransformation` is read;
    /// other SSP transformations are rejected by the reader).
    pub linear_transformation: Option<LinearTransformation>,
}

impl Connection {
    /// A component-to-component connection.
    pub fn new(
        start_element: impl Into<String>,
        start_connector: impl Into<String>,
        end_element: impl Into<String>,
        end_connector: impl Into<String>,
    ) -> Self {
        Connection {
            start_element: Some(start_element.into()),
            start_connector: start_connector.into(),
            end_element: Some(end_element.into()),
            end_connector: end_connector.into(),
            linear_transformation: None,
        }
    }

    /// `element.connector` of the start (just `connector` for the system).
    pub fn start_path(&self) -> String {
        endpoint_path(self.start_element.as_deref(), &self.start_connector)
    }

    /// `element.connector` of the end (just `connector` for the system).
    pub fn end_path(&self) -> String {
        endpoint_path(self.end_element.as_deref(), &self.end_connector)
    }
}

pub(crate) fn endpoint_path(element: Option<&str>, connector: &str) -> String {
    match element {
        Some(e) if !e.is_empty() => format!("{e}.{connector}"),
        _ => connector.to_string(),
    }
}

impl fmt::Display for Connection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} -> {}", self.start_path(), self.end_path())
    }
}

/// `ssd:ParameterBinding`: either a reference to an `.ssv` file (`source`) or inline values.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterBinding {
    /// URI of an `.ssv` file relative to the SSD, e.g. `resources/synchronous.ssv`.
    pub source: Option<String>,
    /// Prepended to every parameter name of the set (empty = none).
    pub prefix: String,
    /// The parameter values: the inline `ssd:ParameterValues` when `source` is `None`, or the
    /// parsed contents of `source` once loaded ([`crate::ssp::SspArchive::open`] loads them).
    /// The writer emits inline values only when `source` is `None`.
    pub values: Option<ParameterSet>,
}

impl ParameterBinding {
    /// A binding to an `.ssv` file, with its contents already known.
    pub fn to_source(source: impl Into<String>, values: Option<ParameterSet>) -> Self {
        ParameterBinding {
            source: Some(source.into()),
            prefix: String::new(),
            values,
        }
    }

    /// A binding with inline values.
    pub fn inline(values: ParameterSet) -> Self {
        ParameterBinding {
            source: None,
            prefix: String::new(),
            values: Some(values),
        }
    }

    /// `(prefix + name, value)` of every parameter (empty if the source is not loaded).
    pub fn qualified_parameters(&self) -> impl Iterator<Item = (String, &ParameterValue)> + '_ {
        self.values
            .iter()
            .flat_map(|s| s.parameters.iter())
            .map(|(n, v)| (format!("{}{}", self.prefix, n), v))
    }

    /// Where the values come from, for messages: the source or `inline values`.
    pub fn origin(&self) -> String {
        match &self.source {
            Some(s) => s.clone(),
            None => "inline values".into(),
        }
    }
}

/// `ssv:ParameterSet`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterSet {
    /// `@name` of the `ssv:ParameterSet`.
    pub name: String,
    /// `@description`.
    pub description: Option<String>,
    /// In document order; names are variable names (component binding) or hierarchical names
    /// (system binding).
    pub parameters: Vec<(String, ParameterValue)>,
}

impl ParameterSet {
    /// An empty set named `name`.
    pub fn new(name: impl Into<String>) -> Self {
        ParameterSet {
            name: name.into(),
            description: None,
            parameters: Vec::new(),
        }
    }

    /// Builder: append a parameter.
    pub fn with(mut self, name: impl Into<String>, value: ParameterValue) -> Self {
        self.parameters.push((name.into(), value));
        self
    }

    /// The last value given for `name` (later entries win, as between bindings).
    pub fn get(&self, name: &str) -> Option<&ParameterValue> {
        self.parameters
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }
}

/// The value of an `ssv:Parameter`.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    /// `ssv:Real`, in the unit of the variable (SI in this project).
    Real(f64),
    /// `ssv:Integer`.
    Integer(i64),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:String`.
    String(String),
    /// SSP writes the item *name* (`pid`); an item's numeric value (`2`) is accepted too.
    /// Resolve with [`crate::ssp::resolve_enumeration`].
    Enumeration(String),
}

impl ParameterValue {
    /// The SSP/FMI type name (`Real`, `Integer`, ...), for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParameterValue::Real(_) => "Real",
            ParameterValue::Integer(_) => "Integer",
            ParameterValue::Boolean(_) => "Boolean",
            ParameterValue::String(_) => "String",
            ParameterValue::Enumeration(_) => "Enumeration",
        }
    }
}

impl fmt::Display for ParameterValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParameterValue::Real(x) => f.write_str(&fmi_schema::xs_double::format(*x)),
            ParameterValue::Integer(i) => write!(f, "{i}"),
            ParameterValue::Boolean(b) => write!(f, "{b}"),
            ParameterValue::String(s) | ParameterValue::Enumeration(s) => f.write_str(s),
        }
    }
}

impl System {
    /// An empty system named `name`.
    pub fn new(name: impl Into<String>) -> Self {
        System {
            name: name.into(),
            ..Default::default()
        }
    }

    /// The component with this name.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The component with this name, mutable.
    pub fn component_mut(&mut self, name: &str) -> Option<&mut Component> {
        self.components.iter_mut().find(|c| c.name == name)
    }

    /// The system connector with this name.
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }

    /// All bindings (system level first, then each component's), with the component's name.
    pub fn all_bindings(&self) -> impl Iterator<Item = (Option<&str>, &ParameterBinding)> + '_ {
        self.parameter_bindings
            .iter()
            .map(|b| (None, b))
            .chain(self.components.iter().flat_map(|c| {
                c.parameter_bindings
                    .iter()
                    .map(move |b| (Some(c.name.as_str()), b))
            }))
    }

    /// The start values to apply to `component`'s variables, with SSP precedence: component
    /// bindings in document order (later wins), then system bindings (which win over component
    /// bindings). Names are the FMU's variable names, in order of first appearance.
    /// Bindings whose source is not loaded contribute nothing; [`crate::ssp::validate`] reports
    /// them.
    pub fn effective_parameters(&self, component: &str) -> Vec<(String, ParameterValue)> {
        let mut out: Vec<(String, ParameterValue)> = Vec::new();
        let mut put = |name: String, value: &ParameterValue| {
            if let Some(slot) = out.iter_mut().find(|(n, _)| *n == name) {
                slot.1 = value.clone();
            } else {
                out.push((name, value.clone()));
            }
        };
        if let Some(c) = self.component(component) {
            for b in &c.parameter_bindings {
                for (name, value) in b.qualified_parameters() {
                    put(name, value);
                }
            }
        }
        for b in &self.parameter_bindings {
            for (name, value) in b.qualified_parameters() {
                if let Some((c, var)) = self.split_hierarchical(&name) {
                    if c == component {
                        put(var.to_string(), value);
                    }
                }
            }
        }
        out
    }

    /// Split a hierarchical name `Component.variable` at the longest component name that
    /// prefixes it (component names may contain dots).
    pub fn split_hierarchical<'a>(&self, name: &'a str) -> Option<(&str, &'a str)> {
        self.components
            .iter()
            .filter(|c| {
                name.len() > c.name.len() + 1
                    && name.starts_with(&c.name)
                    && name.as_bytes()[c.name.len()] == b'.'
            })
            .max_by_key(|c| c.name.len())
            .map(|c| (c.name.as_str(), &name[c.name.len() + 1..]))
    }
}
