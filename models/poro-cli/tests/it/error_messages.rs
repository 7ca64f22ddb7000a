//! Each error message documented in `docs/cli.md` and `docs/stability.md` appears for its
//! cause: bad input (exit 2, parameter, value and range, nothing written), a refused porosity
//! (exit 3, the time and the refused value), unwritable outputs (exit 1), and the advice of
//! `poroelastic::diagnosis::failure_advice` for pores closing at the piston, a layer stretched
//! beyond the law's positive diffusivity, an under-resolved boundary layer and an exhausted
//! step budget, and the second integrator's confirmation of `poroelastic::diagnosis`.

use mol_time::cycles::CycleStop;
use mol_time::SolverError;
use poroelastic::diagnosis::failure_advice;
use poroelastic::simulation::{run, Grid, PeriodicMethod, RunSettings};
use poroelastic::{Parameters, PoroError, StandardConstitutive};
use std::f64::consts::PI;
use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bad_input_names_the_parameter_its_value_and_the_range() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            vec!["--phi0", "1.2"],
            "poro: parameter `phi0` = 1.2 is out of range: allowed (0, 1)",
        ),
        (
            vec!["--phi0", "0.5", "--amplitude", "0.6"],
            "poro: parameter `amplitude` = 0.6 is out of range: allowed (0, phi0 = 0.5): A >= \
             phi0 closes the pores",
        ),
        (
            vec!["--n", "2"],
            "poro: parameter `n` = 2 is out of range: allowed [4, 4096] for chebyshev",
        ),
        (
            vec!["--period", "1e9"],
            "poro: parameter `period` = 1000000000 is out of range: allowed [1e-8, 1e8] \
             (dimensionless, T_pe units)",
        ),
    ];
    for (options, expected) in cases {
        let out = dir.path().join("out");
        let mut args = vec!["run"];
        args.extend(options.iter());
        args.extend(["--out", out.to_str().unwrap()]);
        let (code, stderr) = poro(&args, dir.path());
        assert_eq!(code, Some(2), "{options:?}");
        assert_eq!(stderr.trim_end(), expected);
        assert!(!out.exists(), "{options:?} wrote outputs");
    }
}

/// φ0 = 0.75, A = 0.1, T = 0.001π: the pores close at the piston within the first cycle
/// (`docs/model-defaults.md`, "Cases without a solution"), at t ≈ 3.3e-4 (t/T ≈ 0.10).
const CLOSING: [&str; 10] = [
    "--phi0",
    "0.75",
    "--amplitude",
    "0.1",
    "--period",
    "0.001pi",
    "--cycles",
    "1",
    "--n",
    "32",
];

#[test]
fn refused_porosity_exits_3_with_the_time_and_the_value() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec!["run"];
    args.extend(CLOSING);
    args.extend(["--out", out.to_str().unwrap()]);
    let (code, stderr) = poro(&args, dir.path());
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.starts_with("poro: numerical failure: time integration: step size "),
        "{stderr}"
    );
    assert!(stderr.contains(" at t = 0.000326"), "{stderr}");
    assert!(
        stderr.contains(
            "while the right-hand side kept refusing the state: state refused at \
                         component 0: value -0.0"
        ),
        "{stderr}"
    );
    assert!(stderr.contains("(porosity must stay in (0, 1) with a positive diffusivity"));
    assert!(!out.exists());
}

#[test]
fn poro_run_appends_what_to_change() {
    // The same failure as above: `poro run` appends `diagnosis::failure_advice`, which names the
    // refused porosity (negative: the pores close), its cycle (t/T ≈ 0.10) and the change.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec!["run"];
    args.extend(CLOSING);
    args.extend(["--out", out.to_str().unwrap()]);
    let (code, stderr) = poro(&args, dir.path());
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.contains(
            "; started from rest, the porosity at the piston reaches 0 during the first \
             compression (φ = -"
        ),
        "{stderr}"
    );
    assert!(stderr.contains("(cycle 0.10)"), "{stderr}");
    assert!(
        stderr.contains(
            "ramp the amplitude up (ramp_cycles), or reduce A or lengthen T (`poro limits` maps \
             the amplitudes these laws admit)"
        ),
        "{stderr}"
    );
    // The limits of its period follow, computed by `poro limits`' search within
    // `QUOTE_SECONDS` (about 3 s here; on a machine loaded beyond that, the command that
    // computes them).
    let computed = stderr
        .contains("; at T = 3.1416e-3 with these laws and numerics a run from rest keeps")
        && stderr
            .trim_end()
            .ends_with("`poro limits` maps every period)");
    let deferred = stderr.trim_end().ends_with(
        "the largest admissible amplitude at T = 3.1416e-3 was not found within 10 s: `poro \
         limits --periods 0.0031415926535897933` computes it",
    );
    assert!(computed || deferred, "{stderr}");
    assert!(!out.exists());
}

#[test]
fn a_wall_clock_budget_ends_the_run_with_the_time_reached() {
    // A budget of 1 ns is over before the first step (building the model alone takes
    // longer), so the run stops at its start, t = 0, exit 3, nothing written; a budget that is
    // not positive is bad input (exit 2).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let args = [
        "run",
        "--cycles",
        "2",
        "--n",
        "16",
        "--max-seconds",
        "1e-9",
        "--out",
        out.to_str().unwrap(),
    ];
    let (code, stderr) = poro(&args, dir.path());
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.starts_with(
            "poro: numerical failure: time integration: wall-clock budget of 0.000000001 s \
             exhausted at t = 0; the wall-clock budget (0.000000001 s) ran out at t = 0.0000e0 \
             (cycle 0.00); raise max-seconds"
        ),
        "{stderr}"
    );
    assert!(!out.exists());
    let (code, stderr) = poro(&["run", "--max-seconds", "0"], dir.path());
    assert_eq!(code, Some(2), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "poro: parameter `max-seconds` = 0 is out of range: allowed (0, inf)"
    );
}

#[test]
fn a_generous_wall_clock_budget_changes_nothing() {
    // 2 cycles at T = 0.3π, degree 16, take well under a second; with a budget of an hour the
    // run must complete (the budget is only a bound, not a change of numerics).
    let s = settings(0.75, 0.2, 0.3 * PI, Grid::Chebyshev(16));
    let c = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
    let free = run(c, s.parameters.loading(), &s).unwrap();
    let bounded = RunSettings {
        max_seconds: Some(3600.0),
        ..s.clone()
    };
    let timed = run(c, bounded.parameters.loading(), &bounded).unwrap();
    assert_eq!(
        free.samples.last().unwrap().piston.phi,
        timed.samples.last().unwrap().piston.phi
    );
}

#[test]
fn the_wall_clock_budget_bounds_shooting_too() {
    // φ0 = 0.75, A = 0.001, T = 1e-4π (a case with a solution) by Newton–Krylov shooting at
    // the default degree 198 takes 0.74 s in a release build; a 50 ms budget must end it with
    // the typed error, checked inside the steps of every period integration and before every
    // GMRES product.
    let t = 1e-4 * PI;
    let mut s = settings(0.75, 0.001, t, Grid::Chebyshev(198));
    s.periodic = PeriodicMethod::Shooting;
    s.stop = CycleStop::Periodic {
        tolerance: 3e-6 * t,
        max_cycles: 10_000,
    };
    s.max_seconds = Some(0.05);
    let c = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
    match run(c, s.parameters.loading(), &s) {
        Err(PoroError::Integration(SolverError::WallClock {
            t: reached,
            seconds,
        })) => {
            assert_eq!(seconds, 0.05);
            assert!(reached.is_finite() && reached >= 0.0, "{reached}");
        }
        other => panic!(
            "expected the wall-clock error, got {:?}",
            other.map(|r| r.cycles)
        ),
    }
}

#[test]
fn unwritable_outputs_exit_1() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "not a directory").unwrap();
    let out = file.join("out");
    let args = [
        "run",
        "--period",
        "100pi",
        "--cycles",
        "1",
        "--n",
        "8",
        "--out",
        out.to_str().unwrap(),
    ];
    let (code, stderr) = poro(&args, dir.path());
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.starts_with("poro: cannot write outputs: "),
        "{stderr}"
    );
}

fn settings(phi0: f64, a: f64, t: f64, grid: Grid) -> RunSettings {
    let mut s = RunSettings::recommended(Parameters::new(phi0, a, t).unwrap());
    s.grid = grid;
    s.stop = mol_time::cycles::CycleStop::Fixed(1);
    s
}

fn failure(s: &RunSettings, elasticity: &str, permeability: &str) -> PoroError {
    let c =
        StandardConstitutive::from_names(elasticity, permeability, s.parameters.phi0()).unwrap();
    run(c, s.parameters.loading(), s).unwrap_err()
}

#[test]
fn pores_closing_is_named_with_what_to_change() {
    let s = settings(0.75, 0.1, 0.001 * PI, Grid::Chebyshev(32));
    let advice = failure_advice(&s, &failure(&s, "hencky", "kozeny-carman"));
    assert!(
        advice.starts_with(
            "started from rest, the porosity at the piston reaches 0 during the first \
             compression (φ = -"
        ),
        "{advice}"
    );
    assert!(advice.contains("(cycle 0.10)"), "{advice}");
    assert!(
        advice.ends_with(
            "A periodic state with φ > 0 may still exist at A = 0.1, T = 3.1416e-3, since the \
             first compression is harsher than the periodic regime: ramp the amplitude up \
             (ramp_cycles), or reduce A or lengthen T (`poro limits` maps the amplitudes these \
             laws admit)"
        ),
        "{advice}"
    );
}

#[test]
fn stretching_beyond_the_hencky_limit_is_named() {
    // φ0 = 0.9, A = 0.05, T = 1e-4π, constant permeability: the compression passes, the
    // tension takes the piston to Hencky's limit φ_e = 1 − 0.1/e = 0.96321 (J = e).
    let s = settings(0.9, 0.05, 1e-4 * PI, Grid::Chebyshev(64));
    let advice = failure_advice(&s, &failure(&s, "hencky", "constant"));
    assert!(
        advice.starts_with("the layer at the piston is stretched to φ = 0.9632 at t = "),
        "{advice}"
    );
    assert!(
        advice.ends_with(
            "beyond where the diffusivity of these laws is positive: reduce A, \
                          lengthen T or use another elasticity law"
        ),
        "{advice}"
    );
}

#[test]
fn a_vanishing_solid_fraction_is_named() {
    // φ0 = 0.9, A = 0.2, T = 0.01π, linear elasticity, power-law permeability: in unloading the
    // piston porosity reaches 1 (stress map case, quick 37) at t/T ≈ 0.8.
    let s = settings(0.9, 0.2, 0.01 * PI, Grid::Chebyshev(48));
    let advice = failure_advice(&s, &failure(&s, "linear", "power-law"));
    assert!(
        advice.starts_with("the solid fraction vanishes at the piston (φ = 1"),
        "{advice}"
    );
    assert!(advice.ends_with("reduce A or lengthen T"), "{advice}");
}

#[test]
fn an_unresolved_layer_and_a_step_budget_are_named() {
    // The text for a step-size failure without a refused state: at T = 1e-4π the layer
    // √T = 0.0177 holds 5 nodes of degree 48 (see `defaults::points_in_layer`).
    let s = settings(0.5, 0.01, 1e-4 * PI, Grid::Chebyshev(48));
    let newton = PoroError::Integration(SolverError::NewtonFailure {
        t: 1e-5,
        h: 1e-9,
        failures: 20,
    });
    assert_eq!(
        failure_advice(&s, &newton),
        "boundary layer of width ~√T = 0.018 is resolved by 5 points; use n ≥ 96 or the clustered \
         finite-volume grid (if a finer grid fails at the same time, the solution itself breaks \
         down there: the pores close at the piston)"
    );
    let budget = PoroError::Integration(SolverError::TooManySteps {
        t: 1.0,
        max_steps: 1000,
    });
    assert!(failure_advice(&s, &budget).starts_with("the step budget (1000 steps) ran out"));
    // A real step budget: 1000 steps cannot cover the 20 cycles asked for.
    let mut short = settings(0.75, 0.2, 0.3 * PI, Grid::Chebyshev(16));
    short.options.max_steps = 100;
    short.stop = mol_time::cycles::CycleStop::Fixed(20);
    let e = failure(&short, "hencky", "kozeny-carman");
    assert!(
        e.to_string()
            .starts_with("time integration: step budget of 100 steps exhausted"),
        "{e}"
    );
    assert!(failure_advice(&short, &e).starts_with("the step budget (100 steps) ran out"));
}

#[test]
fn a_failure_of_a_well_resolved_layer_is_not_blamed_on_resolution() {
    // Stability-map case 168: φ0 = 0.75, A = 0.2, T = 1e-4π (linear piston strain 20),
    // linear/Kozeny–Carman, default degree 198 (17 nodes within √T = 0.0177 of the piston),
    // SDIRK: the step size collapses at cycle ≈ 0.02 without a refused state.
    let mut s = settings(0.75, 0.2, 1e-4 * PI, Grid::Chebyshev(198));
    s.method = mol_time::Method::from_name("sdirk").unwrap();
    let e = failure(&s, "linear", "kozeny-carman");
    assert!(
        matches!(
            e,
            PoroError::Integration(SolverError::StepSizeTooSmall {
                last_refusal: None,
                ..
            })
        ),
        "{e}"
    );
    let advice = failure_advice(&s, &e);
    assert!(
        advice.starts_with(
            "boundary layer of width ~√T = 0.018 is resolved by 17 points, so a finer grid will \
             not help: the solution breaks down at t = "
        ),
        "{advice}"
    );
    assert!(
        advice.ends_with(
            "without a refused state, as the layer steepens; at A = 0.2 and T = 3.1416e-4 the \
             pores most likely close at the piston: reduce A or lengthen T (another integrator \
             may report the refused porosity)"
        ),
        "{advice}"
    );
    // `poro run` asks BDF (`poroelastic::diagnosis`), which refuses the closed pores.
    let dir = tempfile::tempdir().unwrap();
    let (code, stderr) = poro(
        &[
            "run",
            "--phi0",
            "0.75",
            "--amplitude",
            "0.2",
            "--period",
            "1e-4pi",
            "--elasticity",
            "linear",
            "--integrator",
            "sdirk",
            "--out",
            "out",
        ],
        dir.path(),
    );
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.contains(
            "without a refused state; the bdf integrator, rerun with the same settings, refuses \
             the state there: started from rest, the porosity at the piston reaches 0 \
             during the first compression (φ = -"
        ),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
}

#[test]
fn a_run_out_of_cycles_is_named() {
    // T = 0.01π decays by e^(−π³·0.01) = e^(−0.310) = 0.7334 per cycle: 3 cycles cannot reach 1e-12.
    let advice = poroelastic::diagnosis::not_periodic_advice(3, 2.5e-4, 1e-12, 0.01 * PI);
    assert_eq!(
        advice,
        "not periodic after 3 cycles (cycle-to-cycle RMS 2.50e-4 > 1.00e-12): the transient \
         decays by about e^(-π²T) = 7.334e-1 per cycle; raise max_cycles, use the periodic \
         shooting method, or (if the RMS has stopped decreasing) loosen periodic_tol to above \
         the integrator's cycle-to-cycle noise"
    );
}
