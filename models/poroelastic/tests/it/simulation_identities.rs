//! Exact identities of the computed model: mass conservation
//! `∫ φ dx = φ0 − a(t)`, the cycle mean of the spatial mean porosity (paper eq. 3.2) and the
//! energy balance `W = Φ` over a cycle of the periodic regime.

use crate::common::{run_case, Numerics};
use approx::abs_diff_eq;
use mol_core::metrics::log_log_slope;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::Parameters;

/// The shifted state `z = y − m(t)` has the linear invariant `Σ w_k z_k = 0`, which BDF and its
/// simplified Newton iterates preserve up to rounding: each step adds a few ulp of the state
/// (≈ N·ε ≈ 1e-14) and ~10³ steps accumulate, as a random walk, ≲ 1e-12. The quadrature of
/// `Profile::porosity_integral` adds another N·ε. Measured 3e-16 (Chebyshev 32) and 6e-16
/// (200 cells), and for the Lagrangian form (∫ J dX = 1 − a); bound 1e-10.
#[test]
fn porosity_integral_is_exact_for_chebyshev_and_finite_volumes() {
    let p = Parameters::figure2();
    for (formulation, grid) in [
        (Formulation::Eulerian, Grid::Chebyshev(32)),
        (Formulation::Eulerian, Grid::FiniteVolume(200)),
        (Formulation::Lagrangian, Grid::Chebyshev(32)),
    ] {
        let r = run_case(
            p.phi0(),
            p.amplitude(),
            p.period(),
            Numerics::chebyshev(32, 1e-8, 1e-10, 2)
                .with_grid(grid)
                .with_formulation(formulation),
        );
        eprintln!("{formulation:?} {grid:?}: mass error {:e}", r.mass_error);
        assert!(r.mass_error < 1e-10, "{grid:?}: {}", r.mass_error);
    }
}

/// ⟨φ⟩(t) = ∫ φ dx/(1 − a) with ∫ φ dx = φ0 − a + (mass defect). Its cycle mean by the periodic
/// trapezoidal rule on the 100 distinct samples has error ~ 2ρ¹⁰⁰ with
/// ρ = q/(p + √(p² − q²)) ≈ 0.05 for p = 1 − A/2, q = A/2 (the poles of 1/(p + q cos θ)):
/// below rounding. So the mean equals 1 − (1 − φ0)/√(1 − A) to the mass error (≲ 1e-12) plus
/// rounding; measured 2e-16, asserted 1e-11.
#[test]
fn cycle_mean_of_mean_porosity_is_the_papers_eq_3_2() {
    let p = Parameters::figure2();
    let r = run_case(
        p.phi0(),
        p.amplitude(),
        p.period(),
        Numerics::chebyshev(32, 1e-8, 1e-10, 1).until_periodic(1e-8),
    );
    assert!(r.converged);
    let distinct = &r.samples[..r.samples.len() - 1];
    let mean = distinct
        .iter()
        .map(|s| (p.phi0() - s.a + s.mass_defect) / (1.0 - s.a))
        .sum::<f64>()
        / distinct.len() as f64;
    let exact = 1.0 - (1.0 - p.phi0()) / (1.0 - p.amplitude()).sqrt();
    eprintln!("cycle mean of ⟨φ⟩ − eq. 3.2: {:e}", mean - exact);
    assert!(
        abs_diff_eq!(mean, exact, epsilon = 1e-11),
        "⟨φ̄⟩ = {mean}, exact {exact}"
    );
}

fn energy_mismatch(grid: Grid, rtol: f64) -> (f64, f64) {
    let p = Parameters::figure2();
    let r = run_case(
        p.phi0(),
        p.amplitude(),
        p.period(),
        Numerics::chebyshev(48, rtol, rtol * 1e-2, 1)
            .with_grid(grid)
            .until_periodic(rtol),
    );
    let e = r.energy;
    (
        (e.work_per_cycle - e.dissipation_per_cycle) / e.dissipation_per_cycle,
        e.dissipation_per_cycle,
    )
}

/// In the periodic regime the stored elastic energy returns to its value, so the piston work
/// equals the Darcy dissipation. Both are trapezoidal sums of smooth periodic integrands
/// (spectral); the Chebyshev solution at degree 48 is resolved to round-off for figure 2, and
/// the state is periodic to the tolerance, so W − Φ is the integration error of the samples,
/// ~ rtol times the sensitivity of the integrands (the gradient in the dissipation amplifies
/// a state error by at most ~10²): ≲ 1e-7 at rtol 1e-9. Measured 1.6e-11; the bound
/// 1e-6.
#[test]
fn piston_work_equals_dissipation_chebyshev() {
    let (mismatch, dissipation) = energy_mismatch(Grid::Chebyshev(48), 1e-9);
    assert!(dissipation > 0.0);
    eprintln!("Chebyshev 48: (W − Φ)/Φ = {mismatch:e}");
    assert!(mismatch.abs() < 1e-6, "(W − Φ)/Φ = {mismatch:e}");
}

/// Finite volumes: the piston stress and the dissipation come from the second-order
/// reconstruction, so W − Φ = O(N⁻²); the observed order over N = 100, 200, 400 is 2 ± 0.3
/// (the integrator error at rtol 1e-9 is far below the N = 400 mismatch). Measured
/// 1.11e-3, 2.84e-4, 7.2e-5: order 1.97 (piston stress from the centre cubic; 1.05e-3,
/// 2.7e-4, 6.9e-5 with the cell-average reconstruction). The scheme's own dissipation closes
/// exactly instead (`discrete_energy`).
#[test]
fn piston_work_minus_dissipation_converges_at_second_order_for_finite_volumes() {
    let cells = [100.0, 200.0, 400.0];
    let mismatch: Vec<f64> = cells
        .iter()
        .map(|&n| {
            energy_mismatch(Grid::FiniteVolume(n as usize), 1e-9)
                .0
                .abs()
        })
        .collect();
    let order = -log_log_slope(&cells, &mismatch).unwrap();
    eprintln!("FV (W − Φ)/Φ {mismatch:?}, order {order}");
    assert!(
        abs_diff_eq!(order, 2.0, epsilon = 0.3),
        "mismatch {mismatch:?}, order {order}"
    );
}
