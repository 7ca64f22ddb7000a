//! The keys of a scenario, defined once: the fields of [`ScenarioFile`] are the scenario keys
//! (`scenario file`, `[base]` of a sweep), in their declared order. Everything else is derived:
//!
//! - [`grid_keys`]: the keys a sweep may vary, the scenario keys without `probes` (a sweep
//!   records piston values only), without the [`PROTOCOL_KEYS`] (a sweep runs the periodic
//!   loading) and without [`OUTPUTS_KEY`] (a sweep writes `sweep.csv`), in the same order,
//!   which is the order of the Cartesian product (`crate::sweep`);
//! - [`parameter_columns`]: the parameter columns of `sweep.csv`, the grid keys with `cycles`
//!   written `requested_cycles` (the `cycles` column is the number integrated).
//!
//! The field names are read from serde's own list of the struct's fields (the `fields` that
//! a derived `Deserialize` hands to `deserialize_struct`), so a new field is a new key
//! everywhere.

use super::ScenarioFile;
use serde::de::{self, Deserialize, Deserializer, Visitor};

/// The key of a scenario that a sweep may not vary: a sweep records piston values only.
pub const NOT_SWEPT: &str = "probes";

/// The key choosing a run's output files (`super::outputs`), which a sweep may not set: a
/// sweep writes one row of `sweep.csv` per case.
pub const OUTPUTS_KEY: &str = "outputs";

/// The keys of the loading protocol (`super::protocol`) and the drainage, which a sweep may
/// not set either: a sweep runs the paper's periodic loading of the paper's layer (drained
/// through the piston) to its periodic regime.
pub const PROTOCOL_KEYS: [&str; 8] = [
    "control",
    "waveform",
    "ramp_time",
    "table",
    "offset",
    "t_end",
    "history",
    "drainage",
];

/// The `[[layer]]` tables of a layered material, which a sweep may not set: a sweep runs
/// the periodic loading of a homogeneous layer.
pub const LAYER_KEY: &str = "layer";

/// A deserializer that only records the field names of the struct asked for.
struct FieldNames(Option<&'static [&'static str]>);

impl<'de> Deserializer<'de> for &mut FieldNames {
    type Error = de::value::Error;

    fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Self::Error> {
        Err(de::Error::custom(
            "only the field names of a struct are read",
        ))
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Self::Error> {
        self.0 = Some(fields);
        Err(de::Error::custom("field names read"))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
        ignored_any
    }
}

/// Every scenario key, in the order of the fields of [`ScenarioFile`].
pub fn scenario_keys() -> &'static [&'static str] {
    let mut names = FieldNames(None);
    // The attempt fails by design once the names are recorded.
    let _ = ScenarioFile::deserialize(&mut names);
    names.0.unwrap_or(&[])
}

/// The keys a sweep's `[grid]` may vary, in the order of the Cartesian product.
pub fn grid_keys() -> Vec<&'static str> {
    scenario_keys()
        .iter()
        .copied()
        .filter(|k| {
            *k != NOT_SWEPT && *k != OUTPUTS_KEY && *k != LAYER_KEY && !PROTOCOL_KEYS.contains(k)
        })
        .collect()
}

/// The parameter columns of `sweep.csv`, in order (after `case`).
pub fn parameter_columns() -> Vec<&'static str> {
    grid_keys()
        .into_iter()
        .map(|k| if k == "cycles" { "requested_cycles" } else { k })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lists_are_the_documented_ones() {
        // docs/cli.md (scenario keys) and docs/sweep.md (sweep.csv columns): a contract.
        assert_eq!(
            scenario_keys(),
            [
                "phi0",
                "amplitude",
                "period",
                "elasticity",
                "permeability",
                "formulation",
                "discretisation",
                "n",
                "integrator",
                "rtol",
                "atol",
                "cycles",
                "samples",
                "periodic_tol",
                "max_cycles",
                "probes",
                "periodic",
                "ramp_cycles",
                "thickness",
                "aggregate_modulus",
                "hydraulic_permeability",
                "intrinsic_permeability",
                "viscosity",
                "displacement",
                "frequency",
                "control",
                "waveform",
                "ramp_time",
                "table",
                "offset",
                "t_end",
                "history",
                "outputs",
                "drainage",
                "layer"
            ]
        );
        assert_eq!(
            grid_keys().len(),
            scenario_keys().len() - 3 - PROTOCOL_KEYS.len()
        );
        assert_eq!(parameter_columns()[11], "requested_cycles");
        assert_eq!(parameter_columns().last(), Some(&"frequency"));
    }
}
