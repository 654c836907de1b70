//! SSP 1.0 system structure: the one system model the master runs (docs/ssp.md).
//!
//! A system is read from an SSP 1.0 `SystemStructure.ssd` (with its `.ssv` parameter sets), from a `.ssp` archive
//! holding one, or from a JSON system file, which [`convert`] turns into the same [`Ssd`]: the master's plan
//! builder ([`super::Plan::build`]) takes only an [`Ssd`]. [`write`] writes an [`Ssd`] back as SSP 1.0 files.
//!
//! What SSP 1.0 has no element for (the master algorithm, the step or schedule, the order, each component's step
//! multiple and start time) is kept in one `ssc:Annotation` of type [`ANNOTATION`] on the `ssd:System`, which
//! other tools ignore.

pub mod convert;
pub mod read;
pub mod write;

use super::{Algorithm, MasterError, SystemSpec, Value, Window};
use crate::fmi::unpack::unpack;
use crate::fmi::{Causality, Fmu, Limits, VarType};
use std::path::Path;

/// The `type` of our `ssc:Annotation` (master settings SSP 1.0 has no element for).
pub const ANNOTATION: &str = "org.cislunar-gnc.master";
/// The namespace of the elements inside that annotation.
pub const ANNOTATION_NS: &str = "https://cislunar-gnc.org/ssp/master";

/// A system: components in the master's order, their connections, and the master settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Ssd {
    /// The `ssd:SystemStructureDescription` and `ssd:System` name.
    pub name: String,
    /// The file the system was read from, named in errors.
    pub file: String,
    /// Stop time, s (`ssd:DefaultExperiment stopTime`; the start time is 0).
    pub stop: f64,
    /// The master algorithm.
    pub algorithm: Algorithm,
    /// The communication-step windows (a fixed step is one window from 0).
    pub windows: Vec<Window>,
    /// Whether the windows are a fixed step (`step`) rather than a schedule: runners sampling one step need it.
    pub fixed_step: bool,
    /// The components in order: the Gauss-Seidel order, under Jacobi the order of initialisation.
    pub components: Vec<Component>,
    /// Output → input connections, scalar, component to component.
    pub connections: Vec<Connection>,
}

/// One `ssd:Component`: an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The `.fmu` it runs, relative to the system file's folder (`resources/<File>.fmu` in written files).
    pub source: String,
    /// System time (s) at which it is initialised, a communication point.
    pub start: f64,
    /// Step multiple: it steps at every `every`-th communication point from its start, and at stop.
    pub every: usize,
    /// Its connectors: the variables its connections and parameters use.
    pub connectors: Vec<Connector>,
    /// Parameter settings, scalar (its `.ssv` parameter set).
    pub parameters: Vec<Parameter>,
}

/// One `ssd:Connector`.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    /// The FMI 2.0 causality of the variable (SSP 1.0 `kind`).
    pub kind: Causality,
    pub ty: VarType,
    pub unit: Option<String>,
}

/// One parameter setting and where it was given (for errors).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: Value,
    /// The file that sets it (a `.ssv`, or the JSON system file).
    pub file: String,
    /// The element or key that sets it.
    pub element: String,
}

/// One scalar connection and where it was given (for errors).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Component and connector it starts at (an output).
    pub from: (String, String),
    /// Component and connector it ends at (an input).
    pub to: (String, String),
    /// The element or key that gives it, e.g. `ssd:Connection[3]` or `connections[2] (a.y -> b.u)`.
    pub element: String,
}

/// A problem with an SSD, SSV or SSP file: which file, which element (and attribute), and why.
#[derive(Debug, Clone, PartialEq)]
pub enum SspError {
    /// The file cannot be read, or the `.ssp` archive cannot be unpacked.
    Read { file: String, reason: String },
    /// The file is not well-formed XML (or uses a DTD).
    Xml { file: String, reason: String },
    /// An element or attribute is missing or has a bad value.
    Element { file: String, element: String, attribute: Option<String>, reason: String },
    /// A connection or parameter binding names a component the system does not have.
    UnknownComponent { file: String, element: String, name: String },
    /// A connection names a connector its component does not declare.
    UnknownConnector { file: String, element: String, component: String, connector: String },
    /// A connector, parameter or connection does not fit the FMU's variable (kind or type), or its other end.
    Mismatch { file: String, element: String, reason: String },
}

impl std::fmt::Display for SspError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SspError::Read { file, reason } => write!(f, "{file}: cannot be read: {reason}"),
            SspError::Xml { file, reason } => write!(f, "{file}: not valid XML: {reason}"),
            SspError::Element { file, element, attribute: Some(a), reason } => {
                write!(f, "{file}: {element}, attribute {a}: {reason}")
            }
            SspError::Element { file, element, attribute: None, reason } => write!(f, "{file}: {element}: {reason}"),
            SspError::UnknownComponent { file, element, name } => {
                write!(f, "{file}: {element}: no component '{name}' in the system")
            }
            SspError::UnknownConnector { file, element, component, connector } => {
                write!(f, "{file}: {element}: component '{component}' has no connector '{connector}'")
            }
            SspError::Mismatch { file, element, reason } => write!(f, "{file}: {element}: {reason}"),
        }
    }
}

impl std::error::Error for SspError {}

/// The SSP 1.0 `kind` of an FMI 2.0 causality (`None`: local and independent variables are no connectors).
pub fn kind_name(c: Causality) -> Option<&'static str> {
    match c {
        Causality::Local | Causality::Independent => None,
        c => Some(c.as_str()),
    }
}

/// The `ssc:`/`ssv:` type element name of a variable type (`None`: enumerations are not supported).
pub fn type_name(t: VarType) -> Option<&'static str> {
    match t {
        VarType::Real => Some("Real"),
        VarType::Integer => Some("Integer"),
        VarType::Boolean => Some("Boolean"),
        VarType::String => Some("String"),
        VarType::Enumeration => None,
    }
}

impl Ssd {
    /// Component `name`'s index.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// Replaces every component's parameters by `sets` (per component, in order: e.g. the parameters a
    /// campaign run set at initialisation, [`super::System::parameters`]), declaring their connectors; `origin`
    /// names them in errors.
    pub fn set_parameters(&mut self, fmus: &[Fmu], sets: &[Vec<(String, Value)>], origin: &str) {
        for ((c, fmu), set) in self.components.iter_mut().zip(fmus).zip(sets) {
            c.parameters = set
                .iter()
                .map(|(name, value)| Parameter {
                    name: name.clone(),
                    value: value.clone(),
                    file: origin.to_string(),
                    element: format!("{} parameter {name}", c.name),
                })
                .collect();
            for (name, _) in set {
                convert::add_connector(c, fmu, name);
            }
        }
    }
}

impl From<SspError> for MasterError {
    fn from(e: SspError) -> Self {
        MasterError::Ssp(e)
    }
}

/// Loads a system file, `.json`, `.ssd` or `.ssp`, and its FMUs in order, for [`super::Plan::build`] (a caller
/// may first replace the stop time). JSON is converted ([`convert::from_json`]); an `.ssd`'s component sources
/// are relative to its folder, a bare file name missing there is looked up in `fmu_dir`; an `.ssp` is unpacked
/// under the importer's rules (docs/fmi.md §Hostile FMUs) and must hold its FMUs.
pub fn load_system(path: &Path, fmu_dir: &Path) -> Result<(Ssd, Vec<Fmu>), MasterError> {
    let file = path.display().to_string();
    match path.extension().and_then(|e| e.to_str()) {
        Some("ssd") => {
            let ssd = read::read_ssd(path, &file)?;
            let fmus = load_fmus(&ssd, path.parent().unwrap_or(Path::new(".")), Some(fmu_dir))?;
            Ok((ssd, fmus))
        }
        Some("ssp") => {
            let read_err = |reason: String| SspError::Read { file: file.clone(), reason };
            let dir = tempfile::Builder::new().prefix("ssp-").tempdir().map_err(|e| read_err(e.to_string()))?;
            unpack(path, dir.path(), &Limits::DEFAULT).map_err(|e| read_err(e.to_string()))?;
            let inner = dir.path().join("SystemStructure.ssd");
            if !inner.is_file() {
                return Err(read_err("no SystemStructure.ssd at the root of the archive".into()).into());
            }
            let mut ssd = read::read_ssd(&inner, &format!("{file}:SystemStructure.ssd"))?;
            let fmus = load_fmus(&ssd, dir.path(), None)?;
            ssd.file = file;
            // The FMUs are unpacked into folders of their own: the archive's folder is no longer needed.
            Ok((ssd, fmus))
        }
        _ => {
            let spec = SystemSpec::load(path)?;
            from_json(&spec, &file, path.parent().unwrap_or(Path::new(".")), fmu_dir)
        }
    }
}

/// The system of JSON file `spec` (read from `origin`) and its FMUs: `path`s relative to `base_dir`, bare names
/// missing there in `fmu_dir` ([`SystemSpec::fmu_path`]).
pub fn from_json(
    spec: &SystemSpec,
    origin: &str,
    base_dir: &Path,
    fmu_dir: &Path,
) -> Result<(Ssd, Vec<Fmu>), MasterError> {
    let mut fmus = Vec::new();
    for n in &spec.order {
        let p = spec.fmu_path(n, base_dir, fmu_dir);
        fmus.push(Fmu::load(&p).map_err(|e| MasterError::Key {
            file: origin.to_string(),
            key: format!("fmus.{n}.path"),
            reason: e.to_string(),
        })?);
    }
    let ssd = convert::from_json(spec, &fmus, origin)?;
    Ok((ssd, fmus))
}

/// Loads every component's FMU: its `source` in `dir`, else (with `fallback`) the file of that name there.
fn load_fmus(ssd: &Ssd, dir: &Path, fallback: Option<&Path>) -> Result<Vec<Fmu>, SspError> {
    ssd.components
        .iter()
        .map(|c| {
            let at = dir.join(&c.source);
            let path = match (at.is_file(), fallback, Path::new(&c.source).file_name()) {
                (false, Some(f), Some(name)) => f.join(name),
                _ => at,
            };
            Fmu::load(&path).map_err(|e| SspError::Element {
                file: ssd.file.clone(),
                element: format!("ssd:Component '{}'", c.name),
                attribute: Some("source".into()),
                reason: e.to_string(),
            })
        })
        .collect()
}

/// The SSP files of JSON system file `json` (its FMUs found as the master finds them, bare names in `fmu_dir`):
/// `SystemStructure.ssd` and the `.ssv` files, by name ([`write::write`]).
pub fn files_of_json(json: &Path, fmu_dir: &Path) -> Result<Vec<write::File>, Box<dyn std::error::Error>> {
    let (ssd, _) = load_system(json, fmu_dir)?;
    Ok(write::write(&ssd)?)
}

/// Writes the SSP files of JSON system file `json` into `out/<stem of json>/`, replacing that folder's `.ssd` and
/// `.ssv` files; returns the folder (`cargo xtask ssp`).
pub fn export(json: &Path, fmu_dir: &Path, out: &Path) -> Result<std::path::PathBuf, Box<dyn std::error::Error>> {
    let (ssd, _) = load_system(json, fmu_dir)?;
    let stem = json.file_stem().ok_or_else(|| format!("{}: no file name", json.display()))?;
    let dir = out.join(stem);
    write_files(&ssd, &dir)?;
    Ok(dir)
}

/// Writes the SSP files of `ssd` into `dir`, replacing its `.ssd` and `.ssv` files.
pub fn write_files(ssd: &Ssd, dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let files = write::write(ssd)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for old in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let old = old.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if matches!(old.extension().and_then(|e| e.to_str()), Some("ssd" | "ssv")) {
            std::fs::remove_file(&old).map_err(|e| format!("{}: {e}", old.display()))?;
        }
    }
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    Ok(())
}
