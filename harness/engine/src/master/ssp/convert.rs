//! JSON system file → [`Ssd`] (docs/ssp.md §From JSON): connection patterns and array shorthands are expanded
//! into scalar component-to-component connections, array parameters into scalar ones, each FMU's connectors are
//! the variables they use (kind, type and unit from its modelDescription.xml).

use super::{Component, Connection, Connector, Parameter, Ssd};
use crate::fmi::{Causality, Fmu};
use crate::master::{typed, MasterError, SystemSpec, Window};
use std::path::Path;

/// The system of JSON file `spec` (read from `origin`), with `fmus` its loaded FMUs in `spec.order`.
pub fn from_json(spec: &SystemSpec, fmus: &[Fmu], origin: &str) -> Result<Ssd, MasterError> {
    let names = &spec.order;
    let idx = |n: &str| names.iter().position(|m| m == n).expect("checked by SystemSpec::parse");
    let mut components: Vec<Component> = names
        .iter()
        .map(|n| {
            let f = &spec.fmus[n];
            let file = Path::new(&f.path).file_name().map(|s| s.to_string_lossy().into_owned());
            Component {
                name: n.clone(),
                source: format!("resources/{}", file.unwrap_or_else(|| f.path.clone())),
                start: f.start,
                every: f.every,
                connectors: Vec::new(),
                parameters: Vec::new(),
            }
        })
        .collect();
    for (c, fmu) in components.iter_mut().zip(fmus) {
        for (key, v) in &spec.fmus[&c.name].parameters {
            let element = format!("fmus.{}.parameters.{key}", c.name);
            let key_err =
                |why: String| MasterError::Key { file: origin.to_string(), key: element.clone(), reason: why };
            for (name, x) in SystemSpec::expand(key, v).map_err(key_err)? {
                let var = fmu
                    .variable(&name)
                    .map_err(|_| key_err(format!("no variable '{name}' in {}", fmu.model_description().model_name)))?;
                let value = typed(var.ty, &x)
                    .ok_or_else(|| key_err(format!("{x} does not fit the {:?} variable '{name}'", var.ty)))?;
                c.parameters.push(Parameter { name, value, file: origin.to_string(), element: element.clone() });
            }
        }
    }
    let mut connections = Vec::new();
    for (i, c) in spec.connections.iter().enumerate() {
        let (sf, sv) = c.from.split_once('.').expect("checked by SystemSpec::parse");
        let (df, dv) = c.to.split_once('.').expect("checked by SystemSpec::parse");
        let element = format!("connections[{i}] ({} -> {})", c.from, c.to);
        let err = |why: String| MasterError::Connection {
            file: origin.to_string(),
            index: i,
            from: c.from.clone(),
            to: c.to.clone(),
            reason: why,
        };
        let src = &fmus[idx(sf)];
        // Exact name; else a pattern with one `*` (any non-empty text, substituted into the `to` name); else
        // `name` stands for the array `name[*`.
        let pairs: Vec<(String, String)> = if src.variable(sv).is_ok() {
            vec![(sv.to_string(), dv.to_string())]
        } else {
            let (pre, post, to) = match sv.split_once('*') {
                Some((a, b)) if dv.contains('*') => (a.to_string(), b.to_string(), dv.to_string()),
                Some(_) => return Err(err(format!("'{dv}' needs a '*' like '{sv}'"))),
                None => (format!("{sv}["), String::new(), format!("{dv}[*")),
            };
            src.model_description()
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Output && v.name.len() > pre.len() + post.len())
                .filter_map(|v| {
                    v.name
                        .strip_prefix(pre.as_str())
                        .and_then(|r| r.strip_suffix(post.as_str()))
                        .map(|mid| (v.name.clone(), to.replacen('*', mid, 1)))
                })
                .collect()
        };
        if pairs.is_empty() {
            return Err(err(format!("no output '{sv}' (nor '{sv}[…]' or a '*' match) in FMU '{sf}'")));
        }
        for (a, b) in pairs {
            if fmus[idx(df)].variable(&b).is_err() {
                return Err(err(format!("no variable '{b}' in FMU '{df}'")));
            }
            connections.push(Connection {
                from: (sf.to_string(), a),
                to: (df.to_string(), b),
                element: element.clone(),
            });
        }
    }
    for (c, fmu) in components.iter_mut().zip(fmus) {
        let used: Vec<String> = connections
            .iter()
            .flat_map(|k| [&k.from, &k.to])
            .filter(|(comp, _)| *comp == c.name)
            .map(|(_, v)| v.clone())
            .chain(c.parameters.iter().map(|p| p.name.clone()))
            .collect();
        for name in &used {
            add_connector(c, fmu, name);
        }
    }
    let (windows, fixed_step) = match (spec.step, &spec.schedule) {
        (Some(step), None) => (vec![Window { from: 0.0, step }], true),
        (_, schedule) => (schedule.clone().unwrap_or_default(), false),
    };
    let name = Path::new(origin).file_stem().map_or("system".into(), |s| s.to_string_lossy().into_owned());
    Ok(Ssd {
        name,
        file: origin.to_string(),
        stop: spec.stop,
        algorithm: spec.algorithm,
        windows,
        fixed_step,
        components,
        connections,
    })
}

/// Declares variable `name` of `fmu` (which has it) as a connector of `c`, once.
pub(super) fn add_connector(c: &mut Component, fmu: &Fmu, name: &str) {
    if c.connectors.iter().any(|k| k.name == name) {
        return;
    }
    let var = fmu.variable(name).expect("the caller looked the variable up");
    c.connectors.push(Connector { name: name.to_string(), kind: var.causality, ty: var.ty, unit: var.unit.clone() });
}
