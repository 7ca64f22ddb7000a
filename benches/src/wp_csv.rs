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
//! Floats are written with `{:e}` (shortest round-trip form), so a CSV read back gives the same
//! values.

use std::fmt;
use std::str::FromStr;

/// The header line, without the newline.
pub const HEADER: &str = "case,method,discretisation,n,rtol,atol,error_rms,error_max,seconds_median,runs,steps,rhs_evals,jacobian_evals,factorizations";

/// One row of the work-precision CSV.
#[derive(Debug, Clone, PartialEq)]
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

impl fmt::Display for WpRecord {
    /// The CSV line (no newline). Text fields must not contain commas.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{},{},{},{},{:e},{:e},{:e},{:e},{:e},{},{},{},{},{}",
            self.case,
            self.method,
            self.discretisation,
            self.n,
            self.rtol,
            self.atol,
            self.error_rms,
            self.error_max,
            self.seconds_median,
            self.runs,
            self.steps,
            self.rhs_evals,
            self.jacobian_evals,
            self.factorizations
        )
    }
}

/// A CSV line that is not a [`WpRecord`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("work-precision CSV line {line:?}: {reason}")]
pub struct ParseError {
    /// The offending line.
    pub line: String,
    /// What is wrong with it.
    pub reason: String,
}

impl FromStr for WpRecord {
    type Err = ParseError;

    fn from_str(line: &str) -> Result<Self, ParseError> {
        let fail = |reason: String| ParseError {
            line: line.to_string(),
            reason,
        };
        let cells: Vec<&str> = line.trim().split(',').collect();
        if cells.len() != 14 {
            return Err(fail(format!("{} columns, expected 14", cells.len())));
        }
        let float = |i: usize| -> Result<f64, ParseError> {
            cells[i]
                .parse()
                .map_err(|_| fail(format!("column {i} ({}) is not a number", cells[i])))
        };
        let count = |i: usize| -> Result<usize, ParseError> {
            cells[i]
                .parse()
                .map_err(|_| fail(format!("column {i} ({}) is not a count", cells[i])))
        };
        Ok(Self {
            case: cells[0].to_string(),
            method: cells[1].to_string(),
            discretisation: cells[2].to_string(),
            n: count(3)?,
            rtol: float(4)?,
            atol: float(5)?,
            error_rms: float(6)?,
            error_max: float(7)?,
            seconds_median: float(8)?,
            runs: count(9)?,
            steps: count(10)?,
            rhs_evals: count(11)?,
            jacobian_evals: count(12)?,
            factorizations: count(13)?,
        })
    }
}

/// Parses a whole CSV file (header first; blank lines skipped).
pub fn parse_csv(text: &str) -> Result<Vec<WpRecord>, ParseError> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    match lines.next() {
        Some(h) if h.trim() == HEADER => {}
        other => {
            return Err(ParseError {
                line: other.unwrap_or("").to_string(),
                reason: format!("expected the header {HEADER}"),
            })
        }
    }
    lines.map(str::parse).collect()
}

/// The CSV text of `records`, header first.
pub fn to_csv(records: &[WpRecord]) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    for r in records {
        out.push_str(&r.to_string());
        out.push('\n');
    }
    out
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
        let text = to_csv(std::slice::from_ref(&r));
        assert_eq!(text.lines().next(), Some(HEADER));
        assert_eq!(parse_csv(&text).unwrap(), vec![r]);
    }

    #[test]
    fn a_short_line_is_refused() {
        let text = format!("{HEADER}\nfigure2,bdf,chebyshev,16\n");
        assert!(parse_csv(&text).is_err());
    }
}
