//! Control parametrisation of the chaser (paper §3.1.3, eqs. 17, 22, 23) and the energy objective (eq. 21).
//!
//! Parameter vector `p` (length [`Parametrisation::n`]), with d = `poly_degree` and K = `fourier_order`:
//!
//! | block            | entries      | meaning                                              |
//! |------------------|--------------|------------------------------------------------------|
//! | a_0 … a_d        | 3 each       | translational coefficients, inertial (MCI) axes      |
//! | α_0 … α_K        | 3 each       | rotational cosine coefficients, chaser body axes     |
//! | β_1 … β_K        | 3 each       | rotational sine coefficients, chaser body axes       |
//! | τ                | 3            | fundamental (non-dimensional) frequency per body axis |
//! | t_f              | 1            | time of flight, s (also the reference time t_ref)     |
//!
//! Normalised control (eq. 17), with s = t/t_f ∈ [0, 1]:
//! - translation: `u_trans(s) = Σ_l a_l P_l(s)`, P_l the shifted Legendre polynomials on [0, 1]. They span the
//!   same space as the monomials (t/t_ref)^l of eq. (22) but are orthogonal, which makes the objective diagonal
//!   in the a_l and the NLP much better conditioned (docs/dependencies.md §SQP);
//! - rotation, per body axis j: `u_rot,j(s) = α_0j/2 + Σ_k [α_kj cos(k τ_j s) + β_kj sin(k τ_j s)]` (eq. 23).
//!
//! The physical controls are `a_C = a_max u_trans` (m/s², MCI) and `α_C = alpha_max u_rot` (rad/s², body).
//! `t_f` must be > 0.

use crate::error::GuidanceError;
use nalgebra::{DMatrix, DVector, Vector3, Vector6};
use std::sync::OnceLock;

/// Control parametrisation settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Parametrisation {
    /// Degree d of the translational polynomial, 0..=3.
    pub poly_degree: usize,
    /// Order K of the rotational Fourier series, 0..=4.
    pub fourier_order: usize,
    /// Acceleration scale a_max, m/s².
    pub a_max: f64,
    /// Angular-acceleration scale alpha_max, rad/s².
    pub alpha_max: f64,
}

impl Default for Parametrisation {
    fn default() -> Self {
        Self { poly_degree: 2, fourier_order: 4, a_max: 1.0, alpha_max: 1.0 }
    }
}

/// Offsets of the blocks of `p`.
#[derive(Debug, Clone, Copy)]
struct Offsets {
    alpha: usize,
    beta: usize,
    tau: usize,
    tf: usize,
}

/// Gauss–Legendre nodes and weights on [0, 1] (Newton on the Legendre recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    (p0, p1) = (p1, ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// 16-point Gauss–Legendre rule on [0, 1].
fn gl16() -> &'static [(f64, f64)] {
    static RULE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    RULE.get_or_init(|| gauss_legendre(16))
}

/// Composite 16-point Gauss–Legendre nodes and weights on [0, 1] with `panels` equal panels.
fn composite(panels: usize) -> impl Iterator<Item = (f64, f64)> {
    let h = 1.0 / panels as f64;
    (0..panels).flat_map(move |m| gl16().iter().map(move |&(x, w)| ((m as f64 + x) * h, w * h)))
}

/// Shifted Legendre polynomial P_l(s) on [0, 1] and its derivative, l ≤ 3.
fn legendre(l: usize, s: f64) -> (f64, f64) {
    match l {
        0 => (1.0, 0.0),
        1 => (2.0 * s - 1.0, 2.0),
        2 => (6.0 * s * s - 6.0 * s + 1.0, 12.0 * s - 6.0),
        _ => (((20.0 * s - 30.0) * s + 12.0) * s - 1.0, (60.0 * s - 60.0) * s + 12.0),
    }
}

impl Parametrisation {
    /// Checks the settings; the error names the field.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        if self.poly_degree > 3 {
            return Err(GuidanceError::parameter("poly_degree", self.poly_degree, "must be in 0..=3"));
        }
        if self.fourier_order > 4 {
            return Err(GuidanceError::parameter("fourier_order", self.fourier_order, "must be in 0..=4"));
        }
        if !(self.a_max > 0.0 && self.a_max.is_finite()) {
            return Err(GuidanceError::parameter("a_max", self.a_max, "must be finite and > 0"));
        }
        if !(self.alpha_max > 0.0 && self.alpha_max.is_finite()) {
            return Err(GuidanceError::parameter("alpha_max", self.alpha_max, "must be finite and > 0"));
        }
        Ok(())
    }

    /// Number of parameters: 3(d+1) + 3(K+1) + 3K + 3 + 1 (40 by default).
    pub fn n(&self) -> usize {
        self.offsets().tf + 1
    }

    /// Index of t_f in `p`.
    pub fn tf_index(&self) -> usize {
        self.offsets().tf
    }

    /// Index of τ (3 entries) in `p`.
    pub fn tau_index(&self) -> usize {
        self.offsets().tau
    }

    fn offsets(&self) -> Offsets {
        let alpha = 3 * (self.poly_degree + 1);
        let beta = alpha + 3 * (self.fourier_order + 1);
        let tau = beta + 3 * self.fourier_order;
        Offsets { alpha, beta, tau, tf: tau + 3 }
    }

    fn check(&self, p: &[f64]) -> Offsets {
        assert_eq!(p.len(), self.n(), "parameter vector length must be Parametrisation::n()");
        self.offsets()
    }

    /// Normalised control u(s), its Jacobian ∂u/∂p at fixed s (6×n, t_f column zero) and ∂u/∂s.
    fn normalised(&self, p: &[f64], s: f64) -> (Vector6<f64>, DMatrix<f64>, Vector6<f64>) {
        let o = self.check(p);
        let mut u = Vector6::zeros();
        let mut du_dp = DMatrix::zeros(6, self.n());
        let mut du_ds = Vector6::zeros();
        for l in 0..=self.poly_degree {
            let (pl, dpl) = legendre(l, s);
            for i in 0..3 {
                u[i] += p[3 * l + i] * pl;
                du_ds[i] += p[3 * l + i] * dpl;
                du_dp[(i, 3 * l + i)] = pl;
            }
        }
        for j in 0..3 {
            let tau = p[o.tau + j];
            let (r, ia0) = (3 + j, o.alpha + j);
            u[r] += 0.5 * p[ia0];
            du_dp[(r, ia0)] = 0.5;
            for k in 1..=self.fourier_order {
                let (ia, ib) = (o.alpha + 3 * k + j, o.beta + 3 * (k - 1) + j);
                let kf = k as f64;
                let (sn, cs) = (kf * tau * s).sin_cos();
                let (a, b) = (p[ia], p[ib]);
                u[r] += a * cs + b * sn;
                du_dp[(r, ia)] = cs;
                du_dp[(r, ib)] = sn;
                let slope = kf * (b * cs - a * sn);
                du_dp[(r, o.tau + j)] += s * slope;
                du_ds[r] += tau * slope;
            }
        }
        (u, du_dp, du_ds)
    }

    fn scales(&self) -> Vector6<f64> {
        Vector6::new(self.a_max, self.a_max, self.a_max, self.alpha_max, self.alpha_max, self.alpha_max)
    }

    /// Physical controls at time t (s from the start of the arc): (a_C in MCI, m/s²; α_C in body axes, rad/s²).
    pub fn eval(&self, p: &[f64], t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (u, _, _) = self.normalised(p, t / p[self.check(p).tf]);
        let phys = u.component_mul(&self.scales());
        (phys.fixed_rows::<3>(0).into_owned(), phys.fixed_rows::<3>(3).into_owned())
    }

    /// ∂(a_C, α_C)/∂p (each 3×n) at fixed physical time t, the t_f column through s = t/t_f.
    pub fn jacobian(&self, p: &[f64], t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let o = self.check(p);
        let s = t / p[o.tf];
        let (_, mut j, du_ds) = self.normalised(p, s);
        j.set_column(o.tf, &(du_ds * (-s / p[o.tf])));
        let scales = self.scales();
        for i in 0..6 {
            j.row_mut(i).scale_mut(scales[i]);
        }
        (j.rows(0, 3).into_owned(), j.rows(3, 3).into_owned())
    }

    /// Eq. (21): F = ½ ∫₀^{t_f} uᵀu dt (normalised u), with its exact gradient and Hessian in all of p.
    ///
    /// F = t_f·G with G = ½ ∫₀¹ |u(s)|² ds independent of t_f. The polynomial part of G is exact by Legendre
    /// orthogonality, ½ Σ_l |a_l|²/(2l+1); the Fourier part (and its derivatives, including those in τ) is
    /// integrated by composite 16-point Gauss–Legendre with 1 + ⌈K|τ_j|⌉ panels, so that the phase of the
    /// highest harmonic of u² over one panel stays below 2 rad (error ≪ 1e-12 relative).
    pub fn objective(&self, p: &[f64]) -> (f64, DVector<f64>, DMatrix<f64>) {
        let o = self.check(p);
        let n = self.n();
        let tf = p[o.tf];
        let mut g = 0.0;
        let mut dg = DVector::zeros(n);
        let mut hg = DMatrix::zeros(n, n);
        for l in 0..=self.poly_degree {
            let w = 1.0 / (2 * l + 1) as f64;
            for i in 3 * l..3 * l + 3 {
                g += 0.5 * w * p[i] * p[i];
                dg[i] = w * p[i];
                hg[(i, i)] = w;
            }
        }
        let kk = self.fourier_order;
        for j in 0..3 {
            // Local parameters [α_0, α_1..α_K, β_1..β_K, τ] of axis j.
            let ids: Vec<usize> = (0..=kk)
                .map(|k| o.alpha + 3 * k + j)
                .chain((1..=kk).map(|k| o.beta + 3 * (k - 1) + j))
                .chain([o.tau + j])
                .collect();
            let it = 2 * kk + 1;
            let tau = p[o.tau + j];
            let mut grad = vec![0.0; it + 1];
            let mut cross = vec![0.0; it + 1]; // ∂²u/∂θ∂τ
            for (s, w) in composite(1 + (kk as f64 * tau.abs()).ceil() as usize) {
                let mut u = 0.5 * p[ids[0]];
                grad.fill(0.0);
                cross.fill(0.0);
                grad[0] = 0.5;
                let mut d2tau = 0.0;
                for k in 1..=kk {
                    let kf = k as f64;
                    let (sn, cs) = (kf * tau * s).sin_cos();
                    let (a, b) = (p[ids[k]], p[ids[kk + k]]);
                    u += a * cs + b * sn;
                    grad[k] = cs;
                    grad[kk + k] = sn;
                    grad[it] += kf * s * (b * cs - a * sn);
                    cross[k] = -kf * s * sn;
                    cross[kk + k] = kf * s * cs;
                    d2tau -= kf * kf * s * s * (a * cs + b * sn);
                }
                cross[it] = d2tau;
                g += 0.5 * w * u * u;
                for (a, &ia) in ids.iter().enumerate() {
                    dg[ia] += w * u * grad[a];
                    for (b, &ib) in ids.iter().enumerate() {
                        hg[(ia, ib)] += w * grad[a] * grad[b];
                    }
                    // u ∂²u: only the τ row and column are non-zero.
                    hg[(ia, ids[it])] += w * u * cross[a];
                    if a != it {
                        hg[(ids[it], ia)] += w * u * cross[a];
                    }
                }
            }
        }
        let mut grad = dg.clone() * tf;
        grad[o.tf] = g;
        let mut hess = hg * tf;
        for i in 0..n {
            hess[(i, o.tf)] = dg[i];
            hess[(o.tf, i)] = dg[i];
        }
        hess[(o.tf, o.tf)] = 0.0;
        (g * tf, grad, hess)
    }

    /// Δv = ∫₀^{t_f} |a_C| dt, m/s (composite Gauss–Legendre, 32 panels of 16 nodes).
    pub fn delta_v(&self, p: &[f64]) -> f64 {
        let tf = p[self.check(p).tf];
        composite(32).map(|(s, w)| w * tf * self.eval(p, s * tf).0.norm()).sum()
    }

    /// Largest |u_i| over `samples` (≥ 2) equally spaced instants of [0, t_f].
    pub fn max_abs_u(&self, p: &[f64], samples: usize) -> f64 {
        (0..samples).map(|k| self.normalised(p, k as f64 / (samples.max(2) - 1) as f64).0.amax()).fold(0.0, f64::max)
    }

    /// Bounds −1 ≤ u_i(t_k) ≤ 1 as rows c ≤ 0 at `nodes` equally spaced instants t_k = t_f·k/(nodes − 1)
    /// (t = 0 alone for one node): rows 12k + 2i = u_i − 1 and 12k + 2i + 1 = −u_i − 1 (2·6·nodes rows), with
    /// their Jacobian (2·6·nodes × n). The nodes sit at fixed fractions of t_f, so the t_f column is zero.
    pub fn bound_constraints(&self, p: &[f64], nodes: usize) -> (DVector<f64>, DMatrix<f64>) {
        let mut c = DVector::zeros(12 * nodes);
        let mut jac = DMatrix::zeros(12 * nodes, self.n());
        for k in 0..nodes {
            let s = if nodes > 1 { k as f64 / (nodes - 1) as f64 } else { 0.0 };
            let (u, du, _) = self.normalised(p, s);
            for i in 0..6 {
                let r = 12 * k + 2 * i;
                c[r] = u[i] - 1.0;
                c[r + 1] = -u[i] - 1.0;
                jac.row_mut(r).copy_from(&du.row(i));
                jac.row_mut(r + 1).copy_from(&(-du.row(i)));
            }
        }
        (c, jac)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_degree_31_exactly() {
        let exact = 1.0 / 32.0;
        let got: f64 = gl16().iter().map(|&(x, w)| w * x.powi(31)).sum();
        assert!((got - exact).abs() < 1e-15, "{got} vs {exact}");
    }
}
