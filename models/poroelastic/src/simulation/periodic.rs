//! How a run reaches the periodic regime.

/// The periodic-regime strategy of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PeriodicMethod {
    /// Integrate cycle after cycle from rest until the cycle-to-cycle difference is below the
    /// tolerance (or for a fixed number of cycles).
    #[default]
    Transient,
    /// Solve Φ_T(y0) = y0 for the periodic state directly (Newton–Krylov shooting).
    Shooting,
    /// Shooting when the estimated transient spans more than a few cycles, else transient.
    Auto,
}

/// Names accepted by [`PeriodicMethod::parse`].
pub const PERIODIC_METHOD_NAMES: [&str; 3] = ["transient", "shooting", "auto"];

impl PeriodicMethod {
    /// Parses `transient`, `shooting` or `auto`.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "transient" => Some(Self::Transient),
            "shooting" => Some(Self::Shooting),
            "auto" => Some(Self::Auto),
            _ => None,
        }
    }

    /// The name [`parse`](Self::parse) accepts.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Transient => "transient",
            Self::Shooting => "shooting",
            Self::Auto => "auto",
        }
    }
}
