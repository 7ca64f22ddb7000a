//! The two ways past a start-up breakdown: a ramped loading (`Ramped`) and continuation in the
//! amplitude (`continue_in_amplitude`).
//!
//! - Where a start from rest succeeds, the ramped run and the continuation reach the same
//!   periodic cycle as the plain run: the periodic state does not depend on how it was
//!   reached. Bound: each run stops at a cycle-to-cycle difference δ below its tolerance, so
//!   lies about δ/(1 − μ) from the periodic state, μ ≈ e^{−π²T} the slowest multiplier
//!   (`shooting_brute_force.rs`); twice the sum of both, plus rtol for the integration errors.
//! - At φ0 = 0.75, A = 0.03, T = 0.001π a start from rest closes the pores at the piston in
//!   the first compression (t/T ≈ 0.23), but the continuation reaches a periodic state with
//!   φ > 0: it is periodic (one more plain cycle from its start differs from it by less than
//!   the tolerance's bound) and conserves mass to round-off.

use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use poroelastic::simulation::{
    continue_in_amplitude, is_breakdown, run, run_from, ContinuationSettings, Outputs,
    PeriodicMethod, RunResult, RunSettings,
};
use poroelastic::{Parameters, Ramped, StandardConstitutive};
use std::f64::consts::PI;

const PHI0: f64 = 0.75;

fn constitutive() -> StandardConstitutive {
    StandardConstitutive::from_names("hencky", "kozeny-carman", PHI0).unwrap()
}

fn settings(amplitude: f64, period: f64, periodic: PeriodicMethod) -> RunSettings {
    let mut s = RunSettings::recommended(Parameters::new(PHI0, amplitude, period).unwrap());
    s.outputs = Outputs {
        profiles: false,
        ..Outputs::default()
    };
    s.samples = 41;
    s.periodic = periodic;
    s
}

fn piston(r: &RunResult) -> Vec<f64> {
    r.samples.iter().map(|s| s.piston.phi).collect()
}

fn tolerance(s: &RunSettings) -> f64 {
    match s.stop {
        CycleStop::Periodic { tolerance, .. } => tolerance,
        CycleStop::Fixed(_) => unreachable!("runs until periodic"),
    }
}

/// The bound of the module documentation for two runs that stopped at `δ1`, `δ2`.
fn bound(d1: f64, d2: f64, period: f64, rtol: f64) -> f64 {
    let mu = (-PI * PI * period).exp();
    2.0 * (d1 + d2) / (1.0 - mu) + rtol
}

#[test]
fn a_ramped_run_reaches_the_periodic_state_of_a_run_from_rest() {
    let period = 0.1 * PI;
    let s = settings(0.1, period, PeriodicMethod::Transient);
    let params = s.parameters;
    let plain = run(constitutive(), params.loading(), &s).unwrap();
    let ramped = run(constitutive(), Ramped::over_cycles(params.loading(), 5), &s).unwrap();
    assert_eq!(ramped.ramp_cycles, 5);
    assert!(ramped.converged && plain.converged);
    assert!(ramped.cycles > 5);
    let d = rms_relative(&piston(&ramped), &piston(&plain)).unwrap();
    let allowed = bound(plain.periodic_rms, ramped.periodic_rms, period, 1e-8);
    assert!(d < allowed, "ramped vs from rest: {d:e} > {allowed:e}");
    // The samples of the last cycle lie after the ramp, in the periodic stage.
    assert!(ramped.samples[0].t >= 5.0 * period - 1e-12);
    assert!(ramped.mass_error < 1e-13, "{:e}", ramped.mass_error);
}

#[test]
fn continuation_agrees_with_shooting_from_rest_where_both_work() {
    let period = 0.01 * PI;
    let s = settings(0.05, period, PeriodicMethod::Shooting);
    let direct = run(constitutive(), s.parameters.loading(), &s).unwrap();
    let cont = continue_in_amplitude(
        constitutive(),
        &s,
        0.05,
        &ContinuationSettings::starting_at(0.01),
    )
    .unwrap();
    assert!(cont.reached_target());
    assert_eq!(cont.reached, 0.05);
    assert!(cont.steps.len() >= 3, "{:?}", cont.steps);
    let d = rms_relative(&piston(&cont.result), &piston(&direct)).unwrap();
    let allowed = bound(direct.periodic_rms, cont.result.periodic_rms, period, 1e-8);
    assert!(d < allowed, "continuation vs direct: {d:e} > {allowed:e}");
}

#[test]
fn continuation_finds_a_periodic_state_that_a_start_from_rest_cannot_reach() {
    let (amplitude, period) = (0.03, 0.001 * PI);
    let s = settings(amplitude, period, PeriodicMethod::Shooting);
    let from_rest = run(constitutive(), s.parameters.loading(), &s).unwrap_err();
    assert!(is_breakdown(&from_rest), "{from_rest}");
    let cont = continue_in_amplitude(
        constitutive(),
        &s,
        amplitude,
        &ContinuationSettings::starting_at(amplitude / 4.0),
    )
    .unwrap();
    assert!(cont.reached_target(), "{:?}", cont.steps);
    let r = &cont.result;
    assert!(r.converged);
    let phi_min = piston(r).into_iter().fold(1.0, f64::min);
    assert!(phi_min > 0.1, "φ_min = {phi_min}");
    assert!(r.mass_error < 1e-13, "{:e}", r.mass_error);
    // Periodic: two plain cycles from its start differ by less than the tolerance's bound
    // (the second cycle against the first).
    let check = RunSettings {
        periodic: PeriodicMethod::Transient,
        stop: CycleStop::Fixed(2),
        ..s.clone()
    };
    let again = run_from(
        constitutive(),
        s.parameters.loading(),
        &check,
        Some(&r.start_state),
    )
    .unwrap();
    let allowed = bound(tolerance(&s), 0.0, period, 1e-8);
    assert!(
        again.periodic_rms < allowed,
        "{:e} > {allowed:e}",
        again.periodic_rms
    );
    let d = rms_relative(&piston(&again), &piston(r)).unwrap();
    assert!(d < allowed, "{d:e} > {allowed:e}");
}

/// Above the largest amplitude of the periodic branch the continuation stops with a 1 %
/// bracket: at T = 0.02π the branch followed from A = 0.05 ends near A = 0.122, where its
/// piston porosity has fallen steeply (to ≈ 0.2 from 0.5 at A = 0.1).
#[test]
fn continuation_brackets_the_end_of_the_periodic_branch() {
    let period = 0.02 * PI;
    let s = settings(0.14, period, PeriodicMethod::Shooting);
    let cont = continue_in_amplitude(
        constitutive(),
        &s,
        0.14,
        &ContinuationSettings::starting_at(0.05),
    )
    .unwrap();
    assert!(!cont.reached_target());
    let failed = cont.failed_above.unwrap();
    assert!(
        failed / cont.reached <= 1.01 + 1e-12,
        "{failed} / {}",
        cont.reached
    );
    assert!((0.11..0.13).contains(&cont.reached), "{}", cont.reached);
}
