//! The defects of the command line that a review found, each checked where it showed: the
//! binary's messages, defaults and files, and the library behind it.

use crate::sweep_common::{poro, poro_ok};
use approx::assert_relative_eq;
use mol_time::cycles::CycleStop;
use poro_cli::plan::Plan;
use poro_cli::run::run;
use poro_cli::scenario::ScenarioFile;
use poroelastic::simulation::{PeriodicMethod, RunSettings};
use poroelastic::{Parameters, PoroError, StandardConstitutive};

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn a_toml_syntax_error_names_the_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.toml"),
        "phi0 = 0.5\nperiod = \"0.3pi\n",
    )
    .unwrap();
    let out = poro(&["run", "bad.toml", "--out", "x"], dir.path());
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    // Before: `poro: scenario file bad.toml: invalid basic string, expected "`.
    assert!(
        message.starts_with("poro: scenario file bad.toml: line 2, column "),
        "{message}"
    );
    assert!(message.contains("\n  2 | period = \"0.3pi\n"), "{message}");
    assert!(!dir.path().join("x").exists());
    // The same in a sweep file.
    std::fs::write(dir.path().join("sweep.toml"), "[grid]\namplitude = [0.1,\n").unwrap();
    let out = poro(&["sweep", "sweep.toml"], dir.path());
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).starts_with("poro: sweep file sweep.toml: line "),
        "{}",
        stderr(&out)
    );
}

#[test]
fn names_are_read_in_any_case_and_misspelt_ones_are_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let quick = [
        "--phi0",
        "0.5",
        "--amplitude",
        "0.05",
        "--n",
        "16",
        "--cycles",
        "1",
        "--samples",
        "5",
        "--rtol",
        "1e-6",
        "--atol",
        "1e-8",
    ];
    let mut args = vec![
        "run",
        "--elasticity",
        "Hencky",
        "--permeability",
        "Kozeny-Carman",
    ];
    args.extend(quick);
    args.extend(["--integrator", "BDF", "--out", "out"]);
    poro_ok(&args, dir.path());
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["parameters"]["elasticity"], "hencky");
    assert_eq!(summary["parameters"]["permeability"], "kozeny-carman");
    assert_eq!(summary["parameters"]["integrator"], "bdf");
    // Before: `chebychev` (any word but `chebyshev`) ran finite volumes.
    let out = poro(
        &["run", "--discretisation", "chebychev", "--out", "cheb"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains(
            "parameter `discretisation` = chebychev is out of range: allowed one of chebyshev, \
             finite-volume"
        ),
        "{}",
        stderr(&out)
    );
    std::fs::write(
        dir.path().join("s.toml"),
        "discretisation = \"chebychev\"\n",
    )
    .unwrap();
    let out = poro(&["run", "s.toml", "--out", "cheb"], dir.path());
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).starts_with(
            "poro: scenario file s.toml: line 1, column 18: parameter `discretisation` = \
             chebychev is out of range: allowed one of chebyshev, finite-volume"
        ),
        "{}",
        stderr(&out)
    );
    assert!(!dir.path().join("cheb").exists());
}

#[test]
fn shooting_with_a_fixed_number_of_cycles_names_the_setting_not_nan() {
    let parameters = Parameters::new(0.75, 0.2, 0.3 * std::f64::consts::PI).unwrap();
    let settings = RunSettings {
        stop: CycleStop::Fixed(2),
        periodic: PeriodicMethod::Shooting,
        ..RunSettings::recommended(parameters)
    };
    let laws = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
    let error = poroelastic::simulation::run(laws, parameters.loading(), &settings).unwrap_err();
    // Before: `run setting periodic = NaN is outside its allowed range …`.
    assert!(
        matches!(error, PoroError::ShootingWithFixedCycles { cycles: 2 }),
        "{error}"
    );
    assert!(!error.to_string().contains("NaN"), "{error}");
    // The command line refuses it as bad input.
    let dir = tempfile::tempdir().unwrap();
    let out = poro(
        &[
            "run",
            "--periodic",
            "shooting",
            "--cycles",
            "2",
            "--out",
            "x",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).starts_with("poro: parameter `periodic` = shooting is out of range"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_sweep_without_out_writes_to_poro_sweep() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("s.toml"),
        "[base]\nphi0 = 0.5\nn = 16\ncycles = 1\nsamples = 5\nrtol = 1e-6\natol = 1e-8\n\
         [grid]\namplitude = [0.01, 0.02]\n",
    )
    .unwrap();
    // Before: `error: the following required arguments were not provided: --out <OUT>`.
    poro_ok(&["sweep", "s.toml"], dir.path());
    let csv = std::fs::read_to_string(dir.path().join("poro-sweep/sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3);
}

#[test]
fn summary_json_spells_lu_factorisations_and_keeps_the_old_key() {
    let dir = tempfile::tempdir().unwrap();
    poro_ok(
        &[
            "run",
            "--phi0",
            "0.5",
            "--amplitude",
            "0.05",
            "--n",
            "16",
            "--cycles",
            "1",
            "--samples",
            "5",
            "--out",
            "out",
        ],
        dir.path(),
    );
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap(),
    )
    .unwrap();
    let stats = &summary["stats"];
    let lu = stats["lu_factorisations"].as_u64().unwrap();
    assert!(lu > 0);
    assert_eq!(stats["factorizations"].as_u64(), Some(lu));
}

#[test]
fn help_says_what_the_amplitude_is() {
    let dir = tempfile::tempdir().unwrap();
    let out = poro_ok(&["run", "--help"], dir.path());
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(help.contains("peak compression"), "{help}");
    assert!(help.contains("a(t) = (A/2)(1 − cos 2πt/T)"), "{help}");
}

#[test]
fn the_library_runs_a_scenario_to_its_energy_balance() {
    // Figure-2 laws at φ0 = 0.5, A = 0.05, T = 0.3π on degree 24, to the periodic regime: the
    // piston work per cycle equals the Darcy dissipation (docs/model.md), to the periodic
    // tolerance and the trapezoidal rule's spectral accuracy.
    let scenario = ScenarioFile::from_toml(
        "inline",
        "phi0 = 0.5\namplitude = 0.05\nn = 24\nrtol = 1e-9\natol = 1e-11\nsamples = 65",
    )
    .unwrap()
    .resolve()
    .unwrap();
    let result = run(&scenario, &Plan::new(&scenario).unwrap()).unwrap();
    assert!(result.model.converged);
    assert_eq!(result.scenario.n, 24);
    let energy = result.model.energy;
    assert!(energy.work_per_cycle > 0.0);
    assert_relative_eq!(
        energy.work_per_cycle,
        energy.dissipation_per_cycle,
        max_relative = 1e-6
    );
}
