//! Dimensional scenarios: the keys in SI units and the scales they define.
//!
//! A scenario is dimensional when it gives `thickness` L (m), `aggregate_modulus` H_A = M (Pa)
//! and one permeability: `hydraulic_permeability` k_h [m⁴/(N·s)], or
//! `intrinsic_permeability` k0 (m²) with `viscosity` μ (Pa·s) (water, 1e-3, by default). Each
//! value is a number in SI base units or a string with a unit (`crate::quantity`: `"2mm"`,
//! `"0.5MPa"`, `"1e-15m^4/Ns"`). The scales of the model (paper §2.9) are then
//!
//! ```text
//! length L,  stress and pressure M,  time T_pe = L²/(k_h M) = μL²/(k0 M),
//! velocity and flux L/T_pe,
//! ```
//!
//! and the loading may be given in SI units: `displacement` (m), the peak compression
//! (A = displacement/L, instead of `amplitude`), and `frequency` (Hz) or the loading period as
//! a time (`"10s"`) (T = 1/(f T_pe), instead of `period`). [`SiScales`] converts both ways;
//! the stress amplitude of stress-controlled loading, when there is one, converts by
//! [`SiScales::stress_to_model`] (a load in Pa over M).
//!
//! The run itself is dimensionless: a dimensional scenario is its dimensionless twin (same
//! φ0, A, T), and its outputs carry SI columns beside the dimensionless ones
//! (`crate::scenario::si_columns`).

use super::error::ScenarioError;
use crate::quantity::{parse_quantity, Dimension};
use poroelastic::dimensional::WATER_VISCOSITY;
use serde::ser::SerializeMap;
use serde::{Deserialize, Serialize, Serializer};

/// A dimensional value as written: a number in SI base units or a string with a unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SiValue {
    /// A number, in SI base units.
    Number(f64),
    /// A number with a unit, such as `"2mm"`.
    Text(String),
}

impl SiValue {
    /// The value in SI base units, or the error naming the key `name`.
    pub fn si(&self, name: &'static str, dimension: Dimension) -> Result<f64, ScenarioError> {
        let text = match self {
            SiValue::Number(x) => x.to_string(),
            SiValue::Text(t) => t.clone(),
        };
        parse_quantity(&text, dimension)
            .map(|q| q.si)
            .map_err(|allowed| ScenarioError::out_of_range(name, text, allowed))
    }
}

/// The dimensional keys of a scenario file, as written (each optional).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SiKeys {
    /// `thickness` (m).
    pub thickness: Option<SiValue>,
    /// `aggregate_modulus` (Pa).
    pub aggregate_modulus: Option<SiValue>,
    /// `hydraulic_permeability` [m⁴/(N·s)].
    pub hydraulic_permeability: Option<SiValue>,
    /// `intrinsic_permeability` (m²).
    pub intrinsic_permeability: Option<SiValue>,
    /// `viscosity` [Pa·s].
    pub viscosity: Option<SiValue>,
    /// `displacement` (m).
    pub displacement: Option<SiValue>,
    /// `frequency` (Hz) (or a period, a time).
    pub frequency: Option<SiValue>,
}

/// The scales of a dimensional scenario, and the SI inputs it was given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiScales {
    /// L (m).
    pub thickness: f64,
    /// H_A = M (Pa).
    pub aggregate_modulus: f64,
    /// k_h = k0/μ [m⁴/(N·s)].
    pub hydraulic_permeability: f64,
    /// The intrinsic permeability k0 (m²) and viscosity μ (Pa·s), when given that way.
    pub intrinsic: Option<(f64, f64)>,
}

impl SiScales {
    /// T_pe = L²/(k_h M) (s).
    pub fn poroelastic_time(&self) -> f64 {
        self.thickness * self.thickness / (self.hydraulic_permeability * self.aggregate_modulus)
    }

    /// The velocity and flux scale L/T_pe [m/s].
    pub fn velocity(&self) -> f64 {
        self.thickness / self.poroelastic_time()
    }

    /// A stress or load in Pa as the model's (scaled by M).
    pub fn stress_to_model(&self, pascals: f64) -> f64 {
        pascals / self.aggregate_modulus
    }
}

impl SiKeys {
    /// Whether no key is given.
    pub fn is_empty(&self) -> bool {
        *self == SiKeys::default()
    }

    /// The scales, or `None` when no scale key is given; a partial or contradictory set is
    /// bad input naming the key.
    pub fn scales(&self) -> Result<Option<SiScales>, ScenarioError> {
        let scale_keys = [
            &self.thickness,
            &self.aggregate_modulus,
            &self.hydraulic_permeability,
            &self.intrinsic_permeability,
            &self.viscosity,
        ];
        if scale_keys.iter().all(|k| k.is_none()) {
            return Ok(None);
        }
        let need = |key: &'static str, value: &Option<SiValue>, dimension| match value {
            Some(v) => v.si(key, dimension),
            None => Err(ScenarioError::out_of_range(
                key,
                "missing",
                "a value: a dimensional scenario gives thickness, aggregate_modulus and \
                 hydraulic_permeability (or intrinsic_permeability with viscosity)",
            )),
        };
        let thickness = need("thickness", &self.thickness, Dimension::Length)?;
        let aggregate_modulus = need(
            "aggregate_modulus",
            &self.aggregate_modulus,
            Dimension::Pressure,
        )?;
        let (hydraulic_permeability, intrinsic) =
            match (&self.hydraulic_permeability, &self.intrinsic_permeability) {
                (Some(kh), None) => {
                    if self.viscosity.is_some() {
                        return Err(ScenarioError::out_of_range(
                            "viscosity",
                            "given",
                            "only with intrinsic_permeability (hydraulic_permeability is \
                             k0/μ already)",
                        ));
                    }
                    (
                        kh.si("hydraulic_permeability", Dimension::HydraulicPermeability)?,
                        None,
                    )
                }
                (None, Some(k0)) => {
                    let k0 = k0.si("intrinsic_permeability", Dimension::IntrinsicPermeability)?;
                    let mu = match &self.viscosity {
                        Some(v) => v.si("viscosity", Dimension::Viscosity)?,
                        None => WATER_VISCOSITY,
                    };
                    (k0 / mu, Some((k0, mu)))
                }
                (Some(_), Some(k0)) => {
                    return Err(ScenarioError::out_of_range(
                        "intrinsic_permeability",
                        format!("{k0:?}"),
                        "not with hydraulic_permeability: give one of the two",
                    ))
                }
                (None, None) => need(
                    "hydraulic_permeability",
                    &None,
                    Dimension::HydraulicPermeability,
                )
                .map(|kh| (kh, None))?,
            };
        Ok(Some(SiScales {
            thickness,
            aggregate_modulus,
            hydraulic_permeability,
            intrinsic,
        }))
    }

    /// The SI part of the scenario: the scales and the SI loading given.
    pub fn resolve(&self) -> Result<SiScenario, ScenarioError> {
        let scales = self.scales()?;
        let displacement = match &self.displacement {
            None => None,
            Some(d) => {
                scales.ok_or_else(|| needs_scales("displacement"))?;
                Some(d.si("displacement", Dimension::Length)?)
            }
        };
        let frequency = match &self.frequency {
            None => None,
            Some(f) => {
                scales.ok_or_else(|| needs_scales("frequency"))?;
                Some(f.si("frequency", Dimension::Frequency)?)
            }
        };
        Ok(SiScenario {
            scales,
            displacement,
            frequency,
        })
    }
}

fn needs_scales(key: &'static str) -> ScenarioError {
    ScenarioError::out_of_range(
        key,
        "given",
        "only in a dimensional scenario (with thickness, aggregate_modulus and a permeability)",
    )
}

/// The SI part of a validated scenario: the scales (if dimensional) and the SI loading given.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SiScenario {
    /// The scales; `None` for a dimensionless scenario.
    pub scales: Option<SiScales>,
    /// The peak compression (m), when given as `displacement` (then `scales` is set).
    pub displacement: Option<f64>,
    /// The loading frequency (Hz), when given as `frequency` (then `scales` is set).
    pub frequency: Option<f64>,
}

impl SiScenario {
    /// The dimensionless amplitude A = displacement/L, when the displacement was given.
    pub fn amplitude(&self) -> Option<f64> {
        Some(self.displacement? / self.scales?.thickness)
    }

    /// The dimensionless period T = 1/(f T_pe), when the frequency was given.
    pub fn period(&self) -> Option<f64> {
        Some(1.0 / (self.frequency? * self.scales?.poroelastic_time()))
    }
}

impl Serialize for SiScenario {
    /// The dimensional keys (null when not given) and `poroelastic_time` in seconds (null for a
    /// dimensionless scenario), in SI base units.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.scales;
        let mut map = serializer.serialize_map(Some(8))?;
        map.serialize_entry("thickness", &s.map(|s| s.thickness))?;
        map.serialize_entry("aggregate_modulus", &s.map(|s| s.aggregate_modulus))?;
        map.serialize_entry(
            "hydraulic_permeability",
            &s.map(|s| s.hydraulic_permeability),
        )?;
        map.serialize_entry(
            "intrinsic_permeability",
            &s.and_then(|s| s.intrinsic.map(|i| i.0)),
        )?;
        map.serialize_entry("viscosity", &s.and_then(|s| s.intrinsic.map(|i| i.1)))?;
        map.serialize_entry("displacement", &self.displacement)?;
        map.serialize_entry("frequency", &self.frequency)?;
        map.serialize_entry("poroelastic_time", &s.map(|s| s.poroelastic_time()))?;
        map.end()
    }
}
