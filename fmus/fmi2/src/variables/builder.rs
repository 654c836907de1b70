//! [`TableBuilder`]: declares a model's variables and returns typed handles to them.
//!
//! A handle ([`Real`], [`Int`], [`Bool`], [`Str`]) is the value reference of one variable together with its base
//! type, so [`crate::Values`] reads and writes it with the matching accessor only: reading an `Int` as a real is a
//! compile error, not a runtime panic. Arrays are `[Real; N]`.
//!
//! ```
//! let mut b = fmi2::TableBuilder::new();
//! let k = b.param_real("k", 2.0, Some("1/s"), "decay rate");
//! let n = b.param_integer("n", 3, "count");
//! let r = b.output_reals::<3>("r", Some("m"), "position");
//! let mut v = fmi2::Values::from_table(&b.finish());
//! v.set_reals(&r, [v.real(k); 3]);
//! assert_eq!((v.reals(&r), v.integer(n)), ([2.0; 3], 3));
//! ```
//!
//! ```compile_fail,E0308
//! let mut b = fmi2::TableBuilder::new();
//! let n = b.param_integer("n", 3, "count");
//! let v = fmi2::Values::from_table(&b.finish());
//! let x: f64 = v.real(n); // an Int handle is not a Real: does not compile
//! ```

use std::marker::PhantomData;

use super::attributes::{Causality, Initial, Start, VarType, Variability};
use super::Variable;

/// The value reference of a variable: its index in the table (0-based; the XML index is this plus one).
/// Untyped: only the generic export layer, which maps the master's raw references, works with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ValueRef(pub u32);

impl ValueRef {
    /// Position in the variable table.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl std::fmt::Display for ValueRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

/// A typed value reference: a variable whose values are `T` (`f64`, `i32`, `bool` or `String`).
/// Only [`TableBuilder`] creates handles.
pub struct Handle<T> {
    vr: ValueRef,
    ty: PhantomData<fn() -> T>,
}

/// Handle of a Real variable.
pub type Real = Handle<f64>;
/// Handle of an Integer variable.
pub type Int = Handle<i32>;
/// Handle of a Boolean variable.
pub type Bool = Handle<bool>;
/// Handle of a String variable.
pub type Str = Handle<String>;

impl<T> Handle<T> {
    fn new(vr: ValueRef) -> Self {
        Handle { vr, ty: PhantomData }
    }

    /// The untyped value reference.
    pub fn vr(self) -> ValueRef {
        self.vr
    }

    /// Position in the variable table.
    pub fn index(self) -> usize {
        self.vr.index()
    }
}

// Manual impls: derives would require `T: Clone` etc. although a handle holds no `T`.
impl<T> Clone for Handle<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Handle<T> {}
impl<T> PartialEq for Handle<T> {
    fn eq(&self, other: &Self) -> bool {
        self.vr == other.vr
    }
}
impl<T> Eq for Handle<T> {}
impl<T> std::hash::Hash for Handle<T> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.vr.hash(state);
    }
}
impl<T> std::fmt::Debug for Handle<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}#{}", std::any::type_name::<T>(), self.vr.0)
    }
}

impl<T> From<Handle<T>> for ValueRef {
    fn from(h: Handle<T>) -> ValueRef {
        h.vr
    }
}

/// The handle types whose variables may carry `min`/`max` (Real and Integer, FMI 2.0 spec §2.2.7).
pub trait Bounded: sealed::Sealed {}
impl Bounded for f64 {}
impl Bounded for i32 {}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for i32 {}
}

/// Fluent builder for a model's variable table; every method returns the new variable's handle(s).
#[derive(Debug, Default, Clone)]
pub struct TableBuilder {
    vars: Vec<Variable>,
}

fn array_names<const N: usize>(base: &str) -> [String; N] {
    std::array::from_fn(|i| format!("{base}[{}]", i + 1))
}

impl TableBuilder {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// The finished table (check it with [`super::check_table`]).
    pub fn finish(self) -> Vec<Variable> {
        self.vars
    }

    /// Number of variables declared so far.
    pub fn len(&self) -> usize {
        self.vars.len()
    }

    /// No variable declared yet?
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// Append any variable; returns its value reference.
    pub fn push(&mut self, v: Variable) -> ValueRef {
        let vr = ValueRef(u32::try_from(self.vars.len()).expect("at most 2^32 variables (32-bit value references)"));
        self.vars.push(v);
        vr
    }

    #[allow(clippy::too_many_arguments)]
    fn add<T>(
        &mut self,
        name: &str,
        desc: &str,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        start: Option<Start>,
        unit: Option<&'static str>,
    ) -> Handle<T> {
        Handle::new(self.push(Variable {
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
        }))
    }

    fn var(&mut self, vr: impl Into<ValueRef>) -> &mut Variable {
        &mut self.vars[vr.into().index()]
    }

    // ---- parameters (variability fixed; see `tunable`) ----

    /// A Real parameter.
    pub fn param_real(&mut self, name: &str, start: f64, unit: Option<&'static str>, desc: &str) -> Real {
        self.add(name, desc, VarType::Real, Causality::Parameter, Variability::Fixed, Some(Start::Real(start)), unit)
    }

    /// Real parameters `name[1]`..`name[N]`.
    pub fn param_reals<const N: usize>(
        &mut self,
        name: &str,
        start: [f64; N],
        unit: Option<&'static str>,
        desc: &str,
    ) -> [Real; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.param_real(&names[i], start[i], unit, desc))
    }

    /// An Integer parameter.
    pub fn param_integer(&mut self, name: &str, start: i32, desc: &str) -> Int {
        let s = Some(Start::Integer(start));
        self.add(name, desc, VarType::Integer, Causality::Parameter, Variability::Fixed, s, None)
    }

    /// A Boolean parameter.
    pub fn param_boolean(&mut self, name: &str, start: bool, desc: &str) -> Bool {
        let s = Some(Start::Boolean(start));
        self.add(name, desc, VarType::Boolean, Causality::Parameter, Variability::Fixed, s, None)
    }

    /// A String parameter.
    pub fn param_string(&mut self, name: &str, start: &str, desc: &str) -> Str {
        let s = Some(Start::String(start.to_string()));
        self.add(name, desc, VarType::String, Causality::Parameter, Variability::Fixed, s, None)
    }

    /// A calculatedParameter (fixed, initial calculated): computed by `initialize`, no start value.
    pub fn calculated_param_real(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> Real {
        self.add(name, desc, VarType::Real, Causality::CalculatedParameter, Variability::Fixed, None, unit)
    }

    // ---- inputs (Real continuous, Integer/Boolean discrete) ----

    /// A Real input.
    pub fn input_real(&mut self, name: &str, start: f64, unit: Option<&'static str>, desc: &str) -> Real {
        let s = Some(Start::Real(start));
        self.add(name, desc, VarType::Real, Causality::Input, Variability::Continuous, s, unit)
    }

    /// Real inputs `name[1]`..`name[N]`.
    pub fn input_reals<const N: usize>(
        &mut self,
        name: &str,
        start: [f64; N],
        unit: Option<&'static str>,
        desc: &str,
    ) -> [Real; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.input_real(&names[i], start[i], unit, desc))
    }

    /// An Integer input.
    pub fn input_integer(&mut self, name: &str, start: i32, desc: &str) -> Int {
        let s = Some(Start::Integer(start));
        self.add(name, desc, VarType::Integer, Causality::Input, Variability::Discrete, s, None)
    }

    /// A Boolean input.
    pub fn input_boolean(&mut self, name: &str, start: bool, desc: &str) -> Bool {
        let s = Some(Start::Boolean(start));
        self.add(name, desc, VarType::Boolean, Causality::Input, Variability::Discrete, s, None)
    }

    // ---- outputs (initial calculated: no start; Real continuous, Integer/Boolean discrete) ----

    /// A Real output.
    pub fn output_real(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> Real {
        self.add(name, desc, VarType::Real, Causality::Output, Variability::Continuous, None, unit)
    }

    /// Real outputs `name[1]`..`name[N]`.
    pub fn output_reals<const N: usize>(&mut self, name: &str, unit: Option<&'static str>, desc: &str) -> [Real; N] {
        let names = array_names::<N>(name);
        std::array::from_fn(|i| self.output_real(&names[i], unit, desc))
    }

    /// An Integer output.
    pub fn output_integer(&mut self, name: &str, desc: &str) -> Int {
        self.add(name, desc, VarType::Integer, Causality::Output, Variability::Discrete, None, None)
    }

    /// A Boolean output.
    pub fn output_boolean(&mut self, name: &str, desc: &str) -> Bool {
        self.add(name, desc, VarType::Boolean, Causality::Output, Variability::Discrete, None, None)
    }

    /// The independent variable `time` (s). Optional in FMI 2.0; the layer keeps its value equal to the current time.
    pub fn time(&mut self) -> Real {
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
    pub fn with_min_max<T: Bounded>(&mut self, h: Handle<T>, min: f64, max: f64) -> &mut Self {
        let v = self.var(h);
        v.min = Some(min);
        v.max = Some(max);
        self
    }

    /// Add a `min` bound.
    pub fn with_min<T: Bounded>(&mut self, h: Handle<T>, min: f64) -> &mut Self {
        self.var(h).min = Some(min);
        self
    }

    /// Add a `max` bound.
    pub fn with_max<T: Bounded>(&mut self, h: Handle<T>, max: f64) -> &mut Self {
        self.var(h).max = Some(max);
        self
    }

    /// Make a parameter `variability="tunable"` (settable in stepComplete).
    pub fn tunable<T>(&mut self, h: Handle<T>) -> &mut Self {
        self.var(h).variability = Variability::Tunable;
        self
    }

    /// Declare the inputs an output depends on directly (direct feedthrough); inputs of any type.
    pub fn feedthrough<T>(&mut self, output: Handle<T>, inputs: &[ValueRef]) -> &mut Self {
        self.var(output).feedthrough = inputs.iter().map(|i| i.index()).collect();
        self
    }

    /// Set `initial` explicitly, with the start value it needs (`None` for calculated).
    pub fn with_initial<T>(&mut self, h: Handle<T>, initial: Initial, start: Option<Start>) -> &mut Self {
        let v = self.var(h);
        v.initial = Some(initial);
        v.start = start;
        self
    }
}
