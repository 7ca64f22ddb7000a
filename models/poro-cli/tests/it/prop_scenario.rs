//! Property tests of the scenario parser and of the command line (proptest), imported from the
//! library `poro_cli`. Properties:
//!
//! - random TOML documents (every scenario key, known from `poro_cli::scenario::keys`, and
//!   unknown keys; numbers including 0, negatives, huge, `nan`, `inf`, strings, names in any
//!   case, arrays, booleans) and raw random strings: `from_toml` either fails with a `scenario
//!   file` error, or `resolve` either fails naming one of the keys in backquotes, or returns a
//!   scenario whose every value is inside its documented range;
//! - random argument vectors for `poro run`: exit 0 (a run), 2 (bad input: stderr names a
//!   parameter, nothing is written) or 3 (numerical failure), never a panic (exit 101) or a
//!   signal.

use poro_cli::scenario::keys::scenario_keys;
use poro_cli::scenario::{
    ScenarioArgs, ScenarioError, ScenarioFile, MAX_N, MAX_PERIOD, MAX_RAMP_CYCLES, MIN_PERIOD,
};
use proptest::prelude::*;
use std::process::Command;

fn toml_value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-2.0f64..2.0).prop_map(|x| format!("{x:?}")),
        prop_oneof![
            Just("0"),
            Just("0.0"),
            Just("-0.0"),
            Just("nan"),
            Just("inf"),
            Just("-inf"),
            Just("1e308"),
            Just("1e-320"),
            Just("3"),
            Just("48"),
            Just("5000"),
            Just("-1"),
            Just("18446744073709551615"),
            Just("true"),
            Just("[]"),
            Just("[0.25, 2.0]"),
            Just("[0.5]"),
            Just("\"0.3pi\""),
            Just("\"pi\""),
            Just("\"-pi\""),
            Just("\"1e9pi\""),
            Just("\"hencky\""),
            Just("\"kozeny-carman\""),
            Just("\"chebyshev\""),
            Just("\"finite-volume\""),
            Just("\"radau5\""),
            Just("\"lagrangian\""),
            Just("\"Hencky\""),
            Just("\"shooting\""),
            Just("\"AUTO\""),
            Just("\"chebychev\""),
            Just("\"\"")
        ]
        .prop_map(String::from),
        "\"[a-z\\-π]{0,12}\"".prop_map(|s| s),
        (0u64..100_000).prop_map(|n| n.to_string()),
    ]
}

fn toml_document() -> impl Strategy<Value = String> {
    let key = prop_oneof![
        9 => (0usize..scenario_keys().len()).prop_map(|k| scenario_keys()[k].to_string()),
        1 => "[a-z_]{1,8}",
    ];
    proptest::collection::vec((key, toml_value()), 0..8).prop_map(|pairs| {
        let mut seen = std::collections::HashSet::new();
        pairs
            .into_iter()
            .filter(|(k, _)| seen.insert(k.clone()))
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect()
    })
}

/// The property shared by both generators.
fn check(text: &str) -> Result<(), TestCaseError> {
    let file = match ScenarioFile::from_toml("s.toml", text) {
        Ok(file) => file,
        Err(e) => {
            let is_file = matches!(e, ScenarioError::File { .. } | ScenarioError::Syntax { .. });
            prop_assert!(is_file, "{e}");
            prop_assert!(e.to_string().starts_with("scenario file s.toml: "), "{e}");
            return Ok(());
        }
    };
    match file.resolve() {
        Ok(s) => {
            prop_assert!(s.phi0 > 0.0 && s.phi0 < 1.0);
            prop_assert!(s.amplitude > 0.0 && s.amplitude < s.phi0);
            prop_assert!((MIN_PERIOD..=MAX_PERIOD).contains(&s.period));
            prop_assert!(s.n >= 4 && s.n <= MAX_N);
            prop_assert!(s.rtol > 0.0 && s.rtol < 1.0 && s.atol > 0.0 && s.atol < 1.0);
            prop_assert!(s.samples >= 3 && s.periodic_tol > 0.0 && s.periodic_tol < 1.0);
            prop_assert!(s.max_cycles >= 1);
            prop_assert!(s.probes.iter().all(|x| (0.0..=1.0).contains(x)));
            prop_assert!(s.ramp_cycles <= MAX_RAMP_CYCLES);
        }
        Err(e) => {
            let message = e.to_string();
            prop_assert!(
                scenario_keys()
                    .iter()
                    .any(|k| message.contains(&format!("parameter `{k}` = "))),
                "{message}"
            );
            prop_assert!(message.contains("allowed"), "{message}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn random_toml_is_a_clear_error_or_a_valid_scenario(text in toml_document()) {
        check(&text)?;
    }

    #[test]
    fn raw_strings_never_panic(text in "(?s).{0,80}") {
        check(&text)?;
    }

    #[test]
    fn mutated_valid_documents_never_panic(
        cut in 0usize..120, insert in "[ =\\[\\]\"a-z0-9.\\n-]{0,6}",
    ) {
        let valid = "phi0 = 0.5\namplitude = 0.1\nperiod = \"2pi\"\nn = 12\nprobes = [0.5]\n";
        let at = cut.min(valid.len());
        let text = format!("{}{insert}{}", &valid[..at], &valid[at..]);
        check(&text)?;
    }
}

fn option_value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("0.5".to_string()),
        Just("0".into()),
        Just("-1".into()),
        Just("nan".into()),
        Just("inf".into()),
        Just("1e400".into()),
        Just("0.3pi".into()),
        Just("pi".into()),
        Just("hencky".into()),
        Just("radau5".into()),
        Just("chebyshev".into()),
        Just("Hencky".into()),
        Just("shooting".into()),
        Just("".into()),
        Just("x".into()),
        Just("0.25,0.5".into()),
        Just("12".into()),
        (0.0f64..1.0).prop_map(|x| format!("{x:.3}")),
    ]
}

/// The scenario options of `poro run`, from their clap definition (`ScenarioArgs`).
fn options() -> Vec<String> {
    use clap::Args as _;
    ScenarioArgs::augment_args(clap::Command::new("run"))
        .get_arguments()
        .filter_map(|a| a.get_long().map(str::to_string))
        .collect()
}

/// The options among [`options`] that are flags (`--history`): they take no value.
fn flags() -> Vec<String> {
    use clap::Args as _;
    ScenarioArgs::augment_args(clap::Command::new("run"))
        .get_arguments()
        .filter(|a| !a.get_action().takes_values())
        .filter_map(|a| a.get_long().map(str::to_string))
        .collect()
}

proptest! {
    // Each case starts a process; the runs that get through are one cycle on ≤ 12 nodes.
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_arguments_exit_0_2_or_3_never_panic(
        picked in proptest::collection::vec((0usize..options().len(), option_value()), 0..4),
    ) {
        let (options, flags) = (options(), flags());
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let mut args: Vec<String> = vec!["run".into()];
        for (k, v) in &picked {
            args.push(format!("--{}", options[*k]));
            if !flags.contains(&options[*k]) {
                args.push(v.clone());
            }
        }
        // Keep the runs that are valid short (later options override earlier ones).
        args.extend(["--n", "12", "--cycles", "1", "--samples", "5", "--discretisation",
            "chebyshev"].map(String::from));
        args.push("--out".into());
        args.push(out.to_string_lossy().into_owned());
        let result = Command::new(env!("CARGO_BIN_EXE_poro")).args(&args).output().unwrap();
        let code = result.status.code();
        let stderr = String::from_utf8_lossy(&result.stderr);
        prop_assert!(matches!(code, Some(0 | 2 | 3)), "{args:?}: {code:?} {stderr}");
        if code == Some(2) {
            prop_assert!(!out.exists(), "{args:?} wrote outputs");
            // Named as the option (`--ramp-time`) or as its scenario key (`ramp_time`).
            let named = options.iter().any(|o| stderr.contains(&format!("`{o}`"))
                || stderr.contains(&format!("--{o}"))
                || stderr.contains(&format!("`{}`", o.replace('-', "_"))));
            prop_assert!(named, "{args:?}: {stderr}");
        }
    }
}

#[test]
fn every_scenario_option_is_a_scenario_key() {
    // File-only keys (docs/cli.md): periodic_tol, max_cycles, the dimensional keys and the
    // [[layer]] tables.
    let file_only = [
        "periodic_tol",
        "max_cycles",
        "thickness",
        "aggregate_modulus",
        "hydraulic_permeability",
        "intrinsic_permeability",
        "viscosity",
        "displacement",
        "frequency",
        "layer",
    ];
    let keys = scenario_keys();
    assert!(file_only.iter().all(|k| keys.contains(k)));
    let options = options();
    assert_eq!(options.len(), keys.len() - file_only.len(), "{options:?}");
    // An option's words are joined by `-`, a key's by `_` (`--ramp-cycles`, `ramp_cycles`).
    assert!(
        options.iter().all(|o| {
            let key = o.replace('-', "_");
            keys.contains(&key.as_str()) && !file_only.contains(&key.as_str())
        }),
        "{options:?}"
    );
}
