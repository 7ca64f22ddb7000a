//! Every layer swapped by one value: each integrator on each discretisation and formulation runs
//! the figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky, Kozeny–Carman) for two cycles and
//! reproduces the piston porosity φ(a, t) of a tight reference run.
//!
//! Expected agreement: Chebyshev of degree 32 is converged far below the tolerance (the error
//! of collocation decays geometrically in N for a smooth solution, and the transient of two
//! cycles is smooth),
//! so Chebyshev runs at rtol 1e-9 agree with the reference to the time-integration error, a few
//! 1e-9 relative (bound 5e-8, i.e. 50 rtol, since global errors accumulate over ~800 steps).
//! Finite volumes carry their second-order error in the reconstructed piston value, measured
//! against the same reference over these two cycles as 4.2e-6, 9.3e-7, 2.16e-7, 5.2e-8 at
//! N = 100…800 (ratios 4.5, 4.3, 4.2: constant ≈ 0.035 N⁻²): 2.2e-7 at N = 400, bound 4e-7.

use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options, METHOD_NAMES};
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunResult, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};

fn figure2(formulation: Formulation, grid: Grid, method: &str, rtol: f64) -> RunResult {
    let parameters = Parameters::figure2();
    let laws = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
    let settings = RunSettings {
        parameters,
        formulation,
        drainage: Drainage::Piston,
        grid,
        method: Method::from_name(method).unwrap(),
        options: Options::with_tolerances(rtol, rtol * 1e-2),
        stop: CycleStop::Fixed(2),
        samples: 41,
        outputs: Outputs {
            profiles: false,
            ..Outputs::default()
        },
        periodic: Default::default(),
        max_seconds: None,
    };
    run(laws, parameters.loading(), &settings).unwrap()
}

/// φ(a, t) at the samples.
fn piston_porosity(result: &RunResult) -> Vec<f64> {
    result.samples.iter().map(|s| s.piston.phi).collect()
}

#[test]
fn every_integrator_discretisation_and_formulation_agree() {
    let reference = figure2(Formulation::Eulerian, Grid::Chebyshev(48), "radau5", 1e-12);
    assert!(reference.mass_error < 1e-13);
    let cases = [
        (Formulation::Eulerian, Grid::Chebyshev(32), 5e-8),
        (Formulation::Eulerian, Grid::FiniteVolume(400), 4e-7),
        (Formulation::Lagrangian, Grid::FiniteVolume(400), 4e-7),
    ];
    for method in METHOD_NAMES {
        for (formulation, grid, bound) in cases {
            let result = figure2(formulation, grid, method, 1e-9);
            let d = rms_relative(&piston_porosity(&result), &piston_porosity(&reference)).unwrap();
            println!(
                "{method} {formulation:?} {grid:?}: RMS rel. diff {d:.2e}, {}",
                result.stats
            );
            assert!(d < bound, "{method} {formulation:?} {grid:?}: {d:e}");
            // The mass identity is a linear invariant of every integrator (to round-off).
            assert!(
                result.mass_error < 1e-12,
                "{method}: mass error {}",
                result.mass_error
            );
        }
    }
}
