//! The initial slope `v_0 ≈ y'(t_0)` from `M v_0 = f(t_0, y_0)`, which BDF's first difference
//! `D_1 = h v_0` and SDIRK's first dense output and stage predictor need.
//!
//! `v_0 = f_0` for `M = I`; `f_i/m_i` on the differential rows of a diagonal `M` and `0` on its
//! algebraic rows (whose derivative is not known at the start: the corrector finds them); for a
//! general `M` one LU factorisation of `M` (the iteration matrix with `c = 1`, `J = 0`), or
//! `v_0 = 0` if `M` is singular. Only predictors and dense output depend on `v_0`.

use crate::driver::Core;
use mol_core::{JacobianStructure, MassMatrix, Matrix};
use mol_linalg::IterationMatrix;

/// Writes `v_0` with `M v_0 = f0` into `slope`. A general `M` is factorised in `lu`, the
/// method's iteration matrix, which then holds no factorisation of `E` (the core is told, and
/// counts the factorisation).
pub(crate) fn initial_slope(
    mass: &MassMatrix,
    structure: &JacobianStructure,
    f0: &[f64],
    lu: &mut IterationMatrix<f64>,
    core: &mut Core,
    slope: &mut [f64],
) {
    match mass {
        MassMatrix::Identity => slope.copy_from_slice(f0),
        MassMatrix::Diagonal(m) => {
            for ((v, &f), &mi) in slope.iter_mut().zip(f0).zip(m) {
                *v = if mi == 0.0 { 0.0 } else { f / mi };
            }
        }
        MassMatrix::General(_) => {
            let zero = Matrix::zeros(f0.len(), structure);
            core.stats.lu_factorisations += 1;
            core.jacobian.factorised(None);
            slope.copy_from_slice(f0);
            let solved = lu
                .factor(1.0, mass, &zero)
                .and_then(|()| lu.solve_in_place(slope));
            if solved.is_err() || slope.iter().any(|v| !v.is_finite()) {
                slope.fill(0.0);
            }
        }
    }
}
