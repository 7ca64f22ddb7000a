//! Coefficients of the BDF/NDF formulas in backward-difference form (Shampine & Reichelt,
//! *The MATLAB ODE Suite*, SIAM J. Sci. Comput. 18, 1997, §2.3).
//!
//! With `γ_k = Σ_{j=1}^{k} 1/j`, the order-`k` NDF with parameter `κ_k` reads
//!
//! ```text
//!     Σ_{j=1}^{k} (1/j) ∇^j y_{n+1} − h f(t_{n+1}, y_{n+1}) − κ_k γ_k (y_{n+1} − y⁽⁰⁾_{n+1}) = 0,
//! ```
//!
//! where `y⁽⁰⁾_{n+1}` is the predictor. `κ_k = 0` gives the BDF. Writing `y_{n+1} = y⁽⁰⁾ + d`,
//! the corrector becomes `α_k d + Σ_{j=1}^k γ_j ∇^j y_n = h f(t_{n+1}, y⁽⁰⁾ + d)` with
//! `α_k = (1 − κ_k) γ_k`, and the local error is `(κ_k γ_k + 1/(k+1)) d` to leading order.
//! The `κ_k` are those of `ode15s` (Shampine & Reichelt, Table 1): `−0.1850, −1/9, −0.0823,
//! −0.0415, 0` for `k = 1..5`.

/// Highest order supported.
pub const MAX_ORDER: usize = 5;

const NDF_KAPPA: [f64; MAX_ORDER + 2] = [0.0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0.0, 0.0];

/// `γ_k`, `α_k` and the error constants `C_k`, indexed by the order `k = 0..=MAX_ORDER + 1`.
#[derive(Debug, Clone)]
pub struct Coefficients {
    /// `γ_k = Σ_{j≤k} 1/j` (`γ_0 = 0`).
    pub gamma: [f64; MAX_ORDER + 2],
    /// `α_k = (1 − κ_k) γ_k`.
    pub alpha: [f64; MAX_ORDER + 2],
    /// `C_k = κ_k γ_k + 1/(k+1)`.
    pub error_const: [f64; MAX_ORDER + 2],
}

impl Coefficients {
    /// Coefficients of the BDF (`ndf = false`) or the NDF (`ndf = true`).
    pub fn new(ndf: bool) -> Self {
        let mut gamma = [0.0; MAX_ORDER + 2];
        let mut alpha = [0.0; MAX_ORDER + 2];
        let mut error_const = [0.0; MAX_ORDER + 2];
        for k in 0..MAX_ORDER + 2 {
            if k > 0 {
                gamma[k] = gamma[k - 1] + 1.0 / k as f64;
            }
            let kappa = if ndf { NDF_KAPPA[k] } else { 0.0 };
            alpha[k] = (1.0 - kappa) * gamma[k];
            error_const[k] = kappa * gamma[k] + 1.0 / (k as f64 + 1.0);
        }
        Self {
            gamma,
            alpha,
            error_const,
        }
    }
}
