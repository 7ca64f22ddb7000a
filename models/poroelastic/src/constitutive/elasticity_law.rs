//! Run-time choice of the built-in elasticity laws by kebab-case name (any case).

use super::builtin::builtin_laws;
use super::{
    Derivatives2, Elasticity, Hencky, HolmesMowSolid, LinearElastic, LogNeoHookean, NeoHookean,
};

builtin_laws! {
    family: "elasticity",
    trait: Elasticity,
    evaluate: evaluate_j -> Derivatives2,
    /// Which built-in elasticity law (no parameters); names are kebab-case.
    kind: ElasticityKind,
    /// One of the built-in elasticity laws with its parameters (Λ/G = 0.515, β = 0.5 by default).
    law: ElasticityLaw,
    laws: {
        /// `linear`: σ' = (φ − φ0)/(1 − φ0).
        Linear(LinearElastic) = "linear",
        /// `hencky`: σ' = ln J / J (the paper's default).
        Hencky(Hencky) = "hencky",
        /// `neo-hookean`.
        NeoHookean(NeoHookean) = "neo-hookean",
        /// `log-neo-hookean`.
        LogNeoHookean(LogNeoHookean) = "log-neo-hookean",
        /// `holmes-mow`: the exponential strain-stiffening solid (`holmes_mow.rs`).
        HolmesMow(HolmesMowSolid) = "holmes-mow",
    }
}
