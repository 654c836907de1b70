//! The interface table of a model's readme, generated from the same variable table as modelDescription.xml
//! (markdown: Variable | Causality | Type | Start | Unit | Description), and its place in the readme between
//! [`BEGIN`] and [`END`] marker comments.
//!
//! Arrays are folded into one row: variables whose names differ only in their array indices (`r[1]`, `r[2]`,
//! `r[3]`; `meas[1].uL` … `meas[64].uL`) and agree in everything else but the start value become `r[1..3]`,
//! `meas[1..64].uL`, provided the indices cover every combination from 1 up. One start value in such a row holds
//! for every element; otherwise the start values are listed in element order.

use std::fmt::Write as _;

use crate::variables::{Start, Variable};
use crate::xml::fmt_real;
use crate::FmuModel;

/// Marker comment that opens the generated table in a readme.
pub const BEGIN: &str = "<!-- interface:begin -->";
/// Marker comment that closes it.
pub const END: &str = "<!-- interface:end -->";

/// Why a readme cannot take the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkerError {
    /// No [`BEGIN`] line.
    MissingBegin,
    /// No [`END`] after [`BEGIN`].
    MissingEnd,
}

impl std::fmt::Display for MarkerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MarkerError::MissingBegin => write!(f, "no {BEGIN} marker"),
            MarkerError::MissingEnd => write!(f, "no {END} marker after {BEGIN}"),
        }
    }
}

impl std::error::Error for MarkerError {}

/// `name` with every all-digit bracket index replaced by `[#]`, and those indices in order.
fn pattern(name: &str) -> (String, Vec<u32>) {
    let mut p = String::with_capacity(name.len());
    let mut idx = Vec::new();
    let mut rest = name;
    while let Some(open) = rest.find('[') {
        let (head, tail) = rest.split_at(open);
        p.push_str(head);
        match tail[1..].find(']').map(|close| (&tail[1..1 + close], &tail[2 + close..])) {
            Some((digits, after)) if !digits.is_empty() && digits.bytes().all(|c| c.is_ascii_digit()) => {
                idx.push(digits.parse().unwrap_or(u32::MAX));
                p.push_str("[#]");
                rest = after;
            }
            _ => {
                p.push('[');
                rest = &tail[1..];
            }
        }
    }
    p.push_str(rest);
    (p, idx)
}

/// One row: the variables it stands for (table positions) and, if folded, the array extents.
struct Row {
    pattern: String,
    members: Vec<usize>,
    indices: Vec<Vec<u32>>,
}

/// Do the members' indices cover exactly 1..=n_j in every dimension, each combination once?
fn extents(indices: &[Vec<u32>]) -> Option<Vec<u32>> {
    let dims = indices.first()?.len();
    if dims == 0 || indices.iter().any(|i| i.len() != dims || i.contains(&0)) {
        return None;
    }
    let n: Vec<u32> = (0..dims).map(|j| indices.iter().map(|i| i[j]).max().unwrap_or(0)).collect();
    let mut seen: Vec<&Vec<u32>> = indices.iter().collect();
    seen.sort();
    seen.dedup();
    let full = n.iter().try_fold(1usize, |acc, &x| acc.checked_mul(x as usize));
    (seen.len() == indices.len() && full == Some(indices.len())).then_some(n)
}

fn same_but_start(a: &Variable, b: &Variable) -> bool {
    (a.ty, a.causality, a.variability, a.unit, &a.description, a.min, a.max)
        == (b.ty, b.causality, b.variability, b.unit, &b.description, b.min, b.max)
}

fn fmt_start(s: &Option<Start>) -> String {
    match s {
        None => String::new(),
        Some(Start::Real(x)) => fmt_real(*x),
        Some(Start::Integer(i)) => i.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(t)) => format!("\"{t}\""),
    }
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The markdown interface table of the variable table `vars`.
pub fn table_markdown(vars: &[Variable]) -> String {
    let mut rows: Vec<Row> = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        let (p, idx) = pattern(&v.name);
        let fold = !idx.is_empty();
        match rows.iter_mut().find(|r| fold && r.pattern == p && same_but_start(&vars[r.members[0]], v)) {
            Some(r) => {
                r.members.push(i);
                r.indices.push(idx);
            }
            None => rows.push(Row { pattern: p, members: vec![i], indices: vec![idx] }),
        }
    }
    let mut o =
        String::from("| Variable | Causality | Type | Start | Unit | Description |\n|---|---|---|---|---|---|\n");
    let mut line = |name: String, members: &[usize]| {
        let v = &vars[members[0]];
        let starts: Vec<String> = members.iter().map(|&m| fmt_start(&vars[m].start)).collect();
        let start = if starts.iter().all(|x| *x == starts[0]) { starts[0].clone() } else { starts.join(", ") };
        let causality = match v.variability {
            crate::Variability::Tunable => format!("{} (tunable)", v.causality.xml_name()),
            _ => v.causality.xml_name().to_string(),
        };
        let _ = writeln!(
            o,
            "| `{}` | {causality} | {} | {} | {} | {} |",
            name,
            v.ty.xml_name(),
            cell(&start),
            cell(v.unit.unwrap_or("")),
            cell(&v.description)
        );
    };
    for r in &rows {
        match (r.members.len() > 1).then(|| extents(&r.indices)).flatten() {
            Some(n) => {
                let mut name = String::new();
                for (k, part) in r.pattern.split("[#]").enumerate() {
                    if k > 0 {
                        let _ = write!(name, "[1..{}]", n[k - 1]);
                    }
                    name.push_str(part);
                }
                line(name, &r.members);
            }
            None => {
                for &m in &r.members {
                    line(vars[m].name.clone(), &[m]);
                }
            }
        }
    }
    o
}

/// The markdown interface table of model `M`.
pub fn interface_table<M: FmuModel>() -> String {
    table_markdown(&M::variables())
}

/// `readme` with the text between its [`BEGIN`] and [`END`] lines replaced by `table`.
pub fn splice(readme: &str, table: &str) -> Result<String, MarkerError> {
    let b = readme.find(BEGIN).ok_or(MarkerError::MissingBegin)? + BEGIN.len();
    let e = readme[b..].find(END).ok_or(MarkerError::MissingEnd)? + b;
    Ok(format!("{}\n{table}{}", &readme[..b], &readme[e..]))
}
