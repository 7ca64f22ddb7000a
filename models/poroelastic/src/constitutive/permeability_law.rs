//! Run-time choice of the built-in permeability laws by kebab-case name (any case).

use super::builtin::builtin_laws;
use super::{
    ConstantPermeability, Derivatives1, HolmesMowPermeability, KozenyCarman, Permeability, PowerLaw,
};

builtin_laws! {
    family: "permeability",
    trait: Permeability,
    evaluate: evaluate -> Derivatives1,
    /// Which built-in permeability law (no parameters); names are kebab-case.
    kind: PermeabilityKind,
    /// One of the built-in permeability laws with its parameters (n = 3, κ = 1, M = 4 by default).
    law: PermeabilityLaw,
    laws: {
        /// `kozeny-carman` (the paper's default).
        KozenyCarman(KozenyCarman) = "kozeny-carman",
        /// `power-law`: (φ/φ0)^n.
        PowerLaw(PowerLaw) = "power-law",
        /// `constant`: k = k0.
        Constant(ConstantPermeability) = "constant",
        /// `holmes-mow`: [(J − φs0)/(1 − φs0)]^κ e^{M(J² − 1)/2} (`holmes_mow.rs`).
        HolmesMow(HolmesMowPermeability) = "holmes-mow",
    }
}
