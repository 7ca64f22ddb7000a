//! The `[[layer]]` tables of a scenario: a layered material, piecewise constant in the
//! reference coordinate X from the piston (first table) to the base (last), run by
//! `poroelastic::simulation::run_layered_protocol` (`docs/theory.md`, "Layered materials").
//!
//! ```toml
//! [[layer]]
//! thickness = 0.2              # a fraction of the layer (all sum to 1, within 1e-9), or in a
//!                              # dimensional scenario a length ("0.4mm"; all sum to thickness)
//! phi0 = 0.85                  # the layer's relaxed porosity
//! elasticity = "neo-hookean"   # its laws (default: the scenario's), with parameters
//! permeability = "kozeny-carman"
//! modulus_factor = 0.4         # its oedometric modulus over the scenario's (default 1), or in
//!                              # a dimensional scenario aggregate_modulus = "0.2MPa"
//! permeability_factor = 3.0    # its k(φ0) over the scenario's (default 1), or
//!                              # hydraulic_permeability = "3e-15m^4/Ns"
//! ```
//!
//! The scenario's modulus and permeability stay the reference scales (the time scale). A
//! layered scenario runs the Lagrangian form (another `formulation` is refused) on finite
//! volumes (the default; `chebyshev` is refused), a non-periodic protocol, and takes φ0 from
//! its layers (the scenario's `phi0` is their mean, `Σ h_i φ0_i`, and may not be given).

use super::choice::Discretisation;
use super::error::ScenarioError;
use super::laws::{deserialize_optional_law, Laws};
use super::si::{SiScales, SiValue};
use crate::quantity::Dimension;
use poroelastic::simulation::{Formulation, THICKNESS_TOLERANCE};
use poroelastic::{ElasticitySpec, PermeabilitySpec};
use serde::{Deserialize, Serialize};

/// One `[[layer]]` table as written; every key optional.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LayerKeys {
    /// Thickness: a fraction, or a length in a dimensional scenario.
    pub thickness: Option<SiValue>,
    /// Relaxed porosity.
    pub phi0: Option<f64>,
    /// Elasticity law (default: the scenario's).
    #[serde(default, deserialize_with = "deserialize_optional_law")]
    pub elasticity: Option<ElasticitySpec>,
    /// Permeability law (default: the scenario's).
    #[serde(default, deserialize_with = "deserialize_optional_law")]
    pub permeability: Option<PermeabilitySpec>,
    /// Oedometric modulus over the reference.
    pub modulus_factor: Option<f64>,
    /// k(φ0) over the reference.
    pub permeability_factor: Option<f64>,
    /// The layer's aggregate modulus (Pa), in a dimensional scenario.
    pub aggregate_modulus: Option<SiValue>,
    /// The layer's hydraulic permeability [m⁴/(N·s)], in a dimensional scenario.
    pub hydraulic_permeability: Option<SiValue>,
}

/// A validated layer (serialised in `summary.json` under `layers`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LayerChoice {
    /// Thickness as a fraction of the whole.
    pub thickness: f64,
    /// Relaxed porosity φ0 ∈ (0, 1).
    pub phi0: f64,
    /// The laws with their parameters.
    #[serde(flatten)]
    pub laws: Laws,
    /// Oedometric modulus over the reference.
    pub modulus_factor: f64,
    /// k(φ0) over the reference.
    pub permeability_factor: f64,
}

fn out_of_range(name: &'static str, value: impl ToString, allowed: impl ToString) -> ScenarioError {
    ScenarioError::out_of_range(name, value, allowed)
}

fn positive(name: &'static str, value: f64) -> Result<f64, ScenarioError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(out_of_range(name, value, "(0, inf)"))
    }
}

/// A factor given directly or as an SI value over the reference scale `reference` (one of
/// them; the SI form only in a dimensional scenario).
fn factor(
    direct: (&'static str, Option<f64>),
    si: (&'static str, &Option<SiValue>, Dimension),
    reference: Option<f64>,
) -> Result<f64, ScenarioError> {
    match (direct.1, si.1) {
        (Some(_), Some(_)) => Err(out_of_range(
            direct.0,
            "given",
            format!(
                "not with layer {} (the same property in SI units): give one",
                si.0
            ),
        )),
        (Some(f), None) => positive(direct.0, f),
        (None, Some(value)) => {
            let reference = reference.ok_or_else(|| {
                out_of_range(
                    si.0,
                    "given",
                    "only in a dimensional scenario (with thickness, \
                 aggregate_modulus and a permeability)",
                )
            })?;
            positive(si.0, value.si(si.0, si.2)? / reference)
        }
        (None, None) => Ok(1.0),
    }
}

/// Validates the layers against the scenario's `laws` (their defaults) and `scales` (of a
/// dimensional scenario); no tables is a homogeneous material.
pub fn resolve(
    tables: &[LayerKeys],
    laws: Laws,
    scales: Option<SiScales>,
) -> Result<Vec<LayerChoice>, ScenarioError> {
    let mut layers = Vec::with_capacity(tables.len());
    for t in tables {
        let thickness = match &t.thickness {
            None => {
                return Err(out_of_range(
                    "layer.thickness",
                    "missing",
                    "given for every layer",
                ))
            }
            Some(SiValue::Number(h)) => positive("layer.thickness", *h)?,
            Some(v @ SiValue::Text(_)) => {
                let s = scales.ok_or_else(|| {
                    out_of_range(
                        "layer.thickness",
                        format!("{v:?}"),
                        "a fraction of the layer (a length only in a dimensional scenario)",
                    )
                })?;
                positive(
                    "layer.thickness",
                    v.si("layer.thickness", Dimension::Length)?,
                )? / s.thickness
            }
        };
        let phi0 = t
            .phi0
            .ok_or_else(|| out_of_range("layer.phi0", "missing", "given for every layer"))?;
        if !(phi0 > 0.0 && phi0 < 1.0) {
            return Err(out_of_range("layer.phi0", phi0, "(0, 1)"));
        }
        let modulus_factor = factor(
            ("layer.modulus_factor", t.modulus_factor),
            (
                "layer.aggregate_modulus",
                &t.aggregate_modulus,
                Dimension::Pressure,
            ),
            scales.map(|s| s.aggregate_modulus),
        )?;
        let permeability_factor = factor(
            ("layer.permeability_factor", t.permeability_factor),
            (
                "layer.hydraulic_permeability",
                &t.hydraulic_permeability,
                Dimension::HydraulicPermeability,
            ),
            scales.map(|s| s.hydraulic_permeability),
        )?;
        layers.push(LayerChoice {
            thickness,
            phi0,
            laws: Laws {
                elasticity: t.elasticity.unwrap_or(laws.elasticity),
                permeability: t.permeability.unwrap_or(laws.permeability),
            },
            modulus_factor,
            permeability_factor,
        });
    }
    let sum: f64 = layers.iter().map(|l| l.thickness).sum();
    if !layers.is_empty() && !((sum - 1.0).abs() <= THICKNESS_TOLERANCE) {
        let values: Vec<String> = match scales {
            Some(s) => layers
                .iter()
                .map(|l| format!("{} m", l.thickness * s.thickness))
                .collect(),
            None => layers.iter().map(|l| l.thickness.to_string()).collect(),
        };
        let allowed = match scales {
            Some(s) => format!(
                "lengths summing to thickness = {} m (they sum to {} m)",
                s.thickness,
                sum * s.thickness
            ),
            None => {
                format!("fractions summing to 1 within {THICKNESS_TOLERANCE:e} (they sum to {sum})")
            }
        };
        return Err(out_of_range(
            "layer.thickness",
            format!("[{}]", values.join(", ")),
            allowed,
        ));
    }
    Ok(layers)
}

/// Checks that each layer holds at least one of the `n` uniform cells (thickness ≥ 1/n), so
/// that the faces moved onto the layers' ends are distinct; else bad input naming `n`.
pub fn check_cells(layers: &[LayerChoice], n: usize) -> Result<(), ScenarioError> {
    match layers.iter().map(|l| l.thickness).reduce(f64::min) {
        Some(thinnest) if thinnest * (n as f64) < 1.0 => Err(out_of_range(
            "n",
            n,
            format!(
                "at least {} cells with these layers: each needs one (the thinnest is {thinnest} \
                 of the whole)",
                (1.0 / thinnest).ceil()
            ),
        )),
        _ => Ok(()),
    }
}

/// The mean relaxed porosity `Σ h_i φ0_i`.
pub fn mean_porosity(layers: &[LayerChoice]) -> f64 {
    layers.iter().map(|l| l.thickness * l.phi0).sum()
}

/// The formulation of a layered scenario: Lagrangian (another given one is refused, naming
/// `formulation`); `resolved` unchanged for a homogeneous one.
pub fn formulation(
    layered: bool,
    given: Option<Formulation>,
    resolved: Formulation,
) -> Result<Formulation, ScenarioError> {
    match given {
        _ if !layered => Ok(resolved),
        Some(f) if f != Formulation::Lagrangian => Err(out_of_range(
            "formulation",
            f.name(),
            "lagrangian with [[layer]] tables (the layers are fixed in X; in x they move with \
             the solid)",
        )),
        _ => Ok(Formulation::Lagrangian),
    }
}

/// The discretisation of a layered scenario: finite volumes (Chebyshev collocation is
/// refused, naming `discretisation`); `given` unchanged for a homogeneous one.
pub fn discretisation(
    layered: bool,
    given: Option<Discretisation>,
) -> Result<Option<Discretisation>, ScenarioError> {
    match given {
        _ if !layered => Ok(given),
        Some(Discretisation::Chebyshev) => Err(out_of_range(
            "discretisation",
            "chebyshev",
            "finite-volume with [[layer]] tables (J and φ jump at the interfaces, which one \
             polynomial cannot follow; the finite volumes put cell faces on them)",
        )),
        _ => Ok(Some(Discretisation::FiniteVolume)),
    }
}
