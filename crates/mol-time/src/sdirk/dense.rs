//! Dense output and the slope `y'` it needs.
//!
//! Over the last step `[t_n, t_n + h]` the solution is the cubic Hermite interpolant
//!
//! ```text
//!     u(t_n + θh) = (2θ³ − 3θ² + 1) y_n + (θ³ − 2θ² + θ) h v_n
//!                 + (−2θ³ + 3θ²) y_{n+1} + (θ³ − θ²) h v_{n+1},
//! ```
//!
//! with `v ≈ y'` at both ends (no published continuous extension is used, so every tableau
//! gets the same interpolant; its error is `O(h⁴)`, matching the order-4 methods).
//!
//! The slopes come from the stages, not from `M⁻¹f`: the stage derivatives `V_i`, defined by
//! `Z_i = y_n + h Σ_{j≤i} a_ij V_j`, are recovered by forward substitution,
//! `V_i = ((Z_i − y_n)/h − Σ_{j<i} a_ij V_j)/γ`, and `v_{n+1} = V_s` (stiffly accurate). On
//! differential rows `M V_i = f(Z_i)` exactly (up to the Newton tolerance), so no solve with
//! `M` is needed even for a general mass matrix; on algebraic rows `V_s` is the Runge–Kutta
//! derivative of the algebraic component, accurate to `O(h^q)` (stage order `q`), so dense
//! output of algebraic components is of lower order, `O(h^{q+1})`. For an L-stable ESDIRK,
//! `V_s` does not depend on the explicit first stage's `V_1 = v_n` (the coefficient is
//! `R(∞) = 0`), so an inexact initial slope does not propagate.
//!
//! The initial slope `v_0` solves `M v_0 = f(t_0, y_0)` ([`crate::initial_slope`]); it only
//! enters the first step's dense output and stage predictor.

/// Writes `u(t_n + θh)` into `out`.
pub(super) fn hermite(
    theta: f64,
    h: f64,
    start: (&[f64], &[f64]),
    end: (&[f64], &[f64]),
    out: &mut [f64],
) {
    let t2 = theta * theta;
    let t3 = t2 * theta;
    let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    let h10 = (t3 - 2.0 * t2 + theta) * h;
    let h01 = -2.0 * t3 + 3.0 * t2;
    let h11 = (t3 - t2) * h;
    let ((y0, v0), (y1, v1)) = (start, end);
    for i in 0..out.len() {
        out[i] = h00 * y0[i] + h10 * v0[i] + h01 * y1[i] + h11 * v1[i];
    }
}
