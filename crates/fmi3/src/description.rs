//! The FMI 3.0 modelDescription.xml of an [`Fmu3`], from the same table as the FMI 2.0 one:
//! arrays for the families (`<Dimension valueReference="0"/>` on the structural parameter, or
//! `<Dimension start="n"/>`), `n` as a UInt64 structuralParameter, units and display units,
//! Enumeration types, and the ModelStructure (`<Output>` and `<InitialUnknown>` with the
//! dependencies of the flat table mapped onto the array variables).

use std::fmt::Write;

use fmu_core::engine::snapshot::fnv1a64;
use fmu_core::units;
use fmu_core::variables::{Causality, Dependencies, Initial, VarType, Variability, Variable};

use crate::layout::{Kind, Layout, Var};
use crate::{Axes, Fmu3};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(x: f64) -> String {
    format!("{x}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// An array's description from its row: `{i}` becomes `i`, `{next}` `i+1`.
fn array_description(d: &str) -> String {
    d.replace("{i}", "i").replace("{next}", "i+1")
}

/// The dependencies of `v` (on flat value references) as FMI 3.0 value references.
fn deps(layout: &Layout, flat: &[Variable], v: &Var, initial: bool) -> Option<String> {
    let mut out: Vec<u32> = Vec::new();
    for k in v.flat..v.flat + v.len {
        let d = match flat.get(k as usize) {
            Some(x) if initial => &x.initial_dependencies,
            Some(x) => &x.dependencies,
            None => return None,
        };
        match d {
            Dependencies::All => return None,
            Dependencies::On(d) => out.extend(d.iter().filter_map(|f| layout.of_flat(*f))),
        }
    }
    out.sort_unstable();
    out.dedup();
    Some(
        out.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" "),
    )
}

fn variable_xml<F: Fmu3>(s: &mut String, flat: &[Variable], v: &Var) {
    let row = &F::ROWS[v.row];
    let x = &flat[v.flat as usize];
    let tag = match v.kind {
        Kind::Float64 => "Float64",
        Kind::Int32 => "Int32",
        Kind::Enumeration => "Enumeration",
        Kind::Boolean => "Boolean",
    };
    let description = if v.array {
        array_description(row.description)
    } else {
        x.description.clone()
    };
    let _ = write!(
        s,
        "    <{tag} name=\"{}\" valueReference=\"{}\"",
        esc(&v.name),
        v.vr
    );
    if let VarType::Enumeration(t) = x.ty {
        let _ = write!(s, " declaredType=\"{t}\"");
    }
    if !description.is_empty() {
        let _ = write!(s, " description=\"{}\"", esc(&description));
    }
    let _ = write!(
        s,
        " causality=\"{}\" variability=\"{}\"",
        causality(x.causality),
        variability(x.variability)
    );
    if x.causality == Causality::Parameter {
        if let Some(i) = x.initial {
            let i = match i {
                Initial::Exact => "exact",
                Initial::Approx => "approx",
                Initial::Calculated => "calculated",
            };
            let _ = write!(s, " initial=\"{i}\"");
        }
    }
    if let Some(u) = x.unit {
        let _ = write!(s, " unit=\"{}\"", esc(u));
    }
    if let Some(u) = x.display_unit {
        let _ = write!(s, " displayUnit=\"{}\"", esc(u));
    }
    let int = |y: f64| format!("{}", y as i64);
    let fmt: &dyn Fn(f64) -> String = match v.kind {
        Kind::Float64 => &num,
        Kind::Boolean => &|y: f64| (y != 0.0).to_string(),
        _ => &int,
    };
    if v.kind != Kind::Enumeration && v.kind != Kind::Boolean {
        if let Some(m) = x.min {
            let _ = write!(s, " min=\"{}\"", fmt(m));
        }
        if let Some(m) = x.max {
            let _ = write!(s, " max=\"{}\"", fmt(m));
        }
    }
    if let Some(st) = x.start {
        let _ = write!(s, " start=\"{}\"", fmt(st));
    }
    if !v.array {
        s.push_str("/>\n");
        return;
    }
    s.push_str(">\n");
    match F::AXES {
        Axes::Structural { .. } => s.push_str("      <Dimension valueReference=\"0\"/>\n"),
        Axes::Fixed(n) => {
            let _ = writeln!(s, "      <Dimension start=\"{n}\"/>");
        }
    }
    let _ = writeln!(s, "    </{tag}>");
}

fn units_xml(s: &mut String, flat: &[Variable]) {
    let used: Vec<&units::Unit> = units::UNITS
        .iter()
        .filter(|u| u.name == "s" || flat.iter().any(|v| v.unit == Some(u.name)))
        .collect();
    if used.is_empty() {
        return;
    }
    s.push_str("  <UnitDefinitions>\n");
    for u in used {
        let b = u.base;
        let mut base = String::new();
        for (name, e) in [
            ("kg", b.kg),
            ("m", b.m),
            ("s", b.s),
            ("A", b.a),
            ("K", b.k),
            ("mol", b.mol),
            ("cd", b.cd),
            ("rad", b.rad),
        ] {
            if e != 0 {
                let _ = write!(base, " {name}=\"{e}\"");
            }
        }
        let _ = writeln!(s, "    <Unit name=\"{}\">", esc(u.name));
        let _ = writeln!(s, "      <BaseUnit{base}/>");
        for d in u.display {
            let _ = write!(
                s,
                "      <DisplayUnit name=\"{}\" factor=\"{}\"",
                esc(d.name),
                num(d.factor)
            );
            if d.offset != 0.0 {
                let _ = write!(s, " offset=\"{}\"", num(d.offset));
            }
            s.push_str("/>\n");
        }
        s.push_str("    </Unit>\n");
    }
    s.push_str("  </UnitDefinitions>\n");
}

/// The modelDescription.xml of `F` with the given instantiation token.
pub fn model_description<F: Fmu3>(token: &str) -> String {
    let n = F::AXES.start();
    let info = F::info(n);
    let flat = &info.variables;
    let layout = Layout::new(F::ROWS, n, flat);
    let caps = info.capabilities;
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        s,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{token}\" description=\"{}\" author=\"{}\" version=\"{}\"",
        esc(info.model_name),
        esc(info.description),
        esc(info.author),
        esc(info.version)
    );
    if let Some(c) = info.copyright {
        let _ = write!(s, " copyright=\"{}\"", esc(c));
    }
    if let Some(l) = info.license {
        let _ = write!(s, " license=\"{}\"", esc(l));
    }
    let _ = writeln!(
        s,
        " generationTool=\"fmi3 (Rust) {}\" variableNamingConvention=\"structured\">",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        s,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"{}\" canGetAndSetFMUState=\"{}\" canSerializeFMUState=\"{}\" canBeInstantiatedOnlyOncePerProcess=\"{}\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" hasEventMode=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" providesIntermediateUpdate=\"false\"/>",
        F::MODEL_IDENTIFIER,
        caps.variable_step_size,
        caps.get_and_set_state,
        caps.serialize_state,
        !caps.many_instances_per_process
    );
    units_xml(&mut s, flat);
    if !info.enum_types.is_empty() {
        s.push_str("  <TypeDefinitions>\n");
        for e in &info.enum_types {
            let _ = writeln!(
                s,
                "    <EnumerationType name=\"{}\" description=\"{}\">",
                esc(e.name),
                esc(e.description)
            );
            for i in &e.items {
                let _ = writeln!(
                    s,
                    "      <Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                    esc(i.name),
                    i.value,
                    esc(i.description)
                );
            }
            s.push_str("    </EnumerationType>\n");
        }
        s.push_str("  </TypeDefinitions>\n");
    }
    s.push_str("  <LogCategories>\n");
    for (c, d) in crate::log::DESCRIPTIONS {
        let _ = writeln!(
            s,
            "    <Category name=\"{}\" description=\"{d}\"/>",
            c.name()
        );
    }
    s.push_str("  </LogCategories>\n");
    let _ = write!(
        s,
        "  <DefaultExperiment startTime=\"{}\"",
        num(info.start_time)
    );
    if let Some(t) = info.stop_time {
        let _ = write!(s, " stopTime=\"{}\"", num(t));
    }
    let _ = writeln!(s, " stepSize=\"{}\"/>", num(info.step_size));
    s.push_str("  <ModelVariables>\n");
    if let Axes::Structural { start, min, max } = F::AXES {
        let _ = writeln!(
            s,
            "    <UInt64 name=\"n\" valueReference=\"0\" description=\"number of axes (actuators in the ring); sets the size of every array\" causality=\"structuralParameter\" variability=\"fixed\" start=\"{start}\" min=\"{min}\" max=\"{max}\"/>"
        );
    }
    for v in &layout.vars {
        variable_xml::<F>(&mut s, flat, v);
    }
    let _ = writeln!(
        s,
        "    <Float64 name=\"time\" valueReference=\"{}\" description=\"simulation time\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>",
        layout.time_vr()
    );
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs: Vec<&Var> = layout
        .vars
        .iter()
        .filter(|v| flat[v.flat as usize].causality == Causality::Output)
        .collect();
    for (tag, initial) in [("Output", false), ("InitialUnknown", true)] {
        for v in &outputs {
            let _ = write!(s, "    <{tag} valueReference=\"{}\"", v.vr);
            if let Some(d) = deps(&layout, flat, v, initial) {
                let _ = write!(s, " dependencies=\"{d}\"");
            }
            s.push_str("/>\n");
        }
    }
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    s
}

/// The instantiationToken: a hash of the model description written with an empty token, so
/// that any change of the table gives a new token.
pub fn token<F: Fmu3>() -> String {
    let xml = model_description::<F>("");
    let b = xml.as_bytes();
    let h1 = fnv1a64(b, 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a64(b, 0x6c62_272e_07bb_0142);
    let s = format!("{:032x}", ((h1 as u128) << 64) | h2 as u128);
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &s[0..8],
        &s[8..12],
        &s[12..16],
        &s[16..20],
        &s[20..32]
    )
}

/// The final modelDescription.xml of `F`.
pub fn generate<F: Fmu3>() -> String {
    model_description::<F>(&token::<F>())
}

/// `main` of an FMI 3.0 FMU's description binary: prints the modelDescription.xml (`xml`).
pub fn description_main<F: Fmu3>(arg: &str) -> std::process::ExitCode {
    match arg {
        "xml" => {
            print!("{}", generate::<F>());
            std::process::ExitCode::SUCCESS
        }
        _ => {
            eprintln!("usage: <package>-description xml");
            std::process::ExitCode::from(2)
        }
    }
}

/// For a model's drift test: the checked-in `modelDescription/3.0/<id>.xml` under
/// `repo_root` must equal what the table generates.
pub fn checked_in_problems<F: Fmu3>(repo_root: &std::path::Path) -> Vec<String> {
    let path = repo_root
        .join("modelDescription/3.0")
        .join(format!("{}.xml", F::MODEL_IDENTIFIER));
    if std::fs::read_to_string(&path).ok().as_deref() != Some(generate::<F>().as_str()) {
        return vec![format!(
            "{} differs from the variable table of {}: run `cargo xtask md` and commit it",
            path.display(),
            F::MODEL_IDENTIFIER
        )];
    }
    vec![]
}
