//! Run-time choice of the built-in elasticity laws by kebab-case name.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::{Derivatives2, Elasticity, Hencky, LinearElastic, LogNeoHookean, NeoHookean};
use crate::error::PoroError;

/// Which built-in elasticity law (no parameters); names are kebab-case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ElasticityKind {
    /// `linear`: σ' = (φ − φ0)/(1 − φ0).
    Linear,
    /// `hencky`: σ' = ln J / J (the paper's default).
    Hencky,
    /// `neo-hookean`.
    NeoHookean,
    /// `log-neo-hookean`.
    LogNeoHookean,
}

impl ElasticityKind {
    /// Every accepted name, in declaration order.
    pub const NAMES: &'static [&'static str] =
        &["linear", "hencky", "neo-hookean", "log-neo-hookean"];

    /// Every kind, in the order of [`NAMES`](Self::NAMES).
    pub const ALL: [ElasticityKind; 4] = [
        ElasticityKind::Linear,
        ElasticityKind::Hencky,
        ElasticityKind::NeoHookean,
        ElasticityKind::LogNeoHookean,
    ];

    /// The kebab-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Hencky => "hencky",
            Self::NeoHookean => "neo-hookean",
            Self::LogNeoHookean => "log-neo-hookean",
        }
    }
}

impl fmt::Display for ElasticityKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ElasticityKind {
    type Err = PoroError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| PoroError::UnknownLaw {
                kind: "elasticity",
                value: s.to_owned(),
                allowed: Self::NAMES,
            })
    }
}

/// One of the built-in elasticity laws with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ElasticityLaw {
    /// Linear elasticity.
    Linear(LinearElastic),
    /// Hencky elasticity.
    Hencky(Hencky),
    /// Neo-Hookean elasticity.
    NeoHookean(NeoHookean),
    /// Logarithmic Neo-Hookean elasticity.
    LogNeoHookean(LogNeoHookean),
}

impl ElasticityLaw {
    /// The law `kind` for relaxed porosity φ0, with default parameters (Λ/G = 0.515).
    pub fn new(kind: ElasticityKind, phi0: f64) -> Result<Self, PoroError> {
        Ok(match kind {
            ElasticityKind::Linear => Self::Linear(LinearElastic::new(phi0)?),
            ElasticityKind::Hencky => Self::Hencky(Hencky::new(phi0)?),
            ElasticityKind::NeoHookean => Self::NeoHookean(NeoHookean::new(phi0)?),
            ElasticityKind::LogNeoHookean => Self::LogNeoHookean(LogNeoHookean::new(phi0)?),
        })
    }

    /// Parses a kebab-case name and builds the law with default parameters.
    pub fn parse(name: &str, phi0: f64) -> Result<Self, PoroError> {
        Self::new(name.parse()?, phi0)
    }

    /// Which law this is.
    pub fn kind(&self) -> ElasticityKind {
        match self {
            Self::Linear(_) => ElasticityKind::Linear,
            Self::Hencky(_) => ElasticityKind::Hencky,
            Self::NeoHookean(_) => ElasticityKind::NeoHookean,
            Self::LogNeoHookean(_) => ElasticityKind::LogNeoHookean,
        }
    }
}

impl Elasticity for ElasticityLaw {
    fn name(&self) -> &str {
        self.kind().name()
    }
    fn relaxed_porosity(&self) -> f64 {
        match self {
            Self::Linear(l) => l.relaxed_porosity(),
            Self::Hencky(l) => l.relaxed_porosity(),
            Self::NeoHookean(l) => l.relaxed_porosity(),
            Self::LogNeoHookean(l) => l.relaxed_porosity(),
        }
    }
    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        match self {
            Self::Linear(l) => l.evaluate_j(j),
            Self::Hencky(l) => l.evaluate_j(j),
            Self::NeoHookean(l) => l.evaluate_j(j),
            Self::LogNeoHookean(l) => l.evaluate_j(j),
        }
    }
}
