//! Default numerics of a run, measured over φ0 × A × T in `docs/model-defaults.md`.
//!
//! - Chebyshev degree `max(48, ⌈3.5/√T⌉)`: the piston boundary layer has width ~√T; degree 48
//!   meets 1e-6 relative in φ(a, t) down to T = 0.01π and misses it at T = 0.001π (7.6e-6),
//!   where degree 64 gives 5.2e-7.
//! - Finite volumes: 400 cells (piston porosity error ≈ 0.035/N², 2.2e-7 at N = 400).
//! - Periodic tolerance `min(rtol, 3e-6·T)`: the distance to the periodic state left by a
//!   cycle-to-cycle tolerance δ is about δ/(π² T) (the transient decays by e^{−π² T} per
//!   cycle), so fast loading needs a smaller δ for the same accuracy.
//! - Time integration: BDF, rtol 1e-8 (the paper's), atol 1e-10; 101 samples per cycle.

/// Smallest default Chebyshev degree; the default is [`default_chebyshev_degree`].
pub const DEFAULT_CHEBYSHEV_DEGREE: usize = 48;
/// Default number of finite-volume cells.
pub const DEFAULT_FINITE_VOLUME_CELLS: usize = 400;
/// Largest resolution accepted.
pub const MAX_N: usize = 4096;
/// Default relative tolerance of the time integration (the paper's).
pub const DEFAULT_RTOL: f64 = 1e-8;
/// Default absolute tolerance of the time integration.
pub const DEFAULT_ATOL: f64 = 1e-10;
/// Default samples per cycle.
pub const DEFAULT_SAMPLES: usize = 101;
/// Default cycle budget when integrating until periodic.
pub const DEFAULT_MAX_CYCLES: usize = 10_000;

/// Default Chebyshev degree for period `T`: `max(48, ⌈3.5/√T⌉)`, at most [`MAX_N`].
pub fn default_chebyshev_degree(period: f64) -> usize {
    let rule = (3.5 / period.sqrt()).ceil();
    if rule.is_finite() && rule > DEFAULT_CHEBYSHEV_DEGREE as f64 {
        (rule as usize).min(MAX_N)
    } else {
        DEFAULT_CHEBYSHEV_DEGREE
    }
}

/// Default periodic tolerance: `min(rtol, 3e-6·T)`.
pub fn default_periodic_tolerance(rtol: f64, period: f64) -> f64 {
    rtol.min(3e-6 * period)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn rules_at_the_measured_points() {
        // T = 0.3π: 3.5/√0.942 = 3.6 < 48; T = 0.001π: ⌈3.5/√0.0031416⌉ = ⌈62.45⌉ = 63.
        assert_eq!(default_chebyshev_degree(0.3 * PI), 48);
        assert_eq!(default_chebyshev_degree(0.001 * PI), 63);
        assert_eq!(default_chebyshev_degree(1e-12), MAX_N);
        assert_eq!(default_periodic_tolerance(1e-8, 0.3 * PI), 1e-8);
        assert!((default_periodic_tolerance(1e-8, 0.001 * PI) - 3e-6 * 0.001 * PI).abs() < 1e-22);
    }
}
