//! `poro run` with a loading protocol: `history.csv` has the documented columns and rows (from
//! t = 0, at least `--samples`, plus the corners), `summary.json` records the protocol, and
//! bad protocol input exits 2 naming the parameter, writing nothing.

use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

fn rows(path: &Path) -> (String, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The creep run of `formulation` (`None`: the default), with `extra` arguments, in `dir/out`.
fn creep(dir: &Path, formulation: Option<&str>, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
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
        "--rtol",
        "1e-7",
        "--atol",
        "1e-9",
        "--samples",
        "21",
        "--out",
        "out",
    ];
    if let Some(f) = formulation {
        args.extend(["--formulation", f]);
    }
    args.extend(extra);
    poro(&args, dir)
}

#[test]
fn a_creep_run_writes_history_to_equilibrium_and_records_the_protocol() {
    for (given, used) in [(None, "lagrangian"), (Some("eulerian"), "eulerian")] {
        let dir = tempfile::tempdir().unwrap();
        let result = creep(dir.path(), given, &[]);
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(result.status.success(), "{used}: {stderr}");
        let out = dir.path().join("out");
        let (header, history) = rows(&out.join("history.csv"));
        assert_eq!(header, "t,a,phi_piston,sigma_piston,qf_piston,qf_mid");
        assert_eq!(history.len(), 21);
        assert_eq!(history[0][0], 0.0);
        // Linear law: 1 − 1/J = −0.1 at equilibrium, a(∞) = 1 − 1/1.1; the run ends within the
        // tolerance of it.
        let exact = 1.0 - 1.0 / 1.1;
        let last = history.last().unwrap();
        assert!(
            (last[1] - exact).abs() < 1e-7 * 1.0 + 1e-9,
            "{used}: {} vs {exact}",
            last[1]
        );
        for row in &history {
            // σ'(a, t) = −S on every row.
            assert!((row[3] + 0.1).abs() < 1e-12, "{used}: {row:?}");
        }
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(summary["protocol"]["control"], "stress");
        assert_eq!(summary["protocol"]["waveform"], "step");
        assert_eq!(summary["protocol"]["at_equilibrium"], true);
        assert_eq!(summary["parameters"]["formulation"], used);
        assert!((summary["protocol"]["final_settlement"].as_f64().unwrap() - exact).abs() < 1e-15);
        assert!(!out.join("cycle.csv").exists());
    }
}

/// An explicit Eulerian creep run (the piston a global unknown) agrees with the default
/// Lagrangian one on the same samples: the two 40-cell finite-volume discretisations (in x
/// and in X) differ at O(a(∞)/N²) = 5.7e-5; measured max |a_E − a_L| = 1.1e-5, and
/// |φ_E − φ_L| at the piston is zero (both Dirichlet: φ_S).
#[test]
fn an_eulerian_creep_run_agrees_with_the_lagrangian_one() {
    let history = |formulation| {
        let dir = tempfile::tempdir().unwrap();
        let result = creep(dir.path(), formulation, &["--t-end", "1"]);
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(0), "{formulation:?}: {stderr}");
        rows(&dir.path().join("out").join("history.csv")).1
    };
    let (e, l) = (history(Some("eulerian")), history(None));
    assert_eq!(e.len(), l.len());
    let mut worst: f64 = 0.0;
    for (x, y) in e.iter().zip(&l) {
        assert_eq!(x[0], y[0]);
        worst = worst.max((x[1] - y[1]).abs());
        assert!((x[2] - y[2]).abs() < 1e-15, "{x:?} vs {y:?}");
    }
    eprintln!("max |a_Eulerian − a_Lagrangian| = {worst:e}");
    assert!(worst < (1.0 - 1.0 / 1.1) / 1600.0, "{worst:e}");
}

#[test]
fn a_ramp_hold_and_a_table_sample_their_corners() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("load.csv"),
        "t,value\n0,0\n0.35,0.04\n0.75,0.05\n",
    )
    .unwrap();
    let common = [
        "--phi0",
        "0.5",
        "--n",
        "16",
        "--rtol",
        "1e-7",
        "--atol",
        "1e-9",
        "--samples",
        "11",
        "--t-end",
        "1",
    ];
    let cases: [(&[&str], &[f64]); 2] = [
        // A ramp of 0.2 in 0.25 closes the pores at the piston (a typed numerical failure).
        (
            &[
                "--waveform",
                "ramp-hold",
                "--ramp-time",
                "0.25",
                "--amplitude",
                "0.1",
            ],
            &[0.25],
        ),
        // Knots off the sample grid (0, 0.1, …, 1): a knot on it is that sample's row.
        (
            &["--waveform", "table", "--table", "load.csv"],
            &[0.35, 0.75],
        ),
    ];
    for (args, corners) in cases {
        let mut full = vec!["run"];
        full.extend(common);
        full.extend(args);
        full.extend(["--out", "out"]);
        let result = poro(&full, dir.path());
        assert!(
            result.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        let (_, history) = rows(&dir.path().join("out/history.csv"));
        assert_eq!(history.len(), 11 + corners.len(), "{args:?}");
        for &c in corners {
            assert!(history.iter().any(|r| r[0] == c), "{args:?}: {c}");
        }
        assert_eq!(history.last().unwrap()[0], 1.0);
    }
}

#[test]
fn bad_protocol_input_exits_2_names_the_parameter_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("back.csv"),
        "t,value\n0,0\n1,0.1\n0.5,0.2\n",
    )
    .unwrap();
    let cases: [(&[&str], &str); 9] = [
        (&["--waveform", "step"], "waveform"),
        (&["--waveform", "ramp-hold"], "ramp_time"),
        (
            &["--waveform", "ramp-hold", "--ramp-time", "-1"],
            "ramp_time",
        ),
        (&["--ramp-time", "1"], "ramp_time"),
        (&["--waveform", "table"], "table"),
        (
            &["--waveform", "table", "--table", "back.csv"],
            "back.csv: line 4",
        ),
        (
            &["--waveform", "table", "--table", "missing.csv"],
            "missing.csv",
        ),
        (
            &[
                "--control",
                "stress",
                "--waveform",
                "step",
                "--amplitude",
                "10",
            ],
            "amplitude",
        ),
        (
            &[
                "--control",
                "stress",
                "--formulation",
                "linearised",
                "--waveform",
                "step",
            ],
            "formulation",
        ),
    ];
    for (args, name) in cases {
        let mut full = vec!["run"];
        full.extend(args);
        full.extend(["--out", "out"]);
        let result = poro(&full, dir.path());
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(name), "{args:?}: {stderr}");
        assert!(!dir.path().join("out").exists(), "{args:?} wrote out/");
    }
    // A tension beyond Hencky's peak 1/e.
    let result = poro(
        &[
            "run",
            "--control",
            "stress",
            "--waveform",
            "step",
            "--amplitude",
            "-0.5",
            "--out",
            "out",
        ],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("stretches past"), "{stderr}");
    assert!(!dir.path().join("out").exists());
}

/// A load near pore closure (φ0 = 0.1, offset 0.005 and a ramp to S = 0.09, drained at the
/// wall) on the Eulerian creep system at the default Chebyshev degree 48: its mass identity,
/// which that system holds only to its truncation error, is off by 2.5e-2 of the smallest fluid
/// content, and the run is refused (exit 3, naming the defect, the target and what to change)
/// rather than returned; the Lagrangian formulation, which conserves mass exactly, runs it.
#[test]
fn an_under_resolved_eulerian_creep_run_is_refused_with_what_to_change() {
    let dir = tempfile::tempdir().unwrap();
    let run = |formulation: &str| {
        poro(
            &[
                "run",
                "--phi0",
                "0.1",
                "--amplitude",
                "0.09",
                "--period",
                "0.01pi",
                "--elasticity",
                "neo-hookean",
                "--discretisation",
                "chebyshev",
                "--integrator",
                "sdirk",
                "--control",
                "stress",
                "--waveform",
                "ramp-hold",
                "--ramp-time",
                "0.031415926535897934",
                "--offset",
                "0.005",
                "--drainage",
                "wall",
                "--formulation",
                formulation,
                "--out",
                formulation,
            ],
            dir.path(),
        )
    };
    let eulerian = run("eulerian");
    let stderr = String::from_utf8_lossy(&eulerian.stderr);
    assert_eq!(eulerian.status.code(), Some(3), "{stderr}");
    let defect: f64 = stderr
        .split("the mass identity holds only to ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(defect > 1e-2 && defect < 5e-2, "{stderr}");
    assert!(
        stderr.contains("(target 1e-5)")
            && stderr.contains("degree 48")
            && stderr.contains(
                "use the Lagrangian formulation (exact mass) or a higher degree (n ≥ 96)"
            ),
        "{stderr}"
    );
    assert!(!dir.path().join("eulerian/summary.json").exists());
    let lagrangian = run("lagrangian");
    assert_eq!(
        lagrangian.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&lagrangian.stderr)
    );
}
