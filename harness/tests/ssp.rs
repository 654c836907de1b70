//! SSP 1.0 system files (docs/ssp.md): a JSON system and the SSD written from it give the same plan and
//! bit-identical runs; bad SSDs are refused by name; the checked-in harness/systems/<name>/ files are current.
//! On the built FMUs (`cargo xtask fmus`).

mod common;

use harness::fmi::{Causality, VarType};
use harness::master::ssp::{files_of_json, write};
use harness::master::{load_system, Algorithm, MasterError, Plan, Ssd, SspError, System};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// nav.json with `algorithm` and a 60 s stop, written into `dir`.
fn nav_variant(dir: &Path, algorithm: &str) -> PathBuf {
    let text = std::fs::read_to_string(root().join("systems/nav.json")).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["algorithm"] = algorithm.into();
    json["stop"] = 60.0.into();
    let path = dir.join("nav.json");
    std::fs::write(&path, serde_json::to_string_pretty(&json).unwrap()).unwrap();
    path
}

/// Writes the SSP files of `ssd` into `dir`; returns the SSD's path.
fn write_into(ssd: &Ssd, dir: &Path) -> PathBuf {
    for (name, text) in write::write(ssd).unwrap() {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir.join("SystemStructure.ssd")
}

/// What a system means to the master, without where each piece was written (file and element names).
fn meaning(ssd: &Ssd) -> impl PartialEq + std::fmt::Debug {
    let comps: Vec<_> = ssd
        .components
        .iter()
        .map(|c| {
            let p: Vec<_> = c.parameters.iter().map(|p| (p.name.clone(), p.value.clone())).collect();
            (c.name.clone(), c.source.clone(), c.start, c.every, c.connectors.clone(), p)
        })
        .collect();
    let conns: Vec<_> = ssd.connections.iter().map(|k| (k.from.clone(), k.to.clone())).collect();
    (ssd.name.clone(), ssd.stop, ssd.algorithm, ssd.windows.clone(), ssd.fixed_step, comps, conns)
}

/// Every output of every FMU (Reals as bits, Integers, Booleans) after initialisation and after each step.
fn run(plan: &Plan) -> Vec<Vec<u64>> {
    let mut sys = System::instantiate(plan, "ssp").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let vrs: Vec<[Vec<u32>; 3]> = plan
        .fmus
        .iter()
        .map(|f| {
            let of = |t: VarType| {
                let vars = &f.model_description().variables;
                vars.iter()
                    .filter(|v| v.causality == Causality::Output && v.ty == t)
                    .map(|v| v.value_reference)
                    .collect()
            };
            [of(VarType::Real), of(VarType::Integer), of(VarType::Boolean)]
        })
        .collect();
    let mut rows = Vec::new();
    loop {
        let mut row = vec![sys.t.to_bits()];
        for (m, [r, i, b]) in sys.members.iter_mut().zip(&vrs) {
            row.extend(m.inst.get_real(r).unwrap().iter().map(|x| x.to_bits()));
            row.extend(m.inst.get_integer(i).unwrap().iter().map(|&x| x as u64));
            row.extend(m.inst.get_boolean(b).unwrap().iter().map(|&x| x as u64));
        }
        rows.push(row);
        if !sys.advance().unwrap() {
            break;
        }
    }
    sys.terminate().unwrap();
    rows
}

/// Issue 11 item 1: the JSON path and the SSD path are one format: the SSD written from nav.json reads back as
/// the same system, builds the same plan and runs bit for bit the same, under both algorithms.
#[test]
fn nav_from_json_and_from_its_ssd_run_bit_identically() {
    for (alg, algorithm) in [("gauss-seidel", Algorithm::GaussSeidel), ("jacobi", Algorithm::Jacobi)] {
        let dir = tempfile::tempdir().unwrap();
        let json = nav_variant(dir.path(), alg);
        let (from_json, fmus) = load_system(&json, &common::fmu_dir()).unwrap();
        assert_eq!(from_json.algorithm, algorithm);
        let ssd_dir = dir.path().join("ssd");
        std::fs::create_dir(&ssd_dir).unwrap();
        let ssd_path = write_into(&from_json, &ssd_dir);
        let (from_ssd, ssd_fmus) = load_system(&ssd_path, &common::fmu_dir()).unwrap();
        assert_eq!(meaning(&from_json), meaning(&from_ssd), "{alg}");
        // nav.json's camera → navigation wiring alone is 320 + 1 scalar connections (the `*` patterns expanded).
        assert!(from_ssd.connections.len() > 321, "{alg}: {} connections", from_ssd.connections.len());
        let (a, b) = (Plan::build(from_json, fmus).unwrap(), Plan::build(from_ssd, ssd_fmus).unwrap());
        assert_eq!(a.names, b.names);
        assert_eq!(a.grid, b.grid);
        let (ra, rb) = (run(&a), run(&b));
        assert_eq!(ra.len(), 61, "{alg}");
        assert!(ra == rb, "{alg}: the runs differ");
        // A different algorithm gives a different run: the comparison sees the algorithm the file carries.
        if algorithm == Algorithm::Jacobi {
            let gs = Plan::build(
                load_system(&nav_variant(dir.path(), "gauss-seidel"), &common::fmu_dir()).unwrap().0,
                a.fmus.clone(),
            );
            assert!(run(&gs.unwrap()) != ra, "Gauss-Seidel and Jacobi runs are equal");
        }
    }
}

/// A `.ssp` archive (SystemStructure.ssd at the root, resources/*.fmu, the .ssv files) loads as the same system.
#[test]
fn an_ssp_archive_loads_as_its_ssd() {
    let dir = tempfile::tempdir().unwrap();
    let json = nav_variant(dir.path(), "jacobi");
    let (ssd, _) = load_system(&json, &common::fmu_dir()).unwrap();
    let ssp = dir.path().join("nav.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&ssp).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    for (name, text) in write::write(&ssd).unwrap() {
        zip.start_file(name, opts).unwrap();
        std::io::Write::write_all(&mut zip, text.as_bytes()).unwrap();
    }
    for c in &ssd.components {
        let fmu = common::fmu_dir().join(Path::new(&c.source).file_name().unwrap());
        zip.start_file(c.source.clone(), opts).unwrap();
        std::io::Write::write_all(&mut zip, &std::fs::read(fmu).unwrap()).unwrap();
    }
    zip.finish().unwrap();
    // No fallback folder: an archive must hold its FMUs.
    let (from_ssp, fmus) = load_system(&ssp, Path::new("/nonexistent")).unwrap();
    assert_eq!(meaning(&ssd), meaning(&from_ssp));
    assert_eq!(from_ssp.file, ssp.display().to_string());
    assert_eq!(fmus.len(), ssd.components.len());
}

/// The error of loading the nav SSD with `edit` applied to its `file` (SystemStructure.ssd or a .ssv).
fn refused(file: &str, edit: impl Fn(&str) -> String) -> (MasterError, String) {
    let dir = tempfile::tempdir().unwrap();
    let (ssd, _) = load_system(&nav_variant(dir.path(), "jacobi"), &common::fmu_dir()).unwrap();
    let path = write_into(&ssd, dir.path());
    let target = dir.path().join(file);
    let text = std::fs::read_to_string(&target).unwrap();
    let edited = edit(&text);
    assert_ne!(edited, text, "the edit of {file} changed nothing");
    std::fs::write(&target, edited).unwrap();
    let e =
        load_system(&path, &common::fmu_dir()).and_then(|(s, f)| Plan::build(s, f)).err().expect("loaded a bad SSD");
    let msg = e.to_string();
    (e, msg)
}

#[test]
fn bad_ssds_are_refused_by_file_element_and_reason() {
    // A connection to a connector the component does not declare.
    let (e, m) = refused("SystemStructure.ssd", |t| {
        t.replace(r#"<ssd:Connector name="rel.x[2]" kind="input"><ssc:Real unit="m"/></ssd:Connector>"#, "")
    });
    assert!(
        matches!(&e, MasterError::Ssp(SspError::UnknownConnector { component, connector, .. })
            if component == "camera" && connector == "rel.x[2]"),
        "{m}"
    );
    assert!(m.contains("SystemStructure.ssd") && m.contains("ssd:Connection") && m.contains("line"), "{m}");
    // A connection to a component the system does not have.
    let (e, m) =
        refused("SystemStructure.ssd", |t| t.replacen(r#"endElement="navigation""#, r#"endElement="navigatoin""#, 1));
    assert!(matches!(&e, MasterError::Ssp(SspError::UnknownComponent { name, .. }) if name == "navigatoin"), "{m}");
    // A connector whose type is not the FMU variable's.
    let (e, m) = refused("SystemStructure.ssd", |t| {
        t.replace(
            r#"<ssd:Connector name="meas.t" kind="input"><ssc:Real unit="s"/>"#,
            r#"<ssd:Connector name="meas.t" kind="input"><ssc:Integer/>"#,
        )
    });
    assert!(matches!(&e, MasterError::Ssp(SspError::Mismatch { .. })), "{m}");
    assert!(m.contains("'navigation'") && m.contains("'meas.t'") && m.contains("Integer"), "{m}");
    // A connection from an input.
    let (e, m) = refused("SystemStructure.ssd", |t| {
        t.replacen(
            r#"startElement="dynamics" startConnector="rel.x[1]""#,
            r#"startElement="camera" startConnector="rel.x[1]""#,
            1,
        )
    });
    assert!(matches!(&e, MasterError::Ssp(SspError::Mismatch { .. })) && m.contains("must be an output"), "{m}");
    // Not XML.
    let (e, m) = refused("SystemStructure.ssd", |t| t[..t.len() / 2].to_string());
    assert!(matches!(&e, MasterError::Ssp(SspError::Xml { .. })) && m.contains("SystemStructure.ssd"), "{m}");
    // A system-level connection (no startElement): other masters reject it too.
    let (e, m) = refused("SystemStructure.ssd", |t| t.replacen(r#"startElement="dynamics" "#, "", 1));
    assert!(matches!(&e, MasterError::Ssp(SspError::Element { attribute: Some(a), .. }) if a == "startElement"), "{m}");
    // A component source outside the file's folder.
    let (_, m) =
        refused("SystemStructure.ssd", |t| t.replacen("resources/CislunarDynamics.fmu", "../CislunarDynamics.fmu", 1));
    assert!(m.contains("ssd:Component 'dynamics'") && m.contains("source") && m.contains("inside"), "{m}");
    // A parameter value of the wrong type, named by its .ssv file and parameter.
    let (e, m) = refused("camera.ssv", |t| t.replace(r#"<ssv:Integer value="25"/>"#, r#"<ssv:Real value="25.0"/>"#));
    assert!(matches!(&e, MasterError::Ssp(SspError::Mismatch { .. })), "{m}");
    assert!(m.contains("camera.ssv") && m.contains("ssv:Parameter 'markers.count'") && m.contains("Integer"), "{m}");
    // A missing master annotation: no step.
    let (_, m) = refused("SystemStructure.ssd", |t| t.replace("org.cislunar-gnc.master", "other.tool"));
    assert!(m.contains("ssd:System 'nav'") && m.contains("org.cislunar-gnc.master"), "{m}");
    // A bad algorithm in it.
    let (_, m) = refused("SystemStructure.ssd", |t| t.replace(r#"algorithm="jacobi""#, r#"algorithm="jakobi""#));
    assert!(m.contains("cg:Master") && m.contains("algorithm") && m.contains("jakobi"), "{m}");
}

/// The checked-in SSP files of every harness/systems/*.json are what `cargo xtask ssp` writes from it today.
#[test]
fn checked_in_ssp_files_are_current() {
    let systems = root().join("systems");
    let mut jsons: Vec<PathBuf> = std::fs::read_dir(&systems)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    jsons.sort();
    assert!(jsons.len() >= 4, "{jsons:?}");
    for json in jsons {
        let dir = systems.join(json.file_stem().unwrap());
        let files = files_of_json(&json, &common::fmu_dir()).unwrap_or_else(|e| panic!("{}: {e}", json.display()));
        let mut names: Vec<String> = files.iter().map(|f| f.0.clone()).collect();
        names.sort();
        let mut present: Vec<String> = std::fs::read_dir(&dir)
            .map(|d| d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect())
            .unwrap_or_default();
        present.retain(|n| n.ends_with(".ssd") || n.ends_with(".ssv"));
        present.sort();
        assert_eq!(present, names, "{}: stale: run `cargo xtask ssp` and commit the result", dir.display());
        for (name, text) in files {
            let old = std::fs::read_to_string(dir.join(&name)).unwrap();
            assert!(old == text, "{}/{name} is stale: run `cargo xtask ssp` and commit the result", dir.display());
        }
    }
}

/// Values that a decimal writer could round, and text that needs escaping, read back unchanged.
#[test]
fn awkward_values_survive_the_files_bit_for_bit() {
    use harness::master::ssp::{read::read_ssd, Component, Parameter};
    use harness::master::{Value, Window};
    let reals = [0.1 + 0.2, 1e-300, -0.0, 5e-324, f64::MAX, 1.0 / 3.0, 123456789.125];
    let mut parameters: Vec<Parameter> = reals
        .iter()
        .enumerate()
        .map(|(i, &x)| Parameter {
            name: format!("p[{i}]"),
            value: Value::Real(x),
            file: String::new(),
            element: String::new(),
        })
        .collect();
    parameters.push(Parameter {
        name: "s".into(),
        value: Value::String("a<b & \"c\"\n'd'".into()),
        file: String::new(),
        element: String::new(),
    });
    parameters.push(Parameter {
        name: "i".into(),
        value: Value::Integer(i32::MIN),
        file: String::new(),
        element: String::new(),
    });
    parameters.push(Parameter {
        name: "b".into(),
        value: Value::Boolean(true),
        file: String::new(),
        element: String::new(),
    });
    let ssd = Ssd {
        name: "odd & <named>".into(),
        file: String::new(),
        stop: 0.3,
        algorithm: Algorithm::Jacobi,
        windows: vec![Window { from: 0.0, step: 0.1 }, Window { from: 0.2, step: 0.05 }],
        fixed_step: false,
        components: vec![Component {
            name: "a".into(),
            source: "resources/A.fmu".into(),
            start: 0.2,
            every: 3,
            connectors: vec![],
            parameters,
        }],
        connections: vec![],
    };
    let dir = tempfile::tempdir().unwrap();
    let path = write_into(&ssd, dir.path());
    let back = read_ssd(&path, "t.ssd").unwrap();
    assert_eq!(meaning(&ssd), meaning(&back));
    for (p, q) in ssd.components[0].parameters.iter().zip(&back.components[0].parameters) {
        if let (Value::Real(x), Value::Real(y)) = (&p.value, &q.value) {
            assert_eq!(x.to_bits(), y.to_bits(), "{}", p.name);
        }
    }
}

/// `harness ssp run --csv` on a system whose camera and filter start late (as mission.json's and approach.json's
/// do): up to their start (they start with the step from it) their cells are empty, after it they hold the FMUs'
/// outputs, and every other component is recorded throughout (before, the first row read the unstarted camera and
/// the run failed).
#[test]
fn ssp_run_records_a_late_component_from_its_start() {
    let dir = tempfile::tempdir().unwrap();
    let (system, csv) = (dir.path().join("late.json"), dir.path().join("late.csv"));
    std::fs::write(&system, common::late_nav(20.0, 10.0).to_string()).unwrap();
    let out = common::harness(&["ssp", "run", system.to_str().unwrap(), "--csv", csv.to_str().unwrap()], dir.path());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut reader = csv::Reader::from_path(&csv).unwrap();
    let header = reader.headers().unwrap().clone();
    let late = |name: &str| name.starts_with("camera.") || name.starts_with("navigation.");
    assert!(header.iter().any(late) && header.iter().any(|h| h.starts_with("dynamics.")), "{header:?}");
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 21, "after initialisation and after each of the 20 steps");
    for row in &rows {
        let t: f64 = row[0].parse().unwrap();
        for (name, cell) in header.iter().zip(row.iter()).skip(1) {
            assert_eq!(cell.is_empty(), late(name) && t <= 10.0, "{name} at {t}: '{cell}'");
        }
    }
}
