//! The constitutive laws of a scenario, read the same way from a scenario file (serde) and
//! from the command line (clap): `name` or `name:key=value,…` (`power-law:n=3`,
//! `holmes-mow:kappa=1,m=4`, `neo-hookean:lambda_over_g=0.515`; names and keys in any case),
//! through `poroelastic::constitutive::LawSpec`, the one registry of the built-in laws and
//! their parameters.
//!
//! An unknown name is [`ScenarioError::UnknownName`] with the allowed names (as for every named
//! choice); an unknown parameter, a malformed `key=value` or a value out of range is
//! [`ScenarioError::Law`], whose message names the law, the parameter, the value and the
//! allowed range. In `summary.json` the laws are written as given (the name alone when every
//! parameter has its default) under `elasticity` and `permeability`, and every parameter
//! actually used under `elasticity_parameters` and `permeability_parameters` ([`Laws`]).

use super::error::ScenarioError;
use poroelastic::constitutive::{describe_parameters, LawKind, LawSpec};
use poroelastic::{ElasticityKind, ElasticitySpec, PermeabilityKind, PermeabilitySpec, PoroError};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::borrow::Cow;

/// The law written `text`, for the scenario key of its family (`elasticity`, `permeability`).
pub fn parse_law<K: LawKind>(text: &str) -> Result<LawSpec<K>, ScenarioError> {
    LawSpec::parse(text).map_err(|error| match error {
        PoroError::UnknownLaw { value, allowed, .. } => ScenarioError::UnknownName {
            name: K::FAMILY,
            value,
            allowed: allowed.to_vec(),
        },
        other => ScenarioError::Law {
            name: K::FAMILY,
            source: other,
        },
    })
}

/// serde `deserialize_with` of an optional law (with `#[serde(default)]`).
pub fn deserialize_optional_law<'de, D, K>(deserializer: D) -> Result<Option<LawSpec<K>>, D::Error>
where
    D: Deserializer<'de>,
    K: LawKind,
{
    let text = Cow::<'de, str>::deserialize(deserializer)?;
    parse_law(&text).map(Some).map_err(serde::de::Error::custom)
}

/// The two laws of a scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Laws {
    /// Elasticity law.
    pub elasticity: ElasticitySpec,
    /// Permeability law.
    pub permeability: PermeabilitySpec,
}

impl Default for Laws {
    /// The paper's laws: Hencky elasticity, Kozeny–Carman permeability.
    fn default() -> Self {
        Self {
            elasticity: LawSpec::new(ElasticityKind::Hencky),
            permeability: LawSpec::new(PermeabilityKind::KozenyCarman),
        }
    }
}

/// Every parameter of `spec` with its value, as a map.
struct Parameters<'a, K>(&'a LawSpec<K>);

impl<K: LawKind> Serialize for Parameters<'_, K> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.values().len()))?;
        for (p, v) in self.0.parameters() {
            map.serialize_entry(p.key, &v)?;
        }
        map.end()
    }
}

impl Serialize for Laws {
    /// `elasticity`, `permeability` (as written), `elasticity_parameters`,
    /// `permeability_parameters` (every parameter used, by key).
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(4))?;
        map.serialize_entry("elasticity", &self.elasticity)?;
        map.serialize_entry("permeability", &self.permeability)?;
        map.serialize_entry("elasticity_parameters", &Parameters(&self.elasticity))?;
        map.serialize_entry("permeability_parameters", &Parameters(&self.permeability))?;
        map.end()
    }
}

/// One line per law of the family `K`: its name and its parameters with defaults and ranges
/// (the help of `--elasticity` and `--permeability`, and `docs/cli.md`).
pub fn law_list<K: LawKind>() -> String {
    K::all()
        .iter()
        .map(|k| {
            format!(
                "{}: {}",
                k.name(),
                describe_parameters(k.parameters()).replace("its parameters: ", "")
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laws_are_read_with_their_parameters_and_bad_ones_are_named() {
        let spec = parse_law::<PermeabilityKind>(" Holmes-Mow : Kappa = 2 , M=3 ").unwrap();
        assert_eq!(spec.kind(), PermeabilityKind::HolmesMow);
        assert_eq!(spec.values(), [2.0, 3.0]);
        assert_eq!(spec.to_string(), "holmes-mow:kappa=2,m=3");
        // The name alone, or every parameter at its default, is written as the name.
        let spec = parse_law::<ElasticityKind>("neo-hookean:lambda_over_g=0.515").unwrap();
        assert_eq!(spec.to_string(), "neo-hookean");
        assert_eq!(
            parse_law::<ElasticityKind>("Hencky").unwrap().kind(),
            ElasticityKind::Hencky
        );
        let message = |text: &str| parse_law::<PermeabilityKind>(text).unwrap_err().to_string();
        assert_eq!(
            message("power-law:n=-1"),
            "parameter `permeability`: the permeability law `power-law`: parameter `n` = -1 is \
             out of range: allowed (0, ∞)"
        );
        assert_eq!(
            message("power-law:x=1"),
            "parameter `permeability`: the permeability law `power-law` has no parameter `x`; \
             its parameters: n (exponent of φ/φ0, default 3, in (0, ∞))"
        );
        assert_eq!(
            message("power-law:n3"),
            "parameter `permeability`: the permeability law `power-law`: `n3` is not \
             key=value; write e.g. `power-law:n=3`"
        );
        assert_eq!(
            message("power-law:n=three"),
            "parameter `permeability`: the permeability law `power-law`: `n=three` is not \
             key=number; write e.g. `power-law:n=3`"
        );
        assert!(message("power-law:n=2,n=3").contains("`n` is given twice"));
        assert!(message("kozeny-carman:n=3").contains("it has no parameters"));
        assert_eq!(
            message("darcy"),
            "parameter `permeability` = darcy is out of range: allowed one of kozeny-carman, \
             power-law, constant, holmes-mow"
        );
    }

    #[test]
    fn the_parameters_actually_used_are_recorded() {
        let laws = Laws {
            elasticity: parse_law("holmes-mow:beta=0.25").unwrap(),
            permeability: parse_law("power-law").unwrap(),
        };
        let value = serde_json::to_value(laws).unwrap();
        assert_eq!(value["elasticity"], "holmes-mow:beta=0.25");
        assert_eq!(value["elasticity_parameters"]["beta"], 0.25);
        assert_eq!(value["permeability"], "power-law");
        assert_eq!(value["permeability_parameters"]["n"], 3.0);
        let value = serde_json::to_value(Laws::default()).unwrap();
        assert_eq!(value["elasticity"], "hencky");
        assert_eq!(value["elasticity_parameters"], serde_json::json!({}));
    }
}
