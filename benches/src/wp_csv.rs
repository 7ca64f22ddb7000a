//! The work-precision CSV schema shared by the poroelastic harness (`poro-work-precision`) and
//! the peer solvers (diffsol, scipy): one row per measured configuration,
//!
//! ```text
//! case,method,discretisation,n,rtol,atol,error_rms,error_max,seconds_median,runs,steps,rhs_evals,jacobian_evals,factorizations
//! ```
//!
//! * `case`: `figure2`, `fast` or `slow` (see `poro_wp::cases`).
//! * `method`: integrator label (`bdf`, `radau5`, `sdirk:<tableau>`, `bdf-fd-dense` for the
//!   paper-like set-up, or a peer's own name such as `diffsol-bdf`).
//! * `discretisation`: `chebyshev`, `finite-volume` (uniform) or `finite-volume-clustered`.
//! * `n`: Chebyshev degree or number of cells.
//! * `rtol`, `atol`: the tolerances passed to the integrator.
//! * `error_rms`, `error_max`: RMS and maximum relative error of φ(a, t) at the samples of the
//!   10th cycle against the case's reference.
//! * `seconds_median`: median wall time of `runs` complete runs (10 cycles from rest).
//! * `steps`: accepted steps; `rhs_evals`: all evaluations of `f` (those of finite-difference
//!   Jacobians included); `jacobian_evals`: Jacobian evaluations; `factorizations`: LU
//!   factorisations of the iteration matrix (real and complex counted alike).
//!
//! Written and read with the `csv` crate; floats are written with `{:e}` (shortest round-trip
//! form), so a CSV read back gives the same values.

use serde::Deserialize;
use std::fmt;

/// The header line, without the newline.
pub const HEADER: &str = "case,method,discretisation,n,rtol,atol,error_rms,error_max,seconds_median,runs,steps,rhs_evals,jacobian_evals,factorizations";

/// One row of the work-precision CSV (read by the column names of [`HEADER`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct WpRecord {
    /// Case name.
    pub case: String,
    /// Integrator label.
    pub method: String,
    /// Discretisation name.
    pub discretisation: String,
    /// Resolution.
    pub n: usize,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// RMS relative error of φ(a, t) over the 10th cycle.
    pub error_rms: f64,
    /// Maximum relative error of φ(a, t) over the 10th cycle.
    pub error_max: f64,
    /// Median wall time of one run, seconds.
    pub seconds_median: f64,
    /// Number of timed runs.
    pub runs: usize,
    /// Accepted steps.
    pub steps: usize,
    /// Evaluations of `f`, including those of finite-difference Jacobians.
    pub rhs_evals: usize,
    /// Jacobian evaluations.
    pub jacobian_evals: usize,
    /// LU factorisations.
    pub factorizations: usize,
}

impl WpRecord {
    /// The cells of the record's row, in the order of [`HEADER`].
    pub fn cells(&self) -> [String; 14] {
        [
            self.case.clone(),
            self.method.clone(),
            self.discretisation.clone(),
            self.n.to_string(),
            format!("{:e}", self.rtol),
            format!("{:e}", self.atol),
            format!("{:e}", self.error_rms),
            format!("{:e}", self.error_max),
            format!("{:e}", self.seconds_median),
            self.runs.to_string(),
            self.steps.to_string(),
            self.rhs_evals.to_string(),
            self.jacobian_evals.to_string(),
            self.factorizations.to_string(),
        ]
    }
}

impl fmt::Display for WpRecord {
    /// The cells separated by commas, for progress lines.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.cells().join(","))
    }
}

/// A text that is not a work-precision CSV.
#[derive(Debug, thiserror::Error)]
pub enum ParseError {
    /// The first line is not [`HEADER`].
    #[error("work-precision CSV: the header is {found:?}, expected {HEADER}")]
    Header {
        /// The header found.
        found: String,
    },
    /// A row is malformed (wrong number of columns, a cell that is not a number).
    #[error("work-precision CSV: {source}")]
    Row {
        /// The CSV reader's error, with the line.
        #[from]
        source: csv::Error,
    },
}

/// Parses a whole CSV file (header first; blank lines skipped).
pub fn parse_csv(text: &str) -> Result<Vec<WpRecord>, ParseError> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader.headers()?;
    if header.iter().ne(HEADER.split(',')) {
        return Err(ParseError::Header {
            found: header.iter().collect::<Vec<_>>().join(","),
        });
    }
    Ok(reader.deserialize().collect::<Result<_, _>>()?)
}

/// The CSV file of `records`, header first.
pub fn to_csv(records: &[WpRecord]) -> Result<Vec<u8>, csv::Error> {
    write_csv(HEADER, records.iter().map(WpRecord::cells))
}

/// A CSV file in memory: the comma-separated `header`, then one record per row (each as long
/// as the header, or an error).
pub fn write_csv<R, C>(header: &str, rows: R) -> Result<Vec<u8>, csv::Error>
where
    R: IntoIterator<Item = C>,
    C: IntoIterator,
    C::Item: AsRef<[u8]>,
{
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header.split(','))?;
    for row in rows {
        writer.write_record(row)?;
    }
    writer.into_inner().map_err(|e| e.into_error().into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_survives_the_round_trip_exactly() {
        let r = WpRecord {
            case: "figure2".into(),
            method: "sdirk:esdirk436l2sa".into(),
            discretisation: "finite-volume-clustered".into(),
            n: 400,
            rtol: 1e-7,
            atol: 1e-9,
            error_rms: 3.456789012345678e-7,
            error_max: 0.1 + 0.2,
            seconds_median: 0.0123,
            runs: 5,
            steps: 1234,
            rhs_evals: 5678,
            jacobian_evals: 12,
            factorizations: 34,
        };
        let text = String::from_utf8(to_csv(std::slice::from_ref(&r)).unwrap()).unwrap();
        assert_eq!(text.lines().next(), Some(HEADER));
        assert_eq!(parse_csv(&text).unwrap(), vec![r]);
    }

    #[test]
    fn the_committed_measurements_are_rewritten_byte_for_byte() {
        let text = include_str!("../results/poro-wp/work_precision.csv");
        let records = parse_csv(text).unwrap();
        assert_eq!(records.len(), text.lines().count() - 1);
        assert_eq!(String::from_utf8(to_csv(&records).unwrap()).unwrap(), text);
    }

    #[test]
    fn a_wrong_header_is_refused() {
        let text = "case,method\nfigure2,bdf\n";
        assert!(matches!(parse_csv(text), Err(ParseError::Header { .. })));
    }

    #[test]
    fn a_short_line_is_refused() {
        let text = format!("{HEADER}\nfigure2,bdf,chebyshev,16\n");
        assert!(parse_csv(&text).is_err());
    }
}
