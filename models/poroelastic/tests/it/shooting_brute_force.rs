//! Shooting (`--periodic shooting`) against the brute-force transient on the model:
//! the periodic cycle found by Newton–Krylov shooting equals the one reached by integrating
//! cycle after cycle from rest, to the tolerance, for every formulation and discretisation;
//! the mass identity holds at the start of the cycle; shooting spends ≥ 10× fewer period
//! integrations at T = 0.001π.
//!
//! **How close the two must be.** Both stop when two consecutive plain cycles differ by
//! `δ < tol` (RMS relative porosity). A cycle whose successor differs by `δ` lies about
//! `δ/(1 − μ)` from the periodic state, `μ` the slowest multiplier of the period map (the
//! transient's cycle-to-cycle ratio, `≈ e^{−π²T}` in the linear limit), so the two cycles
//! differ by at most `(δ_transient + δ_shooting)/(1 − μ)` plus the difference of their
//! integration errors (both at rtol 1e-8; measured ≤ 1e-10 here, allowed 1e-8). `μ` is the
//! largest of the transient's last three cycle-to-cycle ratios and of `e^{−π²T}` (the linear
//! problem's slowest multiplier; a single measured ratio can dip below it). The bound asserted
//! is twice that (the `δ/(1 − μ)` estimate assumes a single dominant mode).
//!
//! CI runs a representative subset (about 10 s); the full grid T ∈ {0.001π, 0.01π, 0.1π, π} ×
//! A ∈ {0.01, 0.2} × {Eulerian, Lagrangian, linearised} × {Chebyshev, finite volumes} is
//! `full_grid_of_periods_amplitudes_formulations_and_grids` (`--ignored`, ~40 s on 2 cores). At A = 0.2 and
//! T ≤ 0.01π the nonlinear model has no periodic state (the Kozeny–Carman layer closes its pores
//! at the piston during the first compression): there both methods must fail alike.

use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::defaults::default_periodic_tolerance;
use poroelastic::simulation::{
    run, Drainage, Formulation, Grid, Outputs, PeriodicMethod, RunResult, RunSettings,
};
use poroelastic::{Parameters, PoroError, StandardConstitutive};
use std::f64::consts::PI;

const PHI0: f64 = 0.75;
const RTOL: f64 = 1e-8;

#[derive(Clone, Copy, Debug)]
struct Case {
    amplitude: f64,
    period: f64,
    formulation: Formulation,
    grid: Grid,
    integrator: &'static str,
}

fn run_case(case: Case, periodic: PeriodicMethod) -> Result<RunResult, PoroError> {
    let parameters = Parameters::new(PHI0, case.amplitude, case.period).unwrap();
    let constitutive = StandardConstitutive::from_names("hencky", "kozeny-carman", PHI0).unwrap();
    let settings = RunSettings {
        parameters,
        formulation: case.formulation,
        drainage: Drainage::Piston,
        grid: case.grid,
        method: Method::from_name(case.integrator).unwrap(),
        options: Options::with_tolerances(RTOL, 1e-10),
        stop: CycleStop::Periodic {
            tolerance: default_periodic_tolerance(RTOL, case.period),
            max_cycles: 10_000,
        },
        samples: 21,
        outputs: Outputs {
            profiles: false,
            ..Outputs::default()
        },
        periodic,
        max_seconds: None,
    };
    run(constitutive, parameters.loading(), &settings)
}

/// Porosity at the piston and at the wall over the last cycle.
fn porosity_series(r: &RunResult) -> Vec<f64> {
    r.samples
        .iter()
        .flat_map(|s| [s.piston.phi, s.wall.phi])
        .collect()
}

/// Runs both methods and checks agreement, mass identity and the report; returns the period
/// integrations (shooting, transient).
fn compare(case: Case) -> (usize, usize) {
    let transient = run_case(case, PeriodicMethod::Transient).unwrap();
    let shooting = run_case(case, PeriodicMethod::Shooting).unwrap();
    assert!(transient.converged && shooting.converged, "{case:?}");
    let h = &transient.history;
    let measured = h
        .windows(2)
        .rev()
        .take(3)
        .map(|w| w[1] / w[0])
        .fold(0.0, f64::max);
    let ratio = measured.max((-PI * PI * case.period).exp()).min(0.999);
    let bound = 2.0 * (transient.periodic_rms + shooting.periodic_rms) / (1.0 - ratio) + RTOL;
    let d = rms_relative(&porosity_series(&shooting), &porosity_series(&transient)).unwrap();
    let (ps, pt) = (&shooting.periodic, &transient.periodic);
    eprintln!(
        "{case:?}: difference {d:.2e} (bound {bound:.2e}); shooting {} Newton, {} Krylov, {} \
         cycles; transient {} cycles; mass error {:.1e}",
        ps.newton_iterations,
        ps.krylov_iterations,
        ps.period_integrations,
        pt.period_integrations,
        shooting.mass_error
    );
    assert!(d < bound, "{case:?}: {d:e} >= {bound:e}");
    // Mass identity ∫φ dx = exact at the start of the cycle (and over it): the invariant is
    // kept to round-off by the bordered Newton step and the projection (sums of ~50 terms of
    // size ≤ 1: 1e-13 leaves a factor ~50 over the 2e-15 rounding).
    assert!(shooting.samples[0].mass_defect.abs() < 1e-13, "{case:?}");
    assert!(shooting.mass_error < 1e-13, "{case:?}");
    assert_eq!(ps.method, PeriodicMethod::Shooting);
    assert_eq!(pt.method, PeriodicMethod::Transient);
    assert_eq!((pt.newton_iterations, pt.krylov_iterations), (0, 0));
    assert_eq!(pt.period_integrations, transient.cycles);
    assert_eq!(ps.period_integrations, shooting.cycles);
    // Two cycles to start, two per Newton step (plus halvings and closing plain cycles).
    assert!(ps.period_integrations >= 2 + 2 * ps.newton_iterations);
    (ps.period_integrations, pt.period_integrations)
}

fn case(amplitude: f64, period: f64, formulation: Formulation, grid: Grid) -> Case {
    Case {
        amplitude,
        period,
        formulation,
        grid,
        integrator: "bdf",
    }
}

/// The target of docs/periodic.md: ≥ 10× fewer period integrations at T = 0.001π (measured 8 against
/// 295 at A = 0.01, degree 63).
#[test]
fn fast_loading_needs_ten_times_fewer_period_integrations() {
    let (shooting, transient) = compare(case(
        0.01,
        0.001 * PI,
        Formulation::Eulerian,
        Grid::Chebyshev(48),
    ));
    assert!(10 * shooting <= transient, "{shooting} vs {transient}");
}

#[test]
fn eulerian_chebyshev_matches_the_transient() {
    for (a, t) in [(0.01, 0.01 * PI), (0.2, 0.1 * PI), (0.01, PI), (0.2, PI)] {
        compare(case(a, t, Formulation::Eulerian, Grid::Chebyshev(48)));
    }
}

#[test]
fn lagrangian_and_finite_volumes_match_the_transient() {
    compare(case(
        0.2,
        0.1 * PI,
        Formulation::Lagrangian,
        Grid::Chebyshev(48),
    ));
    compare(case(
        0.01,
        0.01 * PI,
        Formulation::Lagrangian,
        Grid::FiniteVolume(100),
    ));
    compare(case(
        0.01,
        0.01 * PI,
        Formulation::Eulerian,
        Grid::FiniteVolumeClustered(100, 2.0),
    ));
}

#[test]
fn linearised_model_matches_the_transient() {
    compare(case(
        0.2,
        0.01 * PI,
        Formulation::Linearised,
        Grid::Chebyshev(48),
    ));
    compare(case(
        0.2,
        0.1 * PI,
        Formulation::Linearised,
        Grid::FiniteVolume(100),
    ));
}

#[test]
fn other_integrators_shoot_too() {
    for integrator in ["radau5", "sdirk"] {
        compare(Case {
            integrator,
            ..case(0.2, 0.1 * PI, Formulation::Eulerian, Grid::Chebyshev(32))
        });
    }
}

/// A fixed number of cycles cannot be shot; `auto` falls back to the transient there.
#[test]
fn shooting_needs_a_periodic_stop() {
    let parameters = Parameters::new(PHI0, 0.01, 0.001 * PI).unwrap();
    let constitutive = StandardConstitutive::from_names("hencky", "kozeny-carman", PHI0).unwrap();
    let mut settings = RunSettings::recommended(parameters);
    settings.grid = Grid::Chebyshev(16);
    settings.stop = CycleStop::Fixed(2);
    settings.outputs.profiles = false;
    settings.periodic = PeriodicMethod::Shooting;
    let err = run(constitutive, parameters.loading(), &settings).unwrap_err();
    assert!(err.to_string().contains("periodic"), "{err}");
    settings.periodic = PeriodicMethod::Auto;
    let r = run(constitutive, parameters.loading(), &settings).unwrap();
    assert_eq!(r.periodic.method, PeriodicMethod::Transient);
    assert_eq!(r.cycles, 2);
}

#[test]
#[ignore = "full grid, ~40 s; run with --ignored"]
fn full_grid_of_periods_amplitudes_formulations_and_grids() {
    for formulation in [
        Formulation::Eulerian,
        Formulation::Lagrangian,
        Formulation::Linearised,
    ] {
        for grid in [Grid::Chebyshev(64), Grid::FiniteVolume(200)] {
            for t in [0.001 * PI, 0.01 * PI, 0.1 * PI, PI] {
                for a in [0.01, 0.2] {
                    let c = case(a, t, formulation, grid);
                    match run_case(c, PeriodicMethod::Transient) {
                        Ok(_) => {
                            compare(c);
                        }
                        Err(e) => {
                            eprintln!("{c:?}: no periodic state ({e})");
                            assert!(run_case(c, PeriodicMethod::Shooting).is_err(), "{c:?}");
                        }
                    }
                }
            }
        }
    }
}
