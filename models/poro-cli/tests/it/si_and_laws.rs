//! Dimensional scenarios and laws with parameters through `poro run`: a dimensional scenario
//! runs exactly its dimensionless twin and adds SI columns equal to the dimensionless ones
//! times their scales; `summary.json` records the laws' parameters; bad law parameters exit 2
//! naming the law, the parameter, the value and the range, and write nothing.

use approx::assert_relative_eq;
use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Cartilage-like: L = 2 mm, H_A = 0.5 MPa, k_h = 1e-15 m⁴/(N·s), so T_pe = L²/(k_h H_A) =
/// 4e-6/(1e-15·5e5) = 8000 s; a 0.25 mm compression (A = 0.125) at 1e-4 Hz
/// (T = 1/(1e-4·8000) = 1.25).
const SCENARIO: &str = "phi0 = 0.8\nthickness = \"2mm\"\naggregate_modulus = \"0.5MPa\"\n\
    hydraulic_permeability = \"1e-15m^4/Ns\"\ndisplacement = \"0.25mm\"\nfrequency = \"1e-4Hz\"\n\
    n = 12\ncycles = 1\nsamples = 11\nrtol = 1e-6\nprobes = [0.5]\n";
const T_PE: f64 = 8000.0;

#[test]
fn a_dimensional_scenario_is_its_dimensionless_twin_with_si_columns() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("si.toml"), SCENARIO).unwrap();
    let si = poro(&["run", "si.toml", "--out", "si"], dir.path());
    assert!(
        si.status.success(),
        "{}",
        String::from_utf8_lossy(&si.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("si/summary.json")).unwrap())
            .unwrap();
    let p = &summary["parameters"];
    let (amplitude, period) = (
        p["amplitude"].as_f64().unwrap(),
        p["period"].as_f64().unwrap(),
    );
    assert_relative_eq!(amplitude, 0.125, max_relative = 1e-15);
    assert_relative_eq!(period, 1.25, max_relative = 1e-15);
    assert_relative_eq!(
        p["poroelastic_time"].as_f64().unwrap(),
        T_PE,
        max_relative = 1e-15
    );
    assert_eq!(p["thickness"], 2e-3);
    // The twin: the same φ0, A and T (as resolved, to the last bit) without units.
    let twin = poro(
        &[
            "run",
            "--phi0",
            "0.8",
            "--amplitude",
            &amplitude.to_string(),
            "--period",
            &period.to_string(),
            "--n",
            "12",
            "--cycles",
            "1",
            "--samples",
            "11",
            "--rtol",
            "1e-6",
            "--probes",
            "0.5",
            "--out",
            "twin",
        ],
        dir.path(),
    );
    assert!(
        twin.status.success(),
        "{}",
        String::from_utf8_lossy(&twin.stderr)
    );
    for (file, si_columns, scales) in [
        (
            "cycle.csv",
            vec![
                "t_s",
                "a_m",
                "sigma_piston_Pa",
                "qf_piston_m_per_s",
                "qf_mid_m_per_s",
            ],
            // t, a, σ'(a), q_f(a), q_f(mid) of the dimensionless columns.
            vec![
                (0, T_PE),
                (1, 2e-3),
                (3, 5e5),
                (4, 2e-3 / T_PE),
                (5, 2e-3 / T_PE),
            ],
        ),
        (
            "probes.csv",
            vec![
                "X_m",
                "x_m",
                "u_s_m",
                "v_s_m_per_s",
                "v_f_m_per_s",
                "q_f_m_per_s",
                "sigma_Pa",
                "p_Pa",
            ],
            // X, x, u_s, v_s, v_f, q_f, σ', p.
            vec![
                (1, 2e-3),
                (2, 2e-3),
                (5, 2e-3),
                (6, 2e-3 / T_PE),
                (7, 2e-3 / T_PE),
                (8, 2e-3 / T_PE),
                (9, 5e5),
                (10, 5e5),
            ],
        ),
    ] {
        let (h_si, rows_si) = read_csv(&dir.path().join("si").join(file));
        let (h_twin, rows_twin) = read_csv(&dir.path().join("twin").join(file));
        // The dimensionless columns keep their names and equal the twin's exactly.
        assert_eq!(h_si[..h_twin.len()], h_twin[..], "{file}");
        assert_eq!(h_si[h_twin.len()..], si_columns[..], "{file}");
        assert_eq!(rows_si.len(), rows_twin.len());
        for (a, b) in rows_si.iter().zip(&rows_twin) {
            assert_eq!(a[..b.len()], b[..], "{file}");
            for (k, &(column, scale)) in scales.iter().enumerate() {
                let expected = b[column] * scale;
                let got = a[b.len() + k];
                assert!(
                    (got - expected).abs() <= 4e-15 * expected.abs(),
                    "{file} {}: {got} vs {expected}",
                    si_columns[k]
                );
            }
        }
    }
}

#[test]
fn laws_with_parameters_run_and_are_recorded() {
    let dir = tempfile::tempdir().unwrap();
    let result = poro(
        &[
            "run",
            "--elasticity",
            "Holmes-Mow:beta=0.25",
            "--permeability",
            "holmes-mow:kappa=1,m=4",
            "--n",
            "12",
            "--cycles",
            "1",
            "--samples",
            "5",
            "--rtol",
            "1e-6",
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
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap(),
    )
    .unwrap();
    let p = &summary["parameters"];
    assert_eq!(p["elasticity"], "holmes-mow:beta=0.25");
    assert_eq!(p["elasticity_parameters"]["beta"], 0.25);
    // Every parameter at its default: written as the name, the values recorded beside it.
    assert_eq!(p["permeability"], "holmes-mow");
    assert_eq!(p["permeability_parameters"]["kappa"], 1.0);
    assert_eq!(p["permeability_parameters"]["m"], 4.0);
    assert!(summary["mass_error"].as_f64().unwrap() < 1e-12);
    assert!(p["thickness"].is_null());

    for (law, words) in [
        (
            "power-law:n=-1",
            vec!["`permeability`", "`power-law`", "`n`", "-1", "(0, ∞)"],
        ),
        (
            "power-law:q=2",
            vec!["`power-law`", "no parameter `q`", "n ("],
        ),
        (
            "holmes-mow:kappa",
            vec!["`holmes-mow`", "`kappa`", "key=value"],
        ),
    ] {
        let out = dir.path().join("bad");
        let bad = poro(
            &[
                "run",
                "--permeability",
                law,
                "--out",
                &out.to_string_lossy(),
            ],
            dir.path(),
        );
        assert_eq!(bad.status.code(), Some(2), "{law}");
        let stderr = String::from_utf8_lossy(&bad.stderr);
        for word in words {
            assert!(stderr.contains(word), "{law}: {word} not in {stderr}");
        }
        assert!(!out.exists(), "{law}: something was written");
    }
}
