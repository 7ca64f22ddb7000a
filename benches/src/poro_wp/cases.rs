//! The three cases of the work-precision study (Hencky elasticity, Kozeny–Carman permeability,
//! Eulerian formulation, the paper's loading `a(t) = A(1 − cos 2πt/T)/2`), each integrated
//! [`CYCLES`] cycles from the relaxed state and sampled at [`SAMPLES`] equally spaced phases of
//! the last cycle:
//!
//! | case | φ0 | A | T |
//! |---|---|---|---|
//! | `figure2` | 0.75 | 0.2 | 0.3π (the paper's figure 2) |
//! | `fast` | 0.75 | 0.1 | 0.03π |
//! | `slow` | 0.75 | 0.1 | 10π |

use poroelastic::{Parameters, PoroError, StandardConstitutive};
use std::f64::consts::PI;

/// Cycles integrated from rest; the error is measured over the last of them.
pub const CYCLES: usize = 10;
/// Samples of the last cycle (first and last at its ends), at which φ(a, t) is compared.
pub const SAMPLES: usize = 101;
/// Elasticity law of every case.
pub const ELASTICITY: &str = "hencky";
/// Permeability law of every case.
pub const PERMEABILITY: &str = "kozeny-carman";

/// One loading case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Name in the CSV.
    pub name: &'static str,
    /// Relaxed porosity φ0.
    pub phi0: f64,
    /// Amplitude A.
    pub amplitude: f64,
    /// Period T.
    pub period: f64,
}

impl Case {
    /// The validated parameters.
    pub fn parameters(&self) -> Result<Parameters, PoroError> {
        Parameters::new(self.phi0, self.amplitude, self.period)
    }

    /// Hencky × Kozeny–Carman at this φ0.
    pub fn constitutive(&self) -> Result<StandardConstitutive, PoroError> {
        StandardConstitutive::from_names(ELASTICITY, PERMEABILITY, self.phi0)
    }
}

/// The three cases, in the order of the tables.
pub const CASES: [Case; 3] = [
    Case {
        name: "figure2",
        phi0: 0.75,
        amplitude: 0.2,
        period: 0.3 * PI,
    },
    Case {
        name: "fast",
        phi0: 0.75,
        amplitude: 0.1,
        period: 0.03 * PI,
    },
    Case {
        name: "slow",
        phi0: 0.75,
        amplitude: 0.1,
        period: 10.0 * PI,
    },
];

/// The case called `name`.
pub fn case(name: &str) -> Option<Case> {
    CASES.iter().copied().find(|c| c.name == name)
}
