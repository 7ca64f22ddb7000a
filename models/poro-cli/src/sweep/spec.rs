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

use super::error::SweepError;
use crate::error::CliError;
use crate::scenario::keys::{grid_keys, NOT_SWEPT, OUTPUTS_KEY, PROTOCOL_KEYS};
use crate::scenario::{toml_text, ScenarioFile};
use toml::{Table, Value};

/// A sweep file checked for shape: the base table and the grid axes in the order of
/// [`grid_keys`] (the scenario keys without `probes`): the first is the slowest (outermost)
/// index of the Cartesian product, the last the fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// Scenario keys shared by every case.
    pub base: Table,
    /// Swept keys with their values, in the order of [`grid_keys`].
    pub axes: Vec<(&'static str, Vec<Value>)>,
}

/// Parses and shape-checks the text of a sweep file named `path` (for messages).
pub fn parse(path: &str, text: &str) -> Result<SweepSpec, CliError> {
    from_table(path, toml_text::parse("sweep file", path, text)?)
}

/// Shape-checks the tables of a sweep already read (a file's, or a front end's `base` and
/// `grid` arguments), named `path` in messages.
pub fn from_table(path: &str, top: Table) -> Result<SweepSpec, CliError> {
    let path = path.to_string();
    if let Some(key) = top.keys().find(|k| *k != "base" && *k != "grid") {
        return Err(SweepError::UnknownTopLevel {
            path,
            key: key.clone(),
        }
        .into());
    }
    let table = |name: &'static str| -> Result<Table, CliError> {
        match top.get(name) {
            None => Ok(Table::new()),
            Some(Value::Table(t)) => Ok(t.clone()),
            Some(other) => Err(SweepError::NotATable {
                path: path.clone(),
                name,
                found: other.type_str(),
            }
            .into()),
        }
    };
    let base = table("base")?;
    let grid = table("grid")?;
    if base.contains_key(NOT_SWEPT) || grid.contains_key(NOT_SWEPT) {
        return Err(SweepError::Probes { path }.into());
    }
    if base.contains_key(OUTPUTS_KEY) || grid.contains_key(OUTPUTS_KEY) {
        return Err(SweepError::Outputs { path }.into());
    }
    if let Some(key) = PROTOCOL_KEYS
        .into_iter()
        .find(|k| base.contains_key(*k) || grid.contains_key(*k))
    {
        return Err(SweepError::Protocol { path, key }.into());
    }
    // Unknown or mistyped base keys are reported by the scenario reader itself.
    base.clone()
        .try_into::<ScenarioFile>()
        .map_err(|e| SweepError::Base {
            path: path.clone(),
            message: e.message().to_string(),
        })?;
    let keys = grid_keys();
    if let Some(key) = grid.keys().find(|k| !keys.contains(&k.as_str())) {
        return Err(SweepError::UnknownGridKey {
            path,
            key: key.clone(),
            allowed: keys,
        }
        .into());
    }
    let mut axes = Vec::new();
    for &key in &keys {
        let Some(value) = grid.get(key) else { continue };
        if base.contains_key(key) {
            return Err(SweepError::InBoth { path, key }.into());
        }
        let values = match value {
            Value::Array(values) if !values.is_empty() => values.clone(),
            other => {
                return Err(SweepError::NotAList {
                    path,
                    key,
                    value: other.to_string(),
                }
                .into())
            }
        };
        for (i, v) in values.iter().enumerate() {
            if values[..i].contains(v) {
                return Err(SweepError::Repeated {
                    path,
                    key,
                    value: v.to_string(),
                }
                .into());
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
            ("[base]\nwaveform = \"step\"", "waveform"),
            ("[grid]\nt_end = [1.0, 2.0]", "t_end"),
            ("phi0 = 0.5", "phi0"),
            ("base = 3", "base"),
        ];
        for (text, key) in cases {
            let message = parse("s.toml", text).unwrap_err().to_string();
            assert!(message.contains(&format!("`{key}`")), "{text}: {message}");
        }
    }
}
