//! The [`ReferenceProblem`] trait and the scaled error used to judge a solution.

use mol_core::OdeSystem;

/// An initial value problem with a known solution at its end time.
pub trait ReferenceProblem: OdeSystem {
    /// Initial time.
    fn t0(&self) -> f64 {
        0.0
    }
    /// End time of the reference.
    fn t_end(&self) -> f64;
    /// Initial state (consistent for DAEs).
    fn initial_state(&self) -> Vec<f64>;
    /// Solution at [`t_end`](ReferenceProblem::t_end).
    fn reference(&self) -> Vec<f64>;
    /// The exact solution at any time, where it is known in closed form.
    fn exact(&self, _t: f64) -> Option<Vec<f64>> {
        None
    }
}

/// Scaled error `sqrt((1/n) Σ ((y_i − r_i)/(atol + rtol |r_i|))²)`: the error in units of the
/// requested tolerance (1 means "exactly at tolerance").
pub fn scaled_error(y: &[f64], reference: &[f64], rtol: f64, atol: f64) -> f64 {
    let n = y.len().max(1) as f64;
    let s: f64 = y
        .iter()
        .zip(reference)
        .map(|(&yi, &ri)| ((yi - ri) / (atol + rtol * ri.abs())).powi(2))
        .sum();
    (s / n).sqrt()
}
