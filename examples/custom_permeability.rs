//! A user-defined permeability law plugged into the model's constitutive pair.
//!
//! Holmes & Mow (1990, J. Biomech. 23, 1145–1156) proposed for soft hydrated tissues
//! the strain-dependent permeability
//!
//! ```text
//! k/k0 = [(J − φ_s0)/(1 − φ_s0)]^κ · exp[M (J² − 1)/2],
//! ```
//!
//! with φ_s0 = 1 − φ0 the relaxed solid fraction and J = (1 − φ0)/(1 − φ) the volume ratio.
//! Since (J − φ_s0)/(1 − φ_s0) = (1 − φ0)φ/(φ0(1 − φ)) =: r, we have
//! k(φ) = r^κ e^{M(J² − 1)/2} and dk/dφ = k [κ/(φ(1 − φ)) + M J³/(1 − φ0)]; k(φ0) = 1.
//! The values κ = 1, M = 4 below are illustrative. The law is also built in
//! (`holmes-mow:kappa=1,m=4`, `poroelastic::constitutive::HolmesMowPermeability`); the example
//! checks that both agree.
//!
//! Run with `cargo run -p mol-examples --example custom_permeability`.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use mol_time::bdf::BdfOptions;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::constitutive::{Derivatives1, Hencky};
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunSettings};
use poroelastic::{Constitutive, Elasticity, Parameters, Permeability, PermeabilityLaw, PoroError};

/// Holmes–Mow exponential permeability.
struct HolmesMow {
    phi0: f64,
    kappa: f64,
    m: f64,
}

impl Permeability for HolmesMow {
    fn name(&self) -> &str {
        "holmes-mow"
    }

    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }

    fn evaluate(&self, phi: f64) -> Derivatives1 {
        let solid0 = 1.0 - self.phi0;
        let j = solid0 / (1.0 - phi);
        let r = solid0 * phi / (self.phi0 * (1.0 - phi));
        let value = r.powf(self.kappa) * (0.5 * self.m * (j * j - 1.0)).exp();
        let first = value * (self.kappa / (phi * (1.0 - phi)) + self.m * j * j * j / solid0);
        Derivatives1 { value, first }
    }
}

fn main() -> Result<(), PoroError> {
    let phi0 = 0.75;
    let laws = Constitutive::new(
        Hencky::new(phi0)?,
        HolmesMow {
            phi0,
            kappa: 1.0,
            m: 4.0,
        },
    )?;

    // The normalisation every law must satisfy (round-off level).
    let k0 = laws.permeability().permeability(phi0)?;
    let d0 = laws.diffusivity(phi0)?;
    assert!(abs_diff_eq!(k0, 1.0, epsilon = 1e-15), "k(φ0) = {k0}");
    assert!(abs_diff_eq!(d0, 1.0, epsilon = 1e-14), "D(φ0) = {d0}");
    println!("Holmes–Mow with Hencky, φ0 = {phi0}: k(φ0) = {k0}, D(φ0) = {d0}");

    // dk/dφ against a central difference (h = 1e-6: truncation and rounding ~1e-10).
    let phi = 0.6;
    let h = 1e-6;
    let k = |p: f64| laws.permeability().permeability(p);
    let fd = (k(phi + h)? - k(phi - h)?) / (2.0 * h);
    let exact = laws.permeability().permeability_derivative(phi)?;
    assert_abs_diff_eq!(fd, exact, epsilon = 1e-7 * exact.abs());

    // The built-in law of the same name is the same function (to a few ulps).
    let builtin = PermeabilityLaw::parse("holmes-mow:kappa=1,m=4", phi0)?;
    for i in 1..=9 {
        let phi = 0.1 * i as f64;
        let (mine, theirs) = (laws.permeability().response(phi)?, builtin.response(phi)?);
        assert_abs_diff_eq!(mine.value, theirs.value, epsilon = 1e-14 * mine.value);
        assert_abs_diff_eq!(mine.first, theirs.first, epsilon = 1e-14 * mine.first.abs());
    }

    println!("{:>6} {:>14} {:>14} {:>14}", "φ", "σ'(φ)", "k(φ)", "D(φ)");
    for i in 1..=8 {
        let phi = 0.1 * i as f64;
        let d = laws.diffusivity(phi)?;
        assert!(d > 0.0);
        println!(
            "{phi:>6.2} {:>14.6e} {:>14.6e} {d:>14.6e}",
            laws.elasticity().stress(phi)?,
            laws.permeability().permeability(phi)?
        );
    }

    // A porosity outside (0, 1) is a typed error naming the law, not a NaN.
    match laws.diffusivity(1.2) {
        Err(e) => println!("φ = 1.2 refused: {e}"),
        Ok(d) => panic!("φ = 1.2 accepted: D = {d}"),
    }

    // The same model run with the user's law in place of Kozeny–Carman: nothing else changes.
    let parameters = Parameters::new(phi0, 0.1, 0.3 * std::f64::consts::PI)?;
    let settings = RunSettings {
        parameters,
        formulation: Formulation::Eulerian,
        drainage: Drainage::Piston,
        grid: Grid::Chebyshev(32),
        method: Method::Bdf(BdfOptions::default()),
        options: Options::with_tolerances(1e-8, 1e-10),
        stop: CycleStop::Fixed(3),
        samples: 101,
        outputs: Outputs::default(),
        periodic: Default::default(),
        max_seconds: None,
    };
    let result = run(laws, parameters.loading(), &settings)?;
    let e = result.energy;
    println!(
        "3 cycles with Holmes–Mow: σ'(a) in [{:.5}, {:.5}], mass error {:.1e}, work {:.6e}, dissipation {:.6e}",
        result.extremes.sigma_piston.min,
        result.extremes.sigma_piston.max,
        result.mass_error,
        e.work_per_cycle,
        e.dissipation_per_cycle
    );
    // Mass is exact to round-off whatever the law; work and dissipation agree once the
    // transient (e^{−π² t}, t = 3T ≈ 2.8: 1e-12) has gone, to the time tolerance.
    assert!(result.mass_error < 1e-12);
    assert_abs_diff_eq!(
        e.work_per_cycle,
        e.dissipation_per_cycle,
        epsilon = 1e-6 * e.work_per_cycle
    );
    Ok(())
}
