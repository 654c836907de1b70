//! Attribute rules of a `<ScalarVariable>`: the base type, causality, variability and initial enums, and which
//! combinations FMI 2.0 allows (spec §2.2.7, the causality × variability table and the `initial` table).

/// Base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// `causality` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Start value; its variant must match the variable's `VarType`.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl VarType {
    /// The XML element name (`Real`, `Integer`, …).
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

impl Causality {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

impl Start {
    /// The base type this start value belongs to.
    pub fn ty(&self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        }
    }
}

/// Is (causality, variability) a legal combination (FMI 2.0 spec §2.2.7 table; docs/fmi.md §Variables)?
pub fn legal_combination(c: Causality, v: Variability) -> bool {
    use Causality::*;
    use Variability::*;
    match v {
        Constant => matches!(c, Output | Local),
        Fixed | Tunable => matches!(c, Parameter | CalculatedParameter | Local),
        Discrete => matches!(c, Input | Output | Local),
        Continuous => matches!(c, Input | Output | Local | Independent),
    }
}

/// Default `initial` and the allowed explicit values for (causality, variability); `None` default = no initial.
pub fn initial_rule(c: Causality, v: Variability) -> (Option<Initial>, &'static [Initial]) {
    use Causality::*;
    use Initial::*;
    use Variability::*;
    match (c, v) {
        (Input, _) | (Independent, _) => (None, &[]),
        (_, Constant) => (Some(Exact), &[Exact]),
        (Parameter, _) => (Some(Exact), &[Exact]),
        (CalculatedParameter, _) | (Local, Fixed | Tunable) => (Some(Calculated), &[Approx, Calculated]),
        _ => (Some(Calculated), &[Exact, Approx, Calculated]),
    }
}
