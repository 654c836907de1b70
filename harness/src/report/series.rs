//! Time-series figures: range and speed (Fig. 12), relative attitude and angular velocity (Fig. 13), the
//! navigation error with its 3σ envelope and the NEES per estimator (§5.2, Fig. 14), and the exchanged angular
//! momentum against the 100 N m s of §5.1.3.

use super::data::{MissionReport, NavTrace, Trace};
use super::figure::{
    any_finite, runs_text, samples, tick, time_unit, Figure, FINAL_APPROACH, NOMINAL_POINTS, RUN_POINTS,
};
use super::ReportError;
use crate::plot::memory::{decimate_minmax, Area};
use crate::plot::{self, Line};
use plotters::prelude::*;

/// Angular momentum the attitude actuators may exchange, N m s (paper §5.1.3).
pub const H_LIMIT_NMS: f64 = 100.0;

/// Time points and values.
type Curve = Vec<(f64, f64)>;

/// A reference drawn over a panel.
enum Ref {
    /// A horizontal line over the whole time axis.
    Level(String, f64),
    /// A horizontal line only over the given time intervals, s.
    Intervals(String, f64, Vec<(f64, f64)>),
}

/// One time-series panel.
struct Panel {
    caption: String,
    ylabel: String,
    log: bool,
    /// Time origin of the axis, s, and its name.
    since: (f64, String),
    /// Labelled nominal curves (bold).
    bold: Vec<(String, Curve)>,
    /// Monte Carlo curves (thin grey, unlabelled).
    thin: Vec<Curve>,
    /// Monte Carlo runs the thin curves come from.
    runs: usize,
    refs: Vec<Ref>,
    /// Top of the y axis when the data would squash the references (the caption says what is cut).
    y_max: Option<f64>,
}

impl Panel {
    fn new(caption: impl Into<String>, ylabel: impl Into<String>, log: bool, since: (f64, String)) -> Self {
        let (caption, ylabel) = (caption.into(), ylabel.into());
        Self { caption, ylabel, log, since, bold: vec![], thin: vec![], runs: 0, refs: vec![], y_max: None }
    }

    /// Whether the panel has a finite (and, on a log axis, positive) sample to draw.
    fn has_data(&self) -> bool {
        self.bold.iter().map(|(_, c)| c).chain(&self.thin).any(|c| any_finite(&self.keep(c)))
    }

    /// The drawable points of `c`: finite, and positive on a log axis.
    fn keep(&self, c: &Curve) -> Curve {
        c.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite() && (!self.log || p.1 > 0.0)).collect()
    }
}

/// `(t, f(i))` for the samples of `trace` in `phases` (all when empty).
fn curve(trace: &Trace, phases: &[i32], f: impl Fn(usize) -> f64) -> Curve {
    samples(trace, phases).into_iter().map(|i| (trace.t[i], f(i))).collect()
}

/// The thin curves of every Monte Carlo run (`f` gives a run's curves) and how many runs have data.
fn run_curves(r: &MissionReport, f: impl Fn(&Trace) -> Vec<Curve>) -> (Vec<Curve>, usize) {
    let per_run: Vec<Vec<Curve>> = r.runs.iter().map(f).filter(|c| c.iter().any(|c| any_finite(c))).collect();
    let n = per_run.len();
    (per_run.into_iter().flatten().collect(), n)
}

/// Time origin of the final approach: its first nominal sample.
fn final_start(r: &MissionReport) -> Option<(f64, String)> {
    let i = *samples(&r.nominal, FINAL_APPROACH).first()?;
    let t = r.nominal.t[i];
    Some((t, format!("the start of the final approach (t = {:.2} h)", t / 3600.0)))
}

/// The scenario epoch as a time origin.
fn epoch() -> (f64, String) {
    (0.0, "the scenario epoch".into())
}

/// Draws `p` on `area`.
fn draw_panel(area: &Area, p: &Panel) -> Result<(), String> {
    let bold: Vec<(String, Curve)> =
        p.bold.iter().map(|(n, c)| (n.clone(), decimate_minmax(&p.keep(c), NOMINAL_POINTS))).collect();
    let thin: Vec<Curve> = p.thin.iter().map(|c| decimate_minmax(&p.keep(c), RUN_POINTS)).collect();
    let all = || bold.iter().map(|(_, c)| c).chain(&thin).flatten();
    let (t0, t1) = plot::bounds(all().map(|q| &q.0));
    let (scale, unit) = time_unit(t1 - t0);
    let x = |t: f64| (t - p.since.0) / scale;
    let (x0, x1) = (x(t0), x(t1));
    let mut lines: Vec<Line> =
        thin.iter().map(|c| Line::background(c.iter().map(|q| (x(q.0), q.1)).collect())).collect();
    lines.extend(bold.iter().map(|(n, c)| Line::new(n.as_str(), c.iter().map(|q| (x(q.0), q.1)).collect())));
    for r in &p.refs {
        lines.push(match r {
            Ref::Level(n, v) => Line::new(n.as_str(), vec![(x0, *v), (x1, *v)]),
            Ref::Intervals(n, v, iv) => {
                Line::segments(n.as_str(), iv.iter().flat_map(|a| [(x(a.0), *v), (x(a.1), *v)]).collect())
            }
        });
    }
    let (_, (mut lo, mut hi)) = plot::axes(&lines);
    if let Some(top) = p.y_max {
        hi = hi.min(top);
    }
    let xl = format!("time since {}, {unit}", p.since.1);
    if p.log {
        let pos = lines.iter().flat_map(|l| &l.points).map(|q| q.1).filter(|v| *v > 0.0);
        let (min, max) = pos.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        (lo, hi) = (min * 0.7, max * 1.4);
        let mut c = plot::chart(area, &p.caption, 18, 80, x0..x1, (lo..hi).log_scale())?;
        c.configure_mesh()
            .x_desc(xl)
            .y_desc(&p.ylabel)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(|e| e.to_string())?;
        finish(&mut c, &lines, p.runs)
    } else {
        let mut c = plot::chart(area, &p.caption, 18, 80, x0..x1, lo..hi)?;
        c.configure_mesh()
            .x_desc(xl)
            .y_desc(&p.ylabel)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(|e| e.to_string())?;
        finish(&mut c, &lines, p.runs)
    }
}

/// Lines, the Monte Carlo legend entry and the legend.
fn finish<'a, DB, X, Y>(
    c: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    lines: &[Line],
    runs: usize,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    plot::draw(c, lines)?;
    if runs > 0 {
        plot::background_label(c, &runs_text(runs))?;
    }
    plot::legend_at(c, SeriesLabelPosition::UpperRight)
}

/// A figure of `panels` side by side, or "no data" (naming `what`) when none has a sample.
fn figure(id: &str, caption: String, what: &str, panels: Vec<Panel>) -> Result<Figure, ReportError> {
    if !panels.iter().any(Panel::has_data) {
        return Ok(Figure::no_data(id, caption, what));
    }
    let n = panels.len() as u32;
    Figure::render(id, caption, (900 * n, 620), |root| {
        for (area, p) in root.split_evenly((1, panels.len())).iter().zip(&panels) {
            draw_panel(area, p)?;
        }
        Ok(Vec::new())
    })
}

/// The caption's account of the Monte Carlo runs drawn.
fn drawn(runs: usize) -> String {
    match runs {
        0 => "nominal run only".into(),
        n => format!("nominal bold, {} thin grey", runs_text(n)),
    }
}

/// Intervals (s) where the nominal chaser is inside the FAS (centre distance below `fas_m`).
fn inside(trace: &Trace, fas_m: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut start = None;
    for (i, x) in trace.x_lvlh.iter().enumerate() {
        let now = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt() < fas_m;
        match (now, start) {
            (true, None) => start = Some(trace.t[i]),
            (false, Some(s)) => {
                out.push((s, trace.t[i]));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(end)) = (start, trace.t.last()) {
        out.push((s, *end));
    }
    out
}

/// The samples one panel shows: the whole mission, or the final approach.
struct Window {
    /// Phases shown (all when empty).
    phases: &'static [i32],
    log: bool,
    since: (f64, String),
    name: &'static str,
}

/// The whole mission (a log axis when `log`) and, if the nominal run reaches it, the final approach (linear).
fn windows(r: &MissionReport, log: bool) -> Vec<Window> {
    let name = if log { "whole mission, log" } else { "whole mission" };
    let mut out = vec![Window { phases: &[], log, since: epoch(), name }];
    if let Some(since) = final_start(r) {
        out.push(Window { phases: FINAL_APPROACH, log: false, since, name: "final approach" });
    }
    out
}

/// Fig. 12: port-to-port range and speed over the whole mission (log) and in the final approach (linear).
fn fig12(r: &MissionReport) -> Result<Vec<Figure>, ReportError> {
    let windows = windows(r, true);
    let fas_iv = inside(&r.nominal, r.fas_m);
    let mut out = Vec::new();
    for (id, what, ylabel, field) in [
        (
            "fig12-range",
            "range",
            "port-to-port range, m",
            (|t: &Trace, i: usize| t.port_range[i]) as fn(&Trace, usize) -> f64,
        ),
        ("fig12-speed", "speed", "port-to-port relative speed, m/s", |t: &Trace, i: usize| t.port_speed[i]),
    ] {
        let mut runs = 0;
        let panels = windows
            .iter()
            .map(|w| {
                let (phases, name) = (w.phases, w.name);
                let mut p = Panel::new(format!("Port-to-port {what}, {name}"), ylabel, w.log, w.since.clone());
                p.bold = vec![("nominal".into(), curve(&r.nominal, phases, |i| field(&r.nominal, i)))];
                (p.thin, p.runs) = run_curves(r, |t| vec![curve(t, phases, |i| field(t, i))]);
                runs = runs.max(p.runs);
                p.refs = if what == "range" {
                    vec![
                        Ref::Level(format!("KOS, {} m", r.kos_m), r.kos_m),
                        Ref::Level(format!("FAS, {} m", r.fas_m), r.fas_m),
                    ]
                } else {
                    vec![Ref::Intervals(
                        format!("{} m/s limit inside the FAS", r.v_max_fas),
                        r.v_max_fas,
                        fas_iv.clone(),
                    )]
                };
                p
            })
            .collect();
        let caption = format!(
            "Port-to-port {what} against time ({}), paper §5.1.3, Fig. 12. {}",
            drawn(runs),
            if what == "range" {
                format!("The KOS ({} m) and FAS ({} m) radii are drawn for reference.", r.kos_m, r.fas_m)
            } else {
                format!("The {} m/s limit is drawn only while the nominal chaser is inside the FAS.", r.v_max_fas)
            }
        );
        out.push(figure(id, caption, &format!("the port-to-port {what}"), panels)?);
    }
    Ok(out)
}

/// Fig. 13: relative attitude (rotation vector of δq, deg) and angular velocity (rad/s) in the final approach.
fn fig13(r: &MissionReport) -> Result<Vec<Figure>, ReportError> {
    let since = final_start(r).unwrap_or_else(epoch);
    let mut out = Vec::new();
    for (id, what, ylabel, field) in [
        (
            "fig13-attitude",
            "relative attitude δq = q_T⁻¹ q_C (rotation vector)",
            "δq rotation vector, deg",
            (|t: &Trace| &t.dq_deg) as fn(&Trace) -> &Vec<[f64; 3]>,
        ),
        ("fig13-rate", "relative angular velocity, chaser axes", "δω, rad/s", |t: &Trace| &t.dw),
    ] {
        let comps = |t: &Trace| (0..3).map(|k| curve(t, FINAL_APPROACH, |i| field(t)[i][k])).collect::<Vec<_>>();
        let mut p = Panel::new(format!("Final approach: {what}"), ylabel, false, since.clone());
        p.bold =
            comps(&r.nominal).into_iter().zip(["x", "y", "z"]).map(|(c, a)| (format!("{a} (nominal)"), c)).collect();
        (p.thin, p.runs) = run_curves(r, comps);
        let caption = format!("Final approach, {what}, per axis ({}): paper §5.1.3, Fig. 13.", drawn(p.runs));
        out.push(figure(id, caption, &format!("the final-approach {what}"), vec![p])?);
    }
    Ok(out)
}

/// The exchanged angular momentum against the 100 N m s of §5.1.3.
fn momentum(r: &MissionReport) -> Result<Figure, ReportError> {
    let mut runs = 0;
    let panels = windows(r, false)
        .into_iter()
        .map(|w| {
            let mut p = Panel::new(
                format!("Exchanged angular momentum, {}", w.name),
                "exchanged angular momentum, N m s",
                false,
                w.since,
            );
            p.bold = vec![("nominal".into(), curve(&r.nominal, w.phases, |i| r.nominal.h_exchanged[i]))];
            (p.thin, p.runs) = run_curves(r, |t| vec![curve(t, w.phases, |i| t.h_exchanged[i])]);
            runs = runs.max(p.runs);
            p.refs = vec![Ref::Level(format!("limit, {H_LIMIT_NMS} N m s (§5.1.3)"), H_LIMIT_NMS)];
            p
        })
        .collect();
    let caption =
        format!("Exchanged angular momentum against the {H_LIMIT_NMS} N m s of paper §5.1.3 ({}).", drawn(runs));
    figure("fig-momentum", caption, "the exchanged angular momentum", panels)
}

/// The chaser's cumulative ΔV against time, next to the per-phase table (paper Tables 1–2).
fn delta_v(r: &MissionReport) -> Result<Figure, ReportError> {
    let mut p = Panel::new("Cumulative ΔV", "chaser ΔV so far, m/s", false, epoch());
    p.bold = vec![("nominal".into(), curve(&r.nominal, &[], |i| r.nominal.dv_total[i]))];
    (p.thin, p.runs) = run_curves(r, |t| vec![curve(t, &[], |i| t.dv_total[i])]);
    let caption = format!(
        "Chaser ΔV so far against time ({}); the table gives each phase's share next to paper Tables 1–2.",
        drawn(p.runs)
    );
    figure("fig-dv", caption, "the chaser ΔV", vec![p])
}

/// `name` as an HTML id fragment: lower-case ASCII letters and digits, other characters as '-'.
pub fn slug(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect()
}

/// The error and 3σ of one estimator, position and velocity (log).
fn nav_error(n: &NavTrace) -> Result<Figure, ReportError> {
    let c = |v: &[f64]| n.t.iter().copied().zip(v.iter().copied()).collect::<Curve>();
    let panels = [("position", "m", &n.pos_err, &n.pos_3sigma), ("velocity", "m/s", &n.vel_err, &n.vel_3sigma)]
        .into_iter()
        .map(|(what, unit, err, sig)| {
            let mut p = Panel::new(format!("{}: {what} error", n.name), format!("{what} error, {unit}"), true, epoch());
            p.bold = vec![("|error|".into(), c(err)), ("3σ".into(), c(sig))];
            p
        })
        .collect();
    let caption = format!(
        "{}: estimation error norm against the filter's 3σ, position and velocity (log), where the estimator runs; \
         paper §5.2, Fig. 14.",
        n.name
    );
    figure(&format!("fig14-nav-{}", slug(&n.name)), caption, &format!("the {} error", n.name), panels)
}

/// The average NEES of one estimator (linear) with its 95 % bounds; the axis stops at twice the upper bound or
/// the 99th percentile, whichever is higher, so one spike cannot flatten the bounds, and the caption counts the
/// samples above it.
fn nees(n: &NavTrace) -> Result<Figure, ReportError> {
    let (lo, hi) = n.nees_bounds;
    let mut p = Panel::new(format!("{}: average NEES", n.name), "NEES", false, epoch());
    p.bold =
        vec![(format!("NEES (average of {} runs)", n.runs), n.t.iter().copied().zip(n.nees.iter().copied()).collect())];
    p.refs = vec![
        Ref::Level(format!("95 % lower bound, {lo:.2}"), lo),
        Ref::Level(format!("95 % upper bound, {hi:.2}"), hi),
        Ref::Level(format!("dof, {}", n.nees_dof), n.nees_dof as f64),
    ];
    let mut finite: Vec<f64> = n.nees.iter().copied().filter(|v| v.is_finite()).collect();
    finite.sort_by(f64::total_cmp);
    let p99 = finite.get(finite.len().saturating_sub(1) * 99 / 100).copied().unwrap_or(hi);
    let top = (2.0 * hi).max(p99 * 1.05);
    p.y_max = Some(top);
    let cut = finite.iter().filter(|v| **v > top).count();
    let clipped = match cut {
        0 => String::new(),
        _ => format!(" The axis stops at {top:.1}: {cut} of {} samples lie above it.", finite.len()),
    };
    let caption = format!(
        "{}: average NEES over {} runs ({} degrees of freedom) with the 95 % chi-square bounds [{lo:.2}, {hi:.2}] of \
         the average, linear axis; paper §5.2.{clipped}",
        n.name, n.runs, n.nees_dof
    );
    figure(&format!("nees-{}", slug(&n.name)), caption, &format!("the {} NEES", n.name), vec![p])
}

/// Every time-series figure, in report order.
pub fn figures(r: &MissionReport) -> Result<Vec<Figure>, ReportError> {
    let mut out = vec![delta_v(r)?];
    out.extend(fig12(r)?);
    out.extend(fig13(r)?);
    for n in &r.nav {
        out.push(nav_error(n)?);
        out.push(nees(n)?);
    }
    out.push(momentum(r)?);
    Ok(out)
}
