//! Unit tests of the scenario reader.

use super::*;
use approx::assert_relative_eq;
use poroelastic::{ElasticityKind, PermeabilityKind};

#[test]
fn toml_with_pi_period_resolves() {
    let f = ScenarioFile::from_toml("s.toml", "phi0 = 0.5\namplitude = 0.1\nperiod = \"2pi\"\n")
        .unwrap();
    let s = f.resolve().unwrap();
    assert_eq!(s.phi0, 0.5);
    assert_relative_eq!(s.period, 2.0 * std::f64::consts::PI, max_relative = 1e-15);
    assert_eq!(s.laws.elasticity.kind(), ElasticityKind::Hencky);
}

#[test]
fn each_bad_value_names_its_parameter() {
    let cases: [(&str, &str); 8] = [
        ("phi0 = 1.5", "phi0"),
        ("amplitude = 0.8", "amplitude"),
        ("period = -1.0", "period"),
        ("period = \"xpi\"", "period"),
        ("elasticity = \"rubber\"", "elasticity"),
        ("n = 2", "n"),
        ("rtol = 0.0", "rtol"),
        ("integrator = \"euler\"", "integrator"),
    ];
    for (text, name) in cases {
        // A misspelt name fails as the file is read, a value out of range as it is resolved.
        let err = ScenarioFile::from_toml("s.toml", text)
            .and_then(ScenarioFile::resolve)
            .unwrap_err();
        let message = err.to_string();
        assert!(message.contains(&format!("`{name}`")), "{text}: {message}");
    }
    assert!(ScenarioFile::from_toml("s.toml", "phi0 = ").is_err());
    assert!(ScenarioFile::from_toml("s.toml", "colour = 3").is_err());
}

#[test]
fn defaults_follow_the_measured_rules() {
    // T = 0.3π: degree 48, periodic tolerance rtol; T = 0.001π: ⌈3.5/√(0.00314)⌉ = 63 and
    // 3e-6·T = 9.4e-9 < 1e-8.
    let slow = ScenarioFile::default().resolve().unwrap();
    assert_eq!((slow.n, slow.periodic_tol), (48, 1e-8));
    let fast = ScenarioFile::from_toml("s.toml", "period = \"0.001pi\"\namplitude = 0.02")
        .unwrap()
        .resolve()
        .unwrap();
    assert_eq!(fast.n, 63);
    assert_relative_eq!(
        fast.periodic_tol,
        3e-6 * 0.001 * std::f64::consts::PI,
        max_relative = 1e-15
    );
    // Finite volumes at the figure-2 case: the estimate 1.5 (1/400)²/(0.3π) · (1/3) ·
    // 0.2/√0.3 = 1.21e-6 misses 1e-6, so 500 cells (`defaults::default_finite_volume_grid`);
    // at T = 100π, 400 (the smallest default).
    let fv = ScenarioFile::from_toml("s.toml", "discretisation = \"finite-volume\"")
        .unwrap()
        .resolve()
        .unwrap();
    assert_eq!((fv.n, fv.n_default), (500, true));
    let slow_fv = ScenarioFile::from_toml(
        "s.toml",
        "discretisation = \"finite-volume\"\nperiod = \"100pi\"",
    )
    .unwrap()
    .resolve()
    .unwrap();
    assert_eq!(slow_fv.n, 400);
    let given = ScenarioFile::from_toml("s.toml", "discretisation = \"finite-volume\"\nn = 64")
        .unwrap()
        .resolve()
        .unwrap();
    assert_eq!((given.n, given.n_default), (64, false));
}

#[test]
fn options_override_the_file() {
    let file = ScenarioFile::from_toml("s.toml", "phi0 = 0.5\nn = 30").unwrap();
    let cli = ScenarioFile {
        n: Some(64),
        ..ScenarioFile::default()
    };
    let s = file.overridden_by(cli).resolve().unwrap();
    assert_eq!((s.phi0, s.n), (0.5, 64));
}

#[test]
fn a_table_reads_as_the_same_file_and_a_bad_pair_is_named_by_its_key() {
    let text =
        "phi0 = 0.5\nperiod = \"0.3pi\"\nn = 16\nprobes = [0.25, 1]\nelasticity = \"Linear\"\n";
    let table: toml::Table = toml::from_str(text).unwrap();
    assert_eq!(
        ScenarioFile::from_table(table).unwrap(),
        ScenarioFile::from_toml("s.toml", text).unwrap()
    );
    let bad = |text: &str| {
        let table: toml::Table = toml::from_str(text).unwrap();
        ScenarioFile::from_table(table).unwrap_err().to_string()
    };
    assert_eq!(
        bad("n = 16\nphi0 = \"half\""),
        "parameter `phi0`: invalid type: string \"half\", expected f64"
    );
    let unknown = bad("colour = 3");
    assert!(
        unknown.starts_with("parameter `colour`: unknown field `colour`"),
        "{unknown}"
    );
    assert_eq!(
        bad("discretisation = \"chebychev\""),
        "parameter `discretisation` = chebychev is out of range: allowed one of chebyshev, \
         finite-volume"
    );
}

#[test]
fn names_in_any_case_and_misspelt_names_in_a_file() {
    let s = ScenarioFile::from_toml(
        "s.toml",
        "elasticity = \"Hencky\"\npermeability = \"Power-Law\"\nintegrator = \"RADAU5\"",
    )
    .unwrap()
    .resolve()
    .unwrap();
    assert_eq!(
        (
            s.laws.elasticity.kind(),
            s.laws.permeability.kind(),
            s.integrator
        ),
        (
            ElasticityKind::Hencky,
            PermeabilityKind::PowerLaw,
            Integrator::Radau5
        )
    );
    // Before the scenario was typed, any discretisation other than `chebyshev` ran as finite
    // volumes.
    let err = ScenarioFile::from_toml("s.toml", "discretisation = \"chebychev\"").unwrap_err();
    let message = err.to_string();
    assert!(
        message.starts_with(
            "scenario file s.toml: line 1, column 18: parameter `discretisation` = chebychev is \
             out of range: allowed one of chebyshev, finite-volume"
        ),
        "{message}"
    );
    for key in [
        "elasticity",
        "permeability",
        "formulation",
        "integrator",
        "periodic",
    ] {
        let message = ScenarioFile::from_toml("s.toml", &format!("{key} = \"nonsense\""))
            .unwrap_err()
            .to_string();
        assert!(
            message.contains(&format!(
                "parameter `{key}` = nonsense is out of range: allowed one of "
            )),
            "{message}"
        );
    }
}

#[test]
fn shooting_needs_a_run_until_periodic() {
    let err = ScenarioFile::from_toml("s.toml", "periodic = \"shooting\"\ncycles = 2")
        .unwrap()
        .resolve()
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("parameter `periodic` = shooting is out of range"),
        "{err}"
    );
    assert!(!err.contains("NaN"), "{err}");
}

#[test]
fn laws_with_parameters_in_a_file_and_bad_ones_located() {
    let s = ScenarioFile::from_toml(
        "s.toml",
        "elasticity = \"holmes-mow:beta=0.25\"\npermeability = \"Holmes-Mow:kappa=0.5,M=6\"",
    )
    .unwrap()
    .resolve()
    .unwrap();
    assert_eq!(s.laws.elasticity.values(), [0.25]);
    assert_eq!(s.laws.permeability.values(), [0.5, 6.0]);
    let plan = crate::plan::Plan::new(&s).unwrap();
    assert_eq!(plan.constitutive.permeability().spec(), s.laws.permeability);
    let message =
        ScenarioFile::from_toml("s.toml", "phi0 = 0.5\nelasticity = \"holmes-mow:beta=11\"")
            .unwrap_err()
            .to_string();
    assert!(
        message.starts_with(
            "scenario file s.toml: line 2, column 14: parameter `elasticity`: the elasticity law \
             `holmes-mow`: parameter `beta` = 11 is out of range: allowed [0, 10]"
        ),
        "{message}"
    );
}
