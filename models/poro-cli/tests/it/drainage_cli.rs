//! `poro run --drainage` (scenario key `drainage`): a base-drained creep run is recorded in
//! `summary.json` and settles on the piston-drained curve (the mirror image), a doubly drained
//! periodic run is recorded too, and an unknown drainage is exit 2 naming the key, the value
//! and the allowed names, writing nothing.

use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

fn summary(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The column `a` of `history.csv`.
fn settlement(out: &Path) -> Vec<f64> {
    std::fs::read_to_string(out.join("history.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect()
}

const CREEP: [&str; 19] = [
    "run",
    "--phi0",
    "0.5",
    "--control",
    "stress",
    "--waveform",
    "step",
    "--amplitude",
    "0.1",
    "--elasticity",
    "linear",
    "--discretisation",
    "finite-volume",
    "--n",
    "40",
    "--samples",
    "21",
    "--t-end",
    "2",
];

#[test]
fn a_wall_drained_creep_run_is_recorded_and_mirrors_the_piston_drained_one() {
    let dir = tempfile::tempdir().unwrap();
    for (drainage, out) in [("piston", "p"), ("wall", "w")] {
        let mut args = CREEP.to_vec();
        args.extend(["--drainage", drainage, "--out", out]);
        let result = poro(&args, dir.path());
        assert!(
            result.status.success(),
            "{drainage}: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        assert_eq!(
            summary(&dir.path().join(out))["parameters"]["drainage"],
            drainage
        );
    }
    let (piston, wall) = (
        settlement(&dir.path().join("p")),
        settlement(&dir.path().join("w")),
    );
    assert_eq!(piston.len(), 21);
    for (p, w) in piston.iter().zip(&wall) {
        // The same problem reflected X → 1 − X: equal up to round-off.
        assert!((p - w).abs() < 1e-14, "{p} vs {w}");
    }
    // Linear law: 1 − 1/J = −0.1 at equilibrium, a(∞) = 1 − 1/1.1; the default drainage is
    // the paper's.
    let exact = 1.0 - 1.0 / 1.1;
    let s = summary(&dir.path().join("w"));
    assert!((s["protocol"]["final_settlement"].as_f64().unwrap() - exact).abs() < 1e-15);
    let mut args = CREEP.to_vec();
    args.extend(["--out", "d"]);
    assert!(poro(&args, dir.path()).status.success());
    assert_eq!(
        summary(&dir.path().join("d"))["parameters"]["drainage"],
        "piston"
    );
}

#[test]
fn a_doubly_drained_periodic_run_from_a_scenario_file_is_recorded() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("both.toml"),
        "drainage = \"both\"\ncycles = 1\nperiodic = \"transient\"\nn = 16\nsamples = 11\n",
    )
    .unwrap();
    let result = poro(&["run", "both.toml", "--out", "out"], dir.path());
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    assert_eq!(
        summary(&dir.path().join("out"))["parameters"]["drainage"],
        "both"
    );
}

#[test]
fn an_unknown_drainage_exits_2_naming_the_allowed_values_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.toml"), "drainage = \"sideways\"\n").unwrap();
    let cases: [&[&str]; 2] = [
        &["run", "--drainage", "sideways", "--out", "out"],
        &["run", "bad.toml", "--out", "out"],
    ];
    for args in cases {
        let result = poro(args, dir.path());
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(
                "parameter `drainage` = sideways is out of range: allowed one of piston, wall, \
                 both"
            ),
            "{args:?}: {stderr}"
        );
        assert!(!dir.path().join("out").exists(), "{args:?} wrote out/");
    }
}
