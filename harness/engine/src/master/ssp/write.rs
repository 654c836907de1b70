//! Writing an [`Ssd`] as SSP 1.0 files (docs/ssp.md §Files): `SystemStructure.ssd` and one `<component>.ssv`
//! parameter set per component with parameters, bound to it by an `ssd:ParameterBinding`.
//!
//! Reals are written in Rust's shortest round-trip form, so reading the files back gives the same bits.

use super::read::{NS_SSC, NS_SSD, NS_SSV};
use super::{kind_name, type_name, Ssd, Value, ANNOTATION, ANNOTATION_NS};
use crate::master::Algorithm;
use fmi2::xml::escape_attr;
use std::fmt::Write;

/// A written file: its name relative to the SSD's folder, and its text.
pub type File = (String, String);

/// Why an [`Ssd`] cannot be written as SSP 1.0.
#[derive(Debug, Clone, PartialEq)]
pub enum WriteError {
    /// A component's name cannot name its `.ssv` file.
    ComponentName(String),
    /// A variable kind or type SSP 1.0 connectors cannot hold (component, connector, what).
    Connector(String, String, String),
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::ComponentName(n) => {
                write!(f, "component '{n}': a name of letters, digits, '_' and '-' is needed to name its .ssv file")
            }
            WriteError::Connector(c, k, why) => write!(f, "component '{c}', connector '{k}': {why}"),
        }
    }
}

impl std::error::Error for WriteError {}

/// The value's type element name and its `value` text.
fn value_text(v: &Value) -> (&'static str, String) {
    match v {
        Value::Real(x) => ("Real", format!("{x:?}")),
        Value::Integer(x) => ("Integer", x.to_string()),
        Value::Boolean(x) => ("Boolean", x.to_string()),
        Value::String(x) => ("String", escape_attr(x)),
    }
}

/// The SSD and SSV files of `ssd`: `SystemStructure.ssd` first, then `<component>.ssv` in order.
pub fn write(ssd: &Ssd) -> Result<Vec<File>, WriteError> {
    let mut files = Vec::new();
    let mut s = String::new();
    // `write!` into a String cannot fail.
    let w = &mut s;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<ssd:SystemStructureDescription xmlns:ssd="{NS_SSD}" xmlns:ssc="{NS_SSC}" version="1.0" name="{}" generationTool="cargo xtask ssp">"#,
        escape_attr(&ssd.name)
    );
    let _ = writeln!(w, r#"  <ssd:System name="{}">"#, escape_attr(&ssd.name));
    let _ = writeln!(w, "    <ssd:Elements>");
    for c in &ssd.components {
        let _ = writeln!(
            w,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            escape_attr(&c.name),
            escape_attr(&c.source)
        );
        if !c.connectors.is_empty() {
            let _ = writeln!(w, "        <ssd:Connectors>");
            for k in &c.connectors {
                let bad = |why: &str| WriteError::Connector(c.name.clone(), k.name.clone(), why.into());
                let kind = kind_name(k.kind).ok_or_else(|| bad(&format!("causality {} is no SSP kind", k.kind)))?;
                let ty = type_name(k.ty).ok_or_else(|| bad("enumerations are not supported"))?;
                let unit = match &k.unit {
                    Some(u) if ty == "Real" => format!(r#" unit="{}""#, escape_attr(u)),
                    _ => String::new(),
                };
                let _ = writeln!(
                    w,
                    r#"          <ssd:Connector name="{}" kind="{kind}"><ssc:{ty}{unit}/></ssd:Connector>"#,
                    escape_attr(&k.name)
                );
            }
            let _ = writeln!(w, "        </ssd:Connectors>");
        }
        if !c.parameters.is_empty() {
            let ssv = ssv_name(&c.name)?;
            let _ = writeln!(w, "        <ssd:ParameterBindings>");
            let _ = writeln!(w, r#"          <ssd:ParameterBinding source="{ssv}"/>"#);
            let _ = writeln!(w, "        </ssd:ParameterBindings>");
            files.push((ssv, parameter_set(c)));
        }
        let _ = writeln!(w, "      </ssd:Component>");
    }
    let _ = writeln!(w, "    </ssd:Elements>");
    if !ssd.connections.is_empty() {
        let _ = writeln!(w, "    <ssd:Connections>");
        for k in &ssd.connections {
            let _ = writeln!(
                w,
                r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                escape_attr(&k.from.0),
                escape_attr(&k.from.1),
                escape_attr(&k.to.0),
                escape_attr(&k.to.1)
            );
        }
        let _ = writeln!(w, "    </ssd:Connections>");
    }
    master_annotation(w, ssd);
    let _ = writeln!(w, "  </ssd:System>");
    let _ = writeln!(w, r#"  <ssd:DefaultExperiment startTime="0.0" stopTime="{:?}"/>"#, ssd.stop);
    let _ = writeln!(w, "</ssd:SystemStructureDescription>");
    files.insert(0, ("SystemStructure.ssd".to_string(), s));
    Ok(files)
}

/// The `.ssv` file name of component `name`.
fn ssv_name(name: &str) -> Result<String, WriteError> {
    match !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
        true => Ok(format!("{name}.ssv")),
        false => Err(WriteError::ComponentName(name.to_string())),
    }
}

/// Our annotation: the algorithm, the step (or one `Window` per schedule window), and one `Component` per
/// component in order with its start and step multiple.
fn master_annotation(w: &mut String, ssd: &Ssd) {
    let algorithm = match ssd.algorithm {
        Algorithm::GaussSeidel => "gauss-seidel",
        Algorithm::Jacobi => "jacobi",
    };
    let _ = writeln!(w, "    <ssd:Annotations>");
    let _ = writeln!(w, r#"      <ssc:Annotation type="{ANNOTATION}">"#);
    let step = match (ssd.fixed_step, ssd.windows.first()) {
        (true, Some(win)) => format!(r#" step="{:?}""#, win.step),
        _ => String::new(),
    };
    let _ = writeln!(w, r#"        <cg:Master xmlns:cg="{ANNOTATION_NS}" algorithm="{algorithm}"{step}>"#);
    if !ssd.fixed_step {
        for win in &ssd.windows {
            let _ = writeln!(w, r#"          <cg:Window from="{:?}" step="{:?}"/>"#, win.from, win.step);
        }
    }
    for c in &ssd.components {
        let _ = writeln!(
            w,
            r#"          <cg:Component name="{}" start="{:?}" every="{}"/>"#,
            escape_attr(&c.name),
            c.start,
            c.every
        );
    }
    let _ = writeln!(w, "        </cg:Master>");
    let _ = writeln!(w, "      </ssc:Annotation>");
    let _ = writeln!(w, "    </ssd:Annotations>");
}

/// The name of every `ssv:ParameterSet` written: one name for the whole system, so that a master that applies
/// the sets of one name (ecos: `init(start, "initialValues")`, its default) applies every component's
/// (docs/ssp.md §What the converter writes).
pub const PARAMETER_SET: &str = "initialValues";

/// The `ssv:ParameterSet` of one component, named [`PARAMETER_SET`].
fn parameter_set(c: &super::Component) -> String {
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(w, r#"<ssv:ParameterSet xmlns:ssv="{NS_SSV}" version="1.0" name="{PARAMETER_SET}">"#);
    let _ = writeln!(w, "  <ssv:Parameters>");
    for p in &c.parameters {
        let (ty, v) = value_text(&p.value);
        let _ = writeln!(
            w,
            r#"    <ssv:Parameter name="{}"><ssv:{ty} value="{v}"/></ssv:Parameter>"#,
            escape_attr(&p.name)
        );
    }
    let _ = writeln!(w, "  </ssv:Parameters>");
    let _ = writeln!(w, "</ssv:ParameterSet>");
    s
}
