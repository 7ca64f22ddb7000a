//! Constitutive laws: derivatives against central differences, the normalisation
//! k(φ0) = 1, σ'_φ(φ0) = 1/(1 − φ0), D(φ0) = 1, positivity of D, the Lagrangian
//! diffusivity, and the typed errors. Every built-in law is checked, the exponential
//! (Holmes–Mow) laws within their representable range J ≤ J_max (`holmes_mow.rs`; beyond it
//! they refuse with a typed error, checked here too).

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::constitutive::{
    porosity_of_volume_ratio, volume_ratio, ElasticityKind, Hencky, KozenyCarman, LinearElastic,
    PermeabilityKind, PowerLaw,
};
use poroelastic::{
    Constitutive, Elasticity, ElasticityLaw, Permeability, PermeabilityLaw, PoroError,
};

const PHI0S: [f64; 3] = [0.25, 0.5, 0.75];

fn grid() -> Vec<f64> {
    (1..20).map(|i| 0.05 * i as f64).collect()
}

fn elasticities(phi0: f64) -> Vec<ElasticityLaw> {
    ElasticityKind::ALL
        .iter()
        .map(|&k| ElasticityLaw::new(k, phi0).unwrap())
        .collect()
}

fn permeabilities(phi0: f64) -> Vec<PermeabilityLaw> {
    PermeabilityKind::ALL
        .iter()
        .map(|&k| PermeabilityLaw::new(k, phi0).unwrap())
        .collect()
}

/// Whether φ lies well inside the representable range J ≤ `max_j` of the laws checked
/// (J ≤ 0.99 J_max; every φ for the laws without an exponential, J_max = ∞). Within it the
/// exponential laws vary on scales ≥ 1/|d ln f/dφ| ≳ 5e-4 ℓ at the grid points, so the
/// truncation error of the differences below stays ≲ 3e-7.
fn in_range(phi0: f64, phi: f64, max_j: f64) -> bool {
    volume_ratio(phi0, phi) <= 0.99 * max_j
}

/// Central difference with step h = 1e-5 ℓ, ℓ = min(φ, 1 − φ) the distance to the edge of
/// the domain (the length over which the laws vary by O(1)): truncation (h/ℓ)²/6 ≈ 2e-11
/// and rounding ε/(h/ℓ) ≈ 2e-11 relative, both far below the 1e-6 asserted. The error is
/// measured against the natural size of a derivative, |exact| + |f|/ℓ, so that derivatives
/// crossing zero are judged fairly.
fn check_derivative(label: &str, phi: f64, f: impl Fn(f64) -> f64, exact: f64) {
    let ell = phi.min(1.0 - phi);
    let h = 1e-5 * ell;
    let fd = (f(phi + h) - f(phi - h)) / (2.0 * h);
    let size = exact.abs() + f(phi).abs() / ell;
    let err = (fd - exact).abs() / size;
    assert!(
        err < 1e-6,
        "{label} at φ = {phi}: fd {fd} vs exact {exact} (rel {err:e})"
    );
}

#[test]
fn elasticity_derivatives_match_central_differences() {
    for phi0 in PHI0S {
        for law in elasticities(phi0) {
            for phi in grid() {
                if !in_range(phi0, phi, law.max_volume_ratio()) {
                    continue;
                }
                let r = law.response(phi).unwrap();
                let name = format!("{} dσ'/dφ (φ0 = {phi0})", law.name());
                check_derivative(&name, phi, |p| law.stress(p).unwrap(), r.first);
                let name = format!("{} d²σ'/dφ² (φ0 = {phi0})", law.name());
                check_derivative(&name, phi, |p| law.stress_derivative(p).unwrap(), r.second);
                // J form: the same check in the variable J about J(φ), step relative to J.
                let j = volume_ratio(phi0, phi);
                let rj = law.response_j(j).unwrap();
                assert_abs_diff_eq!(rj.value, r.value, epsilon = 1e-15 * (1.0 + r.value.abs()));
                let h = 1e-5 * (j - (1.0 - phi0)).min(j);
                let s = |jj: f64| law.response_j(jj).unwrap();
                let fd1 = (s(j + h).value - s(j - h).value) / (2.0 * h);
                let fd2 = (s(j + h).first - s(j - h).first) / (2.0 * h);
                let ell = h / 1e-5;
                assert_abs_diff_eq!(
                    fd1,
                    rj.first,
                    epsilon = 1e-6 * (rj.first.abs() + rj.value.abs() / ell)
                );
                assert!(
                    abs_diff_eq!(
                        fd2,
                        rj.second,
                        epsilon = 1e-6 * (rj.second.abs() + rj.first.abs() / ell)
                    ),
                    "{} σ'_JJ at J = {j}",
                    law.name()
                );
            }
        }
    }
}

#[test]
fn permeability_derivatives_match_central_differences() {
    for phi0 in PHI0S {
        for law in permeabilities(phi0) {
            for phi in grid() {
                if !in_range(phi0, phi, law.max_volume_ratio()) {
                    continue;
                }
                let k = law.response(phi).unwrap();
                let name = format!("{} dk/dφ (φ0 = {phi0})", law.name());
                check_derivative(&name, phi, |p| law.permeability(p).unwrap(), k.first);
            }
        }
        let law = PowerLaw::with_exponent(phi0, 2.5).unwrap();
        for phi in grid() {
            let k = law.response(phi).unwrap();
            check_derivative(
                "power-law n = 2.5",
                phi,
                |p| law.permeability(p).unwrap(),
                k.first,
            );
        }
    }
}

#[test]
fn every_law_is_normalised_at_the_relaxed_state() {
    for phi0 in PHI0S {
        for law in elasticities(phi0) {
            let r = law.response(phi0).unwrap();
            // σ'(φ0) = 0 and σ'_φ(φ0) = 1/(1 − φ0) up to the rounding of J = (1 − φ0)/(1 − φ0).
            assert!(
                r.value.abs() < 1e-15,
                "{}: σ'(φ0) = {}",
                law.name(),
                r.value
            );
            let expected = 1.0 / (1.0 - phi0);
            assert!(
                abs_diff_eq!(r.first, expected, epsilon = 1e-14 * expected),
                "{}",
                law.name()
            );
        }
        for law in permeabilities(phi0) {
            let k = law.permeability(phi0).unwrap();
            assert!(
                abs_diff_eq!(k, 1.0, epsilon = 1e-15),
                "{}: k(φ0) = {k}",
                law.name()
            );
        }
        for e in elasticities(phi0) {
            for k in permeabilities(phi0) {
                let c = Constitutive::new(e, k).unwrap();
                let d = c.diffusivity(phi0).unwrap();
                assert!(
                    abs_diff_eq!(d, 1.0, epsilon = 1e-14),
                    "{}/{}: D(φ0) = {d}",
                    e.name(),
                    k.name()
                );
                let dl = c.lagrangian_diffusivity(1.0).unwrap().value;
                assert_abs_diff_eq!(dl, 1.0, epsilon = 1e-14);
            }
        }
    }
}

/// Hencky's σ'_J = (1 − ln J)/J² vanishes at J = e, i.e. φ_e = 1 − (1 − φ0)/e.
fn hencky_limit(phi0: f64) -> f64 {
    1.0 - (1.0 - phi0) / std::f64::consts::E
}

#[test]
fn diffusivity_is_positive_on_a_fine_grid_except_hencky_beyond_j_e() {
    for phi0 in PHI0S {
        for e in elasticities(phi0) {
            for k in permeabilities(phi0) {
                let c = Constitutive::new(e, k).unwrap();
                let max_j = e.max_volume_ratio().min(k.max_volume_ratio());
                for i in 1..10_000 {
                    let phi = i as f64 * 1e-4;
                    let d = c.diffusivity(phi);
                    if volume_ratio(phi0, phi) > max_j {
                        assert!(
                            matches!(d, Err(PoroError::BeyondExponentialRange { .. })),
                            "{}/{} at φ = {phi}: {d:?}",
                            e.name(),
                            k.name()
                        );
                    } else if e.kind() == ElasticityKind::Hencky && phi >= hencky_limit(phi0) {
                        assert!(
                            matches!(d, Err(PoroError::NonPositiveDiffusivity { .. })),
                            "Hencky/{} at φ = {phi}: {d:?}",
                            k.name()
                        );
                    } else {
                        let d = d.unwrap();
                        assert!(
                            d > 0.0 && d.is_finite(),
                            "{}/{} φ = {phi}",
                            e.name(),
                            k.name()
                        );
                    }
                }
            }
        }
        // Just inside the Hencky limit D has a simple zero: D(φ_e − 2δ) ≈ 2 D(φ_e − δ) up to
        // the curvature term, relative size ~ δ |D''/D'| ≲ 1e-5 for δ = 1e-7; asserted 1e-4.
        let c = Constitutive::new(Hencky::new(phi0).unwrap(), KozenyCarman::new(phi0).unwrap())
            .unwrap();
        let delta = 1e-7;
        let d1 = c.diffusivity(hencky_limit(phi0) - delta).unwrap();
        let d2 = c.diffusivity(hencky_limit(phi0) - 2.0 * delta).unwrap();
        assert!(d1 > 0.0, "{d1} {d2}");
        assert!(abs_diff_eq!(d2 / d1, 2.0, epsilon = 1e-4), "{d1} {d2}");
    }
}

#[test]
fn diffusivity_derivative_matches_central_differences() {
    for phi0 in PHI0S {
        for e in elasticities(phi0) {
            for k in permeabilities(phi0) {
                let c = Constitutive::new(e, k).unwrap();
                let max_j = e.max_volume_ratio().min(k.max_volume_ratio());
                for phi in grid() {
                    if e.kind() == ElasticityKind::Hencky && phi > hencky_limit(phi0) - 0.01 {
                        continue;
                    }
                    if !in_range(phi0, phi, max_j) {
                        continue;
                    }
                    let d = c.diffusivity_with_derivative(phi).unwrap();
                    let name = format!("D' {}/{} φ0 = {phi0}", e.name(), k.name());
                    check_derivative(&name, phi, |p| c.diffusivity(p).unwrap(), d.first);
                }
            }
        }
    }
}

/// D_L(J) = k σ'_J / J, with σ'_J = σ'_φ dφ/dJ and dφ/dJ = (1 − φ0)/J² (checked against
/// the φ-form laws to 1e-13), and D_L' against central differences in J.
#[test]
fn lagrangian_diffusivity_is_consistent() {
    for phi0 in PHI0S {
        for e in elasticities(phi0) {
            for k in permeabilities(phi0) {
                let c = Constitutive::new(e, k).unwrap();
                let max_j = e.max_volume_ratio().min(k.max_volume_ratio());
                for phi in grid() {
                    if e.kind() == ElasticityKind::Hencky && phi > hencky_limit(phi0) - 0.01 {
                        continue;
                    }
                    if !in_range(phi0, phi, max_j) {
                        continue;
                    }
                    let j = volume_ratio(phi0, phi);
                    let dl = c.lagrangian_diffusivity(j).unwrap();
                    let phi_j = (1.0 - phi0) / (j * j);
                    let expected =
                        k.permeability(phi).unwrap() * e.stress_derivative(phi).unwrap() * phi_j
                            / j;
                    assert_abs_diff_eq!(dl.value, expected, epsilon = 1e-13 * expected);
                    // Central difference in J, step 1e-5 of the distance to J = 1 − φ0.
                    let ell = (j - (1.0 - phi0)).min(j);
                    let h = 1e-5 * ell;
                    let f = |jj: f64| c.lagrangian_diffusivity(jj).unwrap().value;
                    let fd = (f(j + h) - f(j - h)) / (2.0 * h);
                    let size = dl.first.abs() + dl.value / ell;
                    assert!(
                        abs_diff_eq!(fd, dl.first, epsilon = 1e-6 * size),
                        "{}/{}",
                        e.name(),
                        k.name()
                    );
                }
            }
        }
    }
    assert_abs_diff_eq!(
        porosity_of_volume_ratio(0.3, volume_ratio(0.3, 0.7)),
        0.7,
        epsilon = 1e-15
    );
}

#[test]
fn porosity_outside_the_domain_is_a_typed_error() {
    let phi0 = 0.75;
    for bad in [0.0, 1.0, -0.1, 1.5, f64::NAN] {
        for law in elasticities(phi0) {
            match law.stress(bad) {
                Err(PoroError::PorosityOutOfDomain { law: name, phi }) => {
                    assert_eq!(name, law.name());
                    assert!(phi.is_nan() || phi == bad);
                }
                other => panic!("{}: {other:?}", law.name()),
            }
        }
        for law in permeabilities(phi0) {
            assert!(matches!(
                law.permeability(bad),
                Err(PoroError::PorosityOutOfDomain { .. })
            ));
        }
    }
    let e = LinearElastic::new(phi0).unwrap();
    assert!(matches!(
        e.response_j(0.25),
        Err(PoroError::VolumeRatioOutOfDomain { .. })
    ));
    let msg = e.stress(1.2).unwrap_err().to_string();
    assert!(
        msg.contains("1.2") && msg.contains("(0, 1)") && msg.contains("linear"),
        "{msg}"
    );
}

#[test]
fn law_names_parse_and_bad_names_are_reported() {
    for (kind, name) in ElasticityKind::ALL.iter().zip(ElasticityKind::NAMES) {
        assert_eq!(name.parse::<ElasticityKind>().unwrap(), *kind);
        assert_eq!(kind.to_string(), *name);
    }
    for (kind, name) in PermeabilityKind::ALL.iter().zip(PermeabilityKind::NAMES) {
        assert_eq!(name.parse::<PermeabilityKind>().unwrap(), *kind);
    }
    let err = ElasticityLaw::parse("hookean", 0.5).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("`hookean`"), "{msg}");
    assert!(
        msg.contains("linear, hencky, neo-hookean, log-neo-hookean"),
        "{msg}"
    );
    let err = PermeabilityLaw::parse("kozeny", 0.5).unwrap_err();
    assert!(err
        .to_string()
        .contains("kozeny-carman, power-law, constant"));
    let c =
        poroelastic::StandardConstitutive::from_names("log-neo-hookean", "power-law", 0.6).unwrap();
    assert_eq!(c.elasticity().kind(), ElasticityKind::LogNeoHookean);
    assert_eq!(c.permeability().kind(), PermeabilityKind::PowerLaw);
}

#[test]
fn law_parameters_are_validated() {
    assert!(matches!(
        LinearElastic::new(1.0),
        Err(PoroError::InvalidParameter { .. })
    ));
    assert!(PowerLaw::with_exponent(0.5, 0.0).is_err());
    assert!(poroelastic::constitutive::NeoHookean::with_lame_ratio(0.5, -0.1).is_err());
    assert_eq!(
        Constitutive::new(
            LinearElastic::new(0.5).unwrap(),
            KozenyCarman::new(0.6).unwrap()
        )
        .unwrap_err(),
        PoroError::MismatchedPorosity {
            elasticity: 0.5,
            permeability: 0.6
        }
    );
}

/// Closed forms at one point (φ0 = 0.75, φ = 0.6, J = 0.625) from the tables of the module
/// docs, computed by hand: linear σ' = 1 − 1/J = −0.6; Hencky ln(0.625)/0.625; Kozeny–Carman
/// (0.25²/0.75³)·0.6³/0.4².
#[test]
fn laws_take_their_published_values() {
    let (phi0, phi) = (0.75, 0.6);
    let j: f64 = 0.625;
    let lin = LinearElastic::new(phi0).unwrap().stress(phi).unwrap();
    assert_abs_diff_eq!(lin, (phi - phi0) / (1.0 - phi0), epsilon = 1e-15);
    let h = Hencky::new(phi0).unwrap().stress(phi).unwrap();
    assert_abs_diff_eq!(h, j.ln() / j, epsilon = 1e-15);
    let nh = ElasticityLaw::parse("neo-hookean", phi0)
        .unwrap()
        .stress(phi)
        .unwrap();
    let r = 0.515;
    assert_abs_diff_eq!(
        nh,
        ((j * j - 1.0) / j + r * (j - 1.0)) / (r + 2.0),
        epsilon = 1e-15
    );
    let lnh = ElasticityLaw::parse("log-neo-hookean", phi0)
        .unwrap()
        .stress(phi)
        .unwrap();
    assert_abs_diff_eq!(
        lnh,
        ((j * j - 1.0) / j + r * j.ln() / j) / (r + 2.0),
        epsilon = 1e-15
    );
    let kc = KozenyCarman::new(phi0).unwrap().permeability(phi).unwrap();
    let expected = 0.25f64.powi(2) / 0.75f64.powi(3) * phi.powi(3) / 0.4f64.powi(2);
    assert_abs_diff_eq!(kc, expected, epsilon = 1e-15 * expected);
    let pl = PowerLaw::new(phi0).unwrap().permeability(phi).unwrap();
    assert_abs_diff_eq!(pl, 0.8f64.powi(3), epsilon = 1e-15);
    // Linear elasticity with constant permeability: D = (1 − φ)/(1 − φ0) (spec note).
    let c = poroelastic::StandardConstitutive::from_names("linear", "constant", phi0).unwrap();
    assert_abs_diff_eq!(c.diffusivity(phi).unwrap(), 0.4 / 0.25, epsilon = 1e-15);
}
