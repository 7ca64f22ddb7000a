//! The computed model against the linear-poroelastic solution: the
//! nonlinear model tends to it like A² for small A, and the linearised formulation matches it
//! to the discretisation and tolerance level.

use crate::common::{piston_porosity, run_case, Numerics, PI};
use approx::abs_diff_eq;
use mol_core::metrics::{log_log_slope, rms_relative};
use poroelastic::analytic::{AnalyticSolution, LinearPoroelastic};
use poroelastic::simulation::{Formulation, RunResult};
use poroelastic::Parameters;

const PHI0: f64 = 0.75;

/// RMS relative difference over the last cycle between φ(a, t) and the periodic lpe
/// porosity at x = 0.
fn against_periodic_lpe(amplitude: f64, period: f64, r: &RunResult) -> f64 {
    let lpe = LinearPoroelastic::new(Parameters::new(PHI0, amplitude, period).unwrap());
    let exact: Vec<f64> = r
        .samples
        .iter()
        .map(|s| lpe.periodic_porosity(0.0, s.t).unwrap())
        .collect();
    rms_relative(&piston_porosity(r), &exact).unwrap()
}

/// Nonlinear model in the periodic regime (cycle-to-cycle 1e-9, far below the differences
/// measured here).
fn nonlinear(amplitude: f64, period: f64) -> RunResult {
    run_case(
        PHI0,
        amplitude,
        period,
        Numerics::chebyshev(32, 1e-10, 1e-12, 1).until_periodic(1e-9),
    )
}

/// The nonlinear terms are O(A²) in φ: the difference with lpe is c·A² with c = O(1) for
/// T ≥ 0.1π (the paper's figure 3; the fit below gives c ≈ 0.19 at T = π and 0.82 at
/// T = 0.1π). At A = 1e-3 that predicts 1.9e-7 and 8.2e-7; measured 1.9e-7 and 8.1e-7
/// (the numerical error, ~1e-9, is negligible). Asserted 2e-6 (c ≤ 2).
#[test]
fn nonlinear_model_approaches_lpe_at_small_amplitude() {
    for period in [PI, 0.1 * PI] {
        let a = 1e-3;
        let d = against_periodic_lpe(a, period, &nonlinear(a, period));
        eprintln!("A = {a}, T = {period}: RMS relative difference {d:e}");
        assert!(d < 2e-6, "T = {period}: {d:e}");
    }
}

/// Linear poroelasticity is first order in strain, so the difference scales like A²
/// (paper's figure 3, right). Over A = 0.005…0.04 the next term, O(A³), changes the
/// fitted slope by ~A_max·(c₃/c₂) ≈ 0.1 at most; asserted 2 ± 0.2. Measured slopes 2.02
/// (T = π) and 2.05 (T = 0.1π).
#[test]
fn difference_with_lpe_scales_like_amplitude_squared() {
    for period in [PI, 0.1 * PI] {
        let amps = [0.005, 0.01, 0.02, 0.04];
        let diffs: Vec<f64> = amps
            .iter()
            .map(|&a| against_periodic_lpe(a, period, &nonlinear(a, period)))
            .collect();
        let slope = log_log_slope(&amps, &diffs).unwrap();
        eprintln!("T = {period}: differences {diffs:?}, slope {slope}");
        assert!(
            abs_diff_eq!(slope, 2.0, epsilon = 0.2),
            "T = {period}: {diffs:?}, slope {slope}"
        );
    }
}

/// The linearised formulation solves exactly the problem lpe solves; from rest, the first
/// two cycles (transient included) at Chebyshev degree 32 (spectrally converged for
/// boundary layers of width √(T/π) ≥ 0.3) and rtol 1e-10 agree with `porosity(0, t)` to the
/// integration error, ~10·rtol. A = 0.2 makes the check sensitive (φ − φ0 = O(A)); the
/// linear problem does not care about the size of A. Measured 1.4e-12 … 2.0e-11; asserted
/// 1e-8 relative.
#[test]
fn linearised_formulation_matches_lpe_transient_and_periodic() {
    let a = 0.2;
    for period in [PI, 0.1 * PI] {
        let lpe = LinearPoroelastic::new(Parameters::new(PHI0, a, period).unwrap());
        let r = run_case(
            PHI0,
            a,
            period,
            Numerics::chebyshev(32, 1e-10, 1e-12, 2).with_formulation(Formulation::Linearised),
        );
        let exact: Vec<f64> = r
            .samples
            .iter()
            .map(|s| lpe.porosity(0.0, s.t).unwrap())
            .collect();
        let d = rms_relative(&piston_porosity(&r), &exact).unwrap();
        eprintln!("linearised, T = {period}, cycle 2: {d:e}");
        assert!(d < 1e-8, "T = {period}: {d:e}");
        let periodic = run_case(
            PHI0,
            a,
            period,
            Numerics::chebyshev(32, 1e-10, 1e-12, 1)
                .with_formulation(Formulation::Linearised)
                .until_periodic(1e-10),
        );
        let d = against_periodic_lpe(a, period, &periodic);
        eprintln!("linearised, T = {period}, periodic: {d:e}");
        assert!(d < 1e-8, "T = {period}, periodic: {d:e}");
    }
}
