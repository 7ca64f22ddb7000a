//! The rows of `sweep.csv` (columns are a contract, `docs/sweep.md`): the case id, every
//! scenario parameter ([`parameter_columns`]: the grid keys, `cycles` as `requested_cycles`),
//! then the outcome of the run, ending with `warnings`, the number of warnings of the result
//! (`poroelastic::diagnosis::warnings`; empty for an `error` row).
//!
//! Numbers are written with the shortest decimal that reads back to the same `f64` (Rust's
//! `Display`/`LowerExp`, both round-trip exact), so a row written twice from the same result is
//! the same text. Rows are written and read by the `csv` crate (RFC 4180 quoting: a field is
//! quoted only when it contains a comma or a quote); line breaks in messages become spaces, so
//! one row is one line.

use crate::run::RunResult;
use crate::scenario::keys::{grid_keys, parameter_columns};
use crate::scenario::Scenario;

/// The outcome columns, in order, after the parameters.
pub const OUTCOME_COLUMNS: [&str; 21] = [
    "status",
    "cycles",
    "converged",
    "periodic_rms",
    "dphi_piston_min",
    "dphi_piston_max",
    "qf_piston_min",
    "qf_piston_max",
    "sigma_piston_min",
    "sigma_piston_max",
    "mass_error",
    "work_per_cycle",
    "dissipation_per_cycle",
    "steps",
    "rejected_steps",
    "rhs_evals",
    "jacobian_evals",
    "factorizations",
    "wall_seconds",
    "error",
    "warnings",
];

/// Number of columns of a row.
pub fn columns() -> usize {
    1 + parameter_columns().len() + OUTCOME_COLUMNS.len()
}

/// The header line of `sweep.csv` (without the line break).
pub fn header() -> String {
    std::iter::once("case")
        .chain(parameter_columns())
        .chain(OUTCOME_COLUMNS)
        .collect::<Vec<_>>()
        .join(",")
}

/// `x` as the shortest decimal that reads back exactly: plain between 1e-5 and 1e16, with an
/// exponent otherwise; `NaN`, `inf`, `-inf` when not finite.
pub fn number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A text field on one line.
fn text(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// The parameter fields of a scenario, in [`parameter_columns`] order: its serialised
/// values (those of `summary.json`) at the grid keys, numbers by [`number`], an empty field
/// for a value not given (the dimensional keys of a dimensionless scenario).
pub fn parameter_fields(s: &Scenario) -> Vec<String> {
    let value = serde_json::to_value(s).unwrap_or_default();
    grid_keys()
        .into_iter()
        .map(|key| match &value[key] {
            serde_json::Value::Number(n) => match (n.as_u64(), n.as_f64()) {
                (Some(k), _) => k.to_string(),
                (None, Some(x)) => number(x),
                _ => n.to_string(),
            },
            serde_json::Value::String(t) => text(t),
            // A dimensional key of a dimensionless scenario.
            serde_json::Value::Null => String::new(),
            other => text(&other.to_string()),
        })
        .collect()
}

/// One CSV line of `fields` (no line break).
pub fn line(fields: &[String]) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail; an empty line is never a valid row.
    if writer.write_record(fields).is_err() {
        return String::new();
    }
    let bytes = writer.into_inner().unwrap_or_default();
    String::from_utf8_lossy(&bytes)
        .trim_end_matches('\n')
        .to_string()
}

/// The row of a finished case: `result` is the run or the message of its numerical failure.
pub fn row(
    id: usize,
    scenario: &Scenario,
    result: &Result<RunResult, String>,
    wall_seconds: f64,
) -> String {
    let mut fields = vec![id.to_string()];
    fields.extend(parameter_fields(scenario));
    match result {
        Ok(run) => {
            let r = &run.model;
            let e = &r.extremes;
            let s = &r.stats;
            fields.push("ok".into());
            fields.push(r.cycles.to_string());
            fields.push(r.converged.to_string());
            fields.extend(
                [
                    r.periodic_rms,
                    e.dphi_piston.min,
                    e.dphi_piston.max,
                    e.qf_piston.min,
                    e.qf_piston.max,
                    e.sigma_piston.min,
                    e.sigma_piston.max,
                    r.mass_error,
                    r.energy.work_per_cycle,
                    r.energy.dissipation_per_cycle,
                ]
                .map(number),
            );
            fields.extend(
                [
                    s.accepted_steps,
                    s.rejected_steps,
                    s.total_rhs_evals(),
                    s.jacobian_evals,
                    s.lu_factorisations,
                ]
                .map(|k| k.to_string()),
            );
            fields.push(number(wall_seconds));
            fields.push(String::new());
            fields.push(run.warnings().len().to_string());
        }
        Err(message) => {
            fields.push("error".into());
            // No outcome of a failed run: empty from `cycles` to `factorizations`.
            fields.extend(std::iter::repeat_n(
                String::new(),
                OUTCOME_COLUMNS.len() - 4,
            ));
            fields.push(number(wall_seconds));
            fields.push(text(message));
            // No result to check.
            fields.push(String::new());
        }
    }
    line(&fields)
}

/// Whether `row` records a numerical failure (its `status` is `error`).
pub fn is_error(row: &str) -> bool {
    split(row)
        .is_some_and(|f| f.get(1 + parameter_columns().len()).map(String::as_str) == Some("error"))
}

/// The fields of one CSV line, or `None` if it is not one record exactly as [`line()`] writes
/// it (an unbalanced quote, a torn row).
pub fn split(text: &str) -> Option<Vec<String>> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let record = records.next()?.ok()?;
    if records.next().is_some() {
        return None;
    }
    let fields: Vec<String> = record.iter().map(str::to_string).collect();
    (line(&fields) == text).then_some(fields)
}

/// `sweep.csv`: the header and the rows in the order given.
pub fn document<'a>(rows: impl IntoIterator<Item = &'a String>) -> String {
    let mut out = header();
    out.push('\n');
    for row in rows {
        out.push_str(row);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for x in [
            0.1,
            1e-10,
            0.3 * std::f64::consts::PI,
            1.0 / 3.0,
            2.5e20,
            -7e-300,
        ] {
            assert_eq!(number(x).parse::<f64>().unwrap(), x, "{x}");
        }
        assert_eq!(number(1e-10), "1e-10");
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(f64::NAN), "NaN");
    }

    #[test]
    fn an_error_row_has_every_column_and_its_message_survives_quoting() {
        let message = "step size 1e-19 below the floor, at t = 1\n\"refused\"".to_string();
        let line = row(7, &Scenario::default(), &Err(message), 0.5);
        let fields = split(&line).unwrap();
        assert_eq!(fields.len(), columns());
        assert_eq!(fields[0], "7");
        assert_eq!(
            fields[columns() - 2],
            "step size 1e-19 below the floor, at t = 1 \"refused\""
        );
        assert_eq!(split(&header()).unwrap().len(), columns());
        assert_eq!(split("a,\"b"), None);
    }
}
