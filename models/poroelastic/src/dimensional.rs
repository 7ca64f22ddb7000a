//! Dimensional parameters and the paper's Table 1 (§5.4).
//!
//! The poroelastic time is T_pe = μL²/(k0 M) (paper §2.9), the dimensionless amplitude
//! Ã = amplitude/L and the dimensionless period T̃ = (1/f)/T_pe for a loading frequency f.
//! The paper does not state μ; μ = 1e-3 Pa s (water) reproduces its printed T_pe values.

use serde::{Deserialize, Serialize};

use crate::error::{check_open, check_positive, PoroError};
use crate::parameters::Parameters;

/// Viscosity of water, μ = 1e-3 Pa s, which reproduces Table 1's T_pe.
pub const WATER_VISCOSITY: f64 = 1e-3;

/// T_pe = μL²/(k0 M) in seconds (SI inputs).
pub fn poroelastic_time(viscosity: f64, length: f64, permeability: f64, modulus: f64) -> f64 {
    viscosity * length * length / (permeability * modulus)
}

/// A dimensional problem in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DimensionalParameters {
    /// Relaxed length L (m).
    pub length: f64,
    /// Piston amplitude (maximum displacement) (m).
    pub amplitude: f64,
    /// Relaxed porosity φ0 (-).
    pub relaxed_porosity: f64,
    /// Reference permeability k0 (m²).
    pub permeability: f64,
    /// Oedometric modulus M (Pa).
    pub modulus: f64,
    /// Fluid viscosity μ (Pa s).
    pub viscosity: f64,
    /// Loading frequency f (Hz) (period 1/f).
    pub frequency: f64,
}

impl DimensionalParameters {
    /// T_pe = μL²/(k0 M) (s), after checking that every input is positive and finite.
    pub fn poroelastic_time(&self) -> Result<f64, PoroError> {
        check_positive("L (length) (m)", self.length)?;
        check_positive("k0 (permeability) (m²)", self.permeability)?;
        check_positive("M (oedometric modulus) (Pa)", self.modulus)?;
        check_positive("μ (viscosity) (Pa s)", self.viscosity)?;
        Ok(poroelastic_time(
            self.viscosity,
            self.length,
            self.permeability,
            self.modulus,
        ))
    }

    /// The dimensionless (φ0, A = amplitude/L, T = (1/f)/T_pe), validated.
    pub fn to_parameters(&self) -> Result<Parameters, PoroError> {
        let t_pe = self.poroelastic_time()?;
        check_positive("f (loading frequency) (Hz)", self.frequency)?;
        check_open("φ0 (relaxed porosity)", self.relaxed_porosity, 0.0, 1.0)?;
        Parameters::new(
            self.relaxed_porosity,
            self.amplitude / self.length,
            1.0 / (self.frequency * t_pe),
        )
    }
}

/// One loading regime of a Table 1 row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadingRegime {
    /// Label as printed, e.g. `"sitting"` (empty when the row has one regime).
    pub label: &'static str,
    /// Frequency range (Hz) (low, high) as printed; equal ends for a single value.
    pub frequency: (f64, f64),
    /// Printed T̃/π range (min, max) = (at the high, at the low frequency).
    pub printed_period_over_pi: (f64, f64),
}

/// One row of Table 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tissue {
    /// Tissue, as printed.
    pub name: &'static str,
    /// L (m).
    pub length: f64,
    /// Printed Ã = A/L range (min, max).
    pub amplitude_ratio: (f64, f64),
    /// φ0.
    pub relaxed_porosity: f64,
    /// k0 (m²).
    pub permeability: f64,
    /// M (Pa).
    pub modulus: f64,
    /// Printed (approximate) T_pe (s).
    pub printed_poroelastic_time: f64,
    /// Loading regimes.
    pub regimes: &'static [LoadingRegime],
}

impl Tissue {
    /// T_pe (s) for viscosity μ (Pa s).
    pub fn poroelastic_time(&self, viscosity: f64) -> f64 {
        poroelastic_time(viscosity, self.length, self.permeability, self.modulus)
    }

    /// Dimensionless period range (min, max) of a regime: T̃ = 1/(f T_pe) at f = high, low.
    pub fn period_range(&self, regime: &LoadingRegime, viscosity: f64) -> (f64, f64) {
        let t_pe = self.poroelastic_time(viscosity);
        (
            1.0 / (regime.frequency.1 * t_pe),
            1.0 / (regime.frequency.0 * t_pe),
        )
    }

    /// The dimensional problem of this tissue at amplitude ratio Ã and frequency f.
    pub fn dimensional(
        &self,
        amplitude_ratio: f64,
        frequency: f64,
        viscosity: f64,
    ) -> DimensionalParameters {
        DimensionalParameters {
            length: self.length,
            amplitude: amplitude_ratio * self.length,
            relaxed_porosity: self.relaxed_porosity,
            permeability: self.permeability,
            modulus: self.modulus,
            viscosity,
            frequency,
        }
    }
}

/// The paper's Table 1, as printed.
pub const TABLE_1: [Tissue; 4] = [
    Tissue {
        name: "Brain ECM",
        length: 2e-4,
        amplitude_ratio: (0.1, 0.2),
        relaxed_porosity: 0.2,
        permeability: 2e-15,
        modulus: 2e3,
        printed_poroelastic_time: 10.0,
        regimes: &[LoadingRegime {
            label: "",
            frequency: (0.3, 10.0),
            printed_period_over_pi: (0.003, 0.1),
        }],
    },
    Tissue {
        name: "Cartilage",
        length: 2e-3,
        amplitude_ratio: (0.15, 0.15),
        relaxed_porosity: 0.8,
        permeability: 7.5e-18,
        modulus: 5e6,
        printed_poroelastic_time: 1e2,
        regimes: &[
            LoadingRegime {
                label: "sitting",
                frequency: (0.001, 0.1),
                printed_period_over_pi: (0.03, 3.0),
            },
            LoadingRegime {
                label: "running",
                frequency: (0.1, 1.0),
                printed_period_over_pi: (0.003, 0.03),
            },
        ],
    },
    Tissue {
        name: "Intervertebral disc (annulus fibrosus)",
        length: 1e-2,
        amplitude_ratio: (0.15, 0.15),
        relaxed_porosity: 0.7,
        permeability: 7.5e-19,
        modulus: 2.5e6,
        printed_poroelastic_time: 5e4,
        regimes: &[
            LoadingRegime {
                label: "wake cycle",
                frequency: (2e-5, 2e-5),
                printed_period_over_pi: (0.3, 0.3),
            },
            LoadingRegime {
                label: "sitting",
                frequency: (0.001, 0.1),
                printed_period_over_pi: (6e-5, 6e-3),
            },
            LoadingRegime {
                label: "running",
                frequency: (0.1, 1.0),
                printed_period_over_pi: (6e-6, 6e-5),
            },
        ],
    },
    Tissue {
        name: "Cartilage scaffold (bioreactor)",
        length: 2e-3,
        amplitude_ratio: (0.0, 0.15),
        relaxed_porosity: 0.9,
        permeability: 1e-17,
        modulus: 1e5,
        printed_poroelastic_time: 4e3,
        regimes: &[LoadingRegime {
            label: "",
            frequency: (0.001, 1.0),
            printed_period_over_pi: (1e-4, 0.1),
        }],
    },
];
