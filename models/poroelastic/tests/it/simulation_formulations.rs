//! Independent discretisations of the same model agree: the Eulerian and
//! Lagrangian formulations at matched material points X, and Chebyshev collocation against
//! finite volumes, whose second-order error is estimated from two resolutions.

use crate::common::{piston_porosity, run_case, Numerics};
use approx::abs_diff_eq;
use mol_core::metrics::rms_relative;
use poroelastic::simulation::{Formulation, Grid, RunResult};
use poroelastic::Parameters;

fn figure2(numerics: Numerics) -> RunResult {
    let p = Parameters::figure2();
    run_case(p.phi0(), p.amplitude(), p.period(), numerics)
}

/// Both formulations from rest for two cycles (the same trajectory, periodicity not needed),
/// Chebyshev degree 48 (spectrally converged for figure 2: the default-numerics measurement
/// in docs/model-defaults.md) at rtol 1e-9. The profiles sample φ at 101 evenly spaced X at
/// 11 phases of the second cycle; the Eulerian X(ξ) map is a Simpson table with error
/// ~1e-12. What remains is the two integrations' error, a few rtol: measured 5.4e-11 (max
/// over the 1111 points); bound 1e-6.
#[test]
fn eulerian_and_lagrangian_agree_at_matched_material_points() {
    let base = Numerics {
        profiles: true,
        ..Numerics::chebyshev(48, 1e-9, 1e-11, 2)
    };
    let e = figure2(base);
    let l = figure2(base.with_formulation(Formulation::Lagrangian));
    let mut worst = 0.0_f64;
    for (pe, pl) in e.profiles.iter().zip(&l.profiles) {
        assert_eq!(pe.t, pl.t);
        for (a, b) in pe.points.iter().zip(&pl.points) {
            assert_eq!(a.lagrangian, b.lagrangian);
            worst = worst.max(((a.phi - b.phi) / b.phi).abs());
        }
    }
    eprintln!("E vs L: max relative difference of φ at matched X: {worst:e}");
    assert!(e.profiles.len() == 11 && worst < 1e-6, "{worst:e}");
}

/// Finite volumes converge at second order: with e_N = φ_FV,N − φ_exact ≈ C N⁻² (1 + c/N),
/// e_400/e_800 → 4, and the Richardson estimate (φ_800 − φ_400)/3 of e_800 matches the
/// actual difference with the (converged) Chebyshev solution up to the O(N⁻³) remainder: the
/// estimate is e_800·(r − 1)/3 for the measured ratio r (asserted: ratio 4 ± 0.5, estimate
/// within 10 %). Measured (piston value from the centre cubic, `Discretisation::
/// flux_end_value`): e_400 = 7.61e-8, e_800 = 1.91e-8, ratio 3.99, Richardson estimate of e_800
/// 1.90e-8 (C = e N² = 0.0122). With the cell-average reconstruction it was e_100 = 4.2e-6,
/// e_200 = 9.3e-7, e_400 = 2.16e-7, e_800 = 5.2e-8: ratios 4.5, 4.3, 4.16 (C = 0.035 … 0.033),
/// the pre-asymptotic O(N⁻³) share shrinking like 1/N, so the pair 400/800 is used.
#[test]
fn chebyshev_and_finite_volumes_agree_to_the_finite_volume_error() {
    let cheb = piston_porosity(&figure2(Numerics::chebyshev(48, 1e-10, 1e-12, 2)));
    let fv = |n| {
        piston_porosity(&figure2(
            Numerics::chebyshev(48, 1e-10, 1e-12, 2).with_grid(Grid::FiniteVolume(n)),
        ))
    };
    let (fv400, fv800) = (fv(400), fv(800));
    let e400 = rms_relative(&fv400, &cheb).unwrap();
    let e800 = rms_relative(&fv800, &cheb).unwrap();
    let richardson: Vec<f64> = fv800
        .iter()
        .zip(&fv400)
        .map(|(f2, f1)| f2 + (f2 - f1) / 3.0)
        .collect();
    let estimate = rms_relative(&fv800, &richardson).unwrap();
    eprintln!(
        "FV vs Chebyshev: e400 {e400:e}, e800 {e800:e}, ratio {}, Richardson estimate of e800 {estimate:e}",
        e400 / e800
    );
    assert!(
        abs_diff_eq!(e400 / e800, 4.0, epsilon = 0.5),
        "{e400:e} {e800:e}"
    );
    assert!(
        abs_diff_eq!(estimate / e800, 1.0, epsilon = 0.1),
        "{estimate:e} vs {e800:e}"
    );
}
