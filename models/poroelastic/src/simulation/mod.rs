//! Running the model: the formulations as conservation laws of the spatial layer
//! ([`formulation`]), the derived fields of a computed state ([`fields`]), and a run to the
//! periodic regime with what is measured on its last cycle ([`run`](mod@run)).
//!
//! Swapping a layer is one value in [`RunSettings`]: the formulation, the grid
//! ([`Grid::Chebyshev`] or finite volumes), the integrator (`mol_time::Method`), the
//! constitutive pair (any `Elasticity` × `Permeability`, including a user's own) and the loading.

pub mod continuation;
pub mod creep;
mod cumulative;
pub mod discrete_energy;
pub mod drainage;
pub mod fields;
pub mod formulation;
pub mod grid;
pub mod history;
pub mod layers;
pub mod model;
pub mod periodic;
pub mod protocol_run;
pub mod run;
pub mod settings;
pub mod shifted;
pub mod system;

pub use continuation::{
    continue_in_amplitude, is_breakdown, Continuation, ContinuationSettings, ContinuationStep,
};
pub use drainage::{Drainage, DRAINAGE_NAMES};
pub use fields::{Piston, PointFields, Profile};
pub use formulation::{Formulation, PoroLaw, FORMULATION_NAMES};
pub use grid::Grid;
pub use layers::{Layer, Layered, ScaledElasticity, THICKNESS_TOLERANCE};
pub use periodic::{PeriodicMethod, PERIODIC_METHOD_NAMES};
pub use protocol_run::{run_layered_protocol, run_protocol, ProtocolResult, ProtocolSettings};
pub use run::{run, run_from, CycleSample, Energy, Extremes, ProfileSnapshot, Range, RunResult};
pub use settings::{Outputs, RunSettings};
