//! The layered material of a scenario with `[[layer]]` tables (`crate::scenario::layers`):
//! its layers built from the validated keys, and its protocol checked against every layer
//! (a load must be one that each layer's elasticity, scaled by its modulus factor, carries
//! at equilibrium).

use crate::error::CliError;
use crate::protocol_run::waveform;
use crate::scenario::Scenario;
use poroelastic::simulation::{Layer, Layered};
use poroelastic::{Control, ElasticityLaw, PermeabilityLaw, Protocol, StandardConstitutive};

/// The layers of `scenario` (a bad law parameter for a layer's φ0 is bad input).
pub fn material(scenario: &Scenario) -> Result<Layered<ElasticityLaw, PermeabilityLaw>, CliError> {
    let layers = scenario
        .layers
        .iter()
        .map(|l| {
            Ok(Layer {
                thickness: l.thickness,
                constitutive: StandardConstitutive::from_specs(
                    &l.laws.elasticity,
                    &l.laws.permeability,
                    l.phi0,
                )?,
                modulus: l.modulus_factor,
                permeability: l.permeability_factor,
            })
        })
        .collect::<Result<Vec<_>, poroelastic::PoroError>>()
        .map_err(CliError::Model)?;
    Layered::new(layers).map_err(CliError::Model)
}

/// The protocol of `scenario` on `layers`: under stress control checked against each
/// layer's scaled elasticity in turn; under displacement control against the mean φ0.
pub fn protocol(
    scenario: &Scenario,
    layers: &Layered<ElasticityLaw, PermeabilityLaw>,
) -> Result<Protocol, CliError> {
    let p = &scenario.protocol;
    let waveform = waveform(scenario)?;
    let make = |i: usize| match p.control {
        Control::Displacement => Protocol::displacement(
            waveform.clone(),
            scenario.amplitude,
            p.offset,
            layers.mean_porosity(),
        ),
        Control::Stress => Protocol::stress(
            waveform.clone(),
            scenario.amplitude,
            p.offset,
            layers.elasticity(i),
        ),
    };
    for i in 1..layers.layers().len() {
        make(i).map_err(CliError::Model)?;
    }
    make(0).map_err(CliError::Model)
}
