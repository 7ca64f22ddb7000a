//! Checking an analytic Jacobian against finite differences.
//!
//! [`check_jacobian`] compares every entry of `∂f/∂y` with the central difference
//! `(f(y + δ_j e_j) − f(y − δ_j e_j)) / (2 δ_j)`, `δ_j = ε^{1/3} max(1, |y_j|)`, whose error is
//! the truncation `δ² |f'''| / 6` plus the rounding `ε |f| / δ`, both `O(ε^{2/3}) ≈ 4e-11`
//! relative (Nocedal & Wright, *Numerical Optimization*, 2nd ed., §8.1). Errors are measured
//! against the scale of their row, `max_j |FD_ij|`, since rows of different equations (fields,
//! boundary conditions, global unknowns) carry different units. A correct Jacobian measures
//! 1e-10 – 1e-7; a wrong hand derivative typically 1e-3 or more, while its only symptom in a run
//! is more Newton iterations.

use mol_core::{Matrix, OdeSystem, StateRefused};
use std::fmt;

/// The worst entry of an analytic Jacobian against finite differences.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JacobianCheck {
    /// Row of the worst entry.
    pub row: usize,
    /// Column of the worst entry.
    pub column: usize,
    /// The analytic value there.
    pub analytic: f64,
    /// The central difference there.
    pub finite_difference: f64,
    /// `|analytic − finite_difference|` divided by the row's scale.
    pub relative_error: f64,
    /// The row's scale, `max_j |FD_{row, j}|`.
    pub row_scale: f64,
}

impl fmt::Display for JacobianCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "analytic Jacobian entry ({}, {}) = {:e}, finite differences {:e}: error {:.2e} of the row's scale {:e}",
            self.row,
            self.column,
            self.analytic,
            self.finite_difference,
            self.relative_error,
            self.row_scale
        )
    }
}

/// The worst entry of `sys`'s analytic Jacobian at `(t, y)` against central differences (see
/// the module documentation), or `None` when `sys` offers no analytic Jacobian. Costs `2n`
/// evaluations of `f` and `n²` memory.
pub fn check_jacobian<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    y: &[f64],
) -> Result<Option<JacobianCheck>, StateRefused> {
    let n = sys.dim();
    let mut jac = Matrix::zeros(n, &sys.jacobian_structure());
    match sys.jacobian(t, y, &mut jac) {
        None => return Ok(None),
        Some(result) => result?,
    }
    let mut fd = vec![0.0; n * n];
    let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
    let mut yp = y.to_vec();
    let delta0 = f64::EPSILON.cbrt();
    for j in 0..n {
        let d = delta0 * y[j].abs().max(1.0);
        yp[j] = y[j] + d;
        sys.rhs(t, &yp, &mut plus)?;
        yp[j] = y[j] - d;
        sys.rhs(t, &yp, &mut minus)?;
        yp[j] = y[j];
        for i in 0..n {
            fd[j * n + i] = (plus[i] - minus[i]) / (2.0 * d);
        }
    }
    let mut worst = JacobianCheck {
        row: 0,
        column: 0,
        analytic: jac.get(0, 0),
        finite_difference: fd[0],
        relative_error: 0.0,
        row_scale: 0.0,
    };
    for i in 0..n {
        let scale = (0..n).fold(0.0f64, |m, j| m.max(fd[j * n + i].abs()));
        for j in 0..n {
            let (a, f) = (jac.get(i, j), fd[j * n + i]);
            let error = (a - f).abs() / scale.max(f64::MIN_POSITIVE);
            if error > worst.relative_error || error.is_nan() {
                worst = JacobianCheck {
                    row: i,
                    column: j,
                    analytic: a,
                    finite_difference: f,
                    relative_error: error,
                    row_scale: scale,
                };
            }
        }
    }
    Ok(Some(worst))
}
