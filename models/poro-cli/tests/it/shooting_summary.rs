//! `--periodic`: the `periodic` block of `summary.json` reports the method used and its cost,
//! and a bad value exits 2 naming the parameter and the allowed names, writing nothing.

use std::path::Path;
use std::process::Command;

fn poro(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// At T = 0.01π, A = 0.01 (Chebyshev degree 24, coarse but enough for the counts) the transient
/// needs ~40 cycles (δ_c falls by e^{−π²T} ≈ 0.73 per cycle to 9.4e-8) and shooting 6 (two
/// Newton steps of two cycles each after the first two); `auto` picks shooting there
/// (estimate ln(1/9.4e-8)/(π²·0.0314) = 52 > 10 cycles) and transient at T = π.
#[test]
fn summary_reports_the_periodic_method_and_its_cost() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let out_s = out.to_string_lossy().to_string();
        let mut args = vec!["run", "--amplitude", "0.01", "--n", "24", "--samples", "11"];
        args.extend(extra);
        args.extend(["--out", &out_s]);
        let r = poro(&args, dir.path());
        assert_eq!(
            r.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&r.stderr)
        );
        assert!(String::from_utf8_lossy(&r.stdout).contains("periodic regime by"));
        summary(&out)
    };
    let shooting = run("s", &["--period", "0.01pi", "--periodic", "shooting"]);
    let transient = run("t", &["--period", "0.01pi", "--periodic", "transient"]);
    let auto_fast = run("a", &["--period", "0.01pi"]);
    let auto_slow = run("b", &["--period", "1pi", "--periodic", "auto"]);
    let p = &shooting["periodic"];
    assert_eq!(p["method"], "shooting");
    let newton = p["newton_iterations"].as_u64().unwrap();
    let integrations = p["period_integrations"].as_u64().unwrap();
    assert!((1..=4).contains(&newton), "{p}");
    assert!(p["krylov_iterations"].as_u64().unwrap() >= newton);
    assert!(integrations >= 2 + 2 * newton && integrations <= 12, "{p}");
    assert_eq!(shooting["cycles"].as_u64().unwrap(), integrations);
    let t = &transient["periodic"];
    assert_eq!(t["method"], "transient");
    assert_eq!(t["newton_iterations"], 0);
    assert_eq!(t["krylov_iterations"], 0);
    assert_eq!(t["period_integrations"], transient["cycles"]);
    assert!(t["period_integrations"].as_u64().unwrap() >= 30, "{t}");
    assert_eq!(auto_fast["periodic"]["method"], "shooting");
    assert_eq!(auto_slow["periodic"]["method"], "transient");
    assert_eq!(shooting["parameters"]["periodic"], "shooting");
}

#[test]
fn unknown_periodic_method_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out_s = out.to_string_lossy().to_string();
    let r = poro(
        &["run", "--periodic", "newton", "--out", &out_s],
        dir.path(),
    );
    assert_eq!(r.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(
        stderr.contains("`periodic`") && stderr.contains("newton"),
        "{stderr}"
    );
    assert!(stderr.contains("transient, shooting, auto"), "{stderr}");
    assert!(!out.exists());
}
