//! The paper's own set-up, measured here like for like: Chebyshev degree 300, an ode15s-type
//! integrator (`ode15s-fd-dense`: variable-order NDF 1–5 of Shampine & Reichelt, the step
//! proposal without CVODE's error bias, the Jacobian re-evaluated only after a Newton failure,
//! as ode15s) with a finite-difference dense Jacobian (every one of the 301 columns differenced:
//! [`super::runner::FdDense`]), rtol 1e-8, atol 1e-10, 10 cycles of the figure-2 case; and, to
//! separate the costs, the same with the model's analytic dense Jacobian (`ode15s`), our BDF
//! with its defaults and the FD dense Jacobian (`bdf-fd-dense`), and the ode15s-type FD set-up
//! at N = 48 (the paper's error is dominated by time integration, so N = 300 buys nothing).

use super::cases::Case;
use super::configurations::{Configuration, Discretisation, JacobianKind, ATOL_FACTOR};
use super::runner::RunError;
use super::timing::measure;
use crate::wp_csv::WpRecord;
use mol_time::bdf::BdfOptions;
use mol_time::Method;

/// Tolerance of the paper's runs.
pub const PAPER_RTOL: f64 = 1e-8;
/// Timed runs of each paper-like point.
pub const PAPER_RUNS: usize = 5;

/// The paper-like points: (label, N, Jacobian, ode15s-type options or our BDF defaults).
pub const POINTS: [(&str, usize, JacobianKind, bool); 4] = [
    (
        "ode15s-fd-dense",
        300,
        JacobianKind::FiniteDifferenceDense,
        true,
    ),
    ("ode15s", 300, JacobianKind::Analytic, true),
    (
        "bdf-fd-dense",
        300,
        JacobianKind::FiniteDifferenceDense,
        false,
    ),
    (
        "ode15s-fd-dense",
        48,
        JacobianKind::FiniteDifferenceDense,
        true,
    ),
];

/// ode15s' choices in our BDF: NDFs, no error bias, Jacobian refreshed only on Newton failure.
pub fn ode15s_like() -> BdfOptions {
    let mut options = BdfOptions {
        ndf: true,
        error_bias: 1.0,
        ..BdfOptions::default()
    };
    options.jacobian.max_age = None;
    options
}

/// Measures the paper-like points on `case`.
pub fn measure_points(case: &Case, reference: &[f64]) -> Result<Vec<WpRecord>, RunError> {
    POINTS
        .iter()
        .map(|&(label, n, jacobian, ode15s)| {
            let config = Configuration {
                discretisation: Discretisation::Chebyshev,
                n,
                label: label.to_string(),
                method: Method::Bdf(if ode15s {
                    ode15s_like()
                } else {
                    BdfOptions::default()
                }),
                jacobian,
                rtol: PAPER_RTOL,
                atol: ATOL_FACTOR * PAPER_RTOL,
            };
            measure(case, &config, reference, PAPER_RUNS).map(|(r, _)| r)
        })
        .collect()
}
