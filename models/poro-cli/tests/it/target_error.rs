//! `poro run --target-error E` delivers an error within E: the figure-2 case and cases outside
//! the measured front (every elasticity × permeability pair, φ0, A and T spread) are run through
//! the binary (10 cycles from rest, the setting the front was measured in) and φ(a, t) of their
//! `cycle.csv` is compared with a converged reference computed here (itself checked against a
//! finer one); the reported `error_estimate` must be at most E and at least the actual error;
//! and a target below the best measured error is refused with exit code 2.

use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};
use std::process::Command;

/// φ(a, t) at the 101 samples of the 10th cycle of the figure-2 case, Chebyshev degree `n`, BDF
/// at `rtol` (atol 1e-2·rtol).
fn reference(n: usize, rtol: f64) -> Vec<f64> {
    let case = Case {
        elasticity: "hencky",
        permeability: "kozeny-carman",
        phi0: 0.75,
        amplitude: 0.2,
        period: 0.3 * std::f64::consts::PI,
        reference_n: 32,
    };
    case_reference(&case, n, rtol)
}

/// A scenario of the accuracy tests.
struct Case {
    elasticity: &'static str,
    permeability: &'static str,
    phi0: f64,
    amplitude: f64,
    period: f64,
    /// Chebyshev degree of the converged reference (checked against 1.4× that degree).
    reference_n: usize,
}

/// φ(a, t) at the 101 samples of the 10th cycle of `case`, Chebyshev degree `n`, BDF at `rtol`
/// (atol 1e-2·rtol).
fn case_reference(case: &Case, n: usize, rtol: f64) -> Vec<f64> {
    let parameters = Parameters::new(case.phi0, case.amplitude, case.period).unwrap();
    let settings = RunSettings {
        parameters,
        formulation: Formulation::Eulerian,
        drainage: Drainage::Piston,
        grid: Grid::Chebyshev(n),
        method: Method::Bdf(Default::default()),
        options: Options::with_tolerances(rtol, 1e-2 * rtol),
        stop: CycleStop::Fixed(10),
        samples: 101,
        outputs: Outputs {
            profiles: false,
            ..Outputs::default()
        },
        periodic: Default::default(),
        max_seconds: None,
    };
    let laws =
        StandardConstitutive::from_names(case.elasticity, case.permeability, case.phi0).unwrap();
    let result = run(laws, parameters.loading(), &settings).unwrap();
    result.samples.iter().map(|s| s.piston.phi).collect()
}

#[test]
fn the_picked_configuration_meets_the_target_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let result = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(["run", "--target-error", "1e-6", "--cycles", "10", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&result.stdout);
    assert_eq!(
        result.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&result.stderr)
    );
    assert!(stdout.contains("picked"), "{stdout}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let picked = &summary["parameters"];
    let csv = std::fs::read_to_string(out.join("cycle.csv")).unwrap();
    let phi: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();

    // The reference, and a check of its own accuracy: two resolutions and tolerances that the
    // harness measured at RMS errors of 7e-13 (N = 32, rtol 1e-11) and 4e-12 (N = 48, rtol
    // 1e-10) against Chebyshev 128 with Radau5 at 1e-12 must agree to 1e-10, four decades
    // below the target, so the comparison below measures the picked run's error alone.
    let tight = reference(32, 1e-11);
    let other = reference(48, 1e-10);
    let self_check = rms_relative(&other, &tight).unwrap();
    assert!(self_check < 1e-10, "reference self-check {self_check:e}");

    let error = rms_relative(&phi, &tight).unwrap();
    println!("picked {picked}: RMS relative error of φ(a, t) {error:e}");
    assert!(error <= 1e-6, "picked {picked}: error {error:e} > 1e-6");
}

#[test]
fn a_target_below_the_best_measured_error_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let result = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(["run", "--target-error", "1e-15", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(result.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(
        stderr.contains("`target-error`") && stderr.contains("best measured"),
        "{stderr}"
    );
    assert!(!out.exists());
}

/// φ(a, t) of `cycle.csv` in `out` and the `error_estimate` of `summary.json`.
fn written(out: &std::path::Path) -> (Vec<f64>, serde_json::Value) {
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(out.join("cycle.csv")).unwrap();
    let phi = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    (phi, summary["error_estimate"].clone())
}

/// Runs `case` with `--target-error target` and checks the achieved error against a converged
/// reference: Chebyshev `reference_n` at rtol 1e-10, checked against 1.4 × `reference_n` at
/// rtol 1e-11 to within target/100, so that the comparison measures the run's error alone.
fn assert_target_met(case: &Case, target: f64) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let period = case.period.to_string();
    let args = [
        ("--elasticity", case.elasticity.to_string()),
        ("--permeability", case.permeability.to_string()),
        ("--phi0", case.phi0.to_string()),
        ("--amplitude", case.amplitude.to_string()),
        ("--period", period),
        ("--target-error", target.to_string()),
        ("--cycles", "10".to_string()),
    ];
    let result = Command::new(env!("CARGO_BIN_EXE_poro"))
        .arg("run")
        .args(args.iter().flat_map(|(k, v)| [k.to_string(), v.clone()]))
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&result.stdout);
    assert_eq!(
        result.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let (phi, estimate) = written(&out);
    let reference = case_reference(case, case.reference_n, 1e-10);
    let finer = case_reference(case, case.reference_n * 7 / 5, 1e-11);
    let self_check = rms_relative(&reference, &finer).unwrap();
    assert!(
        self_check <= target / 100.0,
        "reference self-check {self_check:e}"
    );
    let error = rms_relative(&phi, &finer).unwrap();
    let value = estimate["value"].as_f64().unwrap();
    println!(
        "{} × {}, φ0 {}, A {}, T {}: error {error:.2e}, estimate {value:.2e}, {} runs",
        case.elasticity,
        case.permeability,
        case.phi0,
        case.amplitude,
        case.period,
        estimate["runs"]
    );
    assert!(error <= target, "{stdout}: error {error:e} > {target:e}");
    assert!(value <= target && estimate["met"] == true, "{estimate}");
    // The estimate is conservative (module documentation of `poro_cli::error_estimate`).
    assert!(
        error <= value,
        "error {error:e} above the estimate {value:e}"
    );
}

/// Cases outside the measured front (φ0 = 0.75 with A = 0.2, T = 0.3π; A = 0.1 with T = 0.03π
/// and 10π): one per elasticity law, each law with one permeability per test below.
fn cases(permeability: &'static str) -> Vec<Case> {
    let spread = [
        ("linear", 0.6, 0.1, 2.0),
        ("hencky", 0.65, 0.15, 1.5),
        ("neo-hookean", 0.7, 0.2, 1.0),
        ("log-neo-hookean", 0.8, 0.1, 0.7),
    ];
    spread
        .into_iter()
        .map(|(elasticity, phi0, amplitude, period)| Case {
            elasticity,
            permeability,
            phi0,
            amplitude,
            period,
            reference_n: 40,
        })
        .collect()
}

#[test]
fn the_target_is_met_off_the_front_with_kozeny_carman() {
    for case in cases("kozeny-carman") {
        assert_target_met(&case, 1e-6);
    }
}

#[test]
fn the_target_is_met_off_the_front_with_a_power_law() {
    for case in cases("power-law") {
        assert_target_met(&case, 1e-6);
    }
}

#[test]
fn the_target_is_met_off_the_front_with_constant_permeability() {
    for case in cases("constant") {
        assert_target_met(&case, 1e-7);
    }
}

/// The case where the nearest measured point (figure 2, T = 0.3π) misses most: T = 0.1π, whose
/// piston layer needs several refinements of the picked Chebyshev degree.
#[test]
fn the_target_is_met_at_a_period_three_times_shorter_than_measured() {
    let case = Case {
        elasticity: "hencky",
        permeability: "kozeny-carman",
        phi0: 0.75,
        amplitude: 0.2,
        period: 0.1 * std::f64::consts::PI,
        reference_n: 72,
    };
    assert_target_met(&case, 1e-6);
}
