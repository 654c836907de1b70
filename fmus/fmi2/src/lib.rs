//! Generic FMI 2.0 Co-Simulation export layer: one trait ([`FmuModel`]) plus one macro ([`export_fmi2_cs!`]).
//! It knows no physics.
//!
//! How a model crate uses it:
//! 1. Declare the variable table with [`TableBuilder`]; keep the returned typed handles ([`Real`], [`Int`],
//!    [`Bool`], [`Str`], arrays `[Real; N]`) in a layout struct, built once per model type together with the
//!    table (e.g. in a `std::sync::OnceLock`), and return the table from `FmuModel::variables()`.
//! 2. Implement `new` (fresh model), `initialize` (validate parameters, write initial outputs) and `do_step`
//!    (read inputs from [`Values`], advance `t → t+h`, write outputs); return [`FmuError::Discard`] for a step the
//!    model refuses (the layer rolls back) and [`FmuError::Error`] for a fatal problem, naming the variable.
//! 3. In a thin `fmu.rs` behind the crate's `export` feature: `fmi2::export_fmi2_cs!(crate::MyModel);` — this
//!    defines the 34 `fmi2*` C symbols and `model_description_xml()`.
//! 4. Write `model_description::<MyModel>()` to the FMU's `modelDescription.xml` (its GUID is [`guid()`]) and
//!    [`interface_table::<MyModel>()`](interface_table) into its readme (between the [`interface`] markers), and have
//!    tests call [`check_model::<MyModel>()`](check_model), [`testing::check_model_description`] and
//!    [`testing::check_interface_table`].
//!
//! State machine, Discard/rollback and stop-time policy: see [`instance`]. FMU-state byte format: see [`state`].

pub mod context;
pub mod export;
pub mod ffi;
pub mod guid;
pub mod instance;
pub mod interface;
pub mod logger;
mod macros;
mod pin;
pub mod state;
pub mod testing;
pub mod units;
pub mod uri;
pub mod values;
pub mod variables;
pub mod xml;

pub use context::{Context, LogKind};
pub use guid::guid;
pub use instance::{Instance, Mode, Snapshot};
pub use interface::interface_table;
pub use values::{Scalar, Value, Values};
pub use variables::{
    check_table, Bool, Causality, Handle, Initial, Int, Real, Start, Str, TableBuilder, ValueRef, VarType, Variability,
    Variable,
};
pub use xml::model_description;

/// A model failure; the message names the variable and the reason.
#[derive(Debug, Clone, PartialEq)]
pub enum FmuError {
    /// The step (or call) cannot be done as asked; the layer rolls back and returns `fmi2Discard`.
    Discard(String),
    /// The model cannot continue; `fmi2Error`, instance enters the error state.
    Error(String),
}

impl std::fmt::Display for FmuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FmuError::Discard(m) => write!(f, "discard: {m}"),
            FmuError::Error(m) => write!(f, "error: {m}"),
        }
    }
}

impl std::error::Error for FmuError {}

/// A model exported as an FMI 2.0 Co-Simulation FMU.
pub trait FmuModel: Clone + Send + serde::Serialize + serde::de::DeserializeOwned + 'static {
    /// C identifier; names the shared library (`binaries/linux64/<id>.so`).
    const MODEL_IDENTIFIER: &'static str;
    const MODEL_NAME: &'static str;
    const DESCRIPTION: &'static str;
    /// DefaultExperiment: (start, stop, step) in s.
    const DEFAULT_EXPERIMENT: (f64, f64, f64);
    /// The variable table. Value reference of a variable == its index in this Vec (0-based).
    fn variables() -> Vec<Variable>;
    /// Fresh model at fmi2Instantiate; `resources` is the decoded resources directory if the URI was usable.
    fn new(resources: Option<std::path::PathBuf>) -> Self;
    /// Validate parameters and compute the initial outputs from `v`. Called at fmi2ExitInitializationMode,
    /// and also lazily when an output is read in Initialization Mode after values changed.
    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError>;
    /// Advance from t to t+h (inputs already in `v`), writing outputs into `v`.
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError>;
    /// After fmi2SetFMUstate / DeSerialize: re-attach non-serialized resources (e.g. reload a file named by a
    /// parameter in `v`). Default: Ok(()).
    fn restored(&mut self, _v: &Values, _ctx: &mut Context) -> Result<(), FmuError> {
        Ok(())
    }
}

/// Is `s` a C identifier (required for `modelIdentifier`)?
pub fn is_c_identifier(s: &str) -> bool {
    let mut b = s.bytes();
    matches!(b.next(), Some(c) if c.is_ascii_alphabetic() || c == b'_')
        && b.all(|c| c.is_ascii_alphanumeric() || c == b'_')
}

/// Check model `M`: its table ([`check_table`]), `MODEL_IDENTIFIER` and `DEFAULT_EXPERIMENT`.
/// Every model crate should call this in a test.
pub fn check_model<M: FmuModel>() -> Result<(), String> {
    let mut p = Vec::new();
    if !is_c_identifier(M::MODEL_IDENTIFIER) {
        p.push(format!("MODEL_IDENTIFIER \"{}\" is not a C identifier", M::MODEL_IDENTIFIER));
    }
    if M::MODEL_NAME.is_empty() {
        p.push("MODEL_NAME is empty".to_string());
    }
    let (t0, t1, dt) = M::DEFAULT_EXPERIMENT;
    if !(t0.is_finite() && t1.is_finite() && dt.is_finite() && t1 > t0 && dt > 0.0) {
        p.push(format!("DEFAULT_EXPERIMENT ({t0}, {t1}, {dt}) needs finite start < stop and step > 0"));
    }
    if let Err(e) = check_table(&M::variables()) {
        p.push(e);
    }
    if p.is_empty() {
        Ok(())
    } else {
        Err(p.join("\n"))
    }
}
