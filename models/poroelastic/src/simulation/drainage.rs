//! Which ends of the layer drain (`docs/theory.md` §3.2).
//!
//! The layer lies between the piston (X = 0, x = a(t)) and the fixed base (X = 1, x = 1).
//! A drained end has p = 0; an undrained one moves the fluid with the boundary. The total flux
//! q(t) = φ v_f + (1 − φ) v_s is uniform in x; with v_s(0) = ȧ and v_s(1) = 0 it is
//!
//! ```text
//!     piston (the paper's: piston drained, base sealed)   q = 0
//!     wall   (piston sealed, base drained)                q = ȧ
//!     both   (both drained)                               q = ȧ/2
//! ```
//!
//! under displacement control (`both`: by the reflection symmetry X → 1 − X of the Lagrangian
//! problem, which has equal Dirichlet values J(0) = J(1) at the two drained ends; a layered
//! material has it only when its stack is symmetric, `super::layers`). Under
//! stress control q is measured as the solid-velocity flux through the base (`wall`, `both`).

/// Which ends of the layer are permeable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Drainage {
    /// Permeable piston, impermeable base (the paper's).
    #[default]
    Piston,
    /// Impermeable piston, permeable base.
    Wall,
    /// Both ends permeable.
    Both,
}

/// The names [`Drainage::parse`] accepts.
pub const DRAINAGE_NAMES: [&str; 3] = ["piston", "wall", "both"];

impl Drainage {
    /// Every drainage, in the order of [`DRAINAGE_NAMES`].
    pub const ALL: [Drainage; 3] = [Drainage::Piston, Drainage::Wall, Drainage::Both];

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Drainage::Piston => "piston",
            Drainage::Wall => "wall",
            Drainage::Both => "both",
        }
    }

    /// The drainage of a name in [`DRAINAGE_NAMES`], in any case.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|d| d.name().eq_ignore_ascii_case(name.trim()))
    }

    /// Whether the piston (X = 0) is drained.
    pub fn piston_drained(self) -> bool {
        self != Drainage::Wall
    }

    /// Whether the base (X = 1) is drained.
    pub fn base_drained(self) -> bool {
        self != Drainage::Piston
    }

    /// The total flux q under displacement control, from the piston velocity ȧ (module
    /// documentation).
    pub fn total_flux(self, a_dot: f64) -> f64 {
        match self {
            Drainage::Piston => 0.0,
            Drainage::Wall => a_dot,
            Drainage::Both => 0.5 * a_dot,
        }
    }
}

impl std::fmt::Display for Drainage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
