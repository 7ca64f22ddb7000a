//! The finite-volume piston porosity φ(a, t): the cubic through the values at the four centres
//! nearest the piston (`Discretisation::flux_end_value`, what the outputs use) against the
//! quadratic matching the averages of the three nearest cells (`Discretisation::
//! boundary_value`, the cell-average reconstruction the outputs used before), both from the
//! same states, measured against Chebyshev collocation over the second cycle of the figure-2
//! case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky, Kozeny–Carman, Eulerian, BDF at rtol 1e-10).

use mol_space::{Discretisation, Side};
use mol_time::cycles::{run_cycles, CycleStop};
use mol_time::{Method, Options};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::{Parameters, StandardConstitutive};

/// Phases of the second cycle at which φ(a, t) is compared.
const PHASES: usize = 21;

/// φ(a, t) at the phases of the second cycle on `grid`: (flux-end value, cell-average
/// reconstruction).
fn piston_porosity(grid: Grid) -> (Vec<f64>, Vec<f64>) {
    let p = Parameters::figure2();
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0()).unwrap();
    let model = Model::new(constitutive, p.loading(), Formulation::Eulerian, &grid).unwrap();
    let sys = model.system();
    let options = model.options(&Options::with_tolerances(1e-10, 1e-12));
    let mut stepper = Method::from_name("bdf")
        .unwrap()
        .build(sys, 0.0, model.initial_state(), &options)
        .unwrap();
    let phases: Vec<f64> = (0..PHASES)
        .map(|k| k as f64 / (PHASES - 1) as f64)
        .collect();
    let report = run_cycles(
        &mut stepper,
        sys,
        p.period(),
        &phases,
        CycleStop::Fixed(2),
        |_, _| 0.0,
    )
    .unwrap();
    let disc = sys.discretisation();
    report
        .times
        .iter()
        .zip(&report.states)
        .map(|(&t, z)| {
            let phi = sys.field(t, z);
            (
                disc.flux_end_value(&phi, Side::Left),
                disc.boundary_value(&phi, Side::Left),
            )
        })
        .unzip()
}

fn max_error(values: &[f64], reference: &[f64]) -> f64 {
    values
        .iter()
        .zip(reference)
        .map(|(v, r)| (v - r).abs())
        .fold(0.0, f64::max)
}

/// The error constant C of max |φ(a, t) − reference| ≈ C/N² on uniform cells. Measured: the
/// cell-average reconstruction 0.0754, 0.0601, 0.0510 at N = 50, 100, 200 (its O(N⁻³) part
/// still large; a quintic primitive through six faces gives 0.044, 0.041: the cell values are
/// not second-order cell averages of the solution at the piston, `docs/model.md`), the centre
/// cubic 0.0146, 0.0169, 0.0180: ratios 5.17, 3.56, 2.83, and the centre cubic converges at
/// second order (4.506e-7 at N = 200, order 1.91 from N = 100). Asserted: ratio ≥ 2 at every
/// N and the order in [1.7, 2.3]. Chebyshev degree 48 is converged to ~1e-9 here
/// (`docs/model-defaults.md`), far below the N = 200 error.
#[test]
fn centre_cubic_brings_the_finite_volume_piston_error_constant_down() {
    let reference = piston_porosity(Grid::Chebyshev(48)).0;
    let mut centre = Vec::new();
    for n in [50usize, 100, 200] {
        let (cubic, averages) = piston_porosity(Grid::FiniteVolume(n));
        let (new, old) = (
            max_error(&cubic, &reference),
            max_error(&averages, &reference),
        );
        let scale = (n * n) as f64;
        eprintln!(
            "N = {n}: centre cubic {new:.3e} (C = {:.4}), cell averages {old:.3e} (C = {:.4}), \
             ratio {:.2}",
            new * scale,
            old * scale,
            old / new
        );
        assert!(old / new >= 2.0, "N = {n}: {old:e} / {new:e}");
        centre.push(new);
    }
    let order = (centre[1] / centre[2]).log2();
    eprintln!("order of the centre cubic from N = 100 to 200: {order:.3}");
    assert!((1.7..=2.3).contains(&order), "order {order}");
}
