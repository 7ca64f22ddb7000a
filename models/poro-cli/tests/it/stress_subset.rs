//! The CI subset of the stability map: `poro stress --quick` (42 periodic and 20 history cases,
//! 2 of them tables, then 8 covering cases: together every value of every axis,
//! `src/stress/design.rs`, `src/stress/protocols.rs`, `src/stress/covering.rs`).
//! Every case must end as a verified result (`pass`, or
//! `corrected` with the correction named) or a typed error carrying one of the documented
//! messages of `docs/stability.md`; never unverified, a defect (panic, NaN, porosity outside
//! (0, 1) in a returned result) or without an end (each run has a cycle and a step budget).

use crate::sweep_common::fields;
use std::collections::HashMap;
use std::process::Command;

/// The advice sentences of `poroelastic::defaults` that `docs/stability.md` documents.
const DOCUMENTED: [&str; 9] = [
    "the pores close at the piston",
    "the mass identity holds only to",
    "the solid fraction vanishes at the piston",
    "the layer at the piston is stretched to φ",
    "boundary layer of width ~√T",
    "the step budget",
    "not periodic after",
    "the wall-clock budget",
    "the steps collapsed at t =",
];

#[test]
fn every_quick_case_ends_verified_or_with_a_documented_typed_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(["stress", "--quick", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stdout}\n{stderr}");
    let text = std::fs::read_to_string(dir.path().join("stress.csv")).unwrap();
    // The map wrote the tables of its table cases (ids 60, 61) under its output directory.
    for id in [60, 61] {
        let table = std::fs::read_to_string(dir.path().join(format!("tables/case-{id}.csv")));
        assert_eq!(table.unwrap().lines().count(), 9, "case {id}");
    }
    let mut lines = text.lines();
    let header: Vec<String> = fields(lines.next().unwrap());
    assert_eq!(
        header.join(","),
        "id,phi0,amplitude,period_over_pi,elasticity,permeability,discretisation,integrator,\
         outcome,n,correction,cycles,regime,periodic_rms,mass_rel,phi_min,phi_max,agreement,\
         wall_seconds,message,check_n,control,waveform,drainage,offset,formulation,exact_check,\
         exact_error,warnings,material,confirmation"
    );
    let rows: Vec<HashMap<String, String>> = lines
        .map(|l| header.iter().cloned().zip(fields(l)).collect())
        .collect();
    assert_eq!(rows.len(), 70);
    let num = |r: &HashMap<String, String>, k: &str| -> f64 { r[k].parse().unwrap() };
    // Every axis value occurs (the design's own unit test checks the (φ0, A) pairs).
    for (axis, values) in [
        ("phi0", vec!["0.1", "0.25", "0.5", "0.75", "0.9"]),
        (
            "amplitude",
            vec![
                "0.0001", "0.001", "0.01", "0.05", "0.1", "0.2", "0.09", "0.225", "0.45",
            ],
        ),
        (
            "period_over_pi",
            vec!["0.0001", "0.001", "0.01", "0.1", "1", "10", "100"],
        ),
        (
            "elasticity",
            vec![
                "linear",
                "hencky",
                "neo-hookean",
                "neo-hookean:lambda_over_g=2",
                "log-neo-hookean",
                "holmes-mow",
                "holmes-mow:beta=2",
            ],
        ),
        (
            "permeability",
            vec![
                "kozeny-carman",
                "power-law",
                "power-law:n=5",
                "constant",
                "holmes-mow",
                "holmes-mow:kappa=2,m=2",
            ],
        ),
        ("material", vec!["homogeneous", "layered"]),
        ("discretisation", vec!["chebyshev", "finite-volume"]),
        ("integrator", vec!["bdf", "radau5", "sdirk"]),
        ("control", vec!["displacement", "stress"]),
        ("waveform", vec!["sine", "step", "ramp-hold", "table"]),
        ("drainage", vec!["piston", "wall", "both"]),
        ("formulation", vec!["", "eulerian", "lagrangian"]),
        (
            "exact_check",
            vec!["", "settlement", "terzaghi", "ramp-hold"],
        ),
    ] {
        for v in values {
            assert!(rows.iter().any(|r| r[axis] == v), "{axis} = {v} missing");
        }
    }
    // The printed count of runs with warnings is that of the rows with any.
    let warned = rows.iter().filter(|r| num(r, "warnings") > 0.0).count();
    assert!(
        stdout.contains(&format!("small-strain bound): {warned}\n")),
        "{warned}: {stdout}"
    );
    for r in &rows {
        let id = &r["id"];
        assert!(num(r, "wall_seconds").is_finite());
        // A verified run with 0 < φ < 1 throughout has no warning (a linearised run beyond the
        // small-strain bound may).
        if r["formulation"] != "linearised" && num(r, "phi_min") > 0.0 && num(r, "phi_max") < 1.0 {
            assert_eq!(r["warnings"], "0", "{id}: {r:?}");
        }
        match r["outcome"].as_str() {
            "pass" | "corrected" if r["regime"] == "history" => {
                // The verification of src/stress/history.rs, re-checked from the file: the mass
                // identity to round-off, or to the accuracy target for the Eulerian creep system
                // on Chebyshev points (its Dirichlet node's truncation error).
                let creep_chebyshev = r["control"] == "stress"
                    && r["formulation"] == "eulerian"
                    && r["discretisation"] == "chebyshev";
                let mass = if creep_chebyshev { 1e-5 } else { 1e-10 };
                assert!(num(r, "mass_rel") <= mass, "{id}: {r:?}");
                assert!(num(r, "agreement") <= 1e-5, "{id}: {r:?}");
                assert!(
                    num(r, "check_n") >= 4.0 && r["check_n"] != r["n"],
                    "{id}: {r:?}"
                );
                assert!(
                    num(r, "phi_min") > 0.0 && num(r, "phi_max") < 1.0,
                    "{id}: {r:?}"
                );
                // Every protocol with an end state is checked against it: Terzaghi's curve in
                // the linear limit (within 1.5 S + 2e-5), the ramp-hold run of the same case
                // for a table (which samples that ramp-hold; its settlement is checked too),
                // the exact static settlement otherwise.
                let expected = match (r["waveform"].as_str(), r["elasticity"].as_str()) {
                    ("sine", _) => "",
                    ("table", _) => "ramp-hold",
                    ("step", "linear")
                        if r["permeability"] == "constant"
                            && num(r, "amplitude") <= 1e-3
                            && num(r, "offset") == 0.0
                            && r["material"] == "homogeneous" =>
                    {
                        "terzaghi"
                    }
                    _ => "settlement",
                };
                assert_eq!(r["exact_check"], expected, "{id}: {r:?}");
                match expected {
                    "terzaghi" => assert!(
                        num(r, "exact_error") <= 1.5 * num(r, "amplitude") + 2e-5,
                        "{id}: {r:?}"
                    ),
                    "settlement" => assert!(num(r, "exact_error") <= 1e-6, "{id}: {r:?}"),
                    "ramp-hold" => assert!(num(r, "exact_error") <= 1e-5, "{id}: {r:?}"),
                    _ => assert!(num(r, "exact_error").is_nan(), "{id}: {r:?}"),
                }
                assert_eq!(r["correction"].is_empty(), r["outcome"] == "pass", "{id}");
            }
            "pass" | "corrected" => {
                // The verification of src/stress/case.rs, re-checked from the file.
                assert!(num(r, "mass_rel") <= 1e-10, "{id}: {r:?}");
                assert!(num(r, "agreement") <= 1e-5, "{id}: {r:?}");
                // Verified against a different resolution (coarse, or fine).
                assert!(
                    num(r, "check_n") >= 4.0 && r["check_n"] != r["n"],
                    "{id}: {r:?}"
                );
                assert!(
                    num(r, "phi_min") > 0.0 && num(r, "phi_max") < 1.0,
                    "{id}: {r:?}"
                );
                assert!(num(r, "cycles") >= 1.0, "{id}: {r:?}");
                // `periodic = auto` shoots when the transient is estimated to exceed 10
                // cycles, ln(1/tol)/(π²T) > 10: for tol = min(1e-8, 3e-6·T) that is T < 0.06π,
                // so T ≤ 0.01π shoot and T ≥ 0.1π integrate from rest.
                let fast = num(r, "period_over_pi") <= 0.01;
                match r["regime"].as_str() {
                    "shooting" => assert!(fast, "{id}"),
                    "transient" | "noise-floor" => assert!(!fast, "{id}"),
                    other => panic!("{id}: regime {other}"),
                }
                // Periodic: the last cycle-to-cycle RMS is below the default tolerance
                // min(1e-8, 3e-6·T) ≤ 1e-8, or, at the integrator's noise floor, below 10×
                // that (`mol_time::cycles::NOISE_FACTOR`).
                let bound = if r["regime"] == "noise-floor" {
                    1e-7
                } else {
                    1e-8
                };
                assert!(num(r, "periodic_rms") < bound, "{id}: {r:?}");
                assert_eq!(r["correction"].is_empty(), r["outcome"] == "pass", "{id}");
            }
            "error" => {
                let m = &r["message"];
                assert!(
                    DOCUMENTED.iter().any(|d| m.contains(d)),
                    "{id}: undocumented: {m}"
                );
                // A closure is confirmed by a second integrator at the same time
                // (`src/stress/confirm.rs`), and only a closure is rerun.
                let c = &r["confirmation"];
                assert_eq!(
                    m.contains("the pores close"),
                    c.contains("the pores close at t ="),
                    "{id}: {m} / {c}"
                );
            }
            other => panic!("case {id} ended {other}: {}", r["message"]),
        }
    }
}

/// The shortened long run (`poro stress --long --long-cycles 100`: 10 cycles, then 100, at
/// T = π, A = 0.2; the 10,000-cycle run is in `docs/stability.md`). The periodic state is
/// reached at cycle 3 (per-cycle decay e^(−π³) ≈ 3e-14), so from then on every cycle-to-cycle
/// RMS stays below the tolerance 1e-8 and the last cycles of both runs agree to it; the mass
/// identity holds to 1e-10 relative; the peak RSS does not grow between the runs by more than
/// the 90 extra history numbers plus allocator slack (1 MiB).
#[test]
fn the_long_run_neither_drifts_nor_grows() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(["stress", "--long", "--long-cycles", "100", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.path().join("long.csv")).unwrap();
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap());
    let row: HashMap<String, f64> = header
        .into_iter()
        .zip(
            fields(lines.next().unwrap())
                .iter()
                .map(|v| v.parse().unwrap()),
        )
        .collect();
    assert_eq!((row["cycles_short"], row["cycles_long"]), (10.0, 100.0));
    assert!(row["mass_rel"] <= 1e-10, "{row:?}");
    assert!(
        row["first_periodic_cycle"] >= 2.0 && row["first_periodic_cycle"] <= 10.0,
        "{row:?}"
    );
    assert!(row["max_rms_after"] <= row["periodic_tol"], "{row:?}");
    assert!(row["drift_rms"] <= row["periodic_tol"], "{row:?}");
    if row["vmhwm_short_kb"] > 0.0 {
        assert!(
            row["vmhwm_long_kb"] - row["vmhwm_short_kb"] <= 1024.0,
            "{row:?}"
        );
    }
}

/// Quick case 20 (φ0 = 0.25, A = 0.01, T = 100π, neo-Hookean, constant permeability) on a
/// coarse grid (degree 16), where the transient is gone after one cycle (e^(−π²T) = e^(−3100)):
/// at rtol = 1e-8 and a periodic tolerance of 5e-10, Radau IIA's cycle-to-cycle RMS stalls at
/// ≈ 2e-9 (its step sequence, and so its error at the rtol level, differs from cycle to
/// cycle). The run stops at the noise floor (`mol_time::cycles`: below 10 × tolerance and no
/// longer decreasing over 5 cycles), reported as such, instead of spending its 300-cycle budget.
/// BDF and SDIRK repeat their step sequences from cycle to cycle on this case and reach the
/// tolerance themselves (BDF 1e-11, SDIRK 5e-16 at cycles 3 and 5), so they are not flagged.
#[test]
fn radau_at_t_100pi_stops_at_its_noise_floor() {
    use mol_time::cycles::{CycleStop, NOISE_FACTOR, NOISE_WINDOW};
    use poroelastic::simulation::{run, Grid, RunSettings};
    use poroelastic::{Parameters, StandardConstitutive};
    let t = 100.0 * std::f64::consts::PI;
    let tolerance = 5e-10;
    let c = StandardConstitutive::from_names("neo-hookean", "constant", 0.25).unwrap();
    let mut s = RunSettings::recommended(Parameters::new(0.25, 0.01, t).unwrap());
    s.grid = Grid::Chebyshev(16);
    s.outputs.profiles = false;
    s.stop = CycleStop::Periodic {
        tolerance,
        max_cycles: 300,
    };
    s.method = mol_time::Method::from_name("radau5").unwrap();
    let radau = run(c, s.parameters.loading(), &s).unwrap();
    assert!(radau.converged && radau.noise_floor, "{:?}", radau.history);
    assert!(
        radau.periodic_rms >= tolerance && radau.periodic_rms < NOISE_FACTOR * tolerance,
        "{:?}",
        radau.history
    );
    // The first difference that can be judged is cycle NOISE_WINDOW + 2; noise stops soon after.
    assert!(
        radau.cycles >= NOISE_WINDOW + 2 && radau.cycles <= 30,
        "{}",
        radau.cycles
    );
    // Both are the same periodic state to well within the noise: piston porosity at the end of
    // the cycle agrees to 1e-6 relative (the tolerances are 1e-8; the grid is the same).
    let end = |r: &poroelastic::simulation::RunResult| r.samples.last().unwrap().piston.phi;
    for name in ["bdf", "sdirk"] {
        s.method = mol_time::Method::from_name(name).unwrap();
        let other = run(c, s.parameters.loading(), &s).unwrap();
        assert!(
            other.converged && !other.noise_floor && other.periodic_rms < tolerance,
            "{name}: {:?}",
            other.history
        );
        assert!(
            approx::relative_eq!(end(&radau), end(&other), max_relative = 1e-6),
            "{name}"
        );
    }
}

/// `poro stress --max-seconds`: a budget of 1 ns is over before the first step of quick
/// case 20 (T = 100π, integrated from rest), so the case ends as an `error` row whose message is
/// the typed wall-clock error naming the time reached (t = 0) and the advice; the map itself
/// still completes (exit 0).
#[test]
fn a_tiny_wall_clock_budget_ends_a_case_as_a_typed_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args([
            "stress",
            "--quick",
            "--cases",
            "20",
            "--max-seconds",
            "1e-9",
        ])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.path().join("stress.csv")).unwrap();
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap());
    let row: HashMap<String, String> = header
        .into_iter()
        .zip(fields(lines.next().unwrap()))
        .collect();
    assert!(lines.next().is_none());
    assert_eq!(
        (row["id"].as_str(), row["outcome"].as_str()),
        ("20", "error")
    );
    assert!(
        row["message"].starts_with(
            "time integration: wall-clock budget of 0.000000001 s exhausted at t = 0; the \
             wall-clock budget (0.000000001 s) ran out at t = 0.0000e0 (cycle 0.00)"
        ),
        "{row:?}"
    );
}
