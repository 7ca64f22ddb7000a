//! `poro run --outputs`: the outputs chosen are exactly the files in the output directory (a
//! stale file of an earlier run goes), profiles not asked for are not computed, the picture
//! `run.png` has the documented 1120 × 1304 pixels and `run.svg` its axis labels, a bad name
//! is exit 2 naming `outputs`, the value and the allowed names, with nothing written, and a
//! missing font is exit 1 before the run when `plots` is asked for.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Command, Output};

fn poro(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

/// A periodic run of one cycle on a coarse grid: cheap, and its samples are the first cycle.
const QUICK: [&str; 8] = [
    "--n",
    "8",
    "--rtol",
    "1e-6",
    "--cycles",
    "1",
    "--samples",
    "9",
];

/// A creep test: a load step of S = 0.1 on a linear layer, to equilibrium.
const CREEP: [&str; 18] = [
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
    "20",
    "--rtol",
    "1e-6",
    "--samples",
    "11",
];

fn run_ok(args: &[&str], extra: &[&str], cwd: &Path) {
    let mut all = vec!["run"];
    all.extend(args);
    all.extend(extra);
    all.extend(["--out", "out"]);
    let result = poro(&all, cwd);
    assert!(
        result.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&result.stderr)
    );
}

fn files(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|n| n.to_string()).collect()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// Width and height of a PNG from its IHDR chunk (bytes 16..24, big-endian).
fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&bytes[12..16], b"IHDR");
    let word = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (word(16), word(20))
}

/// The SVG text with its XML escapes undone (plotters writes `'` as `&apos;`).
fn svg_text(path: &Path) -> String {
    std::fs::read_to_string(path)
        .unwrap()
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

#[test]
fn the_default_outputs_are_the_files_written_and_the_picture_has_its_size_and_labels() {
    let dir = tempfile::tempdir().unwrap();
    run_ok(&QUICK, &[], dir.path());
    let out = dir.path().join("out");
    assert_eq!(
        files(&out),
        set(&[
            "summary.json",
            "cycle.csv",
            "profiles.csv",
            "run.png",
            "run.svg"
        ])
    );
    let s = summary(&out);
    assert_eq!(
        s["parameters"]["outputs"],
        serde_json::json!(["cycle", "profiles", "plots"])
    );
    // t_frac = 0, 0.1, …, 1: 11 snapshots of 101 points.
    assert_eq!(s["profile_snapshots"], 11);
    assert_eq!(rows(&out.join("profiles.csv")).len(), 11 * 101);
    assert_eq!(png_size(&out.join("run.png")), (1120, 1304));
    let svg = svg_text(&out.join("run.svg"));
    assert!(svg.starts_with("<svg"), "{}", &svg[..80.min(svg.len())]);
    assert!(svg.contains(r#"width="1120" height="1304""#));
    // Labels are typeset: σ' with a prime, q_f as "q", a smaller "f", " at the piston".
    for label in [
        "a (piston compression)",
        "φ at the piston",
        "σ′ at the piston",
        ">\nq\n<",
        ">\nf\n<",
        "X (Lagrangian)",
        "(f) porosity profiles over the last cycle",
    ] {
        assert!(svg.contains(label), "run.svg lacks the label {label}");
    }
}

#[test]
fn outputs_cycle_computes_no_profiles_and_removes_what_it_does_not_write() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    // A first run with everything (and its history) leaves every file in DIR.
    run_ok(&QUICK, &["--history"], dir.path());
    assert_eq!(files(&out).len(), 6);
    let before = rows(&out.join("cycle.csv"));
    run_ok(&QUICK, &["--outputs", "cycle"], dir.path());
    assert_eq!(files(&out), set(&["summary.json", "cycle.csv"]));
    let s = summary(&out);
    assert_eq!(s["parameters"]["outputs"], serde_json::json!(["cycle"]));
    assert_eq!(s["parameters"]["history"], false);
    // Not asked for, the profiles were not computed: none of the 11 snapshots.
    assert_eq!(s["profile_snapshots"], 0);
    // The piston over the cycle does not depend on whether profiles are computed (they are
    // evaluated from the solution at the sample times, the integration is the same).
    assert_eq!(rows(&out.join("cycle.csv")), before);
    // Plots alone: the picture without its profile panel, no CSV but the summary.
    run_ok(&QUICK, &["--outputs", "plots"], dir.path());
    assert_eq!(files(&out), set(&["summary.json", "run.png", "run.svg"]));
    assert_eq!(png_size(&out.join("run.png")), (1120, 1304));
    let svg = svg_text(&out.join("run.svg"));
    assert!(svg.contains("σ′ at the piston"));
    assert!(!svg.contains("porosity profiles"));
}

#[test]
fn history_among_the_outputs_is_the_history_option() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok(&QUICK, &["--outputs", "cycle,history"], dir.path());
    assert_eq!(
        files(&out),
        set(&["summary.json", "cycle.csv", "history.csv"])
    );
    assert_eq!(summary(&out)["parameters"]["history"], true);
    // One cycle from rest: the history's 9 rows are the cycle's 9 samples, integrated again
    // from t = 0 to T by the same integrator with the same tolerances and the same stops, so
    // they agree to rounding.
    let (cycle, history) = (rows(&out.join("cycle.csv")), rows(&out.join("history.csv")));
    assert_eq!(history.len(), 9);
    assert_eq!(cycle.len(), 9);
    for (c, h) in cycle.iter().zip(&history) {
        assert!((c[0] - h[0]).abs() < 1e-12, "t: {c:?} vs {h:?}");
        assert!((c[1] - h[1]).abs() < 1e-12, "a: {c:?} vs {h:?}");
        assert!((c[2] - h[2]).abs() < 1e-12, "φ: {c:?} vs {h:?}");
        assert!((c[3] - h[3]).abs() < 1e-12, "σ': {c:?} vs {h:?}");
    }
    // --history still adds it to the default outputs.
    run_ok(&QUICK, &["--history"], dir.path());
    assert_eq!(
        summary(&out)["parameters"]["outputs"],
        serde_json::json!(["cycle", "profiles", "history", "plots"])
    );
}

#[test]
fn a_history_run_writes_its_history_and_draws_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    // A periodic run's files first: the history run removes what is not its own.
    run_ok(&QUICK, &[], dir.path());
    run_ok(&CREEP, &["--outputs", "plots"], dir.path());
    assert_eq!(
        files(&out),
        set(&["summary.json", "history.csv", "run.png", "run.svg"])
    );
    let s = summary(&out);
    assert_eq!(
        s["parameters"]["outputs"],
        serde_json::json!(["history", "plots"])
    );
    assert_eq!(png_size(&out.join("run.png")), (1120, 1304));
    let svg = svg_text(&out.join("run.svg"));
    for label in ["a (piston compression)", "σ′ at the piston", "from t = 0"] {
        assert!(svg.contains(label), "run.svg lacks {label}");
    }
    // Linear law: the settlement ends at a(∞) = 1 − 1/1.1 (the picture's panel (a)).
    let last = rows(&out.join("history.csv")).last().unwrap().clone();
    assert!((last[1] - (1.0 - 1.0 / 1.1)).abs() < 1e-5, "{last:?}");
    // Without plots, the picture of the earlier run goes.
    run_ok(&CREEP, &["--outputs", "history"], dir.path());
    assert_eq!(files(&out), set(&["summary.json", "history.csv"]));
}

#[test]
fn a_bad_output_name_is_exit_2_naming_outputs_with_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let allowed = "allowed one of cycle, profiles, history, plots";
    let mut args = vec!["run"];
    args.extend(QUICK);
    args.extend(["--outputs", "cycle,movie", "--out", "out"]);
    let bad = poro(&args, dir.path());
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(
        stderr.contains("parameter `outputs` = movie is out of range") && stderr.contains(allowed),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
    // The same in a scenario file.
    std::fs::write(
        dir.path().join("s.toml"),
        "n = 8\ncycles = 1\noutputs = [\"cycle\", \"movie\"]\n",
    )
    .unwrap();
    let bad = poro(&["run", "s.toml", "--out", "out"], dir.path());
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(
        stderr.contains("`outputs` = movie") && stderr.contains(allowed),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
    // cycle and profiles of a history run: exit 2, the allowed outputs named.
    let mut args = vec!["run"];
    args.extend(CREEP);
    args.extend(["--outputs", "history,profiles", "--out", "out"]);
    let bad = poro(&args, dir.path());
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(
        stderr.contains("parameter `outputs` = profiles is out of range: allowed history, plots"),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
}

#[test]
fn the_outputs_key_of_a_scenario_file_is_overridden_by_the_option() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::write(
        dir.path().join("s.toml"),
        "n = 8\nrtol = 1e-6\ncycles = 1\nsamples = 9\noutputs = [\"Cycle\", \"plots\"]\n",
    )
    .unwrap();
    let ok = poro(&["run", "s.toml", "--out", "out"], dir.path());
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert_eq!(
        files(&out),
        set(&["summary.json", "cycle.csv", "run.png", "run.svg"])
    );
    let ok = poro(
        &["run", "s.toml", "--outputs", "profiles", "--out", "out"],
        dir.path(),
    );
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert_eq!(files(&out), set(&["summary.json", "profiles.csv"]));
    assert_eq!(summary(&out)["profile_snapshots"], 11);
}

#[test]
fn without_a_font_plots_exit_1_before_the_run_and_other_outputs_need_none() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no-such-font.ttf");
    let mut args = vec!["run"];
    args.extend(QUICK);
    args.extend(["--out", "out"]);
    let failed = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(&args)
        .env("POROFONT", &missing)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(failed.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert!(stderr.contains("no usable TrueType font"), "{stderr}");
    // Nothing was run (no summary lines) or written.
    assert!(
        failed.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&failed.stdout)
    );
    assert!(!dir.path().join("out").exists());
    args.extend(["--outputs", "cycle"]);
    let ok = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(&args)
        .env("POROFONT", &missing)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert_eq!(
        files(&dir.path().join("out")),
        set(&["summary.json", "cycle.csv"])
    );
}
