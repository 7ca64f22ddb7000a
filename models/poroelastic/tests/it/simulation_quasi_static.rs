//! The computed model against the nonlinear quasi-static solution for slow loading (paper's
//! figure 4).

use crate::common::{piston_porosity, run_case, Numerics, PI};
use approx::abs_diff_eq;
use mol_core::metrics::{log_log_slope, rms_relative};
use poroelastic::analytic::QuasiStatic;
use poroelastic::Parameters;

const PHI0: f64 = 0.75;
const A: f64 = 0.1;

/// RMS relative difference over a cycle of the periodic regime between φ(a, t) and
/// (φ0 − a)/(1 − a). Large T relaxes in one cycle (the slowest mode decays like e^{−π²t}), so
/// three cycles are periodic to ≪ 1e-8.
fn difference(period: f64) -> f64 {
    let qs = QuasiStatic::from_parameters(Parameters::new(PHI0, A, period).unwrap());
    let r = run_case(PHI0, A, period, Numerics::chebyshev(24, 1e-10, 1e-12, 3));
    let exact: Vec<f64> = r
        .samples
        .iter()
        .map(|s| qs.uniform_porosity(s.t).unwrap())
        .collect();
    rms_relative(&piston_porosity(&r), &exact).unwrap()
}

/// The departure from uniformity is driven by ∂φ/∂t ~ A/T against diffusion: φ − φ_qs =
/// O(A/T) (the paper's figure 4: ≈ 1e-4 at T = 100π, A = 0.1). Measured 8.4e-5 at
/// T = 100π; bound 1e-3.
#[test]
fn slow_loading_is_quasi_static() {
    let d = difference(100.0 * PI);
    eprintln!("T = 100π: RMS relative difference {d:e}");
    assert!(d < 1e-3, "{d:e}");
}

/// The first correction to the quasi-static state is linear in 1/T; the O(1/T²) term shifts
/// the fitted slope over T = 25π…100π by ~ 1/(π²T) ≲ 0.01. Measured −0.99999; asserted
/// −1 ± 0.2.
#[test]
fn difference_with_quasi_static_scales_like_one_over_period() {
    let periods = [25.0 * PI, 50.0 * PI, 100.0 * PI];
    let diffs: Vec<f64> = periods.iter().map(|&t| difference(t)).collect();
    let slope = log_log_slope(&periods, &diffs).unwrap();
    eprintln!("differences {diffs:?}, slope {slope}");
    assert!(
        abs_diff_eq!(slope + 1.0, 0.0, epsilon = 0.2),
        "{diffs:?}, slope {slope}"
    );
}
