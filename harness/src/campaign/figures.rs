//! Fig. 14 (each run thin, the run mean thick) and the Fig. 15/16 sweep figures (one mean curve per point).

use super::PointSummary;
use plotters::prelude::*;
use std::path::Path;

type Res = Result<(), Box<dyn std::error::Error + Send + Sync>>;

const COLORS: [RGBColor; 6] = [RGBColor(31, 119, 180), RGBColor(214, 39, 40), RGBColor(44, 160, 44), RGBColor(148, 103, 189), RGBColor(255, 127, 14), RGBColor(23, 190, 207)];

/// One log-scale time-series chart: thin grey `thin` curves and labelled `thick` curves.
fn chart(path: &Path, caption: &str, ylabel: &str, t: &[f64], thin: &[Vec<f64>], thick: &[(String, Vec<f64>)]) -> Res {
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let all = thin.iter().flatten().chain(thick.iter().flat_map(|c| c.1.iter())).filter(|v| **v > 0.0 && v.is_finite());
    let (lo, hi) = all.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
    let (lo, hi) = (lo.max(hi * 1e-6) * 0.8, hi * 1.2);
    let mut c = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t[0]..*t.last().expect("samples"), (lo..hi).log_scale())
        .map_err(|e| e.to_string())?;
    c.configure_mesh().x_desc("time from 200 m, s").y_desc(ylabel).draw().map_err(|e| e.to_string())?;
    for s in thin {
        c.draw_series(LineSeries::new(t.iter().zip(s).filter(|(_, v)| **v > 0.0).map(|(a, b)| (*a, *b)), RGBColor(190, 190, 190).stroke_width(1))).map_err(|e| e.to_string())?;
    }
    for (k, (label, s)) in thick.iter().enumerate() {
        let col = COLORS[k % COLORS.len()];
        c.draw_series(LineSeries::new(t.iter().zip(s).filter(|(_, v)| **v > 0.0).map(|(a, b)| (*a, *b)), col.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
    }
    c.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

/// Fig. 14a/b: e_ρ and e_θ of every run and their mean; and the run-averaged NEES with its 95 % bounds.
pub fn nominal(dir: &Path, s: &PointSummary) -> Res {
    let t: Vec<f64> = s.curves.iter().map(|c| c[0]).collect();
    let col = |k: usize| s.curves.iter().map(|c| c[k]).collect::<Vec<f64>>();
    let rho: Vec<Vec<f64>> = s.series.iter().map(|r| r.e_rho.clone()).collect();
    let th: Vec<Vec<f64>> = s.series.iter().map(|r| r.e_theta.iter().map(|x| x.to_degrees()).collect()).collect();
    chart(&dir.join("fig14a_position_error.png"), &format!("Fig. 14a: relative position error e_rho, {} runs", s.runs), "e_rho, m", &t, &rho, &[("mean".into(), col(1))])?;
    chart(&dir.join("fig14b_attitude_error.png"), &format!("Fig. 14b: relative attitude error e_theta, {} runs", s.runs), "e_theta, deg", &t, &th, &[("mean".into(), col(2))])?;
    let (lo, hi) = s.nees_bounds;
    chart(&dir.join("nees.png"), &format!("Run-averaged NEES (12 dof), {} runs, 95 % bounds", s.runs), "NEES", &t, &[], &[("mean NEES".into(), col(3)), ("lower 95 %".into(), vec![lo; t.len()]), ("upper 95 %".into(), vec![hi; t.len()])])?;
    Ok(())
}

/// Fig. 15/16: mean e_ρ and e_θ per sweep point.
pub fn sweep(dir: &Path, name: &str, label: impl Fn(&PointSummary) -> String, points: &[PointSummary]) -> Res {
    let t: Vec<f64> = points[0].curves.iter().map(|c| c[0]).collect();
    let curves = |k: usize| points.iter().map(|p| (label(p), p.curves.iter().map(|c| c[k]).collect())).collect::<Vec<_>>();
    chart(&dir.join(format!("{name}_position_error.png")), &format!("{name}: mean e_rho"), "e_rho, m", &t, &[], &curves(1))?;
    chart(&dir.join(format!("{name}_attitude_error.png")), &format!("{name}: mean e_theta"), "e_theta, deg", &t, &[], &curves(2))?;
    Ok(())
}
