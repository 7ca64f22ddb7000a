//! The sweep file: a `[base]` scenario and a `[grid]` of lists, checked for shape before any
//! case is built.
//!
//! ```toml
//! [base]                   # any scenario key (docs/cli.md), same meaning and defaults
//! phi0 = 0.5
//! n = 16
//! cycles = 2
//!
//! [grid]                   # scenario keys → non-empty lists of values
//! amplitude = [0.01, 0.02]
//! period = ["0.1pi", "0.3pi"]
//! ```
//!
//! A key may be in `[base]` or in `[grid]`, not both; `probes` is refused (a sweep records
//! piston values only); no other top-level key is allowed.

use crate::CliError;
use toml::{Table, Value};

/// Keys a grid may sweep, in the order of the Cartesian product: the first is the slowest
/// (outermost) index, the last the fastest. This is the order of the scenario keys.
pub const GRID_KEYS: [&str; 16] = [
    "phi0",
    "amplitude",
    "period",
    "elasticity",
    "permeability",
    "formulation",
    "discretisation",
    "n",
    "integrator",
    "rtol",
    "atol",
    "cycles",
    "samples",
    "periodic_tol",
    "max_cycles",
    "periodic",
];

/// A sweep file checked for shape: the base table and the grid axes in [`GRID_KEYS`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// Scenario keys shared by every case.
    pub base: Table,
    /// Swept keys with their values, in the order of [`GRID_KEYS`].
    pub axes: Vec<(&'static str, Vec<Value>)>,
}

fn bad(path: &str, reason: impl std::fmt::Display) -> CliError {
    CliError::Input(format!("sweep file {path}: {reason}"))
}

/// Parses and shape-checks the text of a sweep file named `path` (for messages).
pub fn parse(path: &str, text: &str) -> Result<SweepSpec, CliError> {
    let top: Table = text
        .parse()
        .map_err(|e: toml::de::Error| bad(path, e.message()))?;
    if let Some(key) = top.keys().find(|k| *k != "base" && *k != "grid") {
        return Err(bad(
            path,
            format!("unknown top-level key `{key}`; allowed: [base], [grid]"),
        ));
    }
    let table = |name: &str| -> Result<Table, CliError> {
        match top.get(name) {
            None => Ok(Table::new()),
            Some(Value::Table(t)) => Ok(t.clone()),
            Some(other) => Err(bad(
                path,
                format!("`{name}` must be a table, found {}", other.type_str()),
            )),
        }
    };
    let base = table("base")?;
    let grid = table("grid")?;
    if base.contains_key("probes") || grid.contains_key("probes") {
        return Err(bad(
            path,
            "`probes` is not a sweep key: a sweep records piston values only",
        ));
    }
    // Unknown or mistyped base keys are reported by the scenario reader itself.
    base.clone()
        .try_into::<crate::scenario::ScenarioFile>()
        .map_err(|e| bad(path, format!("[base]: {}", e.message())))?;
    if let Some(key) = grid.keys().find(|k| !GRID_KEYS.contains(&k.as_str())) {
        return Err(bad(
            path,
            format!(
                "[grid] key `{key}` is not a scenario key; allowed: {}",
                GRID_KEYS.join(", ")
            ),
        ));
    }
    let mut axes = Vec::new();
    for key in GRID_KEYS {
        let Some(value) = grid.get(key) else { continue };
        if base.contains_key(key) {
            return Err(bad(
                path,
                format!("`{key}` is in both [base] and [grid]; keep one"),
            ));
        }
        let values = match value {
            Value::Array(values) if !values.is_empty() => values.clone(),
            other => {
                return Err(bad(
                    path,
                    format!("[grid] `{key}` = {other} must be a non-empty list of values"),
                ))
            }
        };
        for (i, v) in values.iter().enumerate() {
            if values[..i].contains(v) {
                return Err(bad(
                    path,
                    format!("[grid] `{key}` lists the value {v} twice"),
                ));
            }
        }
        axes.push((key, values));
    }
    Ok(SweepSpec { base, axes })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_follow_the_scenario_key_order_whatever_the_file_order() {
        let spec = parse(
            "s.toml",
            "[base]\nn = 16\n[grid]\nperiod = [\"0.1pi\", 1.0]\nphi0 = [0.5, 0.6, 0.7]\n",
        )
        .unwrap();
        let keys: Vec<_> = spec.axes.iter().map(|(k, v)| (*k, v.len())).collect();
        assert_eq!(keys, [("phi0", 3), ("period", 2)]);
    }

    #[test]
    fn each_malformed_file_names_the_offending_key() {
        let cases = [
            ("[grid]\ncolour = [1]", "colour"),
            ("[grid]\namplitude = []", "amplitude"),
            ("[grid]\namplitude = 0.1", "amplitude"),
            ("[grid]\namplitude = [0.1, 0.1]", "amplitude"),
            (
                "[base]\namplitude = 0.1\n[grid]\namplitude = [0.2]",
                "amplitude",
            ),
            ("[base]\ncolour = 1", "colour"),
            ("[base]\nprobes = [0.5]", "probes"),
            ("phi0 = 0.5", "phi0"),
            ("base = 3", "base"),
        ];
        for (text, key) in cases {
            let message = parse("s.toml", text).unwrap_err().to_string();
            assert!(message.contains(&format!("`{key}`")), "{text}: {message}");
        }
    }
}
