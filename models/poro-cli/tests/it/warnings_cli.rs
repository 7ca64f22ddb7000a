//! Physically meaningless results are flagged: `summary.json` `warnings` and `warning:` lines
//! on standard error (`poroelastic::diagnosis::warnings`, docs/cli.md "Warnings").

use super::sweep_common::poro_ok;

fn summary(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn piston_porosities(dir: &std::path::Path) -> Vec<f64> {
    let mut reader = csv::Reader::from_path(dir.join("cycle.csv")).unwrap();
    reader
        .records()
        .map(|r| r.unwrap()[2].parse().unwrap())
        .collect()
}

#[test]
fn a_linearised_run_outside_its_regime_warns_with_the_value_and_a_normal_run_does_not() {
    let dir = tempfile::tempdir().unwrap();
    let out = poro_ok(
        &[
            "run",
            "--phi0",
            "0.8",
            "--amplitude",
            "0.05",
            "--period",
            "5e-4",
            "--formulation",
            "linearised",
            "--outputs",
            "cycle",
            "--out",
            "lin",
        ],
        dir.path(),
    );
    let lin = dir.path().join("lin");
    let s = summary(&lin);
    let warnings = s["warnings"].as_array().unwrap();
    let kinds: Vec<&str> = warnings
        .iter()
        .map(|w| w["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["porosity_out_of_range", "small_strain"]);
    // The largest porosity of cycle.csv is at the piston, 1.3552 (above the bound 1).
    let phi = piston_porosities(&lin);
    let max = phi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = phi.iter().copied().fold(f64::INFINITY, f64::min);
    let w = &warnings[0];
    assert_eq!(w["value"].as_f64().unwrap(), max);
    assert!((max - 1.3552).abs() < 5e-5, "{max}");
    assert_eq!(w["bound"].as_f64(), Some(1.0));
    assert_eq!(w["X"].as_f64(), Some(0.0));
    assert_eq!(w["file"].as_str(), Some("cycle.csv"));
    // The strain ψ = (φ0 − φ)/(1 − φ0) is worst at the largest |φ − φ0|: the piston's
    // smallest porosity 0.2348, ψ = (0.8 − 0.2348)/0.2 = 2.826 against the bound 0.05.
    let strain = warnings[1]["value"].as_f64().unwrap();
    let worst = if (max - 0.8).abs() > (0.8 - min).abs() {
        max
    } else {
        min
    };
    assert!((strain - (0.8 - worst) / 0.2).abs() < 1e-12, "{strain}");
    assert!((strain - 2.826).abs() < 5e-4, "{strain}");
    assert_eq!(warnings[1]["bound"].as_f64(), Some(0.05));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let printed: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("warning: "))
        .collect();
    assert_eq!(printed.len(), 2, "{stderr}");
    assert!(
        printed[0].starts_with("warning: porosity φ = 1.3552 at X = 0 "),
        "{}",
        printed[0]
    );
    assert!(printed[0].contains("admissible range 0 < φ < 1"));
    assert!(printed[1].contains("small-strain bound |ψ| ≤ 0.05"));
    assert_eq!(
        format!("warning: {}", w["message"].as_str().unwrap()),
        printed[0]
    );

    // The figure-2 case (Eulerian, 0.63 < φ < 0.82 at the piston) has none.
    let out = poro_ok(
        &["run", "--outputs", "cycle", "--out", "normal"],
        dir.path(),
    );
    let normal = dir.path().join("normal");
    assert_eq!(summary(&normal)["warnings"], serde_json::json!([]));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning:"));
    let phi = piston_porosities(&normal);
    assert!(phi.iter().all(|&p| 0.0 < p && p < 1.0));
}
