//! modelDescription.xml: structure checked with roxmltree, then fmpy's validator (python-check/.venv required).

mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use common::Toy;
use fmi2::*;
use roxmltree::{Document, Node};
use serde::{Deserialize, Serialize};

// Two more tiny models for edge cases: an exact output (no InitialUnknowns) and a parameters-only table.

#[derive(Clone, Serialize, Deserialize)]
struct ExactOut;

impl FmuModel for ExactOut {
    const MODEL_IDENTIFIER: &'static str = "ExactOut";
    const MODEL_NAME: &'static str = "ExactOut";
    const DESCRIPTION: &'static str = "";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (-1.5, 2e5, 1e-3);
    fn variables() -> Vec<Variable> {
        let mut b = TableBuilder::new();
        let p = b.param_integer("p", -4, "line one\nline\ttwo");
        b.with_min_max(p, -10.0, 10.0);
        let o = b.output_real("o", None, "");
        b.with_initial(o, Initial::Exact, Some(Start::Real(2.5e-7)));
        let a = b.output_real("a", None, "approx output");
        b.with_initial(a, Initial::Approx, Some(Start::Real(-0.0)));
        b.finish()
    }
    fn new(_: Option<PathBuf>) -> Self {
        ExactOut
    }
    fn initialize(&mut self, _: &mut Values, _: &mut Context) -> Result<(), FmuError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut Context) -> Result<(), FmuError> {
        Ok(())
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Bare;

impl FmuModel for Bare {
    const MODEL_IDENTIFIER: &'static str = "Bare";
    const MODEL_NAME: &'static str = "Bare";
    const DESCRIPTION: &'static str = "parameters only";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 1.0, 0.5);
    fn variables() -> Vec<Variable> {
        let mut b = TableBuilder::new();
        b.param_boolean("on", false, "");
        b.finish()
    }
    fn new(_: Option<PathBuf>) -> Self {
        Bare
    }
    fn initialize(&mut self, _: &mut Values, _: &mut Context) -> Result<(), FmuError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut Context) -> Result<(), FmuError> {
        Ok(())
    }
}

fn elems<'a, 'i>(n: Node<'a, 'i>) -> Vec<Node<'a, 'i>> {
    n.children().filter(|c| c.is_element()).collect()
}

fn child<'a, 'i>(n: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    elems(n).into_iter().find(|c| c.has_tag_name(name))
}

fn indices(s: Option<&str>) -> Vec<usize> {
    s.expect("attribute present").split_whitespace().map(|x| x.parse().unwrap()).collect()
}

/// Check every rule of docs/fmi.md §Variables–§ModelStructure that a validator would, against the table of `M`.
fn check_structure<M: FmuModel>() {
    let xml = model_description::<M>();
    let doc = Document::parse(&xml).expect("well-formed XML");
    let root = doc.root_element();
    let vars = M::variables();
    assert_eq!(root.tag_name().name(), "fmiModelDescription");
    assert_eq!(root.attribute("fmiVersion"), Some("2.0"));
    assert_eq!(root.attribute("modelName"), Some(M::MODEL_NAME));
    assert_eq!(root.attribute("guid"), Some(guid::<M>().as_str()));
    assert_eq!(root.attribute("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attribute("description"), (!M::DESCRIPTION.is_empty()).then_some(M::DESCRIPTION));
    assert!(root.attribute("generationTool").is_some());

    // element order per XSD
    let order: Vec<&str> = elems(root).iter().map(|n| n.tag_name().name()).collect();
    let xsd =
        ["CoSimulation", "UnitDefinitions", "LogCategories", "DefaultExperiment", "ModelVariables", "ModelStructure"];
    let mut last = 0;
    for o in &order {
        let pos = xsd.iter().position(|x| x == o).unwrap_or_else(|| panic!("unexpected element {o}"));
        assert!(pos >= last, "order {order:?}");
        last = pos;
    }
    for required in ["CoSimulation", "LogCategories", "DefaultExperiment", "ModelVariables", "ModelStructure"] {
        assert!(order.contains(&required), "{required}");
    }

    // CoSimulation flags
    let cs = child(root, "CoSimulation").unwrap();
    let want: HashMap<&str, &str> = [
        ("modelIdentifier", M::MODEL_IDENTIFIER),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ]
    .into();
    let got: HashMap<&str, &str> = cs.attributes().map(|a| (a.name(), a.value())).collect();
    assert_eq!(got, want);
    assert!(elems(cs).is_empty());

    // units: exactly those used, with the table's exponents
    let used: std::collections::BTreeSet<&str> = vars.iter().filter_map(|v| v.unit).collect();
    let declared: Vec<Node> = child(root, "UnitDefinitions").map(elems).unwrap_or_default();
    let names: std::collections::BTreeSet<&str> = declared.iter().map(|u| u.attribute("name").unwrap()).collect();
    assert_eq!(names, used);
    for u in &declared {
        let b = units::lookup(u.attribute("name").unwrap()).unwrap();
        let bu = child(*u, "BaseUnit").expect("BaseUnit");
        let exp = |a: &str| bu.attribute(a).map_or(0, |x| x.parse::<i32>().unwrap());
        assert_eq!(
            (exp("kg"), exp("m"), exp("s"), exp("A"), exp("K"), exp("mol"), exp("cd"), exp("rad")),
            (b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad)
        );
        assert_eq!(bu.attribute("factor").map_or(1.0, |x| x.parse::<f64>().unwrap()), b.factor);
    }

    // log categories
    let cats: Vec<&str> =
        elems(child(root, "LogCategories").unwrap()).iter().map(|c| c.attribute("name").unwrap()).collect();
    assert_eq!(cats, logger::CATEGORIES.iter().map(|c| c.0).collect::<Vec<_>>());

    // default experiment
    let de = child(root, "DefaultExperiment").unwrap();
    let f = |a| de.attribute(a).unwrap().parse::<f64>().unwrap();
    assert_eq!((f("startTime"), f("stopTime"), f("stepSize")), M::DEFAULT_EXPERIMENT);

    // variables in table order
    let svs = elems(child(root, "ModelVariables").unwrap());
    assert_eq!(svs.len(), vars.len());
    for (i, (sv, v)) in svs.iter().zip(&vars).enumerate() {
        assert_eq!(sv.attribute("name"), Some(v.name.as_str()));
        assert_eq!(sv.attribute("valueReference"), Some(i.to_string().as_str()));
        assert_eq!(sv.attribute("causality"), Some(v.causality.xml_name()));
        assert_eq!(sv.attribute("variability"), Some(v.variability.xml_name()));
        if matches!(v.causality, Causality::Input | Causality::Independent) {
            assert_eq!(sv.attribute("initial"), None, "{}", v.name);
        }
        assert_eq!(sv.attribute("initial"), v.initial.map(|x| x.xml_name()));
        let t = elems(*sv);
        assert_eq!(t.len(), 1);
        let t = t[0];
        assert_eq!(t.tag_name().name(), v.ty.xml_name());
        assert_eq!(t.attribute("unit"), v.unit);
        let start = t.attribute("start");
        match v.start_required() {
            Some(true) => assert!(start.is_some(), "{} needs start", v.name),
            Some(false) => assert!(start.is_none(), "{} must not have start", v.name),
            None => {}
        }
        match (&v.start, start) {
            (Some(Start::Real(x)), Some(s)) => {
                assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits())
            }
            (Some(Start::Integer(x)), Some(s)) => assert_eq!(s.parse::<i32>().unwrap(), *x),
            (Some(Start::Boolean(x)), Some(s)) => assert_eq!(s, if *x { "true" } else { "false" }),
            (Some(Start::String(x)), Some(s)) => assert_eq!(s, x),
            (None, None) => {}
            other => panic!("start mismatch for {}: {other:?}", v.name),
        }
        assert_eq!(t.attribute("min").map(|x| x.parse::<f64>().unwrap()), v.min);
        assert_eq!(t.attribute("max").map(|x| x.parse::<f64>().unwrap()), v.max);
    }

    // model structure: Outputs and InitialUnknowns only, never Derivatives, never empty
    let ms = child(root, "ModelStructure").unwrap();
    let parts: Vec<&str> = elems(ms).iter().map(|n| n.tag_name().name()).collect();
    assert!(!parts.contains(&"Derivatives"));
    for p in &parts {
        assert!(["Outputs", "InitialUnknowns"].contains(p));
        assert!(!elems(child(ms, p).unwrap()).is_empty(), "{p} must not be empty");
    }
    let outputs: Vec<usize> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    let out_nodes = child(ms, "Outputs").map(elems).unwrap_or_default();
    assert_eq!(
        out_nodes.iter().map(|u| u.attribute("index").unwrap().parse().unwrap()).collect::<Vec<usize>>(),
        outputs
    );
    for u in &out_nodes {
        let idx: usize = u.attribute("index").unwrap().parse().unwrap();
        let deps = indices(u.attribute("dependencies"));
        let mut want: Vec<usize> = vars[idx - 1].feedthrough.iter().map(|d| d + 1).collect();
        want.sort();
        assert_eq!(deps, want, "Outputs {idx}");
        assert_eq!(u.attribute("dependenciesKind").unwrap().split_whitespace().count(), deps.len());
        for d in deps {
            assert!(matches!(vars[d - 1].causality, Causality::Input | Causality::Independent));
        }
    }
    let expected_iu: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::CalculatedParameter
                || (v.causality == Causality::Output
                    && matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated)))
        })
        .map(|(i, _)| i + 1)
        .collect();
    let iu_nodes = child(ms, "InitialUnknowns").map(elems).unwrap_or_default();
    assert_eq!(
        iu_nodes.iter().map(|u| u.attribute("index").unwrap().parse().unwrap()).collect::<Vec<usize>>(),
        expected_iu
    );
    for u in &iu_nodes {
        let deps = indices(u.attribute("dependencies"));
        assert!(deps.windows(2).all(|w| w[0] < w[1]), "ascending");
        for &d in &deps {
            let k = &vars[d - 1];
            assert!(
                matches!(k.causality, Causality::Input | Causality::Independent)
                    || k.effective_initial() == Some(Initial::Exact),
                "{} is not a known",
                k.name
            );
        }
        let kinds: Vec<&str> = u.attribute("dependenciesKind").unwrap().split_whitespace().collect();
        assert_eq!(kinds.len(), deps.len());
        assert!(kinds.iter().all(|k| *k == "dependent"));
    }
}

#[test]
fn toy_model_description_follows_the_rules() {
    check_structure::<Toy>();
    let xml = model_description::<Toy>();
    let doc = Document::parse(&xml).unwrap();
    // escaping round-trips
    assert_eq!(doc.root_element().attribute("modelName"), Some("Toy Dahlquist <test>"));
    assert!(xml.contains("start=\"toy &amp; &quot;friends&quot;\""));
    // y depends on u; x on nothing: `dependencies=""` is explicit
    let vr = common::vr();
    assert!(xml.contains(&format!(
        "<Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"dependent\"/>",
        vr.y.index() + 1,
        vr.u.index() + 1
    )));
    assert!(xml.contains(&format!("<Unknown index=\"{}\" dependencies=\"\" dependenciesKind=\"\"/>", vr.x.index() + 1)));
    assert!(!xml.contains("Derivatives"));
    assert!(xml.contains("start=\"1.0\""), "shortest round-trip formatting");
}

#[test]
fn edge_case_models_follow_the_rules() {
    check_model::<ExactOut>().unwrap();
    check_model::<Bare>().unwrap();
    check_structure::<ExactOut>();
    check_structure::<Bare>();
    let x = model_description::<ExactOut>();
    // only the approx output is an initial unknown; the exact output is a known it may depend on
    assert!(x.contains("<InitialUnknowns>\n      <Unknown index=\"3\" dependencies=\"1 2\" dependenciesKind=\"dependent dependent\"/>\n    </InitialUnknowns>"), "{x}");
    assert!(!x.contains("UnitDefinitions"));
    assert!(x.contains("description=\"line one line two\""), "controls in normalizedString replaced");
    assert!(x.contains("<Integer start=\"-4\" min=\"-10\" max=\"10\"/>"));
    assert!(x.contains("start=\"2.5e-7\"") && x.contains("start=\"-0.0\""));
    let b = model_description::<Bare>();
    assert!(!b.contains("<Outputs>") && !b.contains("<InitialUnknowns>") && !b.contains("<UnitDefinitions>"));
}

#[test]
fn real_formatting_round_trips() {
    for x in [0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 6.02214076e23, 4.9e-324, f64::MAX, -1e-300, 384400e3, 3.986004418e14] {
        let s = xml::fmt_real(x);
        assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        assert!(!s.contains("inf") && !s.contains("NaN"));
    }
    assert_eq!(xml::escape_attr("a<b>&\"c\"'\n"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;&#10;");
}

/// The fmpy venv; its absence is a failure, not a skip (`.ci/run` creates `python-check/.venv`, CI always has it).
fn python() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../python-check/.venv/bin/python");
    assert!(
        p.exists(),
        "{} is missing: create python-check/.venv (`.ci/run` does: python3 -m venv python-check/.venv && \
         python-check/.venv/bin/pip install -r python-check/requirements.txt)",
        p.display()
    );
    p
}

/// fmpy's own validator (XSD, names, start values, combinations, units, ModelStructure) on a directory with
/// only modelDescription.xml.
fn fmpy_problems(name: &str, xml: &str) -> String {
    let py = python();
    let dir = std::env::temp_dir().join(format!("fmi2-xml-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("modelDescription.xml"), xml).unwrap();
    let script = "import sys\nfrom fmpy.validation import validate_fmu\nfrom fmpy.model_description import read_model_description\n\
                  p = validate_fmu(sys.argv[1])\nprint('\\n'.join(p))\n\
                  md = read_model_description(sys.argv[1], validate=True, validate_variable_names=True, validate_model_structure=True)\n\
                  assert md.guid and md.coSimulation.modelIdentifier\nprint('checked', len(md.modelVariables), 'variables')\n\
                  sys.exit(1 if p else 0)\n";
    let out = std::process::Command::new(py).arg("-c").arg(script).arg(&dir).current_dir(&dir).output().unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "fmpy found problems in {name}:\n{text}\n{xml}");
    text
}

#[test]
fn fmpy_validates_the_model_descriptions() {
    for (name, xml) in [
        ("toy", model_description::<Toy>()),
        ("exact", model_description::<ExactOut>()),
        ("bare", model_description::<Bare>()),
    ] {
        let t = fmpy_problems(name, &xml);
        assert!(t.contains("checked"), "{t}");
    }
}

#[test]
fn fmpy_detects_a_broken_description() {
    // guards against a validator call that can never fail
    python(); // fails here, not inside catch_unwind, when the venv is missing
    let broken =
        model_description::<Toy>().replace("<Unknown index=\"11\" dependencies=\"\" dependenciesKind=\"\"/>\n", "");
    let r = std::panic::catch_unwind(|| fmpy_problems("broken", &broken));
    assert!(r.is_err(), "fmpy should reject an Outputs list that misses an output");
}
