//! `diagnosis::explain_failure`: a breakdown of a well-resolved layer without a refused state
//! is rerun with a second integrator, whose finding replaces the "most likely" of the advice.

use mol_time::cycles::CycleStop;
use mol_time::sdirk::SdirkOptions;
use mol_time::{Method, SolverError};
use poroelastic::diagnosis::explain_failure;
use poroelastic::simulation::{run, Grid, RunSettings};
use poroelastic::{Parameters, PoroError, StandardConstitutive};
use std::f64::consts::PI;

fn sdirk_settings(phi0: f64, a: f64, t: f64, grid: Grid, sdirk: SdirkOptions) -> RunSettings {
    let mut s = RunSettings::recommended(Parameters::new(phi0, a, t).unwrap());
    s.grid = grid;
    s.stop = CycleStop::Fixed(1);
    s.method = Method::Sdirk(sdirk);
    s
}

fn laws(elasticity: &str, permeability: &str, phi0: f64) -> StandardConstitutive {
    StandardConstitutive::from_names(elasticity, permeability, phi0).unwrap()
}

/// Figure-2 parameters (φ0 = 0.75, A = 0.2, T = 0.3π), which every integrator solves, with
/// an SDIRK whose Newton iteration may take one iteration and must reach κ = 1e-300: it never
/// converges, and its step size collapses. The laws, the settings and the failure.
fn newton_cannot_converge() -> (StandardConstitutive, RunSettings, PoroError) {
    let mut sdirk = SdirkOptions::default();
    sdirk.newton.max_iterations = 1;
    sdirk.newton.kappa = Some(1e-300);
    let s = sdirk_settings(0.75, 0.2, 0.3 * PI, Grid::Chebyshev(48), sdirk);
    let c = laws("hencky", "kozeny-carman", 0.75);
    let e = run(c, s.parameters.loading(), &s).unwrap_err();
    (c, s, e)
}

fn unrefused(e: &PoroError) -> bool {
    matches!(
        e,
        PoroError::Integration(
            SolverError::StepSizeTooSmall {
                last_refusal: None,
                ..
            } | SolverError::NewtonFailure { .. }
        )
    )
}

#[test]
fn the_pore_closure_sdirk_cannot_see_is_confirmed_by_bdf() {
    // Stability-map case 168: φ0 = 0.75, A = 0.2, T = 1e-4π, linear/Kozeny–Carman, Chebyshev
    // degree 198 (17 nodes within √T of the piston). SDIRK's step size collapses at
    // t = 7.224e-6 without a refused state; BDF, rerun, refuses φ ≈ −2e-14 at the same time.
    let s = sdirk_settings(
        0.75,
        0.2,
        1e-4 * PI,
        Grid::Chebyshev(198),
        SdirkOptions::default(),
    );
    let c = laws("linear", "kozeny-carman", 0.75);
    let e = run(c, s.parameters.loading(), &s).unwrap_err();
    assert!(unrefused(&e), "{e}");
    let message = explain_failure(c, s.parameters.loading(), &s, &e, None);
    assert!(
        message.contains(
            "boundary layer of width ~√T = 0.018 is resolved by 17 points, so a finer grid will \
             not help: the solution breaks down at t = 7.224"
        ),
        "{message}"
    );
    assert!(
        message.contains(
            "without a refused state; the bdf integrator, rerun with the same settings, refuses \
             the state there: started from rest, the porosity at the piston reaches 0 \
             during the first compression (φ = -"
        ),
        "{message}"
    );
    // The refusal is at the SDIRK breakdown time (to the printed digits) and the change is
    // named.
    assert!(
        message.contains("refused at t = 7.2240e-6 (cycle 0.02))"),
        "{message}"
    );
    assert!(
        message.ends_with(
            "A periodic state with φ > 0 may still exist at A = 0.2, T = 3.1416e-4, since the \
             first compression is harsher than the periodic regime: ramp the amplitude up \
             (ramp_cycles), or reduce A or lengthen T (`poro limits` maps the amplitudes these \
             laws admit)"
        ),
        "{message}"
    );
    assert!(!message.contains("most likely"), "{message}");
}

#[test]
fn an_integrator_that_cannot_converge_is_told_to_make_way() {
    // BDF completes the run the crippled SDIRK cannot.
    let (c, s, e) = newton_cannot_converge();
    assert!(unrefused(&e), "{e}");
    let message = explain_failure(c, s.parameters.loading(), &s, &e, None);
    assert!(
        message.ends_with(
            "without a refused state, but the bdf integrator completes the same run: use \
             integrator = bdf"
        ),
        "{message}"
    );
}

#[test]
fn no_budget_left_means_no_rerun() {
    // The same failure as above with the wall-clock budget spent: the advice of
    // `defaults::failure_advice`, unconfirmed.
    let (c, s, e) = newton_cannot_converge();
    let message = explain_failure(c, s.parameters.loading(), &s, &e, Some(0.0));
    assert!(
        message.ends_with("(another integrator may report the refused porosity)"),
        "{message}"
    );
    assert!(message.starts_with(&e.to_string()), "{message}");
}
