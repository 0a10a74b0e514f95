//! Validation of a system against the model descriptions of its FMUs.

use std::collections::{HashMap, HashSet};

use fmi2::schema::{FmiModelDescription, ScalarVariable, VariableKind};

use super::SspError;
use super::model::*;

/// The FMI value of an enumeration parameter: `value` is an item name (`pid`, as SSP writes it),
/// an item's number as text (`2`), or an `Integer` that is an item's value. `None` if `var` is
/// not an enumeration or the value names no item of its declared type.
pub fn resolve_enumeration(
    md: &FmiModelDescription,
    var: &ScalarVariable,
    value: &ParameterValue,
) -> Option<i32> {
    let items = enumeration_items(md, var)?;
    match value {
        ParameterValue::Enumeration(s) => items
            .iter()
            .find(|i| i.name == *s)
            .map(|i| i.value)
            .or_else(|| {
                let n = s.trim().parse::<i32>().ok()?;
                items.iter().find(|i| i.value == n).map(|i| i.value)
            }),
        ParameterValue::Integer(n) => items
            .iter()
            .find(|i| i64::from(i.value) == *n)
            .map(|i| i.value),
        _ => None,
    }
}

fn enumeration_items<'a>(
    md: &'a FmiModelDescription,
    var: &ScalarVariable,
) -> Option<&'a [fmi2::schema::ItemXml]> {
    let declared = &var.enumeration.as_ref()?.declared_type;
    md.type_definitions
        .as_ref()?
        .simple_types
        .iter()
        .find(|t| t.name == *declared)?
        .enumeration
        .as_ref()
        .map(|e| e.items.as_slice())
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    SignalSource,
    SignalSink,
    ParamSource,
    ParamSink,
    /// `inout` system connector: direction from the connections.
    Any,
}

#[derive(Debug, Clone, PartialEq, Eq)]
struct TypeInfo {
    base: &'static str,
    declared: Option<String>,
}

impl std::fmt::Display for TypeInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.declared {
            Some(d) => write!(f, "{} ({d})", self.base),
            None => f.write_str(self.base),
        }
    }
}

struct End {
    path: String,
    /// `an output (causality output)` etc.
    what: String,
    role: Role,
    ty: Option<TypeInfo>,
}

fn var_type(v: &ScalarVariable) -> Option<TypeInfo> {
    let kind = v.kind()?;
    let declared = match &kind {
        VariableKind::Enumeration(e) => Some(e.declared_type.clone()),
        _ => None,
    };
    Some(TypeInfo {
        base: kind.type_name(),
        declared,
    })
}

fn connector_type_info(t: &ConnectorType) -> TypeInfo {
    TypeInfo {
        base: t.type_name(),
        declared: None,
    }
}

fn expected_kind(causality: &str) -> Option<ConnectorKind> {
    Some(match causality {
        "input" => ConnectorKind::Input,
        "output" => ConnectorKind::Output,
        "parameter" => ConnectorKind::Parameter,
        "calculatedParameter" => ConnectorKind::CalculatedParameter,
        _ => return None,
    })
}

fn has_start(v: &ScalarVariable) -> bool {
    match v.kind() {
        Some(VariableKind::Real(x)) => x.start.is_some(),
        Some(VariableKind::Integer(x)) => x.start.is_some(),
        Some(VariableKind::Boolean(x)) => x.start.is_some(),
        Some(VariableKind::String(x)) => x.start.is_some(),
        Some(VariableKind::Enumeration(x)) => x.start.is_some(),
        None => false,
    }
}

struct Fmu<'a> {
    md: &'a FmiModelDescription,
    vars: HashMap<&'a str, &'a ScalarVariable>,
}

/// Check `system` against the model description of each component (keyed by component name).
/// Rejects, naming `component.connector`: unknown variables in connectors, connections and
/// parameter bindings; connector kinds that differ from the variable's causality; connections
/// that do not go from an output (or system input) to an input (or system output), or from a
/// calculatedParameter to a parameter; type mismatches; inputs with several sources; declared
/// inputs left unconnected (fmpy's `simulate_ssp` needs every input connector connected);
/// bindings to variables that are not parameters or inputs with a start value, or with a value
/// of the wrong type, outside [min, max] or naming no enumeration item; bindings whose `.ssv`
/// was not loaded. All problems are returned together in [`SspError::Invalid`].
pub fn validate(
    system: &System,
    descriptions: &HashMap<String, FmiModelDescription>,
) -> Result<(), SspError> {
    let mut problems: Vec<String> = Vec::new();
    let sys = system.name.as_str();

    // Components and their FMUs.
    let mut seen = HashSet::new();
    let mut fmus: HashMap<&str, Fmu> = HashMap::new();
    for c in &system.components {
        if !seen.insert(c.name.as_str()) {
            problems.push(format!("component '{}' is declared twice", c.name));
        }
        if c.component_type != FMU_MIME_TYPE {
            problems.push(format!(
                "component '{}': type '{}' is not supported (only FMUs, {FMU_MIME_TYPE})",
                c.name, c.component_type
            ));
        }
        if c.implementation.as_deref() == Some("ModelExchange") {
            problems.push(format!(
                "component '{}': implementation ModelExchange is not supported",
                c.name
            ));
        }
        let Some(md) = descriptions.get(&c.name) else {
            problems.push(format!(
                "component '{}': no modelDescription given for {}",
                c.name, c.source
            ));
            continue;
        };
        if md.co_simulation.is_none() {
            problems.push(format!(
                "component '{}': FMU '{}' has no CoSimulation implementation",
                c.name, md.model_name
            ));
        }
        let vars = md
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.as_str(), v))
            .collect();
        fmus.insert(c.name.as_str(), Fmu { md, vars });
    }
    let unknown_var = |c: &str, v: &str, md: &FmiModelDescription, ctx: &str| {
        format!(
            "{c}.{v}: {ctx}unknown variable (no '{v}' in the modelDescription of '{}')",
            md.model_name
        )
    };

    // Connectors.
    let mut seen = HashSet::new();
    for k in &system.connectors {
        if !seen.insert(k.name.as_str()) {
            problems.push(format!("{sys}.{}: system connector declared twice", k.name));
        }
    }
    for c in &system.components {
        let mut seen = HashSet::new();
        for k in &c.connectors {
            if !seen.insert(k.name.as_str()) {
                problems.push(format!("{}.{}: connector declared twice", c.name, k.name));
            }
            let Some(fmu) = fmus.get(c.name.as_str()) else {
                continue;
            };
            let Some(v) = fmu.vars.get(k.name.as_str()) else {
                problems.push(unknown_var(&c.name, &k.name, fmu.md, "connector names an "));
                continue;
            };
            if expected_kind(v.causality()) != Some(k.kind) {
                problems.push(format!(
                    "{}.{}: connector kind '{}' does not match the variable's causality '{}'",
                    c.name,
                    k.name,
                    k.kind,
                    v.causality()
                ));
            }
            if let (Some(t), Some(vt)) = (&k.connector_type, var_type(v)) {
                if t.type_name() != vt.base {
                    problems.push(format!(
                        "{}.{}: connector type {} does not match the variable's type {}",
                        c.name,
                        k.name,
                        t.type_name(),
                        vt
                    ));
                }
            }
        }
    }

    // Connections.
    let resolve = |element: Option<&str>,
                   connector: &str,
                   problems: &mut Vec<String>,
                   conn: &Connection|
     -> Option<End> {
        match element {
            None => {
                let path = format!("{sys}.{connector}");
                let Some(k) = system.connector(connector) else {
                    problems.push(format!(
                        "connection {conn}: '{connector}' is not a connector of system '{sys}'"
                    ));
                    return None;
                };
                let (role, what) = match k.kind {
                    ConnectorKind::Input => (Role::SignalSource, "a system input"),
                    ConnectorKind::Output => (Role::SignalSink, "a system output"),
                    ConnectorKind::Parameter => (Role::ParamSource, "a system parameter"),
                    ConnectorKind::CalculatedParameter => {
                        (Role::ParamSink, "a system calculatedParameter")
                    }
                    ConnectorKind::Inout => (Role::Any, "a system inout"),
                };
                Some(End {
                    path,
                    what: what.into(),
                    role,
                    ty: k.connector_type.as_ref().map(connector_type_info),
                })
            }
            Some(e) => {
                let path = format!("{e}.{connector}");
                let Some(c) = system.component(e) else {
                    problems.push(format!("connection {conn}: unknown element '{e}'"));
                    return None;
                };
                if c.connector(connector).is_none() {
                    problems.push(format!(
                        "{path}: used by connection {conn} but not declared in the ssd:Connectors of '{e}'"
                    ));
                }
                let fmu = fmus.get(e)?;
                let Some(v) = fmu.vars.get(connector) else {
                    problems.push(unknown_var(
                        e,
                        connector,
                        fmu.md,
                        &format!("connection {conn} names an "),
                    ));
                    return None;
                };
                let causality = v.causality();
                let role = match causality {
                    "output" => Role::SignalSource,
                    "input" => Role::SignalSink,
                    "calculatedParameter" => Role::ParamSource,
                    "parameter" => Role::ParamSink,
                    other => {
                        problems.push(format!(
                            "{path}: causality '{other}' cannot be connected (connection {conn})"
                        ));
                        return None;
                    }
                };
                let article = if causality.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                };
                Some(End {
                    path,
                    what: format!("{article} {causality}"),
                    role,
                    ty: var_type(v),
                })
            }
        }
    };

    // sink endpoint -> the start paths of the connections into it
    let mut sinks: HashMap<(Option<&str>, &str), Vec<String>> = HashMap::new();
    for conn in &system.connections {
        let start = resolve(
            conn.start_element.as_deref(),
            &conn.start_connector,
            &mut problems,
            conn,
        );
        let end = resolve(
            conn.end_element.as_deref(),
            &conn.end_connector,
            &mut problems,
            conn,
        );
        let (Some(start), Some(end)) = (start, end) else {
            continue;
        };
        use Role::*;
        let ok = matches!(
            (start.role, end.role),
            (SignalSource, SignalSink) | (ParamSource, ParamSink) | (Any, _) | (_, Any)
        );
        if !ok {
            if matches!(
                (start.role, end.role),
                (SignalSink, SignalSource) | (ParamSink, ParamSource)
            ) {
                problems.push(format!(
                    "connection {conn}: reversed: {} is {} and {} is {}; the start must be the source \
                     (output or system input) and the end the sink (input or system output)",
                    start.path, start.what, end.path, end.what
                ));
            } else {
                problems.push(format!(
                    "connection {conn}: causality mismatch: {} is {} and {} is {}; a connection goes from an \
                     output (or system input) to an input (or system output), or from a calculatedParameter \
                     to a parameter",
                    start.path, start.what, end.path, end.what
                ));
            }
        }
        if let (Some(a), Some(b)) = (&start.ty, &end.ty) {
            let declared_differ =
                a.declared.is_some() && b.declared.is_some() && a.declared != b.declared;
            if a.base != b.base || declared_differ {
                problems.push(format!(
                    "connection {conn}: type mismatch: {} is {a}, {} is {b}",
                    start.path, end.path
                ));
            }
        }
        let reversed = matches!(
            (start.role, end.role),
            (SignalSink, SignalSource) | (ParamSink, ParamSource)
        );
        if ok && end.role != Any {
            sinks
                .entry((conn.end_element.as_deref(), conn.end_connector.as_str()))
                .or_default()
                .push(start.path.clone());
        } else if reversed {
            // already reported; the start is what it feeds (no extra "not connected" problem)
            sinks
                .entry((conn.start_element.as_deref(), conn.start_connector.as_str()))
                .or_default()
                .push(end.path.clone());
        }
    }
    let mut multi: Vec<_> = sinks.iter().filter(|(_, v)| v.len() > 1).collect();
    multi.sort_by(|a, b| a.0.cmp(b.0));
    for ((e, k), sources) in multi {
        problems.push(format!(
            "{}: has {} sources ({}); an input takes exactly one",
            endpoint_path(Some(e.unwrap_or(sys)), k),
            sources.len(),
            sources.join(", ")
        ));
    }
    for c in &system.components {
        for k in c
            .connectors
            .iter()
            .filter(|k| k.kind == ConnectorKind::Input)
        {
            if !sinks.contains_key(&(Some(c.name.as_str()), k.name.as_str())) {
                problems.push(format!(
                    "{}.{}: input connector is not connected (fmpy's simulate_ssp requires every declared input \
                     connector to be connected; connect it or remove the connector)",
                    c.name, k.name
                ));
            }
        }
    }
    for k in system
        .connectors
        .iter()
        .filter(|k| k.kind == ConnectorKind::Output)
    {
        if !sinks.contains_key(&(None, k.name.as_str())) {
            problems.push(format!(
                "{sys}.{}: system output connector is not connected",
                k.name
            ));
        }
    }

    // Parameter bindings.
    let check_target = |c: &str,
                        var: &str,
                        value: &ParameterValue,
                        origin: &str,
                        problems: &mut Vec<String>| {
        let Some(fmu) = fmus.get(c) else { return };
        let Some(v) = fmu.vars.get(var) else {
            problems.push(unknown_var(
                c,
                var,
                fmu.md,
                &format!("parameter binding ({origin}) names an "),
            ));
            return;
        };
        let (causality, variability) = (v.causality(), v.variability());
        let settable = match causality {
            "parameter" => {
                matches!(variability, "fixed" | "tunable")
                    && v.initial.as_deref() != Some("calculated")
            }
            "input" => true,
            _ => false,
        };
        if !settable {
            problems.push(format!(
                "{c}.{var}: parameter binding ({origin}) cannot set it (causality '{causality}', variability \
                 '{variability}'): only parameters and inputs with a start value can be bound"
            ));
            return;
        }
        if !has_start(v) {
            problems.push(format!(
                "{c}.{var}: parameter binding ({origin}): the variable has no start value"
            ));
            return;
        }
        let Some(kind) = v.kind() else { return };
        let mismatch = || {
            format!(
                "{c}.{var}: type mismatch: parameter binding ({origin}) gives {} {value}, the variable is {}",
                value.type_name(),
                kind.type_name()
            )
        };
        match (&kind, value) {
            (VariableKind::Real(r), ParameterValue::Real(x)) => {
                if x.is_nan() || r.min.is_some_and(|m| *x < m) || r.max.is_some_and(|m| *x > m) {
                    problems.push(format!(
                        "{c}.{var}: parameter binding ({origin}): {value} is outside [{}, {}]",
                        r.min.map_or("-INF".into(), fmi2::schema::xs_double::format),
                        r.max.map_or("INF".into(), fmi2::schema::xs_double::format)
                    ));
                }
            }
            (VariableKind::Integer(i), ParameterValue::Integer(n)) => {
                let lo = i.min.map_or(i64::from(i32::MIN), i64::from);
                let hi = i.max.map_or(i64::from(i32::MAX), i64::from);
                if *n < lo || *n > hi {
                    problems.push(format!(
                        "{c}.{var}: parameter binding ({origin}): {n} is outside [{lo}, {hi}]"
                    ));
                }
            }
            (VariableKind::Boolean(_), ParameterValue::Boolean(_)) => {}
            (VariableKind::String(_), ParameterValue::String(_)) => {}
            (
                VariableKind::Enumeration(e),
                ParameterValue::Enumeration(_) | ParameterValue::Integer(_),
            ) => match resolve_enumeration(fmu.md, v, value) {
                None => {
                    let items: Vec<String> = enumeration_items(fmu.md, v)
                        .unwrap_or_default()
                        .iter()
                        .map(|i| format!("{}={}", i.name, i.value))
                        .collect();
                    problems.push(format!(
                            "{c}.{var}: parameter binding ({origin}): '{value}' is not an item of enumeration '{}' ({})",
                            e.declared_type,
                            if items.is_empty() { "type not defined in the modelDescription".into() } else { items.join(", ") }
                        ));
                }
                Some(n) => {
                    if e.min.is_some_and(|m| n < m) || e.max.is_some_and(|m| n > m) {
                        problems.push(format!(
                                "{c}.{var}: parameter binding ({origin}): '{value}' ({n}) is outside the variable's [min, max]"
                            ));
                    }
                }
            },
            _ => problems.push(mismatch()),
        }
    };
    for c in &system.components {
        for b in &c.parameter_bindings {
            if b.source.is_some() && b.values.is_none() {
                problems.push(format!(
                    "{}: parameter binding source '{}' was not loaded",
                    c.name,
                    b.origin()
                ));
                continue;
            }
            for (name, value) in b.qualified_parameters() {
                check_target(&c.name, &name, value, &b.origin(), &mut problems);
            }
        }
    }
    for b in &system.parameter_bindings {
        if b.source.is_some() && b.values.is_none() {
            problems.push(format!(
                "{sys}: parameter binding source '{}' was not loaded",
                b.origin()
            ));
            continue;
        }
        for (name, value) in b.qualified_parameters() {
            if let Some((c, var)) = system.split_hierarchical(&name) {
                check_target(c, var, value, &b.origin(), &mut problems);
            } else if system
                .connector(&name)
                .is_some_and(|k| k.kind == ConnectorKind::Parameter)
            {
                // a parameter of the system's own interface
            } else {
                problems.push(format!(
                    "{sys}: parameter '{name}' of the system binding ({}) names no component variable \
                     (expected Component.variable)",
                    b.origin()
                ));
            }
        }
    }

    if problems.is_empty() {
        Ok(())
    } else {
        Err(SspError::Invalid {
            system: system.name.clone(),
            problems,
        })
    }
}
