//! Reading SSP 1.0 `SystemStructure.ssd` and `.ssv` files into an [`Ssd`] (docs/ssp.md §What the reader
//! accepts). Errors name the file, the element with its line, the attribute and the reason ([`SspError`]).
//!
//! Supported: one `ssd:System` of FMU components (`application/x-fmu-sharedlibrary`), their connectors with
//! `ssc:Real`/`Integer`/`Boolean`/`String` types, parameter bindings of whole components to `.ssv` files
//! (`sourceBase="SSD"`, no prefix, no parameter mapping), connections from one component's connector to
//! another's, `ssd:DefaultExperiment` from 0, and the master settings of our annotation ([`ANNOTATION`]).
//! Refused by name: nested systems, signal dictionaries, system-level connectors and connections to them,
//! inline parameter values, enumerations, sources outside the file's folder.

use super::{Component, Connection, Connector, Parameter, Ssd, SspError, ANNOTATION, ANNOTATION_NS};
use crate::fmi::{Causality, VarType};
use crate::master::{Algorithm, Value, Window};
use roxmltree::{Document, Node};
use std::path::{Component as PathPart, Path};

/// The SSP 1.0 namespaces.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// Largest SSD or SSV file read: 64 MiB.
const MAX_BYTES: u64 = 64 << 20;

/// Reads `path` (a `SystemStructure.ssd`) and its `.ssv` files (relative to its folder); `file` names it in
/// errors.
pub fn read_ssd(path: &Path, file: &str) -> Result<Ssd, SspError> {
    let text = read_text(path, file)?;
    let doc = Document::parse(&text).map_err(|e| SspError::Xml { file: file.into(), reason: e.to_string() })?;
    let r = Reader { file, doc: &doc };
    let root = doc.root_element();
    r.expect(root, NS_SSD, "SystemStructureDescription")?;
    r.version(root)?;
    let system = r.only_child(root, NS_SSD, "System")?;
    for n in r.children(system) {
        match (n.tag_name().namespace(), n.tag_name().name()) {
            (Some(NS_SSD), "Elements" | "Connections" | "Annotations" | "SystemGeometry" | "GraphicalElements") => {}
            _ => return Err(r.unsupported(n, "in ssd:System (only components, connections and annotations)")),
        }
    }
    let mut components = Vec::new();
    if let Some(elements) = r.child(system, NS_SSD, "Elements") {
        for n in r.children(elements) {
            if !n.has_tag_name((NS_SSD, "Component")) {
                return Err(r.unsupported(n, "in ssd:Elements (only ssd:Component: no nested systems)"));
            }
            components.push(r.component(n, path)?);
        }
    }
    let mut connections = Vec::new();
    if let Some(list) = r.child(system, NS_SSD, "Connections") {
        for n in r.children(list) {
            r.expect(n, NS_SSD, "Connection")?;
            let end = |element: &str, connector: &str| -> Result<(String, String), SspError> {
                let e = r.attr(n, element).ok_or_else(|| {
                    r.bad(n, element, "missing: connections must be component to component (no system connectors)")
                })?;
                Ok((e.to_string(), r.required(n, connector)?.to_string()))
            };
            let (from, to) = (end("startElement", "startConnector")?, end("endElement", "endConnector")?);
            connections.push(Connection { from, to, element: r.name(n) });
        }
    }
    let experiment = r.only_child(root, NS_SSD, "DefaultExperiment")?;
    if let Some(s) = r.attr(experiment, "startTime") {
        if r.number(experiment, "startTime", s)? != 0.0 {
            return Err(r.bad(experiment, "startTime", &format!("{s}: the master starts at 0")));
        }
    }
    let stop = r.number(experiment, "stopTime", r.required(experiment, "stopTime")?)?;
    let settings = r.settings(system, &mut components)?;
    let ssd = Ssd {
        name: r.required(root, "name")?.to_string(),
        file: file.to_string(),
        stop,
        algorithm: settings.0,
        windows: settings.1,
        fixed_step: settings.2,
        components,
        connections,
    };
    check_references(&ssd)?;
    Ok(ssd)
}

/// Every connection end names a component of the system and one of its declared connectors.
fn check_references(ssd: &Ssd) -> Result<(), SspError> {
    for c in &ssd.connections {
        for (comp, conn) in [&c.from, &c.to] {
            let Some(k) = ssd.index(comp) else {
                return Err(SspError::UnknownComponent {
                    file: ssd.file.clone(),
                    element: c.element.clone(),
                    name: comp.clone(),
                });
            };
            if !ssd.components[k].connectors.iter().any(|x| &x.name == conn) {
                return Err(SspError::UnknownConnector {
                    file: ssd.file.clone(),
                    element: c.element.clone(),
                    component: comp.clone(),
                    connector: conn.clone(),
                });
            }
        }
    }
    Ok(())
}

fn read_text(path: &Path, file: &str) -> Result<String, SspError> {
    let read = |reason: String| SspError::Read { file: file.into(), reason };
    let len = std::fs::metadata(path).map_err(|e| read(e.to_string()))?.len();
    if len > MAX_BYTES {
        return Err(read(format!("{len} bytes, more than the {MAX_BYTES} read")));
    }
    std::fs::read_to_string(path).map_err(|e| read(e.to_string()))
}

/// A relative path that stays inside the folder it is relative to, or why not.
fn inside(source: &str) -> Result<&Path, String> {
    let p = Path::new(source);
    match p.components().all(|c| matches!(c, PathPart::Normal(_) | PathPart::CurDir)) {
        true if !source.is_empty() => Ok(p),
        _ => Err(format!("'{source}' must be a relative path inside the system file's folder")),
    }
}

/// The master settings of our annotation: algorithm, windows (and whether a fixed step), and the components put
/// in the annotation's order with their `start` and `every`.
type Settings = (Algorithm, Vec<Window>, bool);

struct Reader<'a, 'd> {
    file: &'a str,
    doc: &'a Document<'d>,
}

impl<'a, 'd> Reader<'a, 'd> {
    /// An element's name in errors: its qualified tag, its `name` if any, and its line.
    fn name(&self, n: Node) -> String {
        let prefix = match n.tag_name().namespace() {
            Some(NS_SSD) => "ssd:",
            Some(NS_SSC) => "ssc:",
            Some(NS_SSV) => "ssv:",
            Some(ANNOTATION_NS) => "cg:",
            _ => "",
        };
        let line = self.doc.text_pos_at(n.range().start).row;
        match n.attribute("name") {
            Some(name) => format!("{prefix}{} '{name}' (line {line})", n.tag_name().name()),
            None => format!("{prefix}{} (line {line})", n.tag_name().name()),
        }
    }

    fn bad(&self, n: Node, attribute: &str, reason: &str) -> SspError {
        SspError::Element {
            file: self.file.into(),
            element: self.name(n),
            attribute: Some(attribute.into()),
            reason: reason.into(),
        }
    }

    fn unsupported(&self, n: Node, where_: &str) -> SspError {
        SspError::Element {
            file: self.file.into(),
            element: self.name(n),
            attribute: None,
            reason: format!("not supported {where_}"),
        }
    }

    fn expect(&self, n: Node, ns: &str, tag: &str) -> Result<(), SspError> {
        match n.has_tag_name((ns, tag)) {
            true => Ok(()),
            false => Err(SspError::Element {
                file: self.file.into(),
                element: self.name(n),
                attribute: None,
                reason: format!("expected {tag} in namespace {ns}"),
            }),
        }
    }

    fn version(&self, n: Node) -> Result<(), SspError> {
        match self.required(n, "version")? {
            "1.0" => Ok(()),
            v => Err(self.bad(n, "version", &format!("'{v}': only SSP 1.0 is read"))),
        }
    }

    fn children<'n>(&self, n: Node<'n, 'd>) -> impl Iterator<Item = Node<'n, 'd>> {
        n.children().filter(|c| c.is_element())
    }

    fn child<'n>(&self, n: Node<'n, 'd>, ns: &str, tag: &str) -> Option<Node<'n, 'd>> {
        n.children().find(|c| c.has_tag_name((ns, tag)))
    }

    fn only_child<'n>(&self, n: Node<'n, 'd>, ns: &str, tag: &str) -> Result<Node<'n, 'd>, SspError> {
        self.child(n, ns, tag).ok_or_else(|| SspError::Element {
            file: self.file.into(),
            element: self.name(n),
            attribute: None,
            reason: format!("has no {tag} element"),
        })
    }

    fn attr<'n>(&self, n: Node<'n, 'd>, a: &str) -> Option<&'n str> {
        n.attribute(a)
    }

    fn required<'n>(&self, n: Node<'n, 'd>, a: &str) -> Result<&'n str, SspError> {
        n.attribute(a).ok_or_else(|| self.bad(n, a, "missing"))
    }

    fn number(&self, n: Node, a: &str, s: &str) -> Result<f64, SspError> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| self.bad(n, a, &format!("'{s}' is not a finite number")))
    }

    /// One `ssd:Component` with its connectors and parameter sets.
    fn component(&self, n: Node, ssd_path: &Path) -> Result<Component, SspError> {
        let name = self.required(n, "name")?.to_string();
        match self.attr(n, "type").unwrap_or("application/x-fmu-sharedlibrary") {
            "application/x-fmu-sharedlibrary" => {}
            t => return Err(self.bad(n, "type", &format!("'{t}': only FMUs (application/x-fmu-sharedlibrary)"))),
        }
        let source = self.required(n, "source")?;
        inside(source).map_err(|why| self.bad(n, "source", &why))?;
        let mut connectors = Vec::new();
        if let Some(list) = self.child(n, NS_SSD, "Connectors") {
            for k in self.children(list) {
                self.expect(k, NS_SSD, "Connector")?;
                connectors.push(self.connector(k)?);
            }
        }
        let mut parameters = Vec::new();
        if let Some(list) = self.child(n, NS_SSD, "ParameterBindings") {
            for b in self.children(list) {
                self.expect(b, NS_SSD, "ParameterBinding")?;
                parameters.extend(self.binding(b, ssd_path)?);
            }
        }
        Ok(Component { name, source: source.to_string(), start: 0.0, every: 1, connectors, parameters })
    }

    fn connector(&self, k: Node) -> Result<Connector, SspError> {
        let name = self.required(k, "name")?.to_string();
        let kind = match self.required(k, "kind")? {
            "input" => Causality::Input,
            "output" => Causality::Output,
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            other => {
                return Err(self.bad(
                    k,
                    "kind",
                    &format!("'{other}' is not supported (input, output, parameter, calculatedParameter)"),
                ))
            }
        };
        let t =
            self.children(k).find(|c| c.tag_name().namespace() == Some(NS_SSC)).ok_or_else(|| SspError::Element {
                file: self.file.into(),
                element: self.name(k),
                attribute: None,
                reason: "has no type (ssc:Real, ssc:Integer, ssc:Boolean or ssc:String)".into(),
            })?;
        let ty = match t.tag_name().name() {
            "Real" => VarType::Real,
            "Integer" => VarType::Integer,
            "Boolean" => VarType::Boolean,
            "String" => VarType::String,
            _ => {
                return Err(self.unsupported(t, "as a connector type (ssc:Real, ssc:Integer, ssc:Boolean, ssc:String)"))
            }
        };
        Ok(Connector { name, kind, ty, unit: t.attribute("unit").map(str::to_string) })
    }

    /// The parameters of one `ssd:ParameterBinding` (its `.ssv` file).
    fn binding(&self, b: Node, ssd_path: &Path) -> Result<Vec<Parameter>, SspError> {
        match self.attr(b, "type").unwrap_or("application/x-ssp-parameter-set") {
            "application/x-ssp-parameter-set" => {}
            t => {
                return Err(self.bad(
                    b,
                    "type",
                    &format!("'{t}': only parameter sets (application/x-ssp-parameter-set)"),
                ))
            }
        }
        if self.attr(b, "sourceBase").is_some_and(|s| s != "SSD") {
            return Err(self.bad(b, "sourceBase", "only SSD (sources relative to the SSD file)"));
        }
        if self.attr(b, "prefix").is_some_and(|p| !p.is_empty()) {
            return Err(self.bad(b, "prefix", "not supported: parameter names are the component's variable names"));
        }
        if let Some(c) = self.children(b).next() {
            return Err(self.unsupported(c, "in ssd:ParameterBinding (give the parameters in a .ssv file)"));
        }
        let source = self.required(b, "source")?;
        let rel = inside(source).map_err(|why| self.bad(b, "source", &why))?;
        let path = ssd_path.parent().unwrap_or(Path::new(".")).join(rel);
        let file = format!("{}", Path::new(self.file).parent().unwrap_or(Path::new("")).join(rel).display());
        read_ssv(&path, &file)
    }

    /// The master annotation: algorithm and step or schedule, and the components' order, start and every.
    fn settings(&self, system: Node, components: &mut Vec<Component>) -> Result<Settings, SspError> {
        let master = system
            .children()
            .filter(|a| a.has_tag_name((NS_SSD, "Annotations")))
            .flat_map(|a| a.children())
            .filter(|a| a.has_tag_name((NS_SSC, "Annotation")) && a.attribute("type") == Some(ANNOTATION))
            .flat_map(|a| a.children())
            .find(|m| m.has_tag_name((ANNOTATION_NS, "Master")))
            .ok_or_else(|| SspError::Element {
                file: self.file.into(),
                element: self.name(system),
                attribute: None,
                reason: format!(
                    "has no ssc:Annotation of type \"{ANNOTATION}\" with a Master element (namespace \
                     {ANNOTATION_NS}) giving the communication step: see docs/ssp.md"
                ),
            })?;
        let algorithm = match self.attr(master, "algorithm").unwrap_or("gauss-seidel") {
            "gauss-seidel" => Algorithm::GaussSeidel,
            "jacobi" => Algorithm::Jacobi,
            a => return Err(self.bad(master, "algorithm", &format!("'{a}': gauss-seidel or jacobi"))),
        };
        let windows: Vec<Window> = self
            .children(master)
            .filter(|w| w.has_tag_name((ANNOTATION_NS, "Window")))
            .map(|w| {
                let num = |a| self.number(w, a, self.required(w, a)?);
                Ok(Window { from: num("from")?, step: num("step")? })
            })
            .collect::<Result<_, SspError>>()?;
        let (windows, fixed) = match (self.attr(master, "step"), windows.is_empty()) {
            (Some(s), true) => (vec![Window { from: 0.0, step: self.number(master, "step", s)? }], true),
            (None, false) => (windows, false),
            (Some(_), false) => return Err(self.bad(master, "step", "give either step or Window elements, not both")),
            (None, true) => return Err(self.bad(master, "step", "missing: give step or Window elements")),
        };
        let mut ordered = Vec::new();
        for c in self.children(master).filter(|c| c.has_tag_name((ANNOTATION_NS, "Component"))) {
            let name = self.required(c, "name")?;
            let Some(k) = components.iter().position(|x| x.name == name) else {
                let reason = match ordered.iter().any(|x: &Component| x.name == name) {
                    true => format!("component '{name}' is given twice"),
                    false => format!("no component '{name}' in ssd:Elements"),
                };
                return Err(self.bad(c, "name", &reason));
            };
            let mut comp = components.remove(k);
            if let Some(s) = self.attr(c, "start") {
                comp.start = self.number(c, "start", s)?;
            }
            if let Some(e) = self.attr(c, "every") {
                comp.every = e
                    .trim()
                    .parse()
                    .ok()
                    .filter(|&e| e >= 1)
                    .ok_or_else(|| self.bad(c, "every", &format!("'{e}' must be an integer >= 1")))?;
            }
            ordered.push(comp);
        }
        if let Some(c) = components.first().filter(|_| !ordered.is_empty()) {
            return Err(self.bad(master, "Component", &format!("component '{}' is missing from the order", c.name)));
        }
        ordered.append(components);
        *components = ordered;
        Ok((algorithm, windows, fixed))
    }
}

/// Reads one `.ssv` parameter set; `file` names it in errors.
pub fn read_ssv(path: &Path, file: &str) -> Result<Vec<Parameter>, SspError> {
    let text = read_text(path, file)?;
    let doc = Document::parse(&text).map_err(|e| SspError::Xml { file: file.into(), reason: e.to_string() })?;
    let r = Reader { file, doc: &doc };
    let root = doc.root_element();
    r.expect(root, NS_SSV, "ParameterSet")?;
    r.version(root)?;
    let mut out = Vec::new();
    let Some(list) = r.child(root, NS_SSV, "Parameters") else { return Ok(out) };
    for p in r.children(list) {
        r.expect(p, NS_SSV, "Parameter")?;
        let name = r.required(p, "name")?.to_string();
        let v = r.children(p).find(|c| c.tag_name().namespace() == Some(NS_SSV)).ok_or_else(|| SspError::Element {
            file: file.into(),
            element: r.name(p),
            attribute: None,
            reason: "has no value (ssv:Real, ssv:Integer, ssv:Boolean or ssv:String)".into(),
        })?;
        let s = r.required(v, "value")?;
        let value = match v.tag_name().name() {
            "Real" => Value::Real(r.number(v, "value", s)?),
            "Integer" => Value::Integer(
                s.trim().parse().map_err(|_| r.bad(v, "value", &format!("'{s}' is not a 32-bit integer")))?,
            ),
            "Boolean" => Value::Boolean(match s.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(r.bad(v, "value", &format!("'{s}' is not a boolean"))),
            }),
            "String" => Value::String(s.to_string()),
            _ => return Err(r.unsupported(v, "as a parameter type (ssv:Real, ssv:Integer, ssv:Boolean, ssv:String)")),
        };
        out.push(Parameter { name, value, file: file.into(), element: r.name(p) });
    }
    Ok(out)
}
