//! `poro limits`: the largest amplitude a run from rest survives and the largest with a
//! periodic state (φ0 = 0.75, Hencky / Kozeny–Carman, default numerics).
//!
//! - The limits bracket: at 0.99 A_max the run (from rest: `poro run`; periodic: the
//!   continuation) keeps φ > 0, at 1.01 A_max it breaks down. The search brackets each limit
//!   to 1 %, so both must hold whenever breaking down is monotone in A.
//! - Small-T scaling: linear poroelasticity puts the piston strain at A √(π/T) times a
//!   constant (0.949 in the first compression from rest, 0.707 + ½√(T/π) periodic), so the
//!   pores close at A_max ∝ √T. The measured log–log slopes over T = 0.001π–0.004π are
//!   asserted within 0.1 of ½ (the nonlinear laws change the constant, not the power:
//!   measured 0.496 from rest and 0.477 periodic).

use poro_cli::limits::search::Search;
use poro_cli::scenario::ScenarioFile;
use poroelastic::simulation::{continue_in_amplitude, ContinuationSettings};
use std::f64::consts::PI;

fn slope(points: &[(f64, f64)]) -> f64 {
    let (x, y): (Vec<f64>, Vec<f64>) = points.iter().copied().unzip();
    mol_core::metrics::log_log_slope(&x, &y).unwrap()
}

#[test]
fn each_limit_brackets_a_run_that_succeeds_and_one_that_fails() {
    let file = ScenarioFile::default();
    let search = Search::new(&file, None);
    let t = 0.01 * PI;
    let limit = search.limit_at(t).unwrap();
    assert!(limit.a_fail_from_rest / limit.a_max_from_rest <= 1.01 + 1e-12);
    let a = limit.a_max_from_rest;
    assert!(
        search.survives_from_rest(0.99 * a, t).unwrap(),
        "0.99 × {a}"
    );
    assert!(
        !search.survives_from_rest(1.01 * a, t).unwrap(),
        "1.01 × {a}"
    );
    let p = limit.a_max_periodic;
    assert!(p > 1.2 * a, "periodic {p} against from rest {a}");
    let scenario = poro_cli::limits::search::scenario_at(&file, a, t).unwrap();
    let plan = poro_cli::plan::Plan::new(&scenario).unwrap();
    let reach = |target: f64| {
        continue_in_amplitude(
            plan.constitutive,
            &plan.settings,
            target,
            &ContinuationSettings {
                min_step: 0.01,
                ..ContinuationSettings::starting_at(a)
            },
        )
        .unwrap()
    };
    assert!(reach(0.99 * p).reached_target(), "0.99 × {p}");
    assert!(!reach(1.01 * p).reached_target(), "1.01 × {p}");
}

#[test]
fn at_short_periods_the_limits_scale_like_the_square_root_of_t() {
    let file = ScenarioFile::default();
    let search = Search::new(&file, None);
    let limits: Vec<_> = [0.001, 0.002, 0.004]
        .iter()
        .map(|&t| search.limit_at(t * PI).unwrap())
        .collect();
    let rest: Vec<(f64, f64)> = limits
        .iter()
        .map(|l| (l.period, l.a_max_from_rest))
        .collect();
    let periodic: Vec<(f64, f64)> = limits
        .iter()
        .map(|l| (l.period, l.a_max_periodic))
        .collect();
    let (s_rest, s_periodic) = (slope(&rest), slope(&periodic));
    println!("log–log slope of A_max against T: from rest {s_rest:.3}, periodic {s_periodic:.3}");
    assert!((s_rest - 0.5).abs() < 0.1, "from rest: {s_rest}");
    assert!((s_periodic - 0.5).abs() < 0.1, "periodic: {s_periodic}");
    for l in &limits {
        assert!(l.a_max_periodic > l.a_max_from_rest, "{l:?}");
    }
}

#[test]
fn poro_limits_writes_the_csv_and_the_picture_and_refuses_bad_periods() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("lim");
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_poro"))
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap()
    };
    let ok = run(&["limits", "--periods", "pi", "--out", out.to_str().unwrap()]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let text = std::fs::read_to_string(out.join("limits.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("period,a_max_from_rest,a_max_periodic"));
    let row: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(row[0], PI);
    // Slow loading: A_max is bounded by φ0 = 0.75 (quasi-static closure at A = φ0) and both
    // limits lie within 1 % of each other or the periodic one above.
    assert!(row[1] > 0.3 && row[1] < 0.75, "{row:?}");
    assert!(row[2] >= row[1] && row[2] < 0.75, "{row:?}");
    assert!(lines.next().is_none());
    let stdout = String::from_utf8_lossy(&ok.stdout);
    assert!(stdout.contains("wrote"), "{stdout}");
    let bad = run(&[
        "limits",
        "--periods",
        "fast",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("periods"),
        "{}",
        String::from_utf8_lossy(&bad.stderr)
    );
}
