//! `poro run` of a layered material (`[[layer]]` tables): the worked cartilage example of
//! docs/cli.md settles to the exact static settlement `1 − Σ h_i/(1 + S/m_i)` (linear
//! elasticity in every zone), φ jumps between the zones at equilibrium as each zone's statics
//! say, `summary.json` records the layers, an SI scenario's layers convert to fractions and
//! factors, and bad layered input exits 2 naming the parameter, writing nothing (also an asymmetric
//! stack drained at both ends under displacement control).

use poro_cli::scenario::ScenarioFile;
use std::path::{Path, PathBuf};
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

fn cartilage() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/protocols/cartilage.toml")
}

fn rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// (thickness, φ0, modulus factor) of the zones of `cartilage.toml`.
const ZONES: [(f64, f64, f64); 3] = [(0.2, 0.85, 0.4), (0.5, 0.8, 1.0), (0.3, 0.7, 2.5)];
const LOAD: f64 = 0.2;

#[test]
fn the_cartilage_example_settles_to_the_exact_layered_statics() {
    let dir = tempfile::tempdir().unwrap();
    let file = cartilage();
    let result = poro(
        &["run", file.to_str().unwrap(), "--n", "60", "--out", "out"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(result.status.success(), "{stderr}");
    let out = dir.path().join("out");
    // Linear elasticity: m (1 − 1/J) = −S, J = 1/(1 + S/m) in each zone.
    let j = |m: f64| 1.0 / (1.0 + LOAD / m);
    let exact = 1.0 - ZONES.iter().map(|&(h, _, m)| h * j(m)).sum::<f64>();
    let history = rows(&out.join("history.csv"));
    let last = history.last().unwrap();
    assert!(
        (last[1] - exact).abs() <= 1e-9 * (1.0 - exact) + 1e-11,
        "a = {} vs {exact}",
        last[1]
    );
    for row in &history {
        assert!((row[3] + LOAD).abs() < 1e-12, "σ' at the piston: {row:?}");
    }
    // probes.csv: t,X,x,phi,...,sigma,p; the last sample's three probes, one per zone.
    let probes = rows(&out.join("probes.csv"));
    for (row, &(_, phi0, m)) in probes[probes.len() - 3..].iter().zip(&ZONES) {
        let phi = 1.0 - (1.0 - phi0) / j(m);
        assert!(
            (row[3] - phi).abs() < 1e-8,
            "φ at X = {}: {} vs {phi}",
            row[1],
            row[3]
        );
        assert!(
            (row[9] + LOAD).abs() < 1e-8,
            "σ' at X = {}: {}",
            row[1],
            row[9]
        );
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let p = &summary["parameters"];
    assert_eq!(p["formulation"], "lagrangian");
    assert_eq!(p["discretisation"], "finite-volume");
    let mean: f64 = ZONES.iter().map(|&(h, phi0, _)| h * phi0).sum();
    assert!((p["phi0"].as_f64().unwrap() - mean).abs() < 1e-15);
    let layers = p["layers"].as_array().unwrap();
    assert_eq!(layers.len(), 3);
    assert_eq!(layers[0]["modulus_factor"], 0.4);
    assert_eq!(layers[2]["permeability_factor"], 0.3);
    assert_eq!(layers[1]["elasticity"], "linear");
    let a = summary["protocol"]["final_settlement"].as_f64().unwrap();
    assert!((a - exact).abs() < 1e-14, "{a} vs {exact}");
}

#[test]
fn dimensional_layers_are_lengths_and_moduli() {
    let text = r#"
        control = "stress"
        waveform = "step"
        amplitude = 0.1
        thickness = "2mm"
        aggregate_modulus = "0.5MPa"
        hydraulic_permeability = "1e-15m^4/Ns"
        [[layer]]
        thickness = "0.5mm"
        phi0 = 0.85
        aggregate_modulus = "0.25MPa"
        [[layer]]
        thickness = "1.5mm"
        phi0 = 0.75
        hydraulic_permeability = "4e-16m^4/Ns"
    "#;
    let s = ScenarioFile::from_toml("inline", text)
        .unwrap()
        .resolve()
        .unwrap();
    assert_eq!(s.layers.len(), 2);
    assert!((s.layers[0].thickness - 0.25).abs() < 1e-15);
    assert!((s.layers[0].modulus_factor - 0.5).abs() < 1e-15);
    assert_eq!(s.layers[0].permeability_factor, 1.0);
    assert!((s.layers[1].permeability_factor - 0.4).abs() < 1e-15);
    let bad = text.replace("\"1.5mm\"", "\"1.4mm\"");
    let e = ScenarioFile::from_toml("inline", &bad)
        .unwrap()
        .resolve()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("layer.thickness") && e.contains("thickness = 0.002 m"),
        "{e}"
    );
}

#[test]
fn bad_layered_input_exits_2_naming_the_parameter_and_writes_nothing() {
    let base = std::fs::read_to_string(cartilage()).unwrap();
    let ramp = base
        .replace("control = \"stress\"", "control = \"displacement\"")
        .replace(
            "waveform = \"step\"",
            "waveform = \"ramp-hold\"\nramp_time = 0.1",
        )
        .replace("amplitude = 0.2", "amplitude = 0.1");
    let cases: [(&str, String, &[&str], &[&str]); 7] = [
        (
            "thickness",
            base.replace("thickness = 0.3", "thickness = 0.25"),
            &[],
            &["layer.thickness", "[0.2, 0.5, 0.25]", "sum to 0.95"],
        ),
        (
            "chebyshev",
            base.clone(),
            &["--discretisation", "chebyshev"],
            &["discretisation", "finite-volume"],
        ),
        (
            "formulation",
            ramp.clone(),
            &["--formulation", "eulerian"],
            &["formulation", "lagrangian"],
        ),
        (
            "both",
            ramp.clone(),
            &["--drainage", "both"],
            &["drainage = both", "symmetric under X -> 1 - X"],
        ),
        (
            "periodic",
            base.replace("control = \"stress\"", "")
                .replace("waveform = \"step\"", "")
                .replace("amplitude = 0.2", "amplitude = 0.1"),
            &[],
            &["layer", "non-periodic"],
        ),
        (
            "phi0",
            base.clone(),
            &["--phi0", "0.5"],
            &["phi0", "each layer"],
        ),
        (
            "cells",
            base.replace("thickness = 0.2", "thickness = 0.05")
                .replace("thickness = 0.5", "thickness = 0.65"),
            &["--n", "10"],
            &["`n` = 10", "at least 20 cells"],
        ),
    ];
    for (name, text, args, words) in cases {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("s.toml"), text).unwrap();
        let mut all = vec!["run", "s.toml"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", "out"]);
        let result = poro(&all, dir.path());
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(2), "{name}: {stderr}");
        for w in words {
            assert!(stderr.contains(w), "{name}: `{w}` not in {stderr}");
        }
        assert!(!dir.path().join("out").exists(), "{name}: wrote output");
    }
}
