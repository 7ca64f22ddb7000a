//! The layered material of the stability map: two layers of equal thickness and the case's
//! relaxed porosity φ0 and laws, the lower one (at the wall) stiffer and less permeable,
//! oedometric modulus × [`LOWER_MODULUS_FACTOR`] and k(φ0) × [`LOWER_PERMEABILITY_FACTOR`],
//! as a cartilage-like stack whose deep zone is stiffer and tighter than its surface
//! (`docs/protocols/cartilage.toml`). Its mean φ0 is the case's, so that the case's amplitude
//! bounds (A < φ0) and its mass check (relative to min (φ0 − a)) read as for a homogeneous
//! layer; its exact check is the static settlement 1 − Σ h_i J_i of the layered model
//! (`docs/theory.md` §3.4).

use super::design::Case;
use crate::scenario::si::SiValue;
use crate::scenario::LayerKeys;

/// Oedometric modulus of the lower layer over the upper one's.
pub const LOWER_MODULUS_FACTOR: f64 = 3.0;
/// k(φ0) of the lower layer over the upper one's.
pub const LOWER_PERMEABILITY_FACTOR: f64 = 0.3;

/// The `[[layer]]` tables of a layered case (piston side first).
pub fn layer_tables(case: &Case) -> Vec<LayerKeys> {
    let layer = |modulus_factor: f64, permeability_factor: f64| LayerKeys {
        thickness: Some(SiValue::Number(0.5)),
        phi0: Some(case.phi0),
        elasticity: Some(case.elasticity),
        permeability: Some(case.permeability),
        modulus_factor: Some(modulus_factor),
        permeability_factor: Some(permeability_factor),
        ..LayerKeys::default()
    };
    vec![
        layer(1.0, 1.0),
        layer(LOWER_MODULUS_FACTOR, LOWER_PERMEABILITY_FACTOR),
    ]
}
