//! How a run reaches the periodic regime: cycle after cycle from rest ("transient"), or
//! directly by Newton–Krylov shooting on the period map (`mol_time::periodic`), and what the
//! choice cost.
//!
//! The transient decays like `e^{−π²t}` (the slowest diffusive mode of the layer), so reaching
//! a cycle-to-cycle difference `δ` from rest takes about `ln(1/δ)/(π²T)` cycles: hundreds for
//! `T = 0.001π`, a couple for `T ≳ 1`. Shooting costs two cycles per Newton step plus the
//! linearisations (a handful of cycles' worth); `auto` shoots when the estimated transient
//! exceeds [`AUTO_SHOOTING_CYCLES`] cycles.
//!
//! **Invariants.** The model is integrated in the deviation `z` from the exact total
//! (`super::shifted`), so `Σ_k w_k z_k = 0` (quadrature weights `w`) is a linear invariant of
//! every formulation and discretisation; Chebyshev collocation with substituted boundary fluxes
//! has a second one, the coefficient of the highest mode, `Σ_k (−1)^k c_k z_k` (`c_0 = c_N = ½`,
//! else 1), which annihilates every polynomial of degree `< N` at the Gauss–Lobatto points and
//! hence every `D_ξ G`. Both have multiplier 1 (the period map is singular along them) and are
//! passed to the shooting, which keeps them at their starting values (zero from rest): the mass
//! identity holds at the start of the cycle to round-off.

use super::model::System;
use crate::constitutive::{Elasticity, Permeability};
use crate::loading::Loading;
use mol_space::{AnyDiscretisation, ChebyshevBoundary, Discretisation};

/// The periodic-regime strategy of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PeriodicMethod {
    /// Integrate cycle after cycle from rest until the cycle-to-cycle difference is below the
    /// tolerance (or for a fixed number of cycles).
    #[default]
    Transient,
    /// Solve Φ_T(y0) = y0 for the periodic state directly (Newton–Krylov shooting).
    Shooting,
    /// Shooting when the estimated transient spans more than [`AUTO_SHOOTING_CYCLES`] cycles,
    /// else transient.
    Auto,
}

/// Names accepted by [`PeriodicMethod::parse`].
pub const PERIODIC_METHOD_NAMES: [&str; 3] = ["transient", "shooting", "auto"];

/// `auto` shoots when the transient is estimated to need more cycles than this. Shooting spends
/// two cycles per Newton step and 3–4 steps (measured in `docs/periodic.md`), so below ~10
/// cycles the transient is as cheap and simpler.
pub const AUTO_SHOOTING_CYCLES: f64 = 10.0;

impl PeriodicMethod {
    /// Every method, in the order of [`PERIODIC_METHOD_NAMES`].
    pub const ALL: [PeriodicMethod; 3] = [Self::Transient, Self::Shooting, Self::Auto];

    /// Parses `transient`, `shooting` or `auto`, in any case.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(name.trim()))
    }

    /// The name [`parse`](Self::parse) accepts.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Transient => "transient",
            Self::Shooting => "shooting",
            Self::Auto => "auto",
        }
    }

    /// The method actually used for period `period` and cycle-to-cycle tolerance `tolerance`:
    /// `auto` becomes `shooting` when [`estimated_transient_cycles`] exceeds
    /// [`AUTO_SHOOTING_CYCLES`], else `transient`.
    pub fn resolve(&self, period: f64, tolerance: f64) -> Self {
        match self {
            Self::Auto => {
                if estimated_transient_cycles(period, tolerance) > AUTO_SHOOTING_CYCLES {
                    Self::Shooting
                } else {
                    Self::Transient
                }
            }
            other => *other,
        }
    }
}

impl std::fmt::Display for PeriodicMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Cycles from rest to a cycle-to-cycle difference `tolerance`: the transient, of relative size
/// O(1) at the start, decays like `e^{−π²t}`, so `ln(1/tolerance)/(π²T)` (at least 1).
pub fn estimated_transient_cycles(period: f64, tolerance: f64) -> f64 {
    let pi2 = std::f64::consts::PI * std::f64::consts::PI;
    ((1.0 / tolerance).ln() / (pi2 * period)).max(1.0)
}

/// How the periodic regime was reached, and at what cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PeriodicReport {
    /// `Transient` or `Shooting` (`Auto` resolved).
    pub method: PeriodicMethod,
    /// Newton steps (0 for a transient run).
    pub newton_iterations: usize,
    /// GMRES iterations over all Newton steps (0 for a transient run).
    pub krylov_iterations: usize,
    /// Cycles of the model integrated (for a transient run, the number of cycles).
    pub period_integrations: usize,
}

/// The linear invariants of the integrated state (see the module documentation); none are
/// declared for the creep system, which no periodic loading reaches (a stress protocol has no
/// period).
pub fn invariants<E, K, L>(sys: &System<E, K, L>) -> Vec<Vec<f64>>
where
    E: Elasticity,
    K: Permeability,
    L: Loading + Clone,
{
    if matches!(sys, System::Creep(_)) {
        return Vec::new();
    }
    let disc = sys.discretisation();
    let mut out = vec![disc.weights().to_vec()];
    if let AnyDiscretisation::Chebyshev(c) = disc {
        if c.boundary() == ChebyshevBoundary::Substituted {
            out.push(highest_mode(c.degree()));
        }
    }
    out
}

/// `(−1)^k c_k`, `k = 0..=n`, `c_0 = c_n = ½`, else 1: the discrete-orthogonality functional of
/// `T_n` at the Gauss–Lobatto points.
pub fn highest_mode(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| {
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            if k == 0 || k == n {
                0.5 * sign
            } else {
                sign
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn auto_shoots_only_for_long_transients() {
        // T = 0.001π, δ = 1e-8: ln(1e8)/(π²·0.00314) = 594 cycles; T = π: 0.59 → 1.
        let n = estimated_transient_cycles(0.001 * PI, 1e-8);
        assert!((n - 594.0).abs() < 1.0, "{n}");
        assert_eq!(estimated_transient_cycles(PI, 1e-8), 1.0);
        assert_eq!(
            PeriodicMethod::Auto.resolve(0.001 * PI, 1e-8),
            PeriodicMethod::Shooting
        );
        assert_eq!(
            PeriodicMethod::Auto.resolve(PI, 1e-8),
            PeriodicMethod::Transient
        );
        assert_eq!(
            PeriodicMethod::Transient.resolve(1e-6, 1e-8),
            PeriodicMethod::Transient
        );
    }

    /// The functional annihilates T_j(x_k) = cos(jkπ/n) for j < n (discrete orthogonality on
    /// the Lobatto points), to round-off, and not T_n itself.
    #[test]
    fn highest_mode_annihilates_lower_polynomials() {
        let n = 12;
        let l = highest_mode(n);
        for j in 0..=n {
            let s: f64 = (0..=n)
                .map(|k| l[k] * (j as f64 * k as f64 * PI / n as f64).cos())
                .sum();
            if j < n {
                assert!(s.abs() < 1e-13, "j = {j}: {s}");
            } else {
                assert!((s - n as f64).abs() < 1e-12, "{s}");
            }
        }
    }
}
