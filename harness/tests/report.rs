//! The mission report (issue 10 item 3) on a synthetic mission with known numbers: a piecewise straight-line
//! approach HP0 (10 000 km) → HP1 (100 km) → HP2 (1 km) → HP3 (200 m) → contact, the target on a circular lunar
//! orbit, and three Monte Carlo runs scaled from the nominal. The page must be one self-contained file, carry
//! every figure and table, embed PNGs that decode, show the paper's Tables 1–2 values, draw trajectories on equal
//! scales, and say "no data" for a series without a finite sample.

use base64::Engine as _;
use harness::report::{self, Event, Limit, MissionReport, NavTrace, PhaseRow, ReportError, Trace};

/// Moon gravitational parameter, m³/s² (target on a circular orbit: an analytic MCI trajectory).
const MU_MOON: f64 = 4.902_800_1e12;
/// Target orbit radius, m.
const R_ORBIT: f64 = 7.0e7;
/// Half the port-to-port offset: ports meet when the centres are 2 m apart.
const PORTS_M: f64 = 2.0;

/// (phase, duration s, end point in LVLH m, samples) of the synthetic mission, starting at HP0.
const LEGS: [(i32, f64, [f64; 3], usize); 7] = [
    (7, 5.0 * 86400.0, [-1.0e5, 0.0, 0.0], 6000),
    (8, 86400.0, [-1.0e5, 0.0, 0.0], 1000),
    (4, 20.0 * 3600.0, [-1000.0, 0.0, 0.0], 4000),
    (2, 3600.0, [0.0, 0.0, -200.0], 3600),
    (6, 600.0, [0.0, 0.0, -200.0], 600),
    (3, 3600.0, [0.0, 0.0, -PORTS_M], 3600),
    (0, 1200.0, [0.0, 0.0, -PORTS_M], 1200),
];
const HP0: [f64; 3] = [-1.0e7, 2.0e5, 1.0e6];
/// ΔV of each leg, m/s (the phase table's values).
const DV: [f64; 7] = [12.0, 0.0, 2.9, 0.85, 0.0, 0.15, 0.0];

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// Target MCI position and velocity at `t` on the circular orbit in the x-y plane.
fn target(t: f64) -> ([f64; 3], [f64; 3]) {
    let w = (MU_MOON / R_ORBIT.powi(3)).sqrt();
    let (s, c) = (w * t).sin_cos();
    ([R_ORBIT * c, R_ORBIT * s, 0.0], [-R_ORBIT * w * s, R_ORBIT * w * c, 0.0])
}

/// `x` (LVLH of the target at `r`, `v`: z to the Moon, y = −h/|h|, x = y × z, paper §2.2) in MCI.
fn lvlh_to_mci(r: [f64; 3], v: [f64; 3], x: [f64; 3]) -> [f64; 3] {
    let z = [-r[0] / norm(r), -r[1] / norm(r), -r[2] / norm(r)];
    let h = [r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]];
    let y = [-h[0] / norm(h), -h[1] / norm(h), -h[2] / norm(h)];
    let xa = [y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2], y[0] * z[1] - y[1] * z[0]];
    std::array::from_fn(|k| xa[k] * x[0] + y[k] * x[1] + z[k] * x[2])
}

/// The synthetic mission with positions scaled by `scale` about the target (1 for the nominal), cut after
/// `legs` legs.
fn trace(scale: f64, legs: usize) -> Trace {
    let mut tr = Trace::default();
    let (mut t0, mut p0) = (0.0, HP0);
    let final_start = LEGS[..3].iter().map(|l| l.1).sum::<f64>();
    let mut dv0 = 0.0;
    for (&(phase, dur, p1, n), dv) in LEGS[..legs].iter().zip(DV) {
        let v: [f64; 3] = std::array::from_fn(|k| (p1[k] - p0[k]) / dur * scale);
        for i in 0..n {
            let s = i as f64 / n as f64;
            let t = t0 + s * dur;
            let x: [f64; 3] = std::array::from_fn(|k| (p0[k] + s * (p1[k] - p0[k])) * scale);
            let (rt, vt) = target(t);
            let xm = lvlh_to_mci(rt, vt, x);
            let since = (t - final_start).max(0.0);
            let decay = (-since / 600.0).exp();
            let h = 40.0 * (1.0 - (-since / 1200.0).exp());
            tr.t.push(t);
            tr.phase.push(phase);
            tr.x_lvlh.push(x);
            tr.v_lvlh.push(v);
            tr.r_target.push(rt);
            tr.r_chaser.push(std::array::from_fn(|k| rt[k] + xm[k]));
            tr.port_range.push((norm(x) - PORTS_M).max(0.0));
            tr.port_speed.push(norm(v));
            tr.dq_deg.push([10.0 * decay, -5.0 * decay, 3.0 * decay]);
            tr.dw.push([10.0, -5.0, 3.0].map(|a: f64| -a.to_radians() * decay / 600.0));
            tr.h_exchanged.push(h * scale);
            tr.dv_total.push(dv0 + s * dv);
        }
        (t0, p0, dv0) = (t0 + dur, p1, dv0 + dv);
    }
    tr
}

/// An estimator error series: `err` (m) where `on(phase)`, NaN elsewhere; velocity errors 1e-3 of it.
fn nav(name: &str, nominal: &Trace, on: impl Fn(i32) -> bool, err: impl Fn(f64) -> f64) -> NavTrace {
    let pick = |f: &dyn Fn(usize) -> f64| -> Vec<f64> {
        (0..nominal.t.len()).map(|i| if on(nominal.phase[i]) { f(i) } else { f64::NAN }).collect()
    };
    let range = |i: usize| norm(nominal.x_lvlh[i]);
    NavTrace {
        name: name.into(),
        t: nominal.t.clone(),
        pos_err: pick(&|i| err(range(i))),
        pos_3sigma: pick(&|i| 3.0 * err(range(i))),
        vel_err: pick(&|i| 1e-3 * err(range(i))),
        vel_3sigma: pick(&|i| 3e-3 * err(range(i))),
        nees: pick(&|i| 6.0 + 2.0 * (nominal.t[i] / 100.0).sin()),
        nees_dof: 6,
        // 95 % chi-square bounds of the average NEES of 50 runs of 6 dof: chi2inv(0.025, 300)/50, …(0.975, …)/50.
        nees_bounds: (5.058, 7.020),
        runs: 50,
    }
}

/// The full synthetic mission report with `runs` Monte Carlo runs.
fn mission(runs: usize) -> MissionReport {
    let nominal = trace(1.0, LEGS.len());
    let radio = nav("RadiometricNavigation", &nominal, |p| [7, 8, 4].contains(&p), |r| 10.0 + 1e-3 * r);
    let vision = nav("VisionNavigation", &nominal, |p| [2, 6, 3, 0].contains(&p), |r| 0.01 + 1e-3 * r);
    let ends: Vec<f64> = LEGS.iter().scan(0.0, |t, l| Some(std::mem::replace(t, *t + l.1) + l.1)).collect();
    let events = LEGS
        .windows(2)
        .zip(&ends)
        .map(|(w, t)| Event { t: *t, from: w[0].0, to: w[1].0, reason: format!("reached the end of {}", w[0].0) })
        .collect();
    let row = |name: &str, dv: f64, tof: f64, paper: Option<(f64, f64)>| PhaseRow {
        name: name.into(),
        dv_mps: dv,
        tof_s: tof,
        paper_dv_mps: paper.map(|p| p.0),
        paper_tof_s: paper.map(|p| p.1),
        note: String::new(),
    };
    let limit =
        |name: &str, value: f64, limit: f64, unit: &str| Limit { name: name.into(), value, limit, unit: unit.into() };
    MissionReport {
        title: "Synthetic straight-line rendezvous".into(),
        runs: (1..=runs).map(|k| trace(1.0 + 0.02 * k as f64, LEGS.len())).collect(),
        nominal,
        nav: vec![radio, vision],
        events,
        phases: vec![
            row("far range", DV[0], 5.0 * 86400.0, None),
            row("close range (impulsive)", DV[2], 20.0 * 3600.0, Some((2.78, 20.0 * 3600.0))),
            row("closing", DV[3], 3600.0, Some((0.81, 3600.0))),
            row("final translation", DV[5], 3600.0, Some((0.16, 3600.0))),
        ],
        docking: vec![
            limit("position error", 0.012, 0.05, "m"),
            limit("speed error", 0.004, 0.01, "m/s"),
            limit("attitude error", 0.1, 0.5, "deg"),
        ],
        criteria: vec![
            limit("max |v| inside the FAS", 198.0 / 3600.0, 0.1, "m/s"),
            limit("exchanged angular momentum", 40.0, 100.0, "N m s"),
            limit("KOS entries before the final approach", 0.0, 0.0, "1"),
        ],
        kos_m: 1000.0,
        fas_m: 200.0,
        v_max_fas: 0.1,
        wall_s: 4.0,
        sim_s: ends[ends.len() - 1],
        summary: serde_json::json!({ "docked": true, "note": "<synthetic>" }),
    }
}

/// Writes `r` into a fresh directory and returns the page.
fn page(r: &MissionReport) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = report::write_html(dir.path(), r).expect("report written");
    assert_eq!(path, dir.path().join("report.html"));
    std::fs::read_to_string(path).expect("report readable")
}

/// The `<figure id="…">…</figure>` element with id `id`.
fn element<'a>(html: &'a str, tag: &str, id: &str) -> &'a str {
    let open = format!("<{tag} id=\"{id}\">");
    let start = html.find(&open).unwrap_or_else(|| panic!("no <{tag} id=\"{id}\"> in the report"));
    let end = html[start..].find(&format!("</{tag}>")).expect("closed") + start;
    &html[start..end]
}

/// The value of attribute `name` in `tag`.
fn attr<'a>(tag: &'a str, name: &str) -> &'a str {
    let key = format!("{name}=\"");
    let s = tag.find(&key).unwrap_or_else(|| panic!("no {name} in {}", &tag[..tag.len().min(80)])) + key.len();
    &tag[s..s + tag[s..].find('"').expect("closed attribute")]
}

const FIGURES: [(&str, &str); 18] = [
    ("fig-timeline", "§5.1"),
    ("fig-dv", "Tables 1–2"),
    ("fig7-far-lvlh", "Figs. 6–7"),
    ("fig7-far-mci", "Figs. 6–7"),
    ("fig7a-hp1-arrival", "Fig. 7a"),
    ("fig9-close-lvlh", "Fig. 9"),
    ("fig9-close-mci", "Fig. 9"),
    ("fig11-final-lvlh", "Fig. 11"),
    ("fig11-final-mci", "Fig. 11"),
    ("fig12-range", "Fig. 12"),
    ("fig12-speed", "Fig. 12"),
    ("fig13-attitude", "Fig. 13"),
    ("fig13-rate", "Fig. 13"),
    ("fig14-nav-radiometricnavigation", "Fig. 14"),
    ("nees-radiometricnavigation", "§5.2"),
    ("fig14-nav-visionnavigation", "Fig. 14"),
    ("fig-momentum", "100 N m s"),
    ("fig-docking", "tolerance"),
];

#[test]
fn report_is_one_self_contained_page_with_every_figure_and_table() {
    let html = page(&mission(3));
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    for banned in ["http://", "https://", "<script", "<link", "url(", "@import"] {
        assert!(!html.contains(banned), "the report refers outside itself: {banned}");
    }
    for (k, _) in html.match_indices("src=\"") {
        assert!(html[k + 5..].starts_with("data:image/png;base64,"), "a src that is not an embedded PNG");
    }
    for (id, paper) in FIGURES.iter().chain(&[("nees-visionnavigation", "§5.2")]) {
        let fig = element(&html, "figure", id);
        assert!(fig.contains("<img "), "{id} has no image");
        assert!(fig.contains("<figcaption>") && fig.contains(paper), "{id}'s caption does not name {paper}");
    }
    for id in ["table-timeline", "table-phases", "table-docking", "table-criteria", "table-performance"] {
        assert!(element(&html, "table", id).contains("<td>"), "{id} has no rows");
    }
    // Six transitions of the seven legs, each a timeline row.
    assert_eq!(element(&html, "table", "table-timeline").matches("<tr>").count(), 1 + 6);
    // Speed-up over real time: sim_s / wall_s.
    let sim: f64 = LEGS.iter().map(|l| l.1).sum();
    assert!(element(&html, "table", "table-performance").contains(&format!("{:.0}", sim / 4.0)));
    assert!(element(&html, "details", "summary").contains("&lt;synthetic&gt;"), "summary printed and escaped");
}

/// The IHDR width and height of PNG `bytes` after checking its signature.
fn ihdr(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

#[test]
fn every_embedded_png_decodes_to_its_stated_size_and_is_not_blank() {
    let html = page(&mission(3));
    let imgs: Vec<&str> = html.split("<img ").skip(1).map(|s| &s[..s.find('>').expect("closed img")]).collect();
    assert_eq!(imgs.len(), FIGURES.len() + 1, "one image per figure");
    for tag in imgs {
        let b64 = attr(tag, "src").strip_prefix("data:image/png;base64,").expect("embedded PNG");
        let bytes = base64::engine::general_purpose::STANDARD.decode(b64).expect("base64");
        let (w, h) = ihdr(&bytes);
        assert!(w > 0 && h > 0);
        assert_eq!((attr(tag, "width"), attr(tag, "height")), (w.to_string().as_str(), h.to_string().as_str()));
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().expect("PNG header");
        let mut rgb = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut rgb).expect("PNG data");
        assert_eq!((info.width, info.height), (w, h));
        let drawn = rgb.chunks(3).filter(|p| p != &[255, 255, 255]).count();
        assert!(drawn > (w * h) as usize / 200, "{} is nearly blank: {drawn} non-white pixels", attr(tag, "alt"));
    }
}

#[test]
fn phase_table_sets_each_phase_next_to_tables_1_and_2() {
    let html = page(&mission(0));
    let table = element(&html, "table", "table-phases");
    let row = |name: &str| {
        let s = table.find(&format!("<td>{name}</td>")).unwrap_or_else(|| panic!("no row {name}"));
        &table[s..s + table[s..].find("</tr>").expect("row end")]
    };
    // Table 1 (impulsive close range: 2.78 m/s, 20 h), Table 2 (closing 0.81 m/s, final translation 0.16 m/s, 1 h).
    let close = row("close range (impulsive)");
    assert!(close.contains("<td>2.78</td>") && close.contains("<td>20.00</td>"), "{close}");
    assert!(close.contains(&format!("<td>{:.1}</td>", 100.0 * (2.9 - 2.78) / 2.78)), "{close}");
    let closing = row("closing");
    assert!(closing.contains("<td>0.81</td>") && closing.contains("<td>1.00</td>"), "{closing}");
    assert!(closing.contains(&format!("<td>{:.1}</td>", 100.0 * (0.85 - 0.81) / 0.81)), "{closing}");
    assert!(row("final translation").contains("<td>0.16</td>"));
    assert!(row("far range").contains("<td>–</td>"), "no paper value shown as absent");
}

#[test]
fn trajectory_panels_have_equal_metres_per_pixel_and_hold_the_spheres() {
    let r = mission(3);
    let figs = report::figures(&r).expect("figures");
    let traj: Vec<_> = figs.iter().filter(|f| !f.panels.is_empty()).collect();
    let ids: Vec<&str> = traj.iter().map(|f| f.id.as_str()).collect();
    assert_eq!(ids.len(), 7, "three LVLH, three MCI and the HP1 arrival: {ids:?}");
    for f in &traj {
        assert_eq!(f.panels.len(), if f.id.ends_with("-mci") { 3 } else { 2 }, "{}", f.id);
        for p in &f.panels {
            let (sx, sy) = p.units_per_px();
            assert!(p.px.0 > 100 && p.px.1 > 100, "{}: plot area {:?}", f.id, p.px);
            assert!((sx / sy - 1.0).abs() < 1e-9, "{}: {sx} vs {sy} units per px", f.id);
        }
    }
    // Final approach in metres: the whole KOS (1 km) and the 200 m FAS inside both panels.
    let fin = traj.iter().find(|f| f.id == "fig11-final-lvlh").expect("fig11");
    for p in &fin.panels {
        assert!(p.x.0 <= -1000.0 && p.x.1 >= 1000.0 && p.y.0 <= -1000.0 && p.y.1 >= 1000.0, "{p:?}");
    }
    // Far range in km: HP0 at V-bar −10 000 km (3 % farther on run 3) is inside the axes.
    let far = traj.iter().find(|f| f.id == "fig7-far-lvlh").expect("fig7");
    assert!(far.panels[0].x.0 <= -1.06e4 && far.panels[0].x.1 >= -100.0, "{:?}", far.panels[0]);
}

#[test]
fn captions_claim_only_the_runs_drawn() {
    let mut r = mission(3);
    // Run 3 stops at HP2: the final-approach figures draw two runs, the far-range ones three.
    r.runs[2] = trace(1.06, 3);
    let html = page(&r);
    assert!(element(&html, "figure", "fig7-far-lvlh").contains("3 Monte Carlo runs (thin grey)"));
    assert!(element(&html, "figure", "fig11-final-lvlh").contains("2 Monte Carlo runs (thin grey)"));
    assert!(element(&html, "figure", "fig13-attitude").contains("2 Monte Carlo runs thin grey"));
    let none = page(&mission(0));
    assert!(!none.contains("Monte Carlo runs"), "no run is drawn, none may be claimed");
    assert!(element(&none, "figure", "fig11-final-lvlh").contains("no Monte Carlo run"));
}

#[test]
fn nan_only_series_are_reported_as_no_data() {
    let mut r = mission(0);
    let vision = r.nav.iter_mut().find(|n| n.name == "VisionNavigation").expect("vision");
    for v in
        [&mut vision.pos_err, &mut vision.pos_3sigma, &mut vision.vel_err, &mut vision.vel_3sigma, &mut vision.nees]
    {
        v.iter_mut().for_each(|x| *x = f64::NAN);
    }
    r.nominal.dq_deg.iter_mut().for_each(|q| *q = [f64::NAN; 3]);
    r.docking.iter_mut().for_each(|l| l.value = f64::NAN);
    let html = page(&r);
    for id in ["fig14-nav-visionnavigation", "nees-visionnavigation", "fig13-attitude", "fig-docking"] {
        let fig = element(&html, "figure", id);
        assert!(fig.contains("no data") && !fig.contains("<img "), "{id}: {}", &fig[..fig.len().min(200)]);
    }
    assert!(element(&html, "figure", "fig14-nav-radiometricnavigation").contains("<img "));
    assert!(element(&html, "table", "table-docking").contains("NOT met"), "a NaN error does not meet its tolerance");
}

#[test]
fn bad_traces_are_refused_naming_the_trace_and_field() {
    let mut r = mission(2);
    r.runs[1].port_range.pop();
    let dir = tempfile::tempdir().expect("temp dir");
    let e = report::write_html(dir.path(), &r).expect_err("short series refused");
    assert!(matches!(&e, ReportError::Length { trace, field: "port_range", .. } if trace == "runs[1]"), "{e:?}");
    assert!(e.to_string().contains("runs[1].port_range"), "{e}");
    let mut r = mission(0);
    r.nominal.t[10] = r.nominal.t[9];
    let e = report::write_html(dir.path(), &r).expect_err("repeated time refused");
    assert!(matches!(&e, ReportError::Time { trace, index: 10 } if trace == "nominal"), "{e:?}");
    assert!(!dir.path().join("report.html").exists(), "nothing written for bad input");
}
