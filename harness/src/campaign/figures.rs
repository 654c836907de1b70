//! Fig. 14 (each run thin, the run mean thick), the Fig. 15/16 sweep figures (one mean curve per point), and the
//! approach campaign's Figs. 11–12.

use super::data::{ApproachSeries, PointSummary};
use crate::plot::{self, Line, Res};
use plotters::prelude::*;
use std::path::Path;

/// Curves of (x, y) points.
type Curve = Vec<(f64, f64)>;

/// One 1000 × 600 chart of `lines` on axes `x` × `y`.
fn plot<Y>(path: &Path, caption: &str, labels: (&str, &str), x: std::ops::Range<f64>, y: Y, lines: &[Line]) -> Res
where
    Y: plotters::coord::ranged1d::AsRangedCoord<Value = f64>,
    Y::CoordDescType: plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let mut c = plot::chart(&root, caption, 22, 70, x, y)?;
    c.configure_mesh().x_desc(labels.0).y_desc(labels.1).draw().map_err(|e| e.to_string())?;
    plot::draw(&mut c, lines)?;
    plot::legend(&mut c)?;
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// The grey `thin` curves and the labelled `thick` ones as lines.
fn lines(thin: &[Curve], thick: &[(String, Curve)]) -> Vec<Line> {
    let thin = thin.iter().map(|c| Line::background(c.clone()));
    thin.chain(thick.iter().map(|(l, c)| Line::new(l.as_str(), c.clone()))).collect()
}

/// One log-scale time-series chart of the positive values of `thin` and `thick`.
fn chart(path: &Path, caption: &str, ylabel: &str, t: &[f64], thin: &[Vec<f64>], thick: &[(String, Vec<f64>)]) -> Res {
    let positive = |s: &[f64]| t.iter().zip(s).filter(|(_, v)| **v > 0.0).map(|(a, b)| (*a, *b)).collect::<Curve>();
    let thin: Vec<Curve> = thin.iter().map(|s| positive(s)).collect();
    let thick: Vec<(String, Curve)> = thick.iter().map(|(l, s)| (l.clone(), positive(s))).collect();
    let lines = lines(&thin, &thick);
    let (_, (lo, hi)) = plot::axes(&lines);
    let (lo, hi) = (lo.max(hi * 1e-6) * 0.8, hi * 1.2);
    let x = t[0]..*t.last().expect("samples");
    plot(path, caption, ("time from 200 m, s", ylabel), x, (lo..hi).log_scale(), &lines)
}

/// A linear chart of `thin` and `thick`, axes padded by 5 %.
fn linear(path: &Path, caption: &str, labels: (&str, &str), thin: &[Curve], thick: &[(String, Curve)]) -> Res {
    let lines = lines(thin, thick);
    let ((x0, x1), (y0, y1)) = plot::axes(&lines);
    plot(path, caption, labels, x0..x1, y0..y1, &lines)
}

/// A trajectory chart of `thin` and `thick` with equal axis scales (a circle is drawn round): the ranges are
/// widened to the plotting area's aspect, measured on the same layout.
fn equal(path: &Path, caption: &str, labels: (&str, &str), thin: &[Curve], thick: &[(String, Curve)]) -> Res {
    let lines = lines(thin, thick);
    let mut scratch = vec![0u8; 1000 * 600 * 3];
    let root = BitMapBackend::with_buffer(&mut scratch, (1000, 600)).into_drawing_area();
    let px = plot::chart(&root, caption, 22, 70, 0.0..1.0, 0.0..1.0)?.plotting_area().dim_in_pixel();
    let (x, y) = plot::axes(&lines);
    let (x, y) = plot::equal_scales(x, y, px.0 as f64, px.1 as f64);
    plot(path, caption, labels, x.0..x.1, y.0..y.1, &lines)
}

/// Fig. 11 (relative trajectory in LVLH, V-bar × R-bar, with the FAS, on equal axis scales) and Fig. 12 (range and
/// speed against time, with the 10 cm/s limit drawn where it applies: while run 0 is inside the FAS): every run
/// thin, run 0 thick.
pub fn approach(dir: &Path, step: f64, runs: &[ApproachSeries]) -> Res {
    let n = runs.len();
    let traj = |r: &ApproachSeries| r.x_lvlh.iter().map(|x| (x[0], x[2])).collect::<Curve>();
    let fas: Curve = (0..=180)
        .map(|k| (k as f64 * std::f64::consts::TAU / 180.0).sin_cos())
        .map(|(s, c)| (200.0 * c, 200.0 * s))
        .collect();
    let all: Vec<Curve> = runs.iter().map(traj).collect();
    equal(
        &dir.join("fig11_trajectory_lvlh.png"),
        &format!("Fig. 11: closing and final translation in LVLH, equal scales; {n} runs thin, run 0 bold"),
        ("V-bar x, m", "R-bar z, m"),
        &all,
        &[("run 0".into(), traj(&runs[0])), ("FAS, 200 m".into(), fas)],
    )?;
    let series = |f: &dyn Fn(&ApproachSeries, usize) -> f64| {
        runs.iter()
            .map(|r| (0..r.range.len()).map(|i| (i as f64 * step, f(r, i))).collect::<Curve>())
            .collect::<Vec<_>>()
    };
    let range = series(&|r, i| r.range[i]);
    linear(
        &dir.join("fig12a_range.png"),
        &format!("Fig. 12: range; {n} runs thin, run 0 bold"),
        ("time from HP2, s", "range, m"),
        &range,
        &[("run 0".into(), range[0].clone())],
    )?;
    let speed = series(&|r, i| (r.v_lvlh[i][0].powi(2) + r.v_lvlh[i][1].powi(2) + r.v_lvlh[i][2].powi(2)).sqrt());
    // The limit from run 0's first sample inside the FAS to its end.
    let inside = runs[0].range.iter().position(|r| *r <= 200.0);
    let limit: Curve =
        inside.map_or_else(Vec::new, |i| vec![(i as f64 * step, 0.1), (speed[0].last().map_or(0.0, |p| p.0), 0.1)]);
    linear(
        &dir.join("fig12b_speed.png"),
        &format!("Fig. 12: speed in LVLH; {n} runs thin, run 0 bold"),
        ("time from HP2, s", "|v|, m/s"),
        &speed,
        &[("run 0".into(), speed[0].clone()), ("10 cm/s limit inside the FAS".into(), limit)],
    )?;
    Ok(())
}

/// Fig. 14a/b: e_ρ and e_θ of every run and their mean; and the run-averaged NEES with its 95 % bounds.
pub fn nominal(dir: &Path, s: &PointSummary) -> Res {
    let t: Vec<f64> = s.curves.iter().map(|c| c[0]).collect();
    let col = |k: usize| s.curves.iter().map(|c| c[k]).collect::<Vec<f64>>();
    let rho: Vec<Vec<f64>> = s.series.iter().map(|r| r.e_rho.clone()).collect();
    let th: Vec<Vec<f64>> = s.series.iter().map(|r| r.e_theta.iter().map(|x| x.to_degrees()).collect()).collect();
    chart(
        &dir.join("fig14a_position_error.png"),
        &format!("Fig. 14a: relative position error e_rho, {} runs", s.runs),
        "e_rho, m",
        &t,
        &rho,
        &[("mean".into(), col(1))],
    )?;
    chart(
        &dir.join("fig14b_attitude_error.png"),
        &format!("Fig. 14b: relative attitude error e_theta, {} runs", s.runs),
        "e_theta, deg",
        &t,
        &th,
        &[("mean".into(), col(2))],
    )?;
    let (lo, hi) = s.nees_bounds;
    chart(
        &dir.join("nees.png"),
        &format!("Run-averaged NEES (12 dof), {} runs, 95 % bounds", s.runs),
        "NEES",
        &t,
        &[],
        &[
            ("mean NEES".into(), col(3)),
            ("lower 95 %".into(), vec![lo; t.len()]),
            ("upper 95 %".into(), vec![hi; t.len()]),
        ],
    )?;
    Ok(())
}

/// Fig. 15/16: mean e_ρ and e_θ per sweep point.
pub fn sweep(dir: &Path, name: &str, label: impl Fn(&PointSummary) -> String, points: &[PointSummary]) -> Res {
    let t: Vec<f64> = points[0].curves.iter().map(|c| c[0]).collect();
    let curves =
        |k: usize| points.iter().map(|p| (label(p), p.curves.iter().map(|c| c[k]).collect())).collect::<Vec<_>>();
    chart(
        &dir.join(format!("{name}_position_error.png")),
        &format!("{name}: mean e_rho"),
        "e_rho, m",
        &t,
        &[],
        &curves(1),
    )?;
    chart(
        &dir.join(format!("{name}_attitude_error.png")),
        &format!("{name}: mean e_theta"),
        "e_theta, deg",
        &t,
        &[],
        &curves(2),
    )?;
    Ok(())
}
