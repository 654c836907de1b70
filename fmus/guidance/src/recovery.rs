//! The variables of the safe hold, the retry and the docking gate ([`cislunar_rendezvous::recovery`]; readme
//! §Safe hold and retry, §Docking gate): the `retry.*` and `dock.gate`/`dock.sigmas`/`dock.tol_*` parameters, the
//! vision estimate's 1σ inputs the gate checks, and the `retry.*` outputs.

use cislunar_rendezvous::guidance::Guidance;
use cislunar_rendezvous::recovery::{DockGate, RetryConfig, Sigma};
use fmi2::{Bool, FmuError, Int, Real, TableBuilder, Values};

/// Value references of the recovery variables.
#[derive(Debug, Clone)]
pub struct Vars {
    /// `retry.dist`, `retry.tof`, `retry.speed`, `retry.dv_max`, `retry.sigma_v`.
    retry: [Real; 5],
    retry_max: Int,
    /// `dock.gate`, `dock.sigmas`, `dock.tol_pos`, `dock.tol_vel`, `dock.tol_att`.
    gate: [Real; 5],
    /// `vis.sigma_x`, `vis.sigma_xdot`, `vis.sigma_theta`.
    sigma: [[Real; 3]; 3],
    count: Int,
    dv_left: Real,
    exhausted: Bool,
}

/// Names of the 1σ inputs, in the order of [`Vars::sigma`].
const SIGMA_NAMES: [&str; 3] = ["vis.sigma_x", "vis.sigma_xdot", "vis.sigma_theta"];

impl Vars {
    pub fn declare(t: &mut TableBuilder) -> Self {
        let (r, g) = (RetryConfig::default(), DockGate::default());
        let retry = [
            t.param_real(
                "retry.dist",
                r.dist,
                Some("m"),
                "after a CAM: safe hold point, port-to-port distance along the docking axis (>= fas; default HP3)",
            ),
            t.param_real(
                "retry.tof",
                r.tof,
                Some("s"),
                "time of flight of the retreat from the CAM to the safe hold (at least; see retry.speed)",
            ),
            t.param_real(
                "retry.speed",
                r.speed,
                Some("m/s"),
                "mean speed bound of a retreat: its time of flight is at least the port-distance change over this",
            ),
            t.param_real(
                "retry.dv_max",
                r.dv_max,
                Some("m/s"),
                "no retry once the delta-v commanded since the first CAM reaches this",
            ),
            t.param_real(
                "retry.sigma_v",
                r.sigma_v,
                Some("m/s"),
                "after a CAM: coast (no thrust) while the estimate's velocity 1-sigma (root-sum-square) exceeds this",
            ),
        ];
        let retry_max = t.param_integer(
            "retry.max",
            r.max as i32,
            "final translations started again from the safe hold at most (0: none; the safe hold is then kept)",
        );
        t.with_min(retry_max, 0.0);
        let gate = [
            t.param_real(
                "dock.gate",
                g.dist,
                Some("m"),
                "final translation: inside this estimated port distance the estimate 1-sigma is checked (0: never)",
            ),
            t.param_real(
                "dock.sigmas",
                g.sigmas,
                None,
                "the gate needs dock.sigmas times each 1-sigma within its tolerance",
            ),
            t.param_real("dock.tol_pos", g.tol[0], Some("m"), "docking tolerance on the port-to-port position"),
            t.param_real("dock.tol_vel", g.tol[1], Some("m/s"), "docking tolerance on the port-to-port velocity"),
            t.param_real("dock.tol_att", g.tol[2], Some("rad"), "docking tolerance on the relative attitude angle"),
        ];
        let sigma = [
            t.input_reals(
                SIGMA_NAMES[0],
                [0.0; 3],
                Some("m"),
                "1-sigma of the vision estimate of x (VisionNavigation sigma.x; 0 = exact)",
            ),
            t.input_reals(
                SIGMA_NAMES[1],
                [0.0; 3],
                Some("m/s"),
                "1-sigma of the vision estimate of xdot (VisionNavigation sigma.xdot; 0 = exact)",
            ),
            t.input_reals(
                SIGMA_NAMES[2],
                [0.0; 3],
                Some("rad"),
                "1-sigma of the vision attitude error angles (VisionNavigation sigma.theta; 0 = exact)",
            ),
        ];
        Self {
            retry,
            retry_max,
            gate,
            sigma,
            count: t.output_integer("retry.count", "final translations started again from the safe hold so far"),
            dv_left: t.output_real(
                "retry.dv_left",
                Some("m/s"),
                "retry.dv_max minus the delta-v commanded since the first CAM (retry.dv_max before any CAM)",
            ),
            exhausted: t.output_boolean(
                "retry.exhausted",
                "the retry budget is spent: the safe hold (phase 9) is kept for good",
            ),
        }
    }

    /// The retry and gate settings (checked with the rest of the configuration, `Config::validate`).
    pub fn config(&self, v: &Values) -> Result<(RetryConfig, DockGate), FmuError> {
        let max = v.integer(self.retry_max);
        let max = usize::try_from(max).map_err(|_| FmuError::Error(format!("retry.max = {max}: must be ≥ 0")))?;
        let [dist, tof, speed, dv_max, sigma_v] = v.reals(&self.retry);
        let [gate, sigmas, pos, vel, att] = v.reals(&self.gate);
        Ok((
            RetryConfig { dist, tof, speed, max, dv_max, sigma_v },
            DockGate { dist: gate, sigmas, tol: [pos, vel, att] },
        ))
    }

    /// The 1σ of the estimate planned from: the `vis.sigma_*` inputs (√ of the sum of squares of each) for the
    /// vision estimate; unknown (fails the gate) for the radiometric one, whose covariance is not an input.
    pub fn sigma(&self, v: &Values, vision: bool) -> Result<Sigma, FmuError> {
        if !vision {
            return Ok(Sigma::UNKNOWN);
        }
        let mut norms = [0.0; 3];
        for ((n, vrs), name) in norms.iter_mut().zip(&self.sigma).zip(SIGMA_NAMES) {
            let x = v.reals(vrs);
            if let Some(k) = x.iter().position(|c| !(c.is_finite() && *c >= 0.0)) {
                return Err(FmuError::Discard(format!(
                    "input {name}[{}] = {}: must be finite and ≥ 0; holding the last command",
                    k + 1,
                    x[k]
                )));
            }
            *n = x.iter().map(|c| c * c).sum::<f64>().sqrt();
        }
        Ok(Sigma { pos: norms[0], vel: norms[1], att: norms[2] })
    }

    pub fn write(&self, v: &mut Values, g: &Guidance) {
        v.set_integer(self.count, g.retries as i32);
        v.set_real(self.dv_left, g.retry_dv_left());
        v.set_boolean(self.exhausted, g.recovery.is_some_and(|r| r.exhausted));
    }
}
