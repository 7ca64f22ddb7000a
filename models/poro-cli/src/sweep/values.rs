//! The values of a `sweep.csv` row typed by column, for front ends that hand rows on as data
//! rather than text (the Python bindings): integers, numbers, booleans, text, and
//! [`Value::Missing`] for an empty field (the outcome columns of an `error` row, `warnings`
//! among them, the `error` column of an `ok` row).
//!
//! The kind of each column is derived where it can be: `case` is an integer; a parameter
//! column has the kind of its key's value in a serialised scenario (the `parameters` of
//! `summary.json`: counts are integers, the rest numbers or names); the outcome columns have
//! the kinds of [`OUTCOME_KINDS`], in the order of [`OUTCOME_COLUMNS`].

use super::csv::{split, OUTCOME_COLUMNS};
use crate::scenario::keys::grid_keys;
use crate::scenario::Scenario;

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A count or an id: a non-negative integer.
    Integer,
    /// A number, written as the shortest decimal that reads back exactly (or `NaN`, `inf`).
    Number,
    /// `true` or `false`.
    Boolean,
    /// A name or a message.
    Text,
}

/// The kinds of the outcome columns, in the order of [`OUTCOME_COLUMNS`].
pub const OUTCOME_KINDS: [Kind; OUTCOME_COLUMNS.len()] = [
    Kind::Text,    // status
    Kind::Integer, // cycles
    Kind::Boolean, // converged
    Kind::Number,  // periodic_rms
    Kind::Number,  // dphi_piston_min
    Kind::Number,  // dphi_piston_max
    Kind::Number,  // qf_piston_min
    Kind::Number,  // qf_piston_max
    Kind::Number,  // sigma_piston_min
    Kind::Number,  // sigma_piston_max
    Kind::Number,  // mass_error
    Kind::Number,  // work_per_cycle
    Kind::Number,  // dissipation_per_cycle
    Kind::Integer, // steps
    Kind::Integer, // rejected_steps
    Kind::Integer, // rhs_evals
    Kind::Integer, // jacobian_evals
    Kind::Integer, // factorizations
    Kind::Number,  // wall_seconds
    Kind::Text,    // error
    Kind::Integer, // warnings
];

/// One field of a row, typed.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// An empty field.
    Missing,
    /// An integer column's value.
    Integer(u64),
    /// A number column's value.
    Number(f64),
    /// A boolean column's value.
    Boolean(bool),
    /// A text column's value.
    Text(String),
}

/// The kind of every column of `sweep.csv`, in order (see the module documentation).
pub fn kinds() -> Vec<Kind> {
    let parameters = serde_json::to_value(Scenario::default()).unwrap_or_default();
    let parameter_kind = |key: &str| match &parameters[key] {
        serde_json::Value::Number(n) if n.is_u64() => Kind::Integer,
        serde_json::Value::Number(_) => Kind::Number,
        serde_json::Value::Bool(_) => Kind::Boolean,
        // The dimensional keys (SI numbers), null in the default scenario.
        serde_json::Value::Null => Kind::Number,
        _ => Kind::Text,
    };
    std::iter::once(Kind::Integer)
        .chain(grid_keys().into_iter().map(parameter_kind))
        .chain(OUTCOME_KINDS)
        .collect()
}

/// `field` read as `kind`, or `None` if it is not one.
fn read(field: &str, kind: Kind) -> Option<Value> {
    if field.is_empty() {
        return Some(Value::Missing);
    }
    Some(match kind {
        Kind::Integer => Value::Integer(field.parse().ok()?),
        Kind::Number => Value::Number(field.parse().ok()?),
        Kind::Boolean => Value::Boolean(field.parse().ok()?),
        Kind::Text => Value::Text(field.to_string()),
    })
}

/// The typed values of a row of `sweep.csv`, or `None` if it is not one (a torn line, a
/// field that is not of its column's kind).
pub fn values(row: &str) -> Option<Vec<Value>> {
    let fields = split(row)?;
    let kinds = kinds();
    if fields.len() != kinds.len() {
        return None;
    }
    fields
        .iter()
        .zip(kinds)
        .map(|(field, kind)| read(field, kind))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::csv::{columns, header, row};

    #[test]
    fn every_column_has_a_kind_and_an_error_row_reads_back() {
        assert_eq!(kinds().len(), columns());
        let names: Vec<String> = header().split(',').map(str::to_string).collect();
        let kind_of = |name: &str| kinds()[names.iter().position(|n| n == name).unwrap()];
        assert_eq!(kind_of("n"), Kind::Integer);
        assert_eq!(kind_of("requested_cycles"), Kind::Integer);
        assert_eq!(kind_of("period"), Kind::Number);
        assert_eq!(kind_of("elasticity"), Kind::Text);
        let line = row(
            3,
            &Scenario::default(),
            &Err("pores close, at t = 1".into()),
            0.25,
        );
        let values = values(&line).unwrap();
        assert_eq!(values[0], Value::Integer(3));
        assert_eq!(values[1], Value::Number(0.75));
        let status = names.iter().position(|n| n == "status").unwrap();
        assert_eq!(values[status], Value::Text("error".into()));
        assert_eq!(values[status + 1], Value::Missing);
        assert_eq!(values[columns() - 3], Value::Number(0.25));
        assert_eq!(
            values[columns() - 2],
            Value::Text("pores close, at t = 1".into())
        );
        assert_eq!(values[columns() - 1], Value::Missing);
        assert_eq!(super::values("1,2"), None);
    }

    #[test]
    fn every_field_of_a_finished_case_reads_as_its_kind() {
        let text =
            "[base]\nphi0 = 0.5\namplitude = 0.05\nn = 8\ncycles = 1\nrtol = 1e-5\nsamples = 5\n";
        let spec = crate::sweep::spec::parse("s.toml", text).unwrap();
        let case = crate::sweep::cases::case("s.toml", &spec, 0).unwrap();
        let values = values(&crate::sweep::runner::run_case(&case, None)).unwrap();
        for (value, kind) in values.iter().zip(kinds()) {
            let expected = match value {
                Value::Integer(_) => Kind::Integer,
                Value::Number(_) => Kind::Number,
                Value::Boolean(_) => Kind::Boolean,
                Value::Text(_) => Kind::Text,
                // Only the message of an `ok` row is empty.
                Value::Missing => continue,
            };
            assert_eq!(expected, kind, "{values:?}");
        }
        // The message of an `ok` row is empty, and this run has no warning.
        assert_eq!(values[columns() - 2], Value::Missing);
        assert_eq!(values.last(), Some(&Value::Integer(0)));
        assert!(values.contains(&Value::Text("ok".into())));
        // One cycle: no cycle-to-cycle difference yet.
        assert!(matches!(values[1 + grid_keys().len() + 3], Value::Number(x) if x.is_nan()));
    }
}
