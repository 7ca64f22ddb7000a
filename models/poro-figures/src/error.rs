//! Errors of figure generation.

use thiserror::Error;

/// Why a figure could not be made.
#[derive(Debug, Error)]
pub enum FigureError {
    /// No figure of this name.
    #[error("unknown figure `{name}`: allowed all, {allowed}")]
    UnknownFigure {
        /// The name given.
        name: String,
        /// The allowed names, comma-separated.
        allowed: String,
    },
    /// A figure has no measurement of this name.
    #[error("figure `{figure}` has no measurement `{name}`")]
    UnknownMeasurement {
        /// The figure.
        figure: &'static str,
        /// The name asked for.
        name: String,
    },
    /// A run of the model failed.
    #[error("figure `{figure}`: the run {case} failed: {source}")]
    Run {
        /// The figure.
        figure: &'static str,
        /// The case, e.g. `A = 0.2, T = 0.3π`.
        case: String,
        /// The model's error (boxed: it is large and this variant is rare).
        source: Box<poroelastic::PoroError>,
    },
    /// A measure of agreement or a rate could not be computed from a figure's data.
    #[error("figure `{figure}`: {what}: {source}")]
    Measure {
        /// The figure.
        figure: &'static str,
        /// The measure, e.g. `RMS relative difference to the reference`.
        what: &'static str,
        /// Why the data did not allow it.
        source: mol_core::metrics::MetricsError,
    },
    /// Writing an output failed (the message names the file and the operating system's
    /// reason).
    #[error(transparent)]
    Io(#[from] mol_io::WriteError),
    /// A CSV file could not be composed (a table row of another length than its header).
    #[error("cannot write {path}: {source}")]
    Csv {
        /// The file.
        path: String,
        /// The CSV writer's error.
        source: csv::Error,
    },
    /// A PNG density outside the accepted range.
    #[error("dpi = {value} is out of range: allowed {min} to {max} dots per inch")]
    Dpi {
        /// The density asked for.
        value: u32,
        /// Smallest accepted.
        min: u32,
        /// Largest accepted.
        max: u32,
    },
    /// Drawing failed.
    #[error("cannot draw {path}: {reason}")]
    Draw {
        /// The file.
        path: String,
        /// The plotting crate's message.
        reason: String,
    },
}
