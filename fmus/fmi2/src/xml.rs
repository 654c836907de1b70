//! modelDescription.xml writer (FMI 2.0, Co-Simulation), hand-written with `write!`.
//!
//! Element order follows the XSD: CoSimulation, UnitDefinitions, LogCategories, DefaultExperiment,
//! ModelVariables, ModelStructure (Outputs, InitialUnknowns; never Derivatives). Empty optional lists are
//! omitted, because the XSD requires at least one child in each.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use crate::logger::CATEGORIES;
use crate::units;
use crate::variables::{Causality, Start, VarType, Variable};
use crate::FmuModel;

/// Escape text for a double-quoted attribute value.
pub fn escape_attr(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            '\r' => o.push_str("&#13;"),
            '\t' => o.push_str("&#9;"),
            c if (c as u32) < 0x20 => o.push(' '), // not representable in XML 1.0
            c => o.push(c),
        }
    }
    o
}

/// Escape text for an `xs:normalizedString` attribute (names, descriptions): whitespace controls become spaces.
fn escape_norm(s: &str) -> String {
    escape_attr(&s.replace(['\n', '\r', '\t'], " "))
}

/// Shortest round-trip formatting of an f64 (`{:?}`: "1.0", "1e-5", "6.02214076e23").
pub fn fmt_real(x: f64) -> String {
    format!("{x:?}")
}

fn list(xs: &[usize]) -> String {
    xs.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn kinds(n: usize) -> String {
    vec!["dependent"; n].join(" ")
}

/// 1-based indices of the Outputs dependencies of variable `v` (its feedthrough), ascending.
pub fn output_dependencies(v: &Variable) -> Vec<usize> {
    let s: BTreeSet<usize> = v.feedthrough.iter().map(|vr| vr + 1).collect();
    s.into_iter().collect()
}

/// 1-based indices of the knowns every InitialUnknown may depend on (conservative: all knowns).
pub fn initial_known_indices(vars: &[Variable]) -> Vec<usize> {
    vars.iter().enumerate().filter(|(_, v)| v.is_initial_known()).map(|(i, _)| i + 1).collect()
}

fn write_unit(o: &mut String, name: &str, b: &units::BaseUnit) {
    let _ = write!(o, "    <Unit name=\"{}\">\n      <BaseUnit", escape_attr(name));
    for (attr, e) in
        [("kg", b.kg), ("m", b.m), ("s", b.s), ("A", b.a), ("K", b.k), ("mol", b.mol), ("cd", b.cd), ("rad", b.rad)]
    {
        if e != 0 {
            let _ = write!(o, " {attr}=\"{e}\"");
        }
    }
    if b.factor != 1.0 {
        let _ = write!(o, " factor=\"{}\"", fmt_real(b.factor));
    }
    if b.offset != 0.0 {
        let _ = write!(o, " offset=\"{}\"", fmt_real(b.offset));
    }
    o.push_str("/>\n    </Unit>\n");
}

fn type_element(v: &Variable) -> String {
    let mut a = String::new();
    if v.ty == VarType::Real {
        if let Some(u) = v.unit.filter(|u| units::is_known(u)) {
            let _ = write!(a, " unit=\"{}\"", escape_attr(u));
        }
    }
    if let Some(s) = &v.start {
        match (s, v.ty) {
            (Start::Real(x), VarType::Real) if x.is_finite() => {
                let _ = write!(a, " start=\"{}\"", fmt_real(*x));
            }
            (Start::Integer(i), VarType::Integer) => {
                let _ = write!(a, " start=\"{i}\"");
            }
            (Start::Boolean(b), VarType::Boolean) => {
                let _ = write!(a, " start=\"{b}\"");
            }
            (Start::String(t), VarType::String) => {
                let _ = write!(a, " start=\"{}\"", escape_attr(t));
            }
            _ => {}
        }
    }
    for (attr, b) in [("min", v.min), ("max", v.max)] {
        match (b, v.ty) {
            (Some(x), VarType::Real) if x.is_finite() => {
                let _ = write!(a, " {attr}=\"{}\"", fmt_real(x));
            }
            (Some(x), VarType::Integer) if x.is_finite() => {
                let _ = write!(a, " {attr}=\"{}\"", x as i64);
            }
            _ => {}
        }
    }
    format!("<{}{a}/>", v.ty.xml_name())
}

/// The full modelDescription.xml of model `M`.
pub fn model_description<M: FmuModel>() -> String {
    let vars = M::variables();
    let guid = crate::guid::guid_of(M::MODEL_IDENTIFIER, M::MODEL_NAME, M::DEFAULT_EXPERIMENT, &vars);
    let mut o = String::with_capacity(256 * (vars.len() + 8));
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        o,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{}\"\n  guid=\"{guid}\"\n",
        escape_norm(M::MODEL_NAME)
    );
    if !M::DESCRIPTION.is_empty() {
        let _ = writeln!(o, "  description=\"{}\"", escape_norm(M::DESCRIPTION));
    }
    let _ = write!(
        o,
        "  generationTool=\"cislunar-gnc fmi2 export layer {}\"\n  variableNamingConvention=\"structured\">\n",
        env!("CARGO_PKG_VERSION")
    );

    let _ = write!(
        o,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    \
         canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    \
         providesDirectionalDerivative=\"false\"/>\n",
        escape_attr(M::MODEL_IDENTIFIER)
    );

    // UnitDefinitions: every known unit used, in table order of first use.
    let mut used: Vec<&str> = Vec::new();
    for v in &vars {
        if let Some(u) = v.unit {
            if v.ty == VarType::Real && units::is_known(u) && !used.contains(&u) {
                used.push(u);
            }
        }
    }
    if !used.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        for u in &used {
            write_unit(&mut o, u, &units::lookup(u).expect("known"));
        }
        o.push_str("  </UnitDefinitions>\n");
    }

    o.push_str("  <LogCategories>\n");
    for (n, d) in CATEGORIES {
        let _ = writeln!(o, "    <Category name=\"{}\" description=\"{}\"/>", escape_attr(n), escape_norm(d));
    }
    o.push_str("  </LogCategories>\n");

    let (t0, t1, dt) = M::DEFAULT_EXPERIMENT;
    let _ = writeln!(
        o,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        fmt_real(t0),
        fmt_real(t1),
        fmt_real(dt)
    );

    o.push_str("  <ModelVariables>\n");
    for (vr, v) in vars.iter().enumerate() {
        let _ = writeln!(o, "    <!-- index {} -->", vr + 1);
        let _ = write!(o, "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\"", escape_norm(&v.name));
        if !v.description.is_empty() {
            let _ = write!(o, " description=\"{}\"", escape_norm(&v.description));
        }
        let _ = write!(o, " causality=\"{}\" variability=\"{}\"", v.causality.xml_name(), v.variability.xml_name());
        if let Some(i) = v.initial {
            if !matches!(v.causality, Causality::Input | Causality::Independent) {
                let _ = write!(o, " initial=\"{}\"", i.xml_name());
            }
        }
        let _ = write!(o, ">\n      {}\n    </ScalarVariable>\n", type_element(v));
    }
    o.push_str("  </ModelVariables>\n");

    o.push_str("  <ModelStructure>\n");
    let outputs: Vec<(usize, &Variable)> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        o.push_str("    <Outputs>\n");
        for (i, v) in &outputs {
            let d = output_dependencies(v);
            let _ = writeln!(
                o,
                "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                i + 1,
                list(&d),
                kinds(d.len())
            );
        }
        o.push_str("    </Outputs>\n");
    }
    let unknowns: Vec<usize> =
        vars.iter().enumerate().filter(|(_, v)| v.is_initial_unknown()).map(|(i, _)| i + 1).collect();
    if !unknowns.is_empty() {
        let known = initial_known_indices(&vars);
        o.push_str("    <InitialUnknowns>\n");
        for i in unknowns {
            let d: Vec<usize> = known.iter().copied().filter(|&k| k != i).collect();
            let _ = writeln!(
                o,
                "      <Unknown index=\"{i}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                list(&d),
                kinds(d.len())
            );
        }
        o.push_str("    </InitialUnknowns>\n");
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    o
}
