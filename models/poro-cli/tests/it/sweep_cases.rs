//! `poro sweep` input and rows: a bad sweep file exits 2, names the key and value, and writes
//! nothing; a numerical failure is an `error` row, not a failed sweep; the example sweep (linear
//! poroelasticity) gives piston responses proportional to the amplitude.

use crate::sweep_common::*;
use std::path::Path;

#[test]
fn a_bad_sweep_file_exits_2_names_key_and_value_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str]); 11] = [
        ("[grid]\ncolour = [1, 2]\n", &["`colour`"]),
        (
            "[base]\nphi0 = 0.5\n[grid]\namplitude = [0.1, 0.6]\n",
            &["`amplitude`", "0.6", "case 1"],
        ),
        (
            "[grid]\nperiod = [\"0.1pi\", \"fast\"]\n",
            &["`period`", "fast"],
        ),
        (
            "[grid]\nelasticity = [\"hencky\", \"rubber\"]\n",
            &["`elasticity`", "rubber"],
        ),
        ("[grid]\nn = [16, 2]\n", &["`n`", "2"]),
        ("[base]\nrtol = 0.0\n", &["`rtol`"]),
        ("[grid]\namplitude = []\n", &["`amplitude`"]),
        ("[base]\nprobes = [0.5]\n", &["`probes`"]),
        (
            "[base]\noutputs = [\"cycle\"]\n",
            &["`outputs` is not a sweep key"],
        ),
        (
            "[grid]\noutputs = [[\"cycle\"], [\"plots\"]]\n",
            &["`outputs` is not a sweep key"],
        ),
        ("[base]\nphi0 = \n", &["bad.toml"]),
    ];
    for (text, needles) in cases {
        let file = write_file(dir.path(), "bad.toml", text);
        let result = poro(&["sweep", &file, "--out", "out"], dir.path());
        assert_eq!(result.status.code(), Some(2), "{text}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        for needle in needles {
            assert!(stderr.contains(needle), "{text}: {stderr}");
        }
        assert!(!dir.path().join("out").exists(), "{text} wrote outputs");
    }
    let result = poro(&["sweep", "missing.toml", "--out", "out"], dir.path());
    assert_eq!(result.status.code(), Some(2));
    let result = poro(&["sweep", "--out", "out"], dir.path());
    assert_eq!(result.status.code(), Some(2), "neither a file nor --merge");
    assert!(!dir.path().join("out").exists());
}

fn column<'a>(header: &[String], row: &'a [String], name: &str) -> &'a str {
    &row[header.iter().position(|h| h == name).unwrap()]
}

fn number(header: &[String], row: &[String], name: &str) -> f64 {
    column(header, row, name)
        .parse()
        .unwrap_or_else(|_| panic!("{name} = {:?}", column(header, row, name)))
}

#[test]
fn a_numerical_failure_is_an_error_row_and_the_other_rows_are_complete() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    let out = poro_ok(&["sweep", &file, "--out", "out"], dir.path());
    assert!(String::from_utf8_lossy(&out.stdout).contains("3 numerical failures"));
    let (header, rows) = read_csv(&dir.path().join("out/sweep.csv"));
    assert_eq!(header.join(","), "case,phi0,amplitude,period,elasticity,permeability,formulation,discretisation,n,integrator,rtol,atol,requested_cycles,samples,periodic_tol,max_cycles,periodic,ramp_cycles,thickness,aggregate_modulus,hydraulic_permeability,intrinsic_permeability,viscosity,displacement,frequency,status,cycles,converged,periodic_rms,dphi_piston_min,dphi_piston_max,qf_piston_min,qf_piston_max,sigma_piston_min,sigma_piston_max,mass_error,work_per_cycle,dissipation_per_cycle,steps,rejected_steps,rhs_evals,jacobian_evals,factorizations,wall_seconds,error,warnings");
    assert_eq!(rows.len(), SMALL_CASES);
    for row in &rows {
        assert_eq!(row.len(), header.len());
        let amplitude = number(&header, row, "amplitude");
        if amplitude == 0.45 {
            // A = 0.45 of φ0 = 0.5: the Kozeny–Carman layer closes its pores at the piston.
            assert_eq!(column(&header, row, "status"), "error");
            assert!(
                column(&header, row, "error").contains("porosity"),
                "{row:?}"
            );
            assert_eq!(column(&header, row, "cycles"), "");
            assert_eq!(column(&header, row, "steps"), "");
            assert_eq!(column(&header, row, "warnings"), "");
        } else {
            assert_eq!(column(&header, row, "status"), "ok", "{row:?}");
            assert_eq!(column(&header, row, "error"), "");
            // 0 < φ < 1 throughout (Eulerian): no warning.
            assert_eq!(column(&header, row, "warnings"), "0");
            assert_eq!(number(&header, row, "cycles"), 2.0);
            assert_eq!(column(&header, row, "n"), "16");
            // The compression at the piston reaches at most the imposed bound: the layer
            // shrinks by a, so Δφ(a, t) ≤ 0 and |Δφ| < φ0; the integrator took steps.
            let dphi_min = number(&header, row, "dphi_piston_min");
            assert!(dphi_min < 0.0 && dphi_min > -0.5, "{row:?}");
            assert!(number(&header, row, "steps") > 0.0);
            // ∫φ dx = φ0 − a exactly (mass conservation); the Chebyshev quadrature of the
            // discrete solution holds it to the integration tolerance (rtol 1e-6 on φ ≈ 0.5).
            assert!(number(&header, row, "mass_error") < 1e-5, "{row:?}");
        }
    }
    assert_eq!(
        number(&header, &rows[4], "period"),
        0.1 * std::f64::consts::PI
    );
}

#[test]
fn the_example_sweep_is_linear_in_the_amplitude() {
    let dir = tempfile::tempdir().unwrap();
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/sweeps/lpe-amplitude.toml");
    poro_ok(
        &["sweep", &example.to_string_lossy(), "--out", "out"],
        dir.path(),
    );
    let (header, rows) = read_csv(&dir.path().join("out/sweep.csv"));
    assert_eq!(rows.len(), 6);
    // Linearised formulation, linear elasticity, constant permeability: φ solves a linear
    // problem and σ'(φ) is linear, so σ' at the piston divided by A, and the work per cycle
    // divided by A², are the same for A = 0.001, 0.002, 0.004 at a given period. With
    // atol = 1e-12 ≪ Δφ ≈ 1e-3 the error test is relative, the step sequences nearly scale
    // with A, and each run is accurate to ≈ 100·rtol = 1e-6 relative (≈ 450 steps); a
    // nonlinear response would be off by O(A) ≈ 1e-3.
    for period in [0.1 * std::f64::consts::PI, std::f64::consts::PI] {
        let rows: Vec<&Vec<String>> = rows
            .iter()
            .filter(|r| number(&header, r, "period") == period)
            .collect();
        assert_eq!(rows.len(), 3);
        for (name, power) in [
            ("sigma_piston_min", 1),
            ("sigma_piston_max", 1),
            ("work_per_cycle", 2),
        ] {
            let scaled: Vec<f64> = rows
                .iter()
                .map(|r| number(&header, r, name) / number(&header, r, "amplitude").powi(power))
                .collect();
            for &s in &scaled[1..] {
                approx::assert_relative_eq!(s, scaled[0], max_relative = 1e-6);
            }
        }
    }
}
