//! Test support for model crates: the stale-modelDescription check, and the reference-result regression that
//! every FMU folder's `reference.csv` is checked with (docs/fmi.md §Reference results: each FMU folder carries a small
//! reference result).

use std::path::Path;

use crate::values::Scalar;
use crate::variables::ValueRef;

/// Compares `rows` (first column: time) with the CSV at `path`, column by column within `tol(column, value)`;
/// with the environment variable `CISLUNAR_UPDATE_REFERENCE` set, first rewrites the file from `rows`
/// (round-trip float formatting). Panics with the time, the column and both values on a mismatch.
pub fn check_reference(path: &Path, header: &[String], rows: &[Vec<f64>], tol: impl Fn(&str, f64) -> f64) {
    if std::env::var_os("CISLUNAR_UPDATE_REFERENCE").is_some() {
        let mut text = header.join(",") + "\n";
        for r in rows {
            text += &(r.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",") + "\n");
        }
        std::fs::write(path, text).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
    }
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let reference: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap_or_else(|e| panic!("{}: '{x}': {e}", path.display()))).collect())
        .collect();
    assert_eq!(reference.len(), rows.len(), "{}: row count", path.display());
    for (a, b) in rows.iter().zip(&reference) {
        assert_eq!(a.len(), b.len(), "{}: column count at t = {}", path.display(), a[0]);
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            let limit = if k == 0 { 0.0 } else { tol(&header[k], *y) };
            assert!((x - y).abs() <= limit, "{} t = {} {}: {x} vs reference {y}", path.display(), a[0], header[k]);
        }
    }
}

/// Fails unless the checked-in modelDescription.xml at `path` equals the one generated for `M` (the copy in
/// `modelDescription/` must never go stale).
pub fn check_model_description<M: crate::FmuModel>(path: &Path) {
    let checked_in = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        crate::model_description::<M>() == checked_in,
        "{} is stale or missing: run `cargo xtask fmus` and commit it",
        path.display()
    );
}

/// Fails unless the interface table in the readme at `path` (between the [`crate::interface`] markers) equals
/// the one generated for `M`.
pub fn check_interface_table<M: crate::FmuModel>(path: &Path) {
    let readme = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let fresh = crate::interface::splice(&readme, &crate::interface_table::<M>())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        fresh == readme,
        "the interface table in {} is stale: run `cargo xtask fmus` and commit it",
        path.display()
    );
}

/// A model driven through its variable table by name, in process (no FFI), for model tests.
#[derive(Clone)]
pub struct Sim<M: crate::FmuModel> {
    pub vars: Vec<crate::Variable>,
    pub v: crate::Values,
    pub m: M,
    pub t: f64,
}

impl<M: crate::FmuModel> Default for Sim<M> {
    fn default() -> Self {
        Self { vars: M::variables(), v: crate::Values::start::<M>(), m: M::new(None), t: 0.0 }
    }
}

impl<M: crate::FmuModel> Sim<M> {
    /// Value reference of `name` (panics if there is none).
    pub fn vr(&self, name: &str) -> ValueRef {
        let i = self.vars.iter().position(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"));
        ValueRef(i as u32)
    }
    fn slot<T: Scalar>(&mut self, name: &str) -> &mut T {
        let vr = self.vr(name);
        self.v.scalar_mut(vr)
    }
    fn value<T: Scalar>(&self, name: &str) -> &T {
        self.v.scalar(self.vr(name))
    }
    /// Sets Real `name`.
    pub fn set(&mut self, name: &str, x: f64) -> &mut Self {
        *self.slot(name) = x;
        self
    }
    /// Sets `name[1..]` from `x`.
    pub fn set_vec(&mut self, name: &str, x: &[f64]) -> &mut Self {
        for (k, c) in x.iter().enumerate() {
            self.set(&format!("{name}[{}]", k + 1), *c);
        }
        self
    }
    /// Sets Integer `name`.
    pub fn set_int(&mut self, name: &str, x: i32) -> &mut Self {
        *self.slot(name) = x;
        self
    }
    /// Sets Boolean `name`.
    pub fn set_bool(&mut self, name: &str, x: bool) -> &mut Self {
        *self.slot(name) = x;
        self
    }
    /// Sets String `name`.
    pub fn set_str(&mut self, name: &str, x: &str) -> &mut Self {
        *self.slot(name) = x.to_string();
        self
    }
    /// Real `name`.
    pub fn get(&self, name: &str) -> f64 {
        *self.value(name)
    }
    /// `name[1..=N]`.
    pub fn get_vec<const N: usize>(&self, name: &str) -> [f64; N] {
        std::array::from_fn(|k| self.get(&format!("{name}[{}]", k + 1)))
    }
    /// Integer `name`.
    pub fn int(&self, name: &str) -> i32 {
        *self.value(name)
    }
    /// Boolean `name`.
    pub fn bool(&self, name: &str) -> bool {
        *self.value(name)
    }
    /// `initialize` with a detached context.
    pub fn init(&mut self) -> Result<(), crate::FmuError> {
        self.m.initialize(&mut self.v, &mut crate::Context::new(None))
    }
    /// One step of `h`; the clock advances only on success.
    pub fn step(&mut self, h: f64) -> Result<(), crate::FmuError> {
        let r = self.m.do_step(&mut self.v, self.t, h, &mut crate::Context::new(None));
        if r.is_ok() {
            self.t += h;
        }
        r
    }
    /// The `FmuError::Error` message of `initialize` after `f` changed a fresh model's values (panics if
    /// initialisation does not fail that way).
    pub fn init_error(f: impl FnOnce(&mut Self)) -> String {
        let mut s = Self::default();
        f(&mut s);
        match s.init() {
            Err(crate::FmuError::Error(m)) => m,
            other => panic!("expected an error, got {other:?}"),
        }
    }
}
