//! The `poro` binary: bad input exits 2 with a message naming the parameter and writes nothing;
//! a run writes the documented files with the documented header and row counts.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

#[test]
fn bad_input_exits_2_names_the_parameter_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 11] = [
        (&["run", "--phi0", "1.2"], "phi0"),
        (&["run", "--phi0", "0.5", "--amplitude", "0.6"], "amplitude"),
        (&["run", "--amplitude", "-0.1"], "amplitude"),
        (&["run", "--period", "0"], "period"),
        (&["run", "--period", "fast"], "period"),
        (&["run", "--n", "1"], "n"),
        (&["run", "--rtol", "0"], "rtol"),
        (&["run", "--atol", "-1e-9"], "atol"),
        (&["run", "--elasticity", "rubber"], "elasticity"),
        (&["run", "--integrator", "euler"], "integrator"),
        (&["run", "--discretisation", "spectral"], "discretisation"),
    ];
    for (args, name) in cases {
        let out_dir = dir.path().join(format!("out-{name}"));
        let mut full: Vec<&str> = args.to_vec();
        let out = out_dir.to_string_lossy().to_string();
        full.extend(["--out", &out]);
        let result = poro(&full, dir.path());
        assert_eq!(result.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(stderr.contains(&format!("`{name}`")), "{args:?}: {stderr}");
        assert!(!out_dir.exists(), "{args:?} created {}", out_dir.display());
    }
    // Malformed TOML and unknown keys.
    let scenario = dir.path().join("bad.toml");
    std::fs::write(&scenario, "phi0 = \n").unwrap();
    let result = poro(
        &["run", scenario.to_str().unwrap(), "--out", "x"],
        dir.path(),
    );
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("bad.toml"));
    assert!(!dir.path().join("x").exists());
}

#[test]
fn a_run_writes_the_documented_files() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("fast.toml");
    std::fs::write(
        &scenario,
        "phi0 = 0.5\namplitude = 0.05\nperiod = \"0.3pi\"\nn = 16\nrtol = 1e-6\natol = 1e-8\ncycles = 2\n",
    )
    .unwrap();
    let result = poro(
        &[
            "run",
            scenario.to_str().unwrap(),
            "--samples",
            "21",
            "--out",
            "out",
        ],
        dir.path(),
    );
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let out = dir.path().join("out");
    let cycle = std::fs::read_to_string(out.join("cycle.csv")).unwrap();
    let mut lines = cycle.lines();
    assert_eq!(
        lines.next(),
        Some("t,a,phi_piston,sigma_piston,qf_piston,qf_mid")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 21);
    // First and last rows at the ends of the second cycle: t = T and t = 2T, a = 0 there.
    let period = 0.3 * std::f64::consts::PI;
    assert_relative_eq!(rows[0][0], period, max_relative = 1e-12);
    assert_relative_eq!(rows[20][0], 2.0 * period, max_relative = 1e-12);
    assert_abs_diff_eq!(rows[0][1], 0.0, epsilon = 1e-15);
    assert_abs_diff_eq!(rows[20][1], 0.0, epsilon = 1e-15);
    let profiles = std::fs::read_to_string(out.join("profiles.csv")).unwrap();
    assert_eq!(
        profiles.lines().next(),
        Some("t_frac,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p")
    );
    assert_eq!(profiles.lines().count(), 1 + 11 * 101);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["cycles"], 2);
    assert!(summary["mass_error"].as_f64().unwrap() < 1e-13);
    for key in [
        "steps",
        "rejected_steps",
        "rhs_evals",
        "jacobian_evals",
        "factorizations",
        "wall_seconds",
    ] {
        assert!(summary["stats"][key].is_number(), "stats.{key}");
    }
    assert!(summary["extremes"]["sigma_piston_min"].as_f64().unwrap() < 0.0);
}

#[test]
fn units_converts_si_inputs() {
    // T_pe = μL²/(k0 M) = 1e-3·1e-6/(1e-15·1e4) = 100 s; A = 1e-4/1e-3 = 0.1; T = (1/0.01)/100 = 1.
    let dir = tempfile::tempdir().unwrap();
    let result = poro(
        &[
            "units",
            "--length",
            "1e-3",
            "--permeability",
            "1e-15",
            "--modulus",
            "1e4",
            "--frequency",
            "0.01",
            "--amplitude",
            "1e-4",
            "--porosity",
            "0.5",
        ],
        dir.path(),
    );
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let stdout = String::from_utf8_lossy(&result.stdout);
    assert!(stdout.contains("T_pe = 1.000000e2 s"), "{stdout}");
    assert!(stdout.contains("A = 1.000000e-1"), "{stdout}");
    assert!(stdout.contains("T = 1.000000e0"), "{stdout}");
    let bad = poro(
        &[
            "units",
            "--length",
            "-1",
            "--permeability",
            "1e-15",
            "--modulus",
            "1e4",
            "--frequency",
            "0.01",
            "--amplitude",
            "1e-4",
            "--porosity",
            "0.5",
        ],
        dir.path(),
    );
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn numerical_failure_exits_3_names_the_cause_and_keeps_earlier_outputs() {
    // A = 0.25 against φ0 = 0.3 at T = 0.01π: the compression localises at the piston and the
    // pores close there (φ(a) → 0) within the first cycle; the run must end in exit code 3 with
    // the refused porosity in the message, leaving the earlier run's files as they were.
    let dir = tempfile::tempdir().unwrap();
    let ok = poro(
        &[
            "run", "--n", "16", "--rtol", "1e-6", "--cycles", "1", "--out", "out",
        ],
        dir.path(),
    );
    assert!(ok.status.success());
    let before = std::fs::read_to_string(dir.path().join("out/cycle.csv")).unwrap();
    let failed = poro(
        &[
            "run",
            "--phi0",
            "0.3",
            "--amplitude",
            "0.25",
            "--period",
            "0.01pi",
            "--cycles",
            "1",
            "--out",
            "out",
        ],
        dir.path(),
    );
    assert_eq!(failed.status.code(), Some(3));
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert!(stderr.contains("porosity"), "{stderr}");
    let after = std::fs::read_to_string(dir.path().join("out/cycle.csv")).unwrap();
    assert_eq!(before, after);
}

fn read_csv(path: &Path) -> (String, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn analytic_solutions_are_written_in_the_run_columns() {
    // At T = 0.001π the periodic part of the full linear solution is the very-fast (Stokes)
    // solution up to e^{−1/√T}-small terms (the far wall is ~18 penetration depths away), so
    // the two files must agree to round-off in the porosity and flux columns.
    let dir = tempfile::tempdir().unwrap();
    for name in ["lpe", "vf"] {
        let result = poro(
            &[
                "analytic",
                name,
                "--amplitude",
                "0.01",
                "--period",
                "0.001pi",
                "--samples",
                "21",
                "--out",
                name,
            ],
            dir.path(),
        );
        assert!(
            result.status.success(),
            "{}",
            String::from_utf8_lossy(&result.stderr)
        );
    }
    let (header, lpe) = read_csv(&dir.path().join("lpe/cycle.csv"));
    assert_eq!(header, "t,a,phi_piston,sigma_piston,qf_piston,qf_mid");
    let (_, vf) = read_csv(&dir.path().join("vf/cycle.csv"));
    assert_eq!(lpe.len(), 21);
    for (l, v) in lpe.iter().zip(&vf) {
        assert_abs_diff_eq!(l[1], v[1], epsilon = 1e-12);
        for c in [2, 3, 4] {
            assert_abs_diff_eq!(l[c], v[c], epsilon = 1e-10);
        }
    }
    let (header, profiles) = read_csv(&dir.path().join("vf/profiles.csv"));
    assert_eq!(header, "t_frac,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p");
    assert_eq!(profiles.len(), 11 * 101);
}

#[test]
fn outputs_of_an_earlier_run_do_not_linger() {
    // A run with probes, then one without, in the same directory: the stale probes.csv goes;
    // an analytic solution written there removes the run's summary.json.
    let dir = tempfile::tempdir().unwrap();
    let quick = [
        "--n",
        "8",
        "--rtol",
        "1e-5",
        "--cycles",
        "1",
        "--samples",
        "5",
    ];
    let mut with_probes: Vec<&str> = vec!["run", "--probes", "0.5", "--out", "out"];
    with_probes.extend(quick);
    assert!(poro(&with_probes, dir.path()).status.success());
    assert!(dir.path().join("out/probes.csv").exists());
    let mut without: Vec<&str> = vec!["run", "--out", "out"];
    without.extend(quick);
    assert!(poro(&without, dir.path()).status.success());
    assert!(!dir.path().join("out/probes.csv").exists());
    assert!(dir.path().join("out/summary.json").exists());
    assert!(poro(
        &["analytic", "qs", "--samples", "5", "--out", "out"],
        dir.path()
    )
    .status
    .success());
    assert!(!dir.path().join("out/summary.json").exists());
    // Too few samples for the energy balance, and a period outside the accepted range.
    for args in [["run", "--samples", "2"], ["run", "--period", "1e-9"]] {
        let r = poro(&args, dir.path());
        assert_eq!(r.status.code(), Some(2), "{args:?}");
    }
}

/// A reader that has gone (`poro | head`, the pipe closed before anything is printed): the run
/// still exits 0 and writes its files; printing to a closed pipe is not a panic (exit 101).
#[test]
fn a_closed_standard_output_is_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(["run", "--n", "16", "--out"])
        .arg(&out)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let result = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(out.join("summary.json").exists() && out.join("cycle.csv").exists());
}

/// Quick-map case 39 (φ0 = 0.25, A = 0.1, T = π, Hencky/Kozeny–Carman, finite volumes): the a
/// priori rule gives 400 uniform cells, whose error is 1.7e-4 (`fv-resolution --long`) because
/// the Kozeny–Carman layer compacts to φ = 0.081 (linear theory: 0.175). The a posteriori check
/// sees it (estimate 1.9e-4) and reruns on 4096 cells; summary.json records both grids. With
/// `--n 400` given, the grid is the user's and stays.
#[test]
fn a_default_finite_volume_grid_is_refined_when_the_run_shows_a_thinner_layer() {
    let dir = tempfile::tempdir().unwrap();
    let base = [
        "run",
        "--phi0",
        "0.25",
        "--amplitude",
        "0.1",
        "--period",
        "1pi",
        "--discretisation",
        "finite-volume",
    ];
    let summary = |out: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
    };
    let out = dir.path().join("default");
    let mut args = base.to_vec();
    args.extend(["--out", out.to_str().unwrap()]);
    let result = poro(&args, dir.path());
    let stdout = String::from_utf8_lossy(&result.stdout);
    assert_eq!(result.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains(
            "finite volumes refined after the first run: 400 uniform cells → 4096 uniform cells"
        ),
        "{stdout}"
    );
    let s = summary(&out);
    assert_eq!(s["parameters"]["n"], 4096);
    assert_eq!(s["grid"]["description"], "4096 uniform cells");
    assert_eq!(s["grid"]["refined_from"]["n"], 400);
    let estimate = s["grid"]["refined_from"]["estimated_error"]
        .as_f64()
        .unwrap();
    assert!(estimate > 1e-4 && estimate < 3e-4, "{estimate}");
    let phi_min = s["grid"]["refined_from"]["phi_min"].as_f64().unwrap();
    assert_abs_diff_eq!(phi_min, 0.0807, epsilon = 5e-4);

    let out = dir.path().join("given");
    let mut args = base.to_vec();
    args.extend(["--n", "400", "--out", out.to_str().unwrap()]);
    let result = poro(&args, dir.path());
    assert_eq!(result.status.code(), Some(0));
    assert!(!String::from_utf8_lossy(&result.stdout).contains("refined"));
    let s = summary(&out);
    assert_eq!(s["grid"]["description"], "400 uniform cells");
    assert!(s["grid"]["refined_from"].is_null());
}

/// summary.json's `energy` carries the scheme's own dissipation beside the continuous one: on
/// 30 finite volumes at rtol 1e-10 the piston work equals `discrete_dissipation_per_cycle`
/// to the time integration (measured 9.5e-12 relative), while `dissipation_per_cycle`, the
/// Darcy dissipation of the reconstructed fields, misses it by its discretisation error
/// (1.1e-2 on this grid; `docs/theory.md` §3.5).
#[test]
fn summary_energy_has_the_discrete_dissipation_of_the_finite_volumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let result = poro(
        &[
            "run",
            "--discretisation",
            "finite-volume",
            "--n",
            "30",
            "--rtol",
            "1e-10",
            "--atol",
            "1e-12",
            "--outputs",
            "cycle",
            "--out",
            out.to_str().unwrap(),
        ],
        dir.path(),
    );
    assert_eq!(result.status.code(), Some(0), "{result:?}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let energy = &summary["energy"];
    let work = energy["work_per_cycle"].as_f64().unwrap();
    let discrete = energy["discrete_dissipation_per_cycle"].as_f64().unwrap();
    let continuous = energy["dissipation_per_cycle"].as_f64().unwrap();
    eprintln!(
        "W = {work:e}: (W − D_h)/W = {:e}, (W − Φ)/W = {:e}",
        (work - discrete) / work,
        (work - continuous) / work
    );
    assert!(((work - discrete) / work).abs() <= 1e-10);
    assert!(((work - continuous) / work).abs() > 1e-4);
}
