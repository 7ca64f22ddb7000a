//! The computed model against the early-time (semi-infinite) solution for very fast loading
//!: A = 0.02, T = 0.001π, t < 0.05. The values of I(y) themselves (I_max,
//! I_min) are checked in `fresnel.rs`; here the model's piston strain reproduces them.

use crate::common::{piston_porosity, run_case, Numerics, PI};
use approx::{abs_diff_eq, assert_abs_diff_eq};
use mol_core::metrics::{log_log_slope, rms_relative};
use poroelastic::analytic::{piston_extrema, EarlyTime};
use poroelastic::simulation::{Formulation, RunResult};
use poroelastic::Parameters;

const PHI0: f64 = 0.75;
const A: f64 = 0.02;
const T: f64 = 0.001 * PI;

/// Cycle `cycles` from rest (t ∈ [(cycles − 1)T, cycles·T]) with `samples` samples, degree 64,
/// rtol 1e-10. The piston layer has width √(T/π) ≈ 0.03 but on the first cycle it starts
/// thinner (√t): the linearised first cycle differs from et by 2.3e-8 at degree 48, 1.0e-9
/// at 64 and 5.8e-11 at 96, so 64 is the cheapest degree that leaves the spatial error below
/// the bound 1e-8.
fn cycle(formulation: Formulation, cycles: usize, samples: usize, amplitude: f64) -> RunResult {
    let numerics = Numerics {
        samples,
        ..Numerics::chebyshev(64, 1e-10, 1e-12, cycles).with_formulation(formulation)
    };
    run_case(PHI0, amplitude, T, numerics)
}

fn against_early_time(amplitude: f64, r: &RunResult) -> f64 {
    let et = EarlyTime::new(Parameters::new(PHI0, amplitude, T).unwrap());
    let exact: Vec<f64> = r
        .samples
        .iter()
        .map(|s| et.piston_porosity(s.t).unwrap())
        .collect();
    rms_relative(&piston_porosity(r), &exact).unwrap()
}

/// The linearised model on [0, 1] differs from the semi-infinite one by the wall's image
/// source at distance 2, of relative size e^{−1/t} ≈ 2e-9 at t = 0.05; the rest is the
/// integration error (~10 rtol). Cycles 1, 5 and 15 (t up to 0.047): asserted 1e-8.
#[test]
fn linearised_model_matches_the_early_time_solution() {
    for cycles in [1, 5, 15] {
        let d = against_early_time(A, &cycle(Formulation::Linearised, cycles, 101, A));
        eprintln!("linearised, cycle {cycles}: RMS relative difference {d:e}");
        assert!(d < 1e-8, "cycle {cycles}: {d:e}");
    }
}

/// The nonlinear model departs from et at second order in the piston strain
/// ψ(0, t) ≈ A√(π/T)·I (fast loading concentrates the deformation in the layer, paper §3.2,
/// so the small parameter is ψ, not A): the relative difference in φ is ~ c(1 − φ0)ψ²/φ.
/// (i) For ψ ≪ 1 it scales like A²: on the first cycle, A = 0.001 → 0.002 (ψ ≤ 0.06) gives a
/// log-log slope 2 ± 0.2 (the cubic term shifts it by ~ψ); measured 2.05. (ii) At A = 0.02
/// (ψ ≈ 0.6) the model is close to its compaction limit: the minimum of φ(a, t) over the first
/// cycle is 0.41 at A = 0.02, 0.13 at A = 0.022, and at A = 0.024 φ(a, t) reaches 0 (no
/// solution; docs/model-defaults.md). The quadratic estimate (1 − φ0)ψ²/φ ≈ 0.15 at the peak gives the
/// size: measured 0.12 (cycle 1, the strain peak I_max), 0.050 and 0.042 (cycles 5 and 15,
/// where the oscillation of ψ about the growing mean compression is smaller). Asserted in
/// [0.02, 0.3]: neither as small as A² (4e-4) nor O(1).
#[test]
fn nonlinear_model_departs_from_early_time_at_second_order_in_the_piston_strain() {
    let amps = [0.001, 0.002];
    let small: Vec<f64> = amps
        .iter()
        .map(|&a| against_early_time(a, &cycle(Formulation::Eulerian, 1, 101, a)))
        .collect();
    let slope = log_log_slope(&amps, &small).unwrap();
    eprintln!("nonlinear, cycle 1, A = {amps:?}: {small:?}, slope {slope}");
    assert!(
        abs_diff_eq!(slope, 2.0, epsilon = 0.2),
        "{small:?}, slope {slope}"
    );
    for cycles in [1, 5, 15] {
        let d = against_early_time(A, &cycle(Formulation::Eulerian, cycles, 101, A));
        eprintln!("nonlinear, A = {A}, cycle {cycles}: RMS relative difference {d:e}");
        assert!(d > 0.02 && d < 0.3, "cycle {cycles}: {d:e}");
    }
}

/// Vertex of the parabola through three equally spaced samples (h apart) around an extremum.
fn parabolic_extremum(left: f64, centre: f64, right: f64) -> f64 {
    let curvature = left - 2.0 * centre + right;
    centre - (right - left).powi(2) / (8.0 * curvature)
}

/// On the first cycle the linearised piston strain is A√(π/T)·I(t/T) (paper eq. 3.5), so its
/// extremes normalised by A√(π/T) are I_max = 0.94906 and I_min = −0.54056. With 401 samples
/// (Δy = 1/400) the parabola through the extreme sample and its neighbours errs by
/// ~|I'''|Δy³ ≈ 5e-7, the model by ~1e-9: asserted to 4 digits (5e-5), and to 1e-5.
#[test]
fn linearised_piston_strain_reaches_the_papers_extrema() {
    let r = cycle(Formulation::Linearised, 1, 401, A);
    let scale = A * (PI / T).sqrt();
    let strain: Vec<f64> = piston_porosity(&r)
        .iter()
        .map(|phi| (PHI0 - phi) / (1.0 - PHI0) / scale)
        .collect();
    let refine = |k: usize| parabolic_extremum(strain[k - 1], strain[k], strain[k + 1]);
    let argmax = (1..strain.len() - 1)
        .max_by(|&i, &j| strain[i].total_cmp(&strain[j]))
        .unwrap();
    // The first minimum lies in y ∈ [3/4, 1): search after the maximum.
    let argmin = (argmax + 1..strain.len() - 1)
        .min_by(|&i, &j| strain[i].total_cmp(&strain[j]))
        .unwrap();
    let (i_max, i_min) = (refine(argmax), refine(argmin));
    let exact = piston_extrema().unwrap();
    eprintln!(
        "I_max {i_max} (exact {}), I_min {i_min} (exact {})",
        exact.i_max, exact.i_min
    );
    assert_abs_diff_eq!(i_max, 0.9491, epsilon = 5e-5);
    assert_abs_diff_eq!(i_min, -0.5406, epsilon = 5e-5);
    assert!(abs_diff_eq!(i_max, exact.i_max, epsilon = 1e-5), "{i_max}");
    assert!(abs_diff_eq!(i_min, exact.i_min, epsilon = 1e-5), "{i_min}");
}
