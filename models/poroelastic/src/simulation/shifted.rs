//! Making the mass identity exact in time as well as in space.
//!
//! A conservative discretisation gives `d/dt Σ_k w_k y_k = G(0) − G(1) = ṁ(t)`, a prescribed
//! function of time (`m = φ0 − a` for the Eulerian form in conserved variables, `1 − a` for the
//! Lagrangian form, `φ0 − (1 − φ0) a` for the linearised model; the weights sum to one). An
//! integrator then reproduces `m(t)` only to its own quadrature error of `ṁ`, about the
//! tolerance. Integrating the deviation `z = y − m(t)·1` instead,
//!
//! ```text
//!     z' = f(t, z + m(t)) − ṁ(t)   (differential rows),     0 = f(t, z + m(t))   (algebraic rows),
//! ```
//!
//! gives `Σ_k w_k z_k' = ṁ − ṁ Σ_k w_k = 0`: a linear invariant, which BDF and Runge–Kutta
//! methods (and the simplified Newton iterates, whose Jacobian has vanishing weighted column
//! sums) preserve to round-off. So `∫ φ dx = φ0 − a(t)` holds to round-off at every step.
//! The Jacobian and its structure are those of the wrapped system.

use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};

/// A prescribed total `m(t) = Σ_k w_k y_k` and its rate `ṁ(t)`.
pub trait KnownTotal {
    /// `(m(t), ṁ(t))`.
    fn total(&self, t: f64) -> (f64, f64);
}

/// `sys` integrated in the variable `z = y − m(t)`.
pub struct ShiftedTotal<S, F> {
    inner: S,
    total: F,
    buffer: std::cell::RefCell<Vec<f64>>,
}

impl<S: OdeSystem, F: KnownTotal> ShiftedTotal<S, F> {
    /// Wraps `inner`.
    pub fn new(inner: S, total: F) -> Self {
        let n = inner.dim();
        Self {
            inner,
            total,
            buffer: std::cell::RefCell::new(vec![0.0; n]),
        }
    }

    /// The wrapped system.
    pub fn inner(&self) -> &S {
        &self.inner
    }

    /// The prescribed total.
    pub fn known_total(&self) -> &F {
        &self.total
    }

    /// `y = z + m(t)`.
    pub fn unshift(&self, t: f64, z: &[f64]) -> Vec<f64> {
        let m = self.total.total(t).0;
        z.iter().map(|v| v + m).collect()
    }

    /// `z = y − m(t)`.
    pub fn shift(&self, t: f64, y: &[f64]) -> Vec<f64> {
        let m = self.total.total(t).0;
        y.iter().map(|v| v - m).collect()
    }

    fn differential(&self, k: usize) -> bool {
        match self.inner.mass() {
            MassMatrix::Diagonal(d) => d[k] != 0.0,
            _ => true,
        }
    }
}

impl<S: OdeSystem, F: KnownTotal> OdeSystem for ShiftedTotal<S, F> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    fn rhs(&self, t: f64, z: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let (m, m_dot) = self.total.total(t);
        let mut y = self.buffer.borrow_mut();
        for (yk, zk) in y.iter_mut().zip(z) {
            *yk = zk + m;
        }
        self.inner.rhs(t, &y, f)?;
        for (k, fk) in f.iter_mut().enumerate() {
            if self.differential(k) {
                *fk -= m_dot;
            }
        }
        Ok(())
    }

    fn mass(&self) -> &MassMatrix {
        self.inner.mass()
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        self.inner.jacobian_structure()
    }

    fn jacobian(&self, t: f64, z: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let m = self.total.total(t).0;
        let mut y = self.buffer.borrow_mut();
        for (yk, zk) in y.iter_mut().zip(z) {
            *yk = zk + m;
        }
        self.inner.jacobian(t, &y, jac)
    }
}
