//! `poro run --target-error E` picks a configuration from the measured front whose actual error
//! is within E: the figure-2 case is run through the binary with `--target-error 1e-6` (10
//! cycles from rest, the setting the front was measured in) and φ(a, t) of its `cycle.csv` is
//! compared with a tight reference computed here; and a target below the best measured error
//! is refused with exit code 2.

use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::simulation::{run, Formulation, Grid, Outputs, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};
use std::process::Command;

/// φ(a, t) at the 101 samples of the 10th cycle of the figure-2 case, Chebyshev degree `n`, BDF
/// at `rtol` (atol 1e-2·rtol).
fn reference(n: usize, rtol: f64) -> Vec<f64> {
    let parameters = Parameters::figure2();
    let settings = RunSettings {
        parameters,
        formulation: Formulation::Eulerian,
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
    let laws = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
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
