//! Choosing an integrator by value: [`Method`] builds an [`AnyStepper`], so that swapping BDF
//! for Radau IIA or an SDIRK tableau is a one-line change in user code (or a string on a
//! command line, through [`Method::from_name`]).
//!
//! ```
//! use mol_time::{Method, Options, OutputSpec, Stepper};
//! use mol_core::{OdeSystem, StateRefused};
//!
//! struct Decay;
//! impl OdeSystem for Decay {
//!     fn dim(&self) -> usize { 1 }
//!     fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
//!         f[0] = -y[0];
//!         Ok(())
//!     }
//! }
//! let options = Options::with_tolerances(1e-8, 1e-10);
//! for name in ["bdf", "radau5", "sdirk"] {
//!     let method = Method::from_name(name).unwrap();
//!     let mut stepper = method.build(&Decay, 0.0, &[1.0], &options).unwrap();
//!     let sol = mol_time::solve(&mut stepper, &Decay, 1.0, &OutputSpec::at(vec![1.0])).unwrap();
//!     assert!((sol.y[0][0] - (-1f64).exp()).abs() < 1e-6);
//! }
//! ```

use crate::bdf::{Bdf, BdfOptions};
use crate::radau::{Radau5, RadauOptions};
use crate::sdirk::{Sdirk, SdirkOptions};
use crate::{Options, SolverError, Stats, Stepper};
use mol_core::OdeSystem;

/// An integrator together with its method-specific options.
#[derive(Debug, Clone)]
pub enum Method {
    /// Variable-order BDF.
    Bdf(BdfOptions),
    /// Radau IIA of order 5.
    Radau5(RadauOptions),
    /// An SDIRK tableau.
    Sdirk(SdirkOptions),
}

/// The names [`Method::from_name`] accepts.
pub const METHOD_NAMES: [&str; 3] = ["bdf", "radau5", "sdirk"];

impl Method {
    /// The method for a name in [`METHOD_NAMES`], with default options.
    pub fn from_name(name: &str) -> Result<Self, UnknownMethod> {
        match name {
            "bdf" => Ok(Method::Bdf(BdfOptions::default())),
            "radau5" => Ok(Method::Radau5(RadauOptions::default())),
            "sdirk" => Ok(Method::Sdirk(SdirkOptions::default())),
            _ => Err(UnknownMethod {
                name: name.to_string(),
            }),
        }
    }

    /// Every registered method: each family of [`METHOD_NAMES`] with its default options, and
    /// SDIRK once per registered tableau ([`all_tableaus`](crate::sdirk::all_tableaus)). The
    /// one list that tests and benchmarks loop over, so that a new method or tableau is covered
    /// the moment it is registered.
    pub fn registered() -> Vec<Method> {
        let mut methods = vec![
            Method::Bdf(BdfOptions::default()),
            Method::Radau5(RadauOptions::default()),
        ];
        methods.extend(
            crate::sdirk::all_tableaus()
                .into_iter()
                .map(|tableau| Method::Sdirk(SdirkOptions::with_tableau(tableau))),
        );
        methods
    }

    /// The family's name, as [`from_name`](Self::from_name) accepts it: `"bdf"` (NDF
    /// included), `"radau5"` or `"sdirk"` (any tableau). [`Display`](std::fmt::Display) adds
    /// the variant where the family has several.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Bdf(_) => "bdf",
            Method::Radau5(_) => "radau5",
            Method::Sdirk(_) => "sdirk",
        }
    }

    /// Builds the stepper at `(t0, y0)`.
    pub fn build<S: OdeSystem + ?Sized>(
        &self,
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
    ) -> Result<AnyStepper, SolverError> {
        Ok(match self {
            Method::Bdf(o) => AnyStepper::Bdf(Bdf::new(sys, t0, y0, options, o.clone())?),
            Method::Radau5(o) => AnyStepper::Radau5(Radau5::new(sys, t0, y0, options, *o)?),
            Method::Sdirk(o) => AnyStepper::Sdirk(Sdirk::new(sys, t0, y0, options, o.clone())?),
        })
    }
}

/// The family name, followed by the variant in parentheses where the family has several:
/// `bdf`, `bdf (ndf)`, `radau5`, `sdirk (esdirk436l2sa)`.
impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Method::Bdf(o) if o.ndf => write!(f, "{} (ndf)", self.name()),
            Method::Sdirk(o) => write!(f, "{} ({})", self.name(), o.tableau.name()),
            _ => f.write_str(self.name()),
        }
    }
}

/// A method name that is not one of [`METHOD_NAMES`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown integrator `{name}`: expected one of {}", METHOD_NAMES.join(", "))]
pub struct UnknownMethod {
    /// The name given.
    pub name: String,
}

/// Any of the integrators, behind the [`Stepper`] interface.
// One stepper lives per integration, so the size difference between variants costs nothing;
// boxing would add an indirection to every step.
#[allow(clippy::large_enum_variant)]
pub enum AnyStepper {
    /// BDF.
    Bdf(Bdf),
    /// Radau IIA.
    Radau5(Radau5),
    /// SDIRK.
    Sdirk(Sdirk),
}

macro_rules! dispatch {
    ($self:ident, $s:ident => $e:expr) => {
        match $self {
            AnyStepper::Bdf($s) => $e,
            AnyStepper::Radau5($s) => $e,
            AnyStepper::Sdirk($s) => $e,
        }
    };
}

impl Stepper for AnyStepper {
    fn t(&self) -> f64 {
        dispatch!(self, s => s.t())
    }
    fn y(&self) -> &[f64] {
        dispatch!(self, s => s.y())
    }
    fn t_previous(&self) -> f64 {
        dispatch!(self, s => s.t_previous())
    }
    fn next_step_size(&self) -> f64 {
        dispatch!(self, s => s.next_step_size())
    }
    fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError> {
        dispatch!(self, s => s.step(sys, t_stop))
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        dispatch!(self, s => s.interpolate(t, out))
    }
    fn stats(&self) -> &Stats {
        dispatch!(self, s => s.stats())
    }
    fn reset(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError> {
        dispatch!(self, s => s.reset(t, y))
    }
    fn name(&self) -> &'static str {
        dispatch!(self, s => s.name())
    }
}
