//! `Values`: the current value of every variable, read and written by typed handle ([`crate::Real`], …).
//!
//! A handle comes from the model's own table, so its type always matches; an accessor panics only when a handle
//! of another table is used (unknown vr, or a different type there). That is a bug in the model crate; the
//! export layer turns such a panic into `fmi2Error`.

use serde::{Deserialize, Serialize};

use crate::variables::{Bool, Handle, Int, Real, Start, Str, ValueRef, VarType, Variable};

/// One value of the table's base type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// Its base type.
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

/// A Rust type that holds the values of one base type (`f64` Real, `i32` Integer, `bool` Boolean, `String`
/// String): the link between a [`Handle<T>`] and the [`Value`] variant it refers to.
pub trait Scalar: Clone + std::fmt::Display + Send + 'static {
    /// The base type.
    const TYPE: VarType;
    /// The value, if `v` is of this type.
    fn of(v: &Value) -> Option<&Self>;
    /// The value slot, if `v` is of this type.
    fn of_mut(v: &mut Value) -> Option<&mut Self>;
    /// Why a Set* of this value is refused, if it is (a non-finite Real: FMI 2.0 spec §2.1.7 lets an FMU
    /// reject it; this layer always does).
    fn refusal(&self) -> Option<Refusal> {
        None
    }
}

/// Why a value given to a Set* function is refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refusal {
    /// NaN or ±inf for a Real.
    NotFinite,
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::NotFinite => f.write_str("is not finite"),
        }
    }
}

macro_rules! scalar {
    ($t:ty, $variant:ident $(, $refusal:item)?) => {
        impl Scalar for $t {
            const TYPE: VarType = VarType::$variant;
            $($refusal)?
            fn of(v: &Value) -> Option<&Self> {
                match v {
                    Value::$variant(x) => Some(x),
                    _ => None,
                }
            }
            fn of_mut(v: &mut Value) -> Option<&mut Self> {
                match v {
                    Value::$variant(x) => Some(x),
                    _ => None,
                }
            }
        }
    };
}

scalar!(
    f64,
    Real,
    fn refusal(&self) -> Option<Refusal> {
        (!self.is_finite()).then_some(Refusal::NotFinite)
    }
);
scalar!(i32, Integer);
scalar!(bool, Boolean);
scalar!(String, String);

#[cold]
#[track_caller]
fn mismatch(vr: ValueRef, want: VarType, got: Option<&Value>) -> ! {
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

    /// Number of values (= variables).
    pub fn len(&self) -> usize {
        self.vals.len()
    }

    /// No values?
    pub fn is_empty(&self) -> bool {
        self.vals.is_empty()
    }

    /// The raw value (None for an unknown vr).
    pub fn get(&self, vr: ValueRef) -> Option<&Value> {
        self.vals.get(vr.index())
    }

    /// Do length and types match the table (used to validate deserialized states)?
    pub fn matches(&self, vars: &[Variable]) -> bool {
        self.vals.len() == vars.len() && self.vals.iter().zip(vars).all(|(x, v)| x.ty() == v.ty)
    }

    /// The value at a raw `vr` of type `T` (panics on an unknown vr or another type); the export layer's path,
    /// after it has checked the master's vr against the table.
    #[track_caller]
    pub(crate) fn scalar<T: Scalar>(&self, vr: ValueRef) -> &T {
        let v = self.vals.get(vr.index());
        v.and_then(T::of).unwrap_or_else(|| mismatch(vr, T::TYPE, v))
    }

    /// The slot at a raw `vr` of type `T` (panics like [`Values::scalar`]).
    #[track_caller]
    pub(crate) fn scalar_mut<T: Scalar>(&mut self, vr: ValueRef) -> &mut T {
        match self.vals.get_mut(vr.index()) {
            Some(v) if T::of(v).is_some() => T::of_mut(v).expect("type checked"),
            other => mismatch(vr, T::TYPE, other.map(|v| &*v)),
        }
    }

    #[track_caller]
    fn value<T: Scalar>(&self, h: Handle<T>) -> &T {
        self.scalar(h.vr())
    }

    #[track_caller]
    fn value_mut<T: Scalar>(&mut self, h: Handle<T>) -> &mut T {
        self.scalar_mut(h.vr())
    }

    /// A Real value.
    #[track_caller]
    pub fn real(&self, h: Real) -> f64 {
        *self.value(h)
    }

    /// Set a Real value.
    #[track_caller]
    pub fn set_real(&mut self, h: Real, x: f64) {
        *self.value_mut(h) = x;
    }

    /// Real values of an array of handles.
    #[track_caller]
    pub fn reals<const N: usize>(&self, hs: &[Real; N]) -> [f64; N] {
        hs.map(|h| self.real(h))
    }

    /// Set Real values of an array of handles.
    #[track_caller]
    pub fn set_reals<const N: usize>(&mut self, hs: &[Real; N], x: [f64; N]) {
        for (h, x) in hs.iter().zip(x) {
            self.set_real(*h, x);
        }
    }

    /// An Integer value.
    #[track_caller]
    pub fn integer(&self, h: Int) -> i32 {
        *self.value(h)
    }

    /// Set an Integer value.
    #[track_caller]
    pub fn set_integer(&mut self, h: Int, x: i32) {
        *self.value_mut(h) = x;
    }

    /// A Boolean value.
    #[track_caller]
    pub fn boolean(&self, h: Bool) -> bool {
        *self.value(h)
    }

    /// Set a Boolean value.
    #[track_caller]
    pub fn set_boolean(&mut self, h: Bool, x: bool) {
        *self.value_mut(h) = x;
    }

    /// A String value.
    #[track_caller]
    pub fn string(&self, h: Str) -> &str {
        self.value(h).as_str()
    }

    /// Set a String value (copied in).
    #[track_caller]
    pub fn set_string(&mut self, h: Str, x: &str) {
        let slot = self.value_mut(h);
        slot.clear();
        slot.push_str(x);
    }
}
