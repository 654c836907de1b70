//! Dahlquist: a test-only FMU (not a product FMU, not in `cargo xtask fmus`) for the harness master's step
//! rejection (docs/fmi.md §Step rejection; the crate testfmu-pack, harness/testfmus/pack, builds and packs it).
//!
//! It integrates x' = −k·x + u with the input u held over the step, exactly:
//! x(t + h) = x(t)·e^(−k·h) + u·(1 − e^(−k·h))/k. It refuses (fmi2Discard, the layer rolls back) every step
//! longer than its parameter `h_max`, so a master that retries with a smaller step recovers, and the result is
//! that of a run with the smaller step from the start. Interface: this folder's readme.md.

use fmi2::{Context, FmuError, FmuModel, Real, TableBuilder, Values, Variable};
use serde::{Deserialize, Serialize};

#[cfg(feature = "export")]
mod fmu;

/// The variables.
#[derive(Debug, Clone)]
struct Layout {
    k: Real,
    x0: Real,
    h_max: Real,
    u: Real,
    x: Real,
}

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    t.time();
    let k = t.param_real("k", 1.0, Some("1/s"), "decay rate k of x' = -k x + u, > 0");
    let x0 = t.param_real("x0", 1.0, None, "initial state x(t0)");
    let h_max = t.param_real("h_max", 0.5, Some("s"), "longest step taken; a longer one is discarded (fmi2Discard)");
    let u = t.input_real("u", 0.0, Some("1/s"), "forcing u, held over each step");
    let x = t.output_real("x", None, "state x");
    (Layout { k, x0, h_max, u, x }, t.finish())
}

fmi2::variable_table!(Layout, build_table);

/// The model: its state is the output x itself.
#[derive(Clone, Serialize, Deserialize)]
pub struct Dahlquist {
    #[serde(skip, default = "layout")]
    layout: Layout,
}

impl FmuModel for Dahlquist {
    const MODEL_IDENTIFIER: &'static str = "Dahlquist";
    const MODEL_NAME: &'static str = "Dahlquist";
    const DESCRIPTION: &'static str = "Test FMU: x' = -k x + u, exact steps, steps longer than h_max discarded";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 10.0, 0.5);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Dahlquist { layout: layout() }
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut Context) -> Result<(), FmuError> {
        let l = &self.layout;
        for (name, x) in [("k", v.real(l.k)), ("h_max", v.real(l.h_max))] {
            if !(x.is_finite() && x > 0.0) {
                return Err(FmuError::Error(format!("parameter {name} = {x}: must be finite and > 0")));
            }
        }
        if !v.real(l.x0).is_finite() {
            return Err(FmuError::Error(format!("parameter x0 = {}: must be finite", v.real(l.x0))));
        }
        v.set_real(l.x, v.real(l.x0));
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _ctx: &mut Context) -> Result<(), FmuError> {
        let l = &self.layout;
        let h_max = v.real(l.h_max);
        if h > h_max {
            return Err(FmuError::Discard(format!(
                "step from t = {t} s by h = {h} s is longer than h_max = {h_max} s"
            )));
        }
        let (k, u) = (v.real(l.k), v.real(l.u));
        if !u.is_finite() {
            return Err(FmuError::Discard(format!("input u = {u}: must be finite")));
        }
        let decay = (-k * h).exp();
        v.set_real(l.x, v.real(l.x) * decay + u * (1.0 - decay) / k);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    type Sim = fmi2::testing::Sim<Dahlquist>;

    #[test]
    fn the_model_its_description_and_its_readme_are_consistent() {
        fmi2::check_model::<Dahlquist>().unwrap();
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
        fmi2::testing::check_model_description::<Dahlquist>(&dir.join("modelDescription.xml"));
        fmi2::testing::check_interface_table::<Dahlquist>(&dir.join("readme.md"));
    }

    #[test]
    fn steps_follow_the_exact_solution_and_long_ones_are_refused() {
        let mut s = Sim::default();
        s.set("k", 0.5).set("x0", 2.0).set("u", 0.25).set("h_max", 1.0);
        s.init().unwrap();
        for _ in 0..8 {
            s.step(0.5).unwrap();
        }
        // x(t) = u/k + (x0 − u/k)·e^(−k t) at t = 4 s.
        let exact = 0.5 + 1.5 * (-2.0f64).exp();
        assert!((s.get("x") - exact).abs() < 1e-14, "{} vs {exact}", s.get("x"));
        let before = s.get("x");
        match s.step(1.5) {
            Err(FmuError::Discard(m)) => assert!(m.contains("h = 1.5 s is longer than h_max = 1 s"), "{m}"),
            other => panic!("expected a Discard, got {other:?}"),
        }
        assert_eq!((s.get("x"), s.t), (before, 4.0));
        assert!(Sim::init_error(|s| {
            s.set("k", 0.0);
        })
        .contains("parameter k = 0"));
    }
}
