//! The moving interval `a(t) ≤ x ≤ b(t)` and its map to the fixed computational domain
//! `ξ ∈ [0, 1]`: `x(ξ) = a + h ξ`, `h = b − a`, and the velocity of the point of fixed `ξ`,
//! `v(ξ) = ȧ (1 − ξ) + ḃ ξ` (the paper's appendix D, there with `b ≡ 1`).
//!
//! The ends and their velocities may depend on global unknowns (a Stefan front, a
//! load-controlled piston), so a domain is generic over the [`Scalar`] it is evaluated in.

use crate::Scalar;
use mol_core::StateRefused;

/// One end of the domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// `ξ = 0`, `x = a(t)`.
    Left,
    /// `ξ = 1`, `x = b(t)`.
    Right,
}

impl Side {
    /// Both ends, left first.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// 0 for the left end, 1 for the right.
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
}

/// Positions and velocities of the two ends of the physical domain at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain<T = f64> {
    /// `a(t)`.
    pub left: T,
    /// `ȧ(t)`.
    pub left_velocity: T,
    /// `b(t)`.
    pub right: T,
    /// `ḃ(t)`.
    pub right_velocity: T,
}

impl Domain<f64> {
    /// The fixed unit interval: `x = ξ`, `h = 1`.
    pub const UNIT: Domain = Domain {
        left: 0.0,
        left_velocity: 0.0,
        right: 1.0,
        right_velocity: 0.0,
    };

    /// The same domain in the scalar `T` (constant: no derivative).
    pub fn lift<T: Scalar>(&self) -> Domain<T> {
        Domain {
            left: T::from(self.left),
            left_velocity: T::from(self.left_velocity),
            right: T::from(self.right),
            right_velocity: T::from(self.right_velocity),
        }
    }
}

impl<T: Scalar> Domain<T> {
    /// A fixed interval `[a, b]`.
    pub fn fixed(left: T, right: T) -> Self {
        Self {
            left,
            left_velocity: T::zero(),
            right,
            right_velocity: T::zero(),
        }
    }

    /// The interval `[a, 1]` with a moving left end (the piston of the poroelastic model).
    pub fn piston(a: T, a_dot: T) -> Self {
        Self {
            left: a,
            left_velocity: a_dot,
            right: T::one(),
            right_velocity: T::zero(),
        }
    }

    /// `h = b − a`.
    pub fn width(&self) -> T {
        self.right - self.left
    }

    /// `ḣ = ḃ − ȧ`.
    pub fn width_rate(&self) -> T {
        self.right_velocity - self.left_velocity
    }

    /// `x(ξ) = a + h ξ`.
    pub fn x(&self, xi: f64) -> T {
        self.left + self.width() * xi
    }

    /// Velocity of the map, `v(ξ) = ȧ (1 − ξ) + ḃ ξ`.
    pub fn map_velocity(&self, xi: f64) -> T {
        self.left_velocity * (1.0 - xi) + self.right_velocity * xi
    }

    /// The domain itself, refused if its width is not positive and finite.
    pub(crate) fn checked(self) -> Result<Self, StateRefused> {
        let h = self.width().re();
        if !(h > 0.0) || !h.is_finite() {
            return Err(StateRefused {
                index: 0,
                value: h,
                reason: "domain width b(t) − a(t) must be positive",
            });
        }
        Ok(self)
    }
}
