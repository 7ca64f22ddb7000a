//! Loading protocols beyond the paper's cosine: displacement or stress control
//! ([`Control`]), a waveform ([`Waveform`]: sine, step, linear ramp and hold, a table read
//! from a file and interpolated by a monotone cubic), and a static pre-load reached at
//! equilibrium before the waveform starts (the offset, [`statics`]). A [`Protocol`] is a
//! [`crate::Loading`]; runs of a non-periodic protocol are
//! [`crate::simulation::protocol_run`]. The derivations (the stress-controlled boundary
//! condition, the statics of the offset) are in `docs/theory.md`, "Loading protocols".

pub mod pchip;
pub mod piston;
pub mod statics;
pub mod table;
pub mod waveform;

pub use pchip::MonotoneCubic;
pub use piston::{Control, Protocol, CONTROL_NAMES};
pub use statics::StaticBranch;
pub use table::parse_table;
pub use waveform::{Waveform, WaveformKind, WAVEFORM_NAMES};
