//! Run-time choice of the built-in permeability laws by kebab-case name.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::{ConstantPermeability, Derivatives1, KozenyCarman, Permeability, PowerLaw};
use crate::error::PoroError;

/// Which built-in permeability law (no parameters); names are kebab-case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PermeabilityKind {
    /// `kozeny-carman` (the paper's default).
    KozenyCarman,
    /// `power-law`: (φ/φ0)^n.
    PowerLaw,
    /// `constant`: k = k0.
    Constant,
}

impl PermeabilityKind {
    /// Every accepted name, in declaration order.
    pub const NAMES: &'static [&'static str] = &["kozeny-carman", "power-law", "constant"];

    /// Every kind, in the order of [`NAMES`](Self::NAMES).
    pub const ALL: [PermeabilityKind; 3] = [
        PermeabilityKind::KozenyCarman,
        PermeabilityKind::PowerLaw,
        PermeabilityKind::Constant,
    ];

    /// The kebab-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::KozenyCarman => "kozeny-carman",
            Self::PowerLaw => "power-law",
            Self::Constant => "constant",
        }
    }
}

impl fmt::Display for PermeabilityKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PermeabilityKind {
    type Err = PoroError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| PoroError::UnknownLaw {
                kind: "permeability",
                value: s.to_owned(),
                allowed: Self::NAMES,
            })
    }
}

/// One of the built-in permeability laws with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PermeabilityLaw {
    /// Normalised Kozeny–Carman.
    KozenyCarman(KozenyCarman),
    /// Power law.
    PowerLaw(PowerLaw),
    /// Constant.
    Constant(ConstantPermeability),
}

impl PermeabilityLaw {
    /// The law `kind` for relaxed porosity φ0, with default parameters (n = 3).
    pub fn new(kind: PermeabilityKind, phi0: f64) -> Result<Self, PoroError> {
        Ok(match kind {
            PermeabilityKind::KozenyCarman => Self::KozenyCarman(KozenyCarman::new(phi0)?),
            PermeabilityKind::PowerLaw => Self::PowerLaw(PowerLaw::new(phi0)?),
            PermeabilityKind::Constant => Self::Constant(ConstantPermeability::new(phi0)?),
        })
    }

    /// Parses a kebab-case name and builds the law with default parameters.
    pub fn parse(name: &str, phi0: f64) -> Result<Self, PoroError> {
        Self::new(name.parse()?, phi0)
    }

    /// Which law this is.
    pub fn kind(&self) -> PermeabilityKind {
        match self {
            Self::KozenyCarman(_) => PermeabilityKind::KozenyCarman,
            Self::PowerLaw(_) => PermeabilityKind::PowerLaw,
            Self::Constant(_) => PermeabilityKind::Constant,
        }
    }
}

impl Permeability for PermeabilityLaw {
    fn name(&self) -> &str {
        self.kind().name()
    }
    fn relaxed_porosity(&self) -> f64 {
        match self {
            Self::KozenyCarman(l) => l.relaxed_porosity(),
            Self::PowerLaw(l) => l.relaxed_porosity(),
            Self::Constant(l) => l.relaxed_porosity(),
        }
    }
    fn evaluate(&self, phi: f64) -> Derivatives1 {
        match self {
            Self::KozenyCarman(l) => l.evaluate(phi),
            Self::PowerLaw(l) => l.evaluate(phi),
            Self::Constant(l) => l.evaluate(phi),
        }
    }
}
