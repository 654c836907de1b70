//! Campaign statistics: run means, convergence times, and NEES consistency against χ² bounds.

use super::data::{Override, PointSummary, RunSeries, Setting};

/// Standard normal quantile for the two 95 % two-sided bounds.
const Z_975: f64 = 1.959_963_984_540_054;

/// Wilson–Hilferty χ² quantile, `k (1 − 2/(9k) + z √(2/(9k)))³` (relative error < 1e-4 for k ≥ 100).
pub fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Two-sided 95 % bounds of the average of `runs` independent 12-dof NEES values.
pub fn nees_bounds(dof: f64, runs: usize) -> (f64, f64) {
    let k = dof * runs as f64;
    (chi2_quantile(k, -Z_975) / runs as f64, chi2_quantile(k, Z_975) / runs as f64)
}

fn mean_over_runs(series: &[RunSeries], f: impl Fn(&RunSeries) -> &Vec<f64>) -> Vec<f64> {
    let n = f(&series[0]).len();
    (0..n).map(|i| series.iter().map(|s| f(s)[i]).sum::<f64>() / series.len() as f64).collect()
}

/// First time from which `v` stays below `limit` to the end.
fn below_from(t: &[f64], v: &[f64], limit: f64) -> Option<f64> {
    let last_above = v.iter().rposition(|x| x.is_nan() || *x >= limit);
    match last_above {
        None => Some(t[0]),
        Some(i) if i + 1 < v.len() => Some(t[i + 1]),
        Some(_) => None,
    }
}

/// The summary of a point's runs (`step`: the communication step, s).
pub fn summarise(point: Setting, overrides: Vec<Override>, step: f64, series: Vec<RunSeries>) -> PointSummary {
    let runs = series.len();
    let n = series[0].e_rho.len();
    let t: Vec<f64> = (0..n).map(|i| i as f64 * step).collect();
    let rho = mean_over_runs(&series, |s| &s.e_rho);
    let theta: Vec<f64> = mean_over_runs(&series, |s| &s.e_theta).into_iter().map(f64::to_degrees).collect();
    let nees = mean_over_runs(&series, |s| &s.nees);
    // A run shorter than 300 s (`--duration`) has no sample in the window: its figures are NaN (null in
    // summary.json, named in the printed text), not a mean over nothing.
    let after: Vec<usize> = (0..n).filter(|&i| t[i] >= 300.0).collect();
    let over_after = |x: f64| if after.is_empty() { f64::NAN } else { x };
    let mean_of = |v: &[f64]| over_after(after.iter().map(|&i| v[i]).sum::<f64>() / after.len() as f64);
    let max_of = |v: &[f64]| over_after(after.iter().map(|&i| v[i]).fold(0.0, f64::max));
    let bounds = nees_bounds(12.0, runs);
    let inside = |i: &&usize| nees[**i] >= bounds.0 && nees[**i] <= bounds.1;
    let stepped: Vec<usize> = (1..n).collect();
    let used: Vec<i32> = series.iter().flat_map(|s| s.used[1..].iter().copied()).collect();
    PointSummary {
        point,
        overrides,
        runs,
        steps: n - 1,
        initial_range_m: series[0].range[0],
        final_range_m: *series[0].range.last().expect("steps"),
        max_lateral_m: series.iter().flat_map(|s| s.lateral.iter().copied()).fold(0.0, f64::max),
        mean_e_rho_after_300s_m: mean_of(&rho),
        max_mean_e_rho_after_300s_m: max_of(&rho),
        mean_e_theta_after_300s_deg: mean_of(&theta),
        max_mean_e_theta_after_300s_deg: max_of(&theta),
        e_rho_below_0_1m_from_s: below_from(&t, &rho, 0.1),
        e_theta_below_0_2deg_from_s: below_from(&t, &theta, 0.2),
        final_mean_e_rho_m: *rho.last().expect("steps"),
        final_mean_e_theta_deg: *theta.last().expect("steps"),
        nees_bounds: bounds,
        nees_fraction_inside: stepped.iter().filter(inside).count() as f64 / stepped.len().max(1) as f64,
        nees_fraction_inside_after_300s: over_after(after.iter().filter(inside).count() as f64 / after.len() as f64),
        mean_markers_used: used.iter().map(|&u| u as f64).sum::<f64>() / used.len().max(1) as f64,
        min_markers_used: used.iter().copied().min().unwrap_or(0),
        total_gated: series.iter().flat_map(|s| s.gated.iter()).map(|&g| g as i64).sum(),
        curves: (0..n).map(|i| [t[i], rho[i], theta[i], nees[i]]).collect(),
        series,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tabulated χ² quantiles (Abramowitz & Stegun table 26.8): k = 100: 74.2219 (2.5 %), 129.561 (97.5 %).
    #[test]
    fn wilson_hilferty_matches_tabulated_quantiles() {
        assert!((chi2_quantile(100.0, -Z_975) - 74.2219).abs() < 0.02);
        assert!((chi2_quantile(100.0, Z_975) - 129.561).abs() < 0.02);
    }

    fn series(n: usize, e_rho: f64) -> RunSeries {
        RunSeries {
            e_rho: vec![e_rho; n],
            e_theta: vec![0.001; n],
            nees: vec![12.0; n],
            used: vec![25; n],
            gated: vec![0; n],
            range: vec![200.0; n],
            lateral: vec![0.0; n],
        }
    }

    #[test]
    fn the_window_after_300_s_is_averaged_and_an_empty_one_is_nan() {
        let point = Setting { sigma_pix: 1.0, markers: 25 };
        // Step 100 s: samples at 0, 100, …, 500 s; the window holds 300, 400, 500 s.
        let mut s = series(6, 0.5);
        s.e_rho[3..].copy_from_slice(&[0.01, 0.02, 0.03]);
        let p = summarise(point, vec![], 100.0, vec![s]);
        assert!((p.mean_e_rho_after_300s_m - 0.02).abs() < 1e-15);
        assert_eq!(p.max_mean_e_rho_after_300s_m, 0.03);
        assert_eq!(p.nees_fraction_inside_after_300s, 1.0);
        // 120 s of 1 s steps: nothing at t ≥ 300 s.
        let p = summarise(point, vec![], 1.0, vec![series(121, 0.5)]);
        assert!(p.mean_e_rho_after_300s_m.is_nan() && p.max_mean_e_theta_after_300s_deg.is_nan());
        assert!(p.nees_fraction_inside_after_300s.is_nan());
        assert_eq!(p.final_mean_e_rho_m, 0.5);
    }

    #[test]
    fn stays_below_from_the_last_crossing() {
        let t = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(below_from(&t, &[5.0, 0.05, 0.2, 0.05], 0.1), Some(3.0));
        assert_eq!(below_from(&t, &[0.0, 0.0, 0.0, 0.0], 0.1), Some(0.0));
        assert_eq!(below_from(&t, &[0.0, 0.0, 0.0, 1.0], 0.1), None);
    }
}
