//! The parts of an FMI 2.0 `modelDescription.xml` a Co-Simulation master needs, parsed with
//! `roxmltree` (lenient: unknown elements and attributes are ignored, but a DTD, a size over
//! [`MAX_MODEL_DESCRIPTION_BYTES`], nesting deeper than [`MAX_XML_DEPTH`] and conflicting value
//! references are refused: docs/fmi.md §Hostile FMUs).

use std::collections::{BTreeMap, HashMap};
use std::io::Read;
use std::path::Path;

use super::{FmiError, Refusal};

/// Largest `modelDescription.xml` the importer reads: 16 MiB (the project's largest is about 120 kB).
pub const MAX_MODEL_DESCRIPTION_BYTES: u64 = 16 << 20;
/// Deepest element nesting accepted in `modelDescription.xml`: 64 (FMI 2.0 needs 5, e.g.
/// `fmiModelDescription/ModelStructure/Outputs/Unknown`, plus vendor annotations).
pub const MAX_XML_DEPTH: usize = 64;

/// Base type of a scalar variable. Enumerations are accessed with the Integer functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// `causality` of a scalar variable (FMI 2.0 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// The attribute value, e.g. `calculatedParameter`.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }

    /// Parses the attribute value; `None` for anything FMI 2.0 does not define.
    fn parse(s: &str) -> Option<Causality> {
        [
            Causality::Parameter,
            Causality::CalculatedParameter,
            Causality::Input,
            Causality::Output,
            Causality::Local,
            Causality::Independent,
        ]
        .into_iter()
        .find(|c| c.as_str() == s)
    }
}

impl std::fmt::Display for Causality {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One `ScalarVariable` element.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    /// `causality` attribute (default local).
    pub causality: Causality,
    /// `variability` attribute (default "continuous").
    pub variability: String,
    /// `initial` attribute if given (no default applied).
    pub initial: Option<String>,
    /// `start` attribute of the type element, verbatim.
    pub start: Option<String>,
    /// `unit` of the Real element, or of its `declaredType` if the element has none.
    pub unit: Option<String>,
    /// `description` attribute (default "").
    pub description: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    /// `CoSimulation/@modelIdentifier`: the shared library is `binaries/<platform>/<id>.so`.
    pub model_identifier: String,
    pub guid: String,
    pub description: String,
    pub generation_tool: Option<String>,
    pub variables: Vec<ScalarVariable>,
    /// `(startTime, stopTime, stepSize)`. `Some` only when `DefaultExperiment` has both
    /// `stopTime` and `stepSize`; `startTime` defaults to 0.
    pub default_experiment: Option<(f64, f64, f64)>,
    /// `DefaultExperiment/@tolerance`.
    pub default_tolerance: Option<f64>,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub needs_execution_tool: bool,
    pub provides_directional_derivative: bool,
    /// `ModelStructure/Outputs`: 0-based indices into `variables`.
    pub outputs: Vec<usize>,
    /// `ModelStructure/InitialUnknowns`: 0-based indices into `variables`.
    pub initial_unknowns: Vec<usize>,
    by_name: HashMap<String, usize>,
}

/// The base type whose get/set functions access a variable: value references are unique per
/// such type (FMI 2.0 §2.2.7), and Enumerations share the Integer functions.
fn access_type(ty: VarType) -> VarType {
    match ty {
        VarType::Enumeration => VarType::Integer,
        t => t,
    }
}

/// Why an alias set (variables of one base type sharing a value reference) is not allowed, if it
/// is not. FMI 2.0 §2.2.7: aliases hold one value, so at most one of them may be set by the
/// importer (causality parameter or input), a constant cannot share its value with a variable
/// that changes, and at most one non-constant alias may define the start value.
fn alias_conflict(set: &[&ScalarVariable]) -> Option<&'static str> {
    let settable = set.iter().filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input)).count();
    let constant = set.iter().filter(|v| v.variability == "constant").count();
    let starts = set.iter().filter(|v| v.variability != "constant" && v.start.is_some()).count();
    if settable > 1 {
        Some("more than one of them is a parameter or an input: setting one would overwrite the other")
    } else if constant > 0 && constant < set.len() {
        Some("a constant may not share its value with a variable that is not constant")
    } else if starts > 1 {
        Some("more than one of them defines a start value")
    } else {
        None
    }
}

/// Refuses the first alias set that FMI 2.0 does not allow (in value-reference order).
fn check_value_references(variables: &[ScalarVariable]) -> Result<(), FmiError> {
    let mut sets: BTreeMap<(u8, u32), Vec<&ScalarVariable>> = BTreeMap::new();
    for v in variables {
        sets.entry((access_type(v.ty) as u8, v.value_reference)).or_default().push(v);
    }
    for set in sets.values().filter(|s| s.len() > 1) {
        if let Some(reason) = alias_conflict(set) {
            return Err(FmiError::refused(
                "modelDescription.xml",
                Refusal::DuplicateValueReference {
                    value_reference: set[0].value_reference,
                    ty: access_type(set[0].ty),
                    names: set.iter().map(|v| v.name.clone()).collect(),
                    reason,
                },
            ));
        }
    }
    Ok(())
}

/// Deepest element nesting of the document (the root element is depth 1), without recursion:
/// nodes come in document order, so a node's parent has its depth before the node is seen.
fn element_depth(doc: &roxmltree::Document) -> usize {
    let mut depth = vec![0usize; doc.descendants().count() + 1];
    let mut max = 0;
    for n in doc.descendants().filter(|n| n.is_element()) {
        let d = n.parent().map_or(0, |p| depth[p.id().get_usize()]) + 1;
        depth[n.id().get_usize()] = d;
        max = max.max(d);
    }
    max
}

impl ModelDescription {
    /// Reads and parses the file at `path` (an unpacked FMU's `modelDescription.xml`), refusing a
    /// missing file or one over [`MAX_MODEL_DESCRIPTION_BYTES`] before reading it whole.
    pub fn read(path: &Path) -> Result<ModelDescription, FmiError> {
        let refused = |r| FmiError::refused("modelDescription.xml", r);
        let file = std::fs::File::open(path).map_err(|_| refused(Refusal::NoModelDescription))?;
        let mut bytes = Vec::new();
        file.take(MAX_MODEL_DESCRIPTION_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| FmiError::new("modelDescription.xml", None, format!("cannot read {}: {e}", path.display())))?;
        if bytes.len() as u64 > MAX_MODEL_DESCRIPTION_BYTES {
            let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(bytes.len() as u64);
            return Err(refused(Refusal::ModelDescriptionTooLarge { bytes: size, limit: MAX_MODEL_DESCRIPTION_BYTES }));
        }
        let xml = String::from_utf8(bytes)
            .map_err(|e| refused(Refusal::MalformedModelDescription { reason: format!("not UTF-8: {e}") }))?;
        ModelDescription::parse(&xml)
    }

    /// Parses modelDescription.xml text. Only FMI 2.0 Co-Simulation descriptions are accepted.
    pub fn parse(xml: &str) -> Result<ModelDescription, FmiError> {
        let err = |m: String| FmiError::new("modelDescription.xml", None, m);
        let refused = |r| FmiError::refused("modelDescription.xml", r);
        let doc = roxmltree::Document::parse(xml)
            .map_err(|e| refused(Refusal::MalformedModelDescription { reason: format!("not well-formed XML: {e}") }))?;
        let depth = element_depth(&doc);
        if depth > MAX_XML_DEPTH {
            return Err(refused(Refusal::ModelDescriptionTooDeep { depth, limit: MAX_XML_DEPTH }));
        }
        let root = doc.root_element();
        if root.tag_name().name() != "fmiModelDescription" {
            return Err(err(format!("root element is <{}>, expected <fmiModelDescription>", root.tag_name().name())));
        }
        let req = |node: roxmltree::Node, a: &str| -> Result<String, FmiError> {
            node.attribute(a)
                .map(str::to_owned)
                .ok_or_else(|| err(format!("<{}> has no `{a}` attribute", node.tag_name().name())))
        };
        let fmi_version = req(root, "fmiVersion")?;
        if fmi_version != "2.0" {
            return Err(refused(Refusal::UnknownFmiVersion { version: fmi_version }));
        }
        let model_name = req(root, "modelName")?;
        let guid = req(root, "guid")?;

        let child = |name: &str| root.children().find(|n| n.is_element() && n.tag_name().name() == name);
        let cs =
            child("CoSimulation").ok_or_else(|| err("no <CoSimulation> element: not a Co-Simulation FMU".into()))?;
        let model_identifier = req(cs, "modelIdentifier")?;
        if model_identifier.is_empty()
            || !model_identifier.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            || model_identifier.starts_with(|c: char| c.is_ascii_digit())
        {
            return Err(err(format!("modelIdentifier \"{model_identifier}\" is not a C identifier")));
        }
        let flag = |name: &str| -> Result<bool, FmiError> {
            match cs.attribute(name) {
                None => Ok(false),
                Some("true") | Some("1") => Ok(true),
                Some("false") | Some("0") => Ok(false),
                Some(v) => Err(err(format!("CoSimulation/@{name} = \"{v}\" is not a boolean"))),
            }
        };

        let num = |node: roxmltree::Node, a: &str| -> Result<Option<f64>, FmiError> {
            node.attribute(a)
                .map(|v| {
                    v.trim()
                        .parse::<f64>()
                        .map_err(|_| err(format!("{}/@{a} = \"{v}\" is not a number", node.tag_name().name())))
                })
                .transpose()
        };
        let (default_experiment, default_tolerance) = match child("DefaultExperiment") {
            None => (None, None),
            Some(de) => {
                let start = num(de, "startTime")?.unwrap_or(0.0);
                let stop = num(de, "stopTime")?;
                let step = num(de, "stepSize")?;
                (stop.zip(step).map(|(stop, step)| (start, stop, step)), num(de, "tolerance")?)
            }
        };

        // Units of declared types, for variables that inherit their unit.
        let mut type_units: HashMap<&str, &str> = HashMap::new();
        if let Some(td) = child("TypeDefinitions") {
            for st in td.children().filter(|n| n.is_element() && n.tag_name().name() == "SimpleType") {
                if let (Some(name), Some(real)) =
                    (st.attribute("name"), st.children().find(|n| n.is_element() && n.tag_name().name() == "Real"))
                {
                    if let Some(u) = real.attribute("unit") {
                        type_units.insert(name, u);
                    }
                }
            }
        }

        let mut variables = Vec::new();
        let mut by_name = HashMap::new();
        if let Some(mv) = child("ModelVariables") {
            for sv in mv.children().filter(|n| n.is_element() && n.tag_name().name() == "ScalarVariable") {
                let name = req(sv, "name")?;
                let vr_text = req(sv, "valueReference")?;
                let value_reference = vr_text
                    .trim()
                    .parse::<u32>()
                    .map_err(|_| err(format!("variable `{name}`: valueReference \"{vr_text}\" is not a u32")))?;
                let tyel = sv
                    .children()
                    .find(|n| n.is_element() && n.tag_name().name() != "Annotations")
                    .ok_or_else(|| err(format!("variable `{name}` has no type element")))?;
                let ty = match tyel.tag_name().name() {
                    "Real" => VarType::Real,
                    "Integer" => VarType::Integer,
                    "Boolean" => VarType::Boolean,
                    "String" => VarType::String,
                    "Enumeration" => VarType::Enumeration,
                    other => return Err(err(format!("variable `{name}` has unknown type element <{other}>"))),
                };
                let unit = tyel.attribute("unit").map(str::to_owned).or_else(|| {
                    tyel.attribute("declaredType").and_then(|d| type_units.get(d)).map(|u| (*u).to_owned())
                });
                let causality = match sv.attribute("causality") {
                    None => Causality::Local,
                    Some(c) => Causality::parse(c).ok_or_else(|| {
                        err(format!("variable `{name}`: causality \"{c}\" is not an FMI 2.0 causality"))
                    })?,
                };
                if by_name.insert(name.clone(), variables.len()).is_some() {
                    return Err(err(format!("variable name `{name}` is not unique")));
                }
                variables.push(ScalarVariable {
                    value_reference,
                    ty,
                    causality,
                    variability: sv.attribute("variability").unwrap_or("continuous").to_owned(),
                    initial: sv.attribute("initial").map(str::to_owned),
                    start: tyel.attribute("start").map(str::to_owned),
                    unit,
                    description: sv.attribute("description").unwrap_or("").to_owned(),
                    name,
                });
            }
        }

        check_value_references(&variables)?;

        let mut outputs = Vec::new();
        let mut initial_unknowns = Vec::new();
        if let Some(ms) = child("ModelStructure") {
            for (list_name, list) in [("Outputs", &mut outputs), ("InitialUnknowns", &mut initial_unknowns)] {
                let Some(el) = ms.children().find(|n| n.is_element() && n.tag_name().name() == list_name) else {
                    continue;
                };
                for u in el.children().filter(|n| n.is_element() && n.tag_name().name() == "Unknown") {
                    let idx = req(u, "index")?;
                    let i = idx.trim().parse::<usize>().ok().filter(|&i| i >= 1 && i <= variables.len()).ok_or_else(
                        || {
                            err(format!(
                                "ModelStructure/{list_name}: index \"{idx}\" is not in 1..={}",
                                variables.len()
                            ))
                        },
                    )?;
                    list.push(i - 1);
                }
            }
        }

        Ok(ModelDescription {
            fmi_version,
            model_name,
            model_identifier,
            guid,
            description: root.attribute("description").unwrap_or("").to_owned(),
            generation_tool: root.attribute("generationTool").map(str::to_owned),
            variables,
            default_experiment,
            default_tolerance,
            can_get_and_set_fmu_state: flag("canGetAndSetFMUstate")?,
            can_serialize_fmu_state: flag("canSerializeFMUstate")?,
            can_handle_variable_communication_step_size: flag("canHandleVariableCommunicationStepSize")?,
            can_be_instantiated_only_once_per_process: flag("canBeInstantiatedOnlyOncePerProcess")?,
            needs_execution_tool: flag("needsExecutionTool")?,
            provides_directional_derivative: flag("providesDirectionalDerivative")?,
            outputs,
            initial_unknowns,
            by_name,
        })
    }

    /// The variable called `name`; the error names it.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmiError> {
        self.by_name.get(name).map(|&i| &self.variables[i]).ok_or_else(|| {
            FmiError::new("lookup", None, format!("model `{}` has no variable named `{name}`", self.model_name))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}" description="d" generationTool="t">
  <CoSimulation modelIdentifier="My_Model1" canGetAndSetFMUstate="true" canSerializeFMUstate="1"
      canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Len"><Real unit="m"/></SimpleType></TypeDefinitions>
  <DefaultExperiment startTime="1" stopTime="10" stepSize="0.5" tolerance="1e-9"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact">
      <Real start="1.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="input"><Real declaredType="Len" start="0"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed" description="count">
      <Integer start="3"/><Annotations/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="0" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="0" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_fields() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.model_name, "M");
        assert_eq!(md.model_identifier, "My_Model1");
        assert_eq!(md.guid, "{abc}");
        assert_eq!(md.default_experiment, Some((1.0, 10.0, 0.5)));
        assert_eq!(md.default_tolerance, Some(1e-9));
        assert!(md.can_get_and_set_fmu_state && md.can_serialize_fmu_state);
        assert!(!md.can_be_instantiated_only_once_per_process);
        assert_eq!(md.variables.len(), 5);
        let x = md.variable("x").unwrap();
        assert_eq!((x.ty, x.start.as_deref(), x.unit.as_deref()), (VarType::Real, Some("1.5"), Some("m")));
        assert_eq!(md.variable("y").unwrap().unit.as_deref(), Some("m"));
        assert_eq!(md.variable("y").unwrap().variability, "continuous");
        let n = md.variable("n").unwrap();
        assert_eq!((n.ty, n.description.as_str(), n.causality), (VarType::Integer, "count", Causality::Parameter));
        assert_eq!(md.variable("b").unwrap().ty, VarType::Boolean);
        assert_eq!(md.variable("s").unwrap().start.as_deref(), Some(""));
        assert_eq!(md.outputs, vec![0]);
        let e = md.variable("nope").unwrap_err();
        assert!(e.to_string().contains("`nope`"), "{e}");
    }

    #[test]
    fn rejects_bad_input() {
        let me = XML.replace("<CoSimulation", "<ModelExchange");
        assert!(ModelDescription::parse(&me).unwrap_err().message.contains("CoSimulation"));
        let v3 = XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
        assert!(ModelDescription::parse(&v3).unwrap_err().message.contains("3.0"));
        let bad_id = XML.replace("My_Model1", "../evil");
        assert!(ModelDescription::parse(&bad_id).is_err());
        let dup = XML.replace("name=\"y\"", "name=\"x\"");
        assert!(ModelDescription::parse(&dup).unwrap_err().message.contains("`x`"));
        let bad_causality = XML.replace("causality=\"input\"", "causality=\"inputs\"");
        assert!(ModelDescription::parse(&bad_causality).unwrap_err().message.contains("\"inputs\""));
        assert!(ModelDescription::parse("<a").is_err());
    }

    #[test]
    fn value_reference_aliases_follow_fmi2() {
        let with = |vars: &str| XML.replace("</ModelVariables>", &format!("{vars}</ModelVariables>"));
        let sv = |name: &str, attrs: &str, ty: &str| {
            format!(r#"<ScalarVariable name="alias_{name}" valueReference="9" {attrs}><{ty}/></ScalarVariable>"#)
        };
        // Allowed: an input read back through an output alias; a local alias of a parameter; the same
        // value reference on different base types.
        for ok in [
            sv("u", r#"causality="input""#, "Real start=\"0\"") + &sv("yy", r#"causality="output""#, "Real"),
            sv("p", r#"causality="parameter""#, "Integer start=\"2\"") + &sv("l", "", "Integer"),
            sv("r", r#"causality="input""#, "Real start=\"0\"")
                + &sv("i", r#"causality="input""#, "Integer start=\"0\""),
        ] {
            ModelDescription::parse(&with(&ok)).unwrap_or_else(|e| panic!("{ok}: {e}"));
        }
        for (bad, why) in [
            (
                sv("a", r#"causality="parameter""#, "Boolean") + &sv("b", r#"causality="parameter""#, "Boolean"),
                "parameter or an input",
            ),
            (
                sv("c", r#"variability="constant""#, "Real start=\"1\"") + &sv("d", r#"causality="output""#, "Real"),
                "constant",
            ),
            (sv("e", "", "Real start=\"1\"") + &sv("f", r#"causality="output""#, "Real start=\"2\""), "start value"),
        ] {
            let e = ModelDescription::parse(&with(&bad)).unwrap_err();
            assert!(matches!(e.refusal(), Some(Refusal::DuplicateValueReference { value_reference: 9, .. })), "{e}");
            assert!(e.message.contains(why), "{why}: {e}");
        }
    }
}
