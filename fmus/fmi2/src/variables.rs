//! The variable table: `Variable`, its attribute enums, `TableBuilder` and `check_table`.
//!
//! The value reference of a variable is its index in the table (0-based); the XML index is that plus one.

use crate::units;

/// Base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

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

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` = the spec default for (causality, variability); see [`Variable::effective_initial`].
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Inputs (value references) this output depends on directly; empty = none.
    pub feedthrough: Vec<usize>,
}

impl VarType {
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
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

impl Start {
    pub fn ty(&self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        }
    }
}

/// Is (causality, variability) a legal combination (spec table, docs/fmi.md §Variables)?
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

impl Variable {
    /// `initial` as given, else the spec default (`None` for inputs and the independent variable).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial.or(initial_rule(self.causality, self.variability).0)
    }

    /// Does the spec require (`Some(true)`) or forbid (`Some(false)`) a start value? `None`: optional.
    pub fn start_required(&self) -> Option<bool> {
        if self.causality == Causality::Independent {
            return Some(false);
        }
        if self.causality == Causality::Input {
            return Some(true);
        }
        match self.effective_initial() {
            Some(Initial::Exact | Initial::Approx) => Some(true),
            Some(Initial::Calculated) => Some(false),
            None => None,
        }
    }

    /// A "known" for InitialUnknowns: inputs, the independent variable and non-constant `initial="exact"` variables.
    pub fn is_initial_known(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Independent)
            || (self.variability != Variability::Constant && self.effective_initial() == Some(Initial::Exact))
    }

    /// Member of `<InitialUnknowns>`: outputs with initial approx/calculated, and every calculatedParameter.
    pub fn is_initial_unknown(&self) -> bool {
        self.causality == Causality::CalculatedParameter
            || (self.causality == Causality::Output
                && matches!(self.effective_initial(), Some(Initial::Approx | Initial::Calculated)))
    }
}

/// Fluent builder for a model's variable table; every method returns the new value reference(s).
#[derive(Debug, Default, Clone)]
pub struct TableBuilder {
    vars: Vec<Variable>,
}

fn array_names<const N: usize>(base: &str) -> [String; N] {
    std::array::from_fn(|i| format!("{base}[{}]", i + 1))
}

impl TableBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    /// The finished table (check it with [`check_table`]).
    pub fn finish(self) -> Vec<Variable> {
        self.vars
    }

    /// Number of variables declared so far.
    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// Append any variable; returns its value reference.
    pub fn push(&mut self, v: Variable) -> usize {
        self.vars.push(v);
        self.vars.len() - 1
    }

    /// Direct access to a declared variable (escape hatch for attributes without a helper).
    pub fn variable_mut(&mut self, vr: usize) -> &mut Variable {
        &mut self.vars[vr]
    }

    #[allow(clippy::too_many_arguments)]
    fn add(
        &mut self,
        name: &str,
        desc: &str,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        start: Option<Start>,
        unit: Option<&'static str>,
    ) -> usize {
        self.push(Variable {
            name: name.to_string(),
            description: desc.to_string(),
            ty,
            causality,
            variability,
            initial: None,
            start,
            unit,
            min: None,
            max: None,
            feedthrough: Vec::new(),
        })
    }

    // ---- parameters (variability fixed; see `tunable`) ----

    pub fn param_real(&mut self, name: &str, start: f64, unit: Option<&'static str>, desc: &str) -> usize {
        self.add(name, desc, VarType::Real, Causality::Parameter, Variability::Fixed, Some(Start::Real(start)), unit)
    }

    /// `name[1]`..`name[N]`.
    pub fn param_reals<const N: usize>(
        &mut self,
        name: &str,
        start: [f64; N],
        unit: Option<&'static str>,
        desc: &str,
    ) -> [usize; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.param_real(&names[i], start[i], unit, desc))
    }

    pub fn param_integer(&mut self, name: &str, start: i32, desc: &str) -> usize {
        let s = Some(Start::Integer(start));
        self.add(name, desc, VarType::Integer, Causality::Parameter, Variability::Fixed, s, None)
    }

    pub fn param_boolean(&mut self, name: &str, start: bool, desc: &str) -> usize {
        let s = Some(Start::Boolean(start));
        self.add(name, desc, VarType::Boolean, Causality::Parameter, Variability::Fixed, s, None)
    }

    pub fn param_string(&mut self, name: &str, start: &str, desc: &str) -> usize {
        let s = Some(Start::String(start.to_string()));
        self.add(name, desc, VarType::String, Causality::Parameter, Variability::Fixed, s, None)
    }

    /// A calculatedParameter (fixed, initial calculated): computed by `initialize`, no start value.
    pub fn calculated_param_real(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> usize {
        self.add(name, desc, VarType::Real, Causality::CalculatedParameter, Variability::Fixed, None, unit)
    }

    // ---- inputs (Real continuous, Integer/Boolean discrete) ----

    pub fn input_real(&mut self, name: &str, start: f64, unit: Option<&'static str>, desc: &str) -> usize {
        let s = Some(Start::Real(start));
        self.add(name, desc, VarType::Real, Causality::Input, Variability::Continuous, s, unit)
    }

    pub fn input_reals<const N: usize>(
        &mut self,
        name: &str,
        start: [f64; N],
        unit: Option<&'static str>,
        desc: &str,
    ) -> [usize; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.input_real(&names[i], start[i], unit, desc))
    }

    pub fn input_integer(&mut self, name: &str, start: i32, desc: &str) -> usize {
        let s = Some(Start::Integer(start));
        self.add(name, desc, VarType::Integer, Causality::Input, Variability::Discrete, s, None)
    }

    pub fn input_boolean(&mut self, name: &str, start: bool, desc: &str) -> usize {
        let s = Some(Start::Boolean(start));
        self.add(name, desc, VarType::Boolean, Causality::Input, Variability::Discrete, s, None)
    }

    // ---- outputs (initial calculated: no start; Real continuous, Integer/Boolean discrete) ----

    pub fn output_real(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> usize {
        self.add(name, desc, VarType::Real, Causality::Output, Variability::Continuous, None, unit)
    }

    pub fn output_reals<const N: usize>(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> [usize; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.output_real(&names[i], unit, desc))
    }

    pub fn output_integer(&mut self, name: &str, desc: &str) -> usize {
        self.add(name, desc, VarType::Integer, Causality::Output, Variability::Discrete, None, None)
    }

    pub fn output_boolean(&mut self, name: &str, desc: &str) -> usize {
        self.add(name, desc, VarType::Boolean, Causality::Output, Variability::Discrete, None, None)
    }

    /// The independent variable `time` (s). Optional in FMI 2.0; the layer keeps its value equal to the current time.
    pub fn time(&mut self) -> usize {
        self.add(
            "time",
            "Simulation time",
            VarType::Real,
            Causality::Independent,
            Variability::Continuous,
            None,
            Some("s"),
        )
    }

    // ---- attribute modifiers ----

    /// Add `min`/`max` bounds.
    pub fn with_min_max(&mut self, vr: usize, min: f64, max: f64) -> &mut Self {
        self.vars[vr].min = Some(min);
        self.vars[vr].max = Some(max);
        self
    }

    pub fn with_min(&mut self, vr: usize, min: f64) -> &mut Self {
        self.vars[vr].min = Some(min);
        self
    }

    pub fn with_max(&mut self, vr: usize, max: f64) -> &mut Self {
        self.vars[vr].max = Some(max);
        self
    }

    /// Make a parameter `variability="tunable"` (settable in stepComplete).
    pub fn tunable(&mut self, vr: usize) -> &mut Self {
        self.vars[vr].variability = Variability::Tunable;
        self
    }

    /// Declare the inputs an output depends on directly (direct feedthrough).
    pub fn feedthrough(&mut self, output: usize, inputs: &[usize]) -> &mut Self {
        self.vars[output].feedthrough = inputs.to_vec();
        self
    }

    /// Set `initial` explicitly, with the start value it needs (`None` for calculated).
    pub fn with_initial(&mut self, vr: usize, initial: Initial, start: Option<Start>) -> &mut Self {
        self.vars[vr].initial = Some(initial);
        self.vars[vr].start = start;
        self
    }
}

/// Is `name` legal under `variableNamingConvention="structured"` (spec EBNF, without quoted Q-names)?
pub fn is_structured_name(name: &str) -> bool {
    fn identifier(s: &[u8]) -> bool {
        let mut i = 0;
        loop {
            // B-name
            match s.get(i) {
                Some(c) if c.is_ascii_alphabetic() || *c == b'_' => i += 1,
                _ => return false,
            }
            while matches!(s.get(i), Some(c) if c.is_ascii_alphanumeric() || *c == b'_') {
                i += 1;
            }
            // optional arrayIndices
            if s.get(i) == Some(&b'[') {
                i += 1;
                loop {
                    let d0 = i;
                    while matches!(s.get(i), Some(c) if c.is_ascii_digit()) {
                        i += 1;
                    }
                    if i == d0 {
                        return false;
                    }
                    match s.get(i) {
                        Some(b',') => i += 1,
                        Some(b']') => {
                            i += 1;
                            break;
                        }
                        _ => return false,
                    }
                }
            }
            match s.get(i) {
                None => return true,
                Some(b'.') => i += 1,
                _ => return false,
            }
        }
    }
    let b = name.as_bytes();
    if let Some(inner) = name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        if identifier(inner.as_bytes()) {
            return true;
        }
        return inner.rsplit_once(',').is_some_and(|(id, n)| {
            identifier(id.as_bytes()) && !n.is_empty() && n.bytes().all(|c| c.is_ascii_digit())
        });
    }
    identifier(b)
}

/// Check a variable table against the FMI 2.0 rules this layer relies on. Returns every problem found,
/// one per line. Model crates should call this (via [`crate::check_model`]) in a test.
pub fn check_table(vars: &[Variable]) -> Result<(), String> {
    let mut p: Vec<String> = Vec::new();
    if vars.is_empty() {
        p.push("the table is empty (ModelVariables needs at least one ScalarVariable)".into());
    }
    if vars.len() > u32::MAX as usize {
        p.push("too many variables for 32-bit value references".into());
    }
    let mut names = std::collections::HashSet::new();
    let mut independents = 0;
    for (vr, v) in vars.iter().enumerate() {
        let n = &v.name;
        let who = format!("variable \"{n}\" (vr {vr})");
        if !names.insert(n.as_str()) {
            p.push(format!("{who}: duplicate name"));
        }
        if !is_structured_name(n) {
            p.push(format!("{who}: not a legal structured name"));
        }
        if v.ty != VarType::Real && v.variability == Variability::Continuous {
            p.push(format!("{who}: only Real variables may be continuous"));
        }
        if !legal_combination(v.causality, v.variability) {
            p.push(format!(
                "{who}: causality=\"{}\" with variability=\"{}\" is not allowed",
                v.causality.xml_name(),
                v.variability.xml_name()
            ));
        }
        let (_, allowed) = initial_rule(v.causality, v.variability);
        if let Some(i) = v.initial {
            if !allowed.contains(&i) {
                p.push(format!(
                    "{who}: initial=\"{}\" is not allowed for causality=\"{}\", variability=\"{}\"",
                    i.xml_name(),
                    v.causality.xml_name(),
                    v.variability.xml_name()
                ));
            }
        }
        match (v.start_required(), &v.start) {
            (Some(true), None) => p.push(format!("{who}: a start value is required")),
            (Some(false), Some(_)) => p.push(format!("{who}: a start value is not allowed")),
            _ => {}
        }
        if let Some(s) = &v.start {
            if s.ty() != v.ty {
                p.push(format!("{who}: start value type {:?} does not match {:?}", s.ty(), v.ty));
            }
            match s {
                Start::Real(x) if !x.is_finite() => p.push(format!("{who}: start value {x} is not finite")),
                Start::String(s) if s.contains('\0') => p.push(format!("{who}: start string contains NUL")),
                _ => {}
            }
        }
        if v.causality == Causality::Independent {
            independents += 1;
            if v.ty != VarType::Real {
                p.push(format!("{who}: the independent variable must be Real"));
            }
        }
        // bounds
        let bounded = v.min.is_some() || v.max.is_some();
        if bounded && !matches!(v.ty, VarType::Real | VarType::Integer) {
            p.push(format!("{who}: min/max only allowed on Real and Integer"));
        }
        for (what, b) in [("min", v.min), ("max", v.max)] {
            if let Some(b) = b {
                if !b.is_finite() {
                    p.push(format!("{who}: {what} {b} is not finite"));
                } else if v.ty == VarType::Integer && (b.fract() != 0.0 || b < i32::MIN as f64 || b > i32::MAX as f64) {
                    p.push(format!("{who}: {what} {b} is not a 32-bit integer"));
                }
            }
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                p.push(format!("{who}: min {lo} > max {hi}"));
            }
        }
        let start_num = match v.start {
            Some(Start::Real(x)) => Some(x),
            Some(Start::Integer(i)) => Some(i as f64),
            _ => None,
        };
        if let Some(x) = start_num {
            if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                p.push(format!("{who}: start value {x} outside [min, max]"));
            }
        }
        // unit
        if let Some(u) = v.unit {
            if v.ty != VarType::Real {
                p.push(format!("{who}: unit only allowed on Real"));
            }
            if units::lookup(u).is_none() {
                p.push(format!("{who}: unknown unit \"{u}\" (add it to fmi2::units)"));
            }
        }
        // feedthrough
        if !v.feedthrough.is_empty() && v.causality != Causality::Output {
            p.push(format!("{who}: feedthrough is only meaningful for outputs"));
        }
        let mut seen = std::collections::HashSet::new();
        for &d in &v.feedthrough {
            if !seen.insert(d) {
                p.push(format!("{who}: feedthrough lists vr {d} twice"));
            }
            match vars.get(d) {
                None => p.push(format!("{who}: feedthrough vr {d} does not exist")),
                Some(dv) if !matches!(dv.causality, Causality::Input | Causality::Independent) => {
                    p.push(format!("{who}: feedthrough vr {d} (\"{}\") is not an input", dv.name))
                }
                _ => {}
            }
        }
    }
    if independents > 1 {
        p.push(format!("{independents} independent variables (at most one allowed)"));
    }
    if p.is_empty() {
        Ok(())
    } else {
        Err(p.join("\n"))
    }
}
