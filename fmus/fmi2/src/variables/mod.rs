//! The variable table: [`Variable`] (one `<ScalarVariable>`) and [`check_table`], with its three parts as
//! submodules: the attribute rules ([`attributes`]), the builder and its typed handles ([`builder`]) and the
//! structured-name grammar ([`names`]).
//!
//! The value reference of a variable is its index in the table (0-based); the XML index is that plus one.

pub mod attributes;
pub mod builder;
pub mod names;

pub use attributes::{initial_rule, legal_combination, Causality, Initial, Start, VarType, Variability};
pub use builder::{Bool, Bounded, Handle, Int, Real, Str, TableBuilder, ValueRef};
pub use names::is_structured_name;

use crate::units;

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
