//! `Values`: the current value of every variable, indexed by value reference.
//!
//! Accessors panic on an unknown vr or a type mismatch: that is a bug in the model crate (its vrs come from its
//! own table); the export layer turns such a panic into `fmi2Error`.

use serde::{Deserialize, Serialize};

use crate::variables::{Start, VarType, Variable};

/// One value of the table's base type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn ty(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// The value a variable has before anything is set: its start value, else zero / false / "".
    pub fn start_of(v: &Variable) -> Value {
        match (&v.start, v.ty) {
            (Some(Start::Real(x)), VarType::Real) => Value::Real(*x),
            (Some(Start::Integer(i)), VarType::Integer) => Value::Integer(*i),
            (Some(Start::Boolean(b)), VarType::Boolean) => Value::Boolean(*b),
            (Some(Start::String(s)), VarType::String) => Value::String(s.clone()),
            (_, VarType::Real) => Value::Real(0.0),
            (_, VarType::Integer) => Value::Integer(0),
            (_, VarType::Boolean) => Value::Boolean(false),
            (_, VarType::String) => Value::String(String::new()),
        }
    }
}

/// One value per variable of the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    vals: Vec<Value>,
}

#[cold]
#[track_caller]
fn mismatch(vr: usize, want: VarType, got: Option<&Value>) -> ! {
    match got {
        None => panic!("value reference {vr} does not exist"),
        Some(v) => panic!("value reference {vr} is {:?}, not {want:?}", v.ty()),
    }
}

impl Values {
    /// Start values of a table.
    pub fn from_table(vars: &[Variable]) -> Self {
        Values { vals: vars.iter().map(Value::start_of).collect() }
    }

    /// Start values of model `M`.
    pub fn start<M: crate::FmuModel>() -> Self {
        Self::from_table(&M::variables())
    }

    pub fn len(&self) -> usize {
        self.vals.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vals.is_empty()
    }

    /// The raw value (None for an unknown vr).
    pub fn get(&self, vr: usize) -> Option<&Value> {
        self.vals.get(vr)
    }

    /// Do length and types match the table (used to validate deserialized states)?
    pub fn matches(&self, vars: &[Variable]) -> bool {
        self.vals.len() == vars.len() && self.vals.iter().zip(vars).all(|(x, v)| x.ty() == v.ty)
    }

    #[track_caller]
    pub fn real(&self, vr: usize) -> f64 {
        match self.vals.get(vr) {
            Some(Value::Real(x)) => *x,
            other => mismatch(vr, VarType::Real, other),
        }
    }

    #[track_caller]
    pub fn set_real(&mut self, vr: usize, x: f64) {
        match self.vals.get_mut(vr) {
            Some(Value::Real(slot)) => *slot = x,
            other => mismatch(vr, VarType::Real, other.map(|v| &*v)),
        }
    }

    #[track_caller]
    pub fn reals<const N: usize>(&self, vrs: &[usize; N]) -> [f64; N] {
        std::array::from_fn(|i| self.real(vrs[i]))
    }

    #[track_caller]
    pub fn set_reals<const N: usize>(&mut self, vrs: &[usize; N], x: [f64; N]) {
        for (vr, x) in vrs.iter().zip(x) {
            self.set_real(*vr, x);
        }
    }

    #[track_caller]
    pub fn integer(&self, vr: usize) -> i32 {
        match self.vals.get(vr) {
            Some(Value::Integer(i)) => *i,
            other => mismatch(vr, VarType::Integer, other),
        }
    }

    #[track_caller]
    pub fn set_integer(&mut self, vr: usize, x: i32) {
        match self.vals.get_mut(vr) {
            Some(Value::Integer(slot)) => *slot = x,
            other => mismatch(vr, VarType::Integer, other.map(|v| &*v)),
        }
    }

    #[track_caller]
    pub fn boolean(&self, vr: usize) -> bool {
        match self.vals.get(vr) {
            Some(Value::Boolean(b)) => *b,
            other => mismatch(vr, VarType::Boolean, other),
        }
    }

    #[track_caller]
    pub fn set_boolean(&mut self, vr: usize, x: bool) {
        match self.vals.get_mut(vr) {
            Some(Value::Boolean(slot)) => *slot = x,
            other => mismatch(vr, VarType::Boolean, other.map(|v| &*v)),
        }
    }

    #[track_caller]
    pub fn string(&self, vr: usize) -> &str {
        match self.vals.get(vr) {
            Some(Value::String(s)) => s,
            other => mismatch(vr, VarType::String, other),
        }
    }

    #[track_caller]
    pub fn set_string(&mut self, vr: usize, x: &str) {
        match self.vals.get_mut(vr) {
            Some(Value::String(slot)) => {
                slot.clear();
                slot.push_str(x);
            }
            other => mismatch(vr, VarType::String, other.map(|v| &*v)),
        }
    }
}
