//! The Holmes–Mow laws (`constitutive/holmes_mow.rs`): the permeability against its published
//! J form, the solid's reduction from FEBio's strain energy to confined compression, its
//! small-strain expansion (the linear law with modulus M), the representable range, the
//! parameters read from their written form, and runs with both laws (periodic state, exact
//! mass, work = dissipation, Eulerian = Lagrangian).

use approx::assert_relative_eq;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::constitutive::{
    volume_ratio, HolmesMowPermeability, HolmesMowSolid, DEFAULT_HOLMES_MOW_BETA,
};
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunSettings};
use poroelastic::{
    Elasticity, ElasticityLaw, Parameters, Permeability, PermeabilityLaw, PoroError,
    StandardConstitutive,
};

/// Holmes & Mow (1990): k/k0 = [(J − φs0)/(1 − φs0)]^κ e^{M(J² − 1)/2}, φs0 = 1 − φ0, written
/// in J as published.
fn published_permeability(phi0: f64, kappa: f64, m: f64, j: f64) -> f64 {
    let solid0 = 1.0 - phi0;
    ((j - solid0) / (1.0 - solid0)).powf(kappa) * (0.5 * m * (j * j - 1.0)).exp()
}

#[test]
fn permeability_is_the_published_law_and_one_at_the_relaxed_state() {
    for phi0 in [0.2, 0.5, 0.8] {
        for (kappa, m) in [(1.0, 4.0), (0.0848, 4.638), (2.0, 0.0), (0.0, 10.0)] {
            let law = HolmesMowPermeability::with_exponents(phi0, kappa, m).unwrap();
            assert_eq!(law.permeability(phi0).unwrap(), 1.0);
            for phi in [0.05, 0.3, phi0, 0.6, 0.85] {
                let j = volume_ratio(phi0, phi);
                if j > law.max_volume_ratio() {
                    continue;
                }
                let expected = published_permeability(phi0, kappa, m, j);
                // The φ form r^κ e^{…} with r = (1 − φ0)φ/(φ0(1 − φ)): a few ulps apart.
                assert_relative_eq!(
                    law.permeability(phi).unwrap(),
                    expected,
                    max_relative = 1e-13
                );
            }
        }
    }
}

/// Q of FEBio's Holmes–Mow strain energy, β/(Λ + 2G) [(2G − Λ)(I1 − 3) + Λ(I2 − 3) −
/// (Λ + 2G) ln J²], for F = diag(J, 1, 1) (I1 = J² + 2, I2 = 2J² + 1), with G = 1, Λ = ratio.
fn febio_exponent(beta: f64, ratio: f64, j: f64) -> f64 {
    let (lambda, g) = (ratio, 1.0);
    let (i1, i2) = (j * j + 2.0, 2.0 * j * j + 1.0);
    beta / (lambda + 2.0 * g)
        * ((2.0 * g - lambda) * (i1 - 3.0) + lambda * (i2 - 3.0)
            - (lambda + 2.0 * g) * (j * j).ln())
}

#[test]
fn solid_stress_is_the_derivative_of_febios_energy_in_confined_compression() {
    // W/M = (e^Q − 1)/(4β) (c = M/(2β)); σ' = dW/dJ, checked by a central difference with
    // h = 1e-5 (truncation h²|W'''|/6 ≲ 1e-9 of σ' here), for three Lamé ratios: Q, hence σ',
    // does not depend on Λ/G.
    let phi0 = 0.6;
    for beta in [0.1, DEFAULT_HOLMES_MOW_BETA, 2.0] {
        let law = HolmesMowSolid::with_beta(phi0, beta).unwrap();
        for j in [0.5, 0.8, 1.2, 2.0] {
            for ratio in [0.0, 0.515, 5.0] {
                let w = |jj: f64| (febio_exponent(beta, ratio, jj).exp() - 1.0) / (4.0 * beta);
                let h = 1e-5;
                let fd = (w(j + h) - w(j - h)) / (2.0 * h);
                let s = law.response_j(j).unwrap();
                assert_relative_eq!(fd, s.value, max_relative = 1e-8);
            }
        }
    }
}

#[test]
fn solid_is_linear_with_modulus_m_at_small_strain() {
    // σ'(1 + ε) = ε − ε²/2 + (1/2 + 2β)ε³ + O(ε⁴) (g = (J − 1/J)/2, Q = 2βε² + O(ε³)):
    // σ'(φ0) = 0, σ'_J(1) = 1 and the next two coefficients from σ'(1 ± ε) at ε = 1e-3
    // (O(ε²) error: a few 1e-5 of the coefficient at β = 3; bound 1e-3).
    for phi0 in [0.25, 0.75] {
        for beta in [0.0, 0.5, 3.0] {
            let law = HolmesMowSolid::with_beta(phi0, beta).unwrap();
            let relaxed = law.response(phi0).unwrap();
            assert_eq!(relaxed.value, 0.0);
            assert_relative_eq!(relaxed.first, 1.0 / (1.0 - phi0), max_relative = 1e-15);
            // The even and odd parts of σ'(1 ± ε) isolate the two coefficients up to O(ε²).
            let eps = 1e-3;
            let (up, down) = (
                law.response_j(1.0 + eps).unwrap().value,
                law.response_j(1.0 - eps).unwrap().value,
            );
            let quadratic = 0.5 * (up + down) / (eps * eps);
            let cubic = (0.5 * (up - down) - eps) / (eps * eps * eps);
            assert_relative_eq!(quadratic, -0.5, max_relative = 1e-3);
            let expected = 0.5 + 2.0 * beta;
            assert_relative_eq!(cubic, expected, max_relative = 1e-3);
        }
    }
}

#[test]
fn beyond_the_exponential_range_is_a_typed_error() {
    let phi0 = 0.75;
    // Permeability: J_max = √(1 + 200/M) = √51 for M = 4.
    let k = HolmesMowPermeability::new(phi0).unwrap();
    assert_relative_eq!(k.max_volume_ratio(), 51f64.sqrt(), max_relative = 1e-15);
    let beyond = 1.0 - (1.0 - phi0) / (1.001 * k.max_volume_ratio());
    let within = 1.0 - (1.0 - phi0) / (0.999 * k.max_volume_ratio());
    assert!(k.permeability(within).unwrap().is_finite());
    assert!(matches!(
        k.permeability(beyond),
        Err(PoroError::BeyondExponentialRange { .. })
    ));
    // Solid: Q(J_max) = 100.
    let s = HolmesMowSolid::new(phi0).unwrap();
    let j = s.max_volume_ratio();
    assert_relative_eq!(
        DEFAULT_HOLMES_MOW_BETA * (j * j - 1.0 - 2.0 * j.ln()),
        100.0,
        max_relative = 1e-13
    );
    let message = s.response_j(1.01 * j).unwrap_err().to_string();
    assert!(
        message.contains("holmes-mow") && message.contains("e^100"),
        "{message}"
    );
    // No limit without the exponential.
    assert_eq!(
        HolmesMowSolid::with_beta(phi0, 0.0)
            .unwrap()
            .max_volume_ratio(),
        f64::INFINITY
    );
}

#[test]
fn parameters_are_read_and_recorded() {
    let phi0 = 0.5;
    let e = ElasticityLaw::parse("HOLMES-MOW:beta=2", phi0).unwrap();
    assert_eq!(e.spec().values(), [2.0]);
    let k = PermeabilityLaw::parse("holmes-mow:m=6", phi0).unwrap();
    assert_eq!(k.spec().values(), [1.0, 6.0]);
    assert_eq!(k.spec().to_string(), "holmes-mow:kappa=1,m=6");
    let p = PermeabilityLaw::parse("power-law:n=2.5", phi0).unwrap();
    assert_relative_eq!(p.permeability(0.25).unwrap(), 0.5f64.powf(2.5));
    let nh = ElasticityLaw::parse("neo-hookean:lambda_over_g=1", phi0).unwrap();
    // r = 1: σ' = [(J − 1/J) + (J − 1)]/3 at J = 2 (φ = 0.75): (1.5 + 1)/3.
    assert_relative_eq!(nh.stress(0.75).unwrap(), 2.5 / 3.0, max_relative = 1e-15);
    let err = ElasticityLaw::parse("holmes-mow:beta=-1", phi0).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the elasticity law `holmes-mow`: parameter `beta` = -1 is out of range: allowed [0, 10]"
    );
    let err = PermeabilityLaw::parse("constant:n=1", phi0).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the permeability law `constant` has no parameter `n`; it has no parameters"
    );
}

/// The figure-2 loading (φ0 = 0.75, A = 0.2, T = 0.3π) with both Holmes–Mow laws, Chebyshev
/// degree 24, until the cycle-to-cycle RMS difference is below 1e-7.
fn holmes_mow_run(formulation: Formulation) -> poroelastic::simulation::RunResult {
    let parameters = Parameters::figure2();
    let laws =
        StandardConstitutive::from_names("holmes-mow", "holmes-mow:kappa=1,m=4", parameters.phi0())
            .unwrap();
    let settings = RunSettings {
        parameters,
        formulation,
        drainage: Drainage::Piston,
        grid: Grid::Chebyshev(24),
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(1e-8, 1e-10),
        stop: CycleStop::Periodic {
            tolerance: 1e-7,
            max_cycles: 200,
        },
        samples: 101,
        outputs: Outputs {
            profiles: false,
            ..Outputs::default()
        },
        periodic: Default::default(),
        max_seconds: None,
    };
    run(laws, parameters.loading(), &settings).unwrap()
}

#[test]
fn runs_with_both_holmes_mow_laws_reach_the_periodic_state_exactly_conserving_mass() {
    let eulerian = holmes_mow_run(Formulation::Eulerian);
    let lagrangian = holmes_mow_run(Formulation::Lagrangian);
    for (name, r) in [("eulerian", &eulerian), ("lagrangian", &lagrangian)] {
        let e = r.energy;
        eprintln!(
            "{name}: {} cycles, rms {:.1e}, mass error {:.1e}, work {:.6e}, dissipation {:.6e}",
            r.cycles, r.periodic_rms, r.mass_error, e.work_per_cycle, e.dissipation_per_cycle
        );
        assert!(
            r.converged,
            "{name}: not periodic after {} cycles",
            r.cycles
        );
        // The exact mass identity of both formulations (docs/model.md), whatever the law.
        assert!(r.mass_error < 1e-10, "{name}: {}", r.mass_error);
        // Periodic state: the piston's work per cycle is dissipated by the flow, to the
        // time and space discretisation error (1e-4 relative at degree 24).
        assert_relative_eq!(
            e.work_per_cycle,
            e.dissipation_per_cycle,
            max_relative = 1e-4
        );
    }
    // The two formulations discretise the same problem: φ(a, t) over the last cycle agrees to
    // the spatial error of degree 24 (1e-4 asserted).
    let diff = eulerian
        .samples
        .iter()
        .zip(&lagrangian.samples)
        .map(|(a, b)| (a.piston.phi - b.piston.phi).abs())
        .fold(0.0, f64::max);
    assert!(diff < 1e-4, "Eulerian vs Lagrangian φ(a, t): {diff:e}");
}
