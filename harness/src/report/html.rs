//! The self-contained HTML page: inline style, figures as `data:image/png;base64` images, tables, and the
//! summary as a collapsible block. Nothing refers outside the file.

use super::data::{Limit, MissionReport};
use super::figure::{phase_name, Content, Figure};
use base64::Engine as _;
use std::fmt::Write as _;

/// `s` with the HTML special characters escaped.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1900px;margin:1em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;padding:0.25em 0.6em;\
text-align:right}td:first-child,th:first-child{text-align:left}th{background:#eee}figure{margin:1em 0 2em}\
img{max-width:100%;height:auto}figcaption{font-size:0.95em;color:#444}.nodata{padding:2em;background:#f4f4f4;\
font-style:italic}.fail{color:#b00;font-weight:bold}.pass{color:#080}pre{background:#f6f6f6;padding:1em;\
overflow:auto}";

/// A `<figure>` with its id, image (or "no data") and caption.
fn figure(f: &Figure) -> String {
    let body = match &f.content {
        Content::Png { bytes, width, height } => format!(
            "<img alt=\"{}\" width=\"{width}\" height=\"{height}\" src=\"data:image/png;base64,{}\">",
            escape(&f.id),
            base64::engine::general_purpose::STANDARD.encode(bytes)
        ),
        Content::NoData(why) => format!("<p class=\"nodata\">{}</p>", escape(why)),
    };
    format!("<figure id=\"{}\">{body}<figcaption>{}</figcaption></figure>\n", escape(&f.id), escape(&f.caption))
}

/// A table with id `id`, header `head` and rows of already escaped cells.
fn table(id: &str, head: &[&str], rows: impl IntoIterator<Item = Vec<String>>) -> String {
    let mut s = format!("<table id=\"{id}\"><thead><tr>");
    for h in head {
        let _ = write!(s, "<th>{}</th>", escape(h));
    }
    s.push_str("</tr></thead><tbody>");
    for row in rows {
        s.push_str("<tr>");
        for c in row {
            let _ = write!(s, "<td>{c}</td>");
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>\n");
    s
}

/// `v` with `digits` decimals, or "–" when absent or not finite.
fn num(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.digits$}"),
        _ => "–".into(),
    }
}

/// Rows of value, limit, unit and verdict.
fn limits(id: &str, rows: &[Limit]) -> String {
    let verdict = |l: &Limit| {
        if l.met() {
            "<span class=\"pass\">met</span>".to_string()
        } else {
            "<span class=\"fail\">NOT met</span>".to_string()
        }
    };
    let rows = rows
        .iter()
        .map(|l| vec![escape(&l.name), num(Some(l.value), 4), num(Some(l.limit), 4), escape(&l.unit), verdict(l)]);
    table(id, &["criterion", "value", "limit", "unit", "verdict"], rows)
}

/// The page: sections in the order of issue 10 item 3, each figure where it belongs.
pub fn page(r: &MissionReport, figures: &[Figure]) -> String {
    let mut s = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}</style>\
         </head><body>\n<h1>{}</h1>\n",
        escape(&r.title),
        escape(&r.title)
    );
    // Each figure goes in the first section whose prefix it has; any other one at the end, never dropped.
    let mut placed = vec![false; figures.len()];
    let mut figs = |s: &mut String, prefix: &str| {
        for (f, done) in figures.iter().zip(placed.iter_mut()) {
            if !*done && f.id.starts_with(prefix) {
                *done = true;
                s.push_str(&figure(f));
            }
        }
    };
    s.push_str("<h2>Phase timeline</h2>\n");
    figs(&mut s, "fig-timeline");
    let events = r.events.iter().map(|e| {
        vec![
            num(Some(e.t), 1),
            num(Some(e.t / 3600.0), 3),
            escape(&phase_name(e.from)),
            escape(&phase_name(e.to)),
            escape(&e.reason),
        ]
    });
    s.push_str(&table("table-timeline", &["t, s", "t, h", "from", "to", "reason"], events));

    s.push_str("<h2>ΔV and time of flight per phase (paper Tables 1–2)</h2>\n");
    let phases = r.phases.iter().map(|p| {
        let diff = p.paper_dv_mps.map(|d| 100.0 * (p.dv_mps - d) / d);
        vec![
            escape(&p.name),
            num(Some(p.dv_mps), 3),
            num(p.paper_dv_mps, 2),
            num(diff, 1),
            num(Some(p.tof_s / 3600.0), 2),
            num(p.paper_tof_s.map(|t| t / 3600.0), 2),
            escape(&p.note),
        ]
    });
    let head = ["phase", "ΔV, m/s", "paper ΔV, m/s", "ΔV − paper, %", "TOF, h", "paper TOF, h", "note"];
    s.push_str(&table("table-phases", &head, phases));
    figs(&mut s, "fig-dv");

    s.push_str("<h2>Trajectories per phase (paper Figs. 6–7, 9, 11)</h2>\n");
    for g in ["fig7-", "fig7a-", "fig9-", "fig11-"] {
        figs(&mut s, g);
    }
    s.push_str("<h2>Range and speed (paper Fig. 12)</h2>\n");
    figs(&mut s, "fig12-");
    s.push_str("<h2>Relative attitude and angular velocity in the final approach (paper Fig. 13)</h2>\n");
    figs(&mut s, "fig13-");
    s.push_str("<h2>Navigation error and consistency (paper §5.2, Fig. 14)</h2>\n");
    if r.nav.is_empty() {
        s.push_str("<p class=\"nodata\">no data: the run reports no estimator</p>\n");
    }
    for n in &r.nav {
        let slug = super::series::slug(&n.name);
        figs(&mut s, &format!("fig14-nav-{slug}"));
        figs(&mut s, &format!("nees-{slug}"));
    }
    s.push_str("<h2>Exchanged angular momentum (paper §5.1.3)</h2>\n");
    figs(&mut s, "fig-momentum");
    s.push_str("<h2>Docking errors against tolerances</h2>\n");
    figs(&mut s, "fig-docking");
    s.push_str(&limits("table-docking", &r.docking));
    s.push_str("<h2>Mission criteria</h2>\n");
    s.push_str(&limits("table-criteria", &r.criteria));

    s.push_str("<h2>Wall time and speed-up over real time</h2>\n");
    let speedup = if r.wall_s > 0.0 { Some(r.sim_s / r.wall_s) } else { None };
    let perf =
        vec![vec![num(Some(r.sim_s), 1), num(Some(r.sim_s / 86400.0), 3), num(Some(r.wall_s), 2), num(speedup, 0)]];
    s.push_str(&table(
        "table-performance",
        &["simulated, s", "simulated, days", "wall, s", "speed-up over real time"],
        perf,
    ));

    if placed.iter().any(|p| !p) {
        s.push_str("<h2>Other figures</h2>\n");
        figures.iter().zip(&placed).filter(|(_, p)| !**p).for_each(|(f, _)| s.push_str(&figure(f)));
    }

    let summary = serde_json::to_string_pretty(&r.summary).unwrap_or_else(|e| format!("(summary not printable: {e})"));
    let _ = write!(
        s,
        "<details id=\"summary\"><summary>summary.json</summary><pre>{}</pre></details>\n</body></html>\n",
        escape(&summary)
    );
    s
}
