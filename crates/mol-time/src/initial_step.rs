//! Starting step size, after Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4 (algorithm
//! `HINIT` of their codes), applied with the mass matrix `M` on the diagonal rows where it is
//! nonsingular:
//!
//! ```text
//!     d0 = ‖y0‖,  d1 = ‖f(t0, y0)‖,  h0 = 0.01·d0/d1  (1e-6 if either is < 1e-5),
//!     y1 = y0 + h0 f0,  d2 = ‖f(t0 + h0, y1) − f0‖ / h0,
//!     h1 = (0.01 / max(d1, d2))^{1/(p+1)}  (max(1e-6, 1e-3 h0) if both ≤ 1e-15),
//!     h  = min(100 h0, h1),
//! ```
//!
//! with `‖·‖` the weighted RMS norm of the error test and `p` the method's order. Algebraic rows
//! (zero mass) are left out of the norms, since `f_i = 0` there.

use crate::norm::ErrorWeights;
use crate::{SolverError, Stats};
use mol_core::{MassMatrix, OdeSystem};

/// Proposes a first step size for a method of order `order`, from `f0 = f(t0, y0)`, at most
/// `max_step` and `span` (the distance to the first stop time).
#[allow(clippy::too_many_arguments)]
pub fn initial_step<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    f0: &[f64],
    order: usize,
    weights: &ErrorWeights,
    span: f64,
    max_step: f64,
    stats: &mut Stats,
) -> Result<f64, SolverError> {
    let n = y0.len();
    let differential = |i: usize| match sys.mass() {
        MassMatrix::Diagonal(d) => d[i] != 0.0,
        _ => true,
    };
    let masked = |v: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| if differential(i) { v[i] } else { 0.0 })
            .collect()
    };
    let d0 = weights.norm(&masked(y0));
    let d1 = weights.norm(&masked(f0));
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(span).min(max_step);
    let y1: Vec<f64> = (0..n)
        .map(|i| {
            if differential(i) {
                y0[i] + h0 * f0[i]
            } else {
                y0[i]
            }
        })
        .collect();
    let mut f1 = vec![0.0; n];
    stats.rhs_evals += 1;
    let d2 = match sys.rhs(t0 + h0, &y1, &mut f1) {
        Ok(()) => {
            let diff: Vec<f64> = (0..n).map(|i| f1[i] - f0[i]).collect();
            weights.norm(&masked(&diff)) / h0
        }
        // A refused trial state: fall back to the cautious first guess.
        Err(_) => return Ok(h0 * 0.01),
    };
    if !d2.is_finite() {
        return Err(SolverError::NonFinite { t: t0, index: 0 });
    }
    let h1 = if d1.max(d2) <= 1e-15 {
        (1e-6f64).max(h0 * 1e-3)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / (order as f64 + 1.0))
    };
    Ok((100.0 * h0).min(h1).min(span).min(max_step))
}
