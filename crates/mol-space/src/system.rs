//! A [`ConservationLaw`] on a [`Discretisation`], as the time layer's [`OdeSystem`].
//!
//! With `r(t, u)` the discretisation's residual (`d(h u_k)/dt = r_k` on balance rows, `0 = r_k`
//! on algebraic rows), the state `y` is either the field itself or the conserved variable
//! ([`StateForm`]):
//!
//! ```text
//!     Primitive:  y = u,     u_k' = (r_k − ḣ u_k) / h,     ∂f/∂y = (∂r/∂u − ḣ I) / h,
//!     Conserved:  y = h u,   y_k' = r_k,                   ∂f/∂y = (∂r/∂u) / h,
//! ```
//!
//! (algebraic rows: `f_k = r_k`, and `∂f/∂y = ∂r/∂u` resp. `(∂r/∂u)/h`). The mass matrix is the
//! identity, or diagonal with zeros on the algebraic rows; the Jacobian structure is the
//! discretisation's, declared automatically; the Jacobian is analytic unless
//! [`JacobianSource::FiniteDifference`] is chosen. In conserved form the finite-volume total
//! `Σ V_k y_k` is a linear invariant with constant weights, which Runge–Kutta and BDF methods
//! preserve; with the analytic Jacobian (whose weighted column sums vanish) the simplified
//! Newton iterates preserve it too, so `∫ h u dξ` changes only by the boundary fluxes, to
//! round-off, even when the domain moves.

use crate::scratch::{sized, with_scratch};
use crate::{BoundaryKind, ConservationLaw, Discretisation, Side, SpaceError};
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};
use std::cell::RefCell;

thread_local! {
    /// The field `u = y/h` of a conserved state (reused; see [`crate::scratch`]).
    static FIELD: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

/// The state variable of a [`MethodOfLines`] system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StateForm {
    /// `y = u` (the default).
    #[default]
    Primitive,
    /// `y = h(t) u`: exact discrete conservation on a moving domain.
    Conserved,
}

/// Where the integrator's Jacobian comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JacobianSource {
    /// Assembled from the law's `u`-derivatives (the default).
    #[default]
    Analytic,
    /// None offered: the time layer builds a coloured finite-difference Jacobian over the
    /// declared structure (3 evaluations of `f` for finite volumes, `n` for Chebyshev).
    FiniteDifference,
}

/// The semi-discrete system of `law` on `disc`; see the module documentation.
#[derive(Debug, Clone)]
pub struct MethodOfLines<L, D> {
    law: L,
    disc: D,
    form: StateForm,
    jacobian: JacobianSource,
    mass: MassMatrix,
    algebraic: Vec<bool>,
}

const MAX_CONSISTENCY_ITERATIONS: usize = 30;

impl<L: ConservationLaw, D: Discretisation> MethodOfLines<L, D> {
    /// The system of `law` on `disc`, in primitive form.
    pub fn new(law: L, disc: D) -> Self {
        let rows = disc.algebraic_rows(&law);
        let n = disc.len();
        let mut algebraic = vec![false; n];
        rows.iter().for_each(|&k| algebraic[k] = true);
        let mass = if rows.is_empty() {
            MassMatrix::Identity
        } else {
            MassMatrix::Diagonal(
                algebraic
                    .iter()
                    .map(|&a| if a { 0.0 } else { 1.0 })
                    .collect(),
            )
        };
        Self {
            law,
            disc,
            form: StateForm::default(),
            jacobian: JacobianSource::default(),
            mass,
            algebraic,
        }
    }

    /// The same system with another state variable.
    pub fn with_state_form(mut self, form: StateForm) -> Self {
        self.form = form;
        self
    }

    /// The same system with another Jacobian source.
    pub fn with_jacobian(mut self, source: JacobianSource) -> Self {
        self.jacobian = source;
        self
    }

    /// The Jacobian source.
    pub fn jacobian_source(&self) -> JacobianSource {
        self.jacobian
    }

    /// The law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The discretisation.
    pub fn discretisation(&self) -> &D {
        &self.disc
    }

    /// The state variable.
    pub fn state_form(&self) -> StateForm {
        self.form
    }

    fn width(&self, t: f64) -> f64 {
        self.law.domain(t).width()
    }

    /// The field `u` at the nodes from the state `y` at time `t`.
    pub fn field(&self, t: f64, y: &[f64]) -> Vec<f64> {
        match self.form {
            StateForm::Primitive => y.to_vec(),
            StateForm::Conserved => {
                let h = self.width(t);
                y.iter().map(|v| v / h).collect()
            }
        }
    }

    /// Runs `f` on the field of the state `y` at time `t` (`y` itself in primitive form), without
    /// allocating.
    fn with_field<R>(&self, t: f64, y: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
        match self.form {
            StateForm::Primitive => f(y),
            StateForm::Conserved => {
                let h = self.width(t);
                with_scratch(&FIELD, |buffer| {
                    let u = sized(buffer, y.len());
                    u.iter_mut().zip(y).for_each(|(uk, yk)| *uk = yk / h);
                    f(u)
                })
            }
        }
    }

    /// The state `y` from the field `u` at the nodes at time `t`.
    pub fn state(&self, t: f64, u: &[f64]) -> Vec<f64> {
        match self.form {
            StateForm::Primitive => u.to_vec(),
            StateForm::Conserved => {
                let h = self.width(t);
                u.iter().map(|v| v * h).collect()
            }
        }
    }

    /// Physical positions `x_k = a + h ξ_k` of the nodes at time `t`.
    pub fn positions(&self, t: f64) -> Vec<f64> {
        let d = self.law.domain(t);
        self.disc.nodes().iter().map(|&xi| d.x(xi)).collect()
    }

    /// `∫_a^b u dx = h Σ_k w_k u_k`, the conserved total.
    pub fn total(&self, t: f64, y: &[f64]) -> f64 {
        let u = self.field(t, y);
        self.width(t)
            * self
                .disc
                .weights()
                .iter()
                .zip(&u)
                .map(|(w, v)| w * v)
                .sum::<f64>()
    }

    /// `u` at the end `side`: the prescribed value at a Dirichlet end, otherwise reconstructed.
    pub fn boundary_value(&self, t: f64, y: &[f64], side: Side) -> f64 {
        match self.law.boundary_kind(side) {
            BoundaryKind::Dirichlet => self.law.boundary_value(side, t),
            BoundaryKind::Flux => self.disc.boundary_value(&self.field(t, y), side),
        }
    }

    /// `∂u/∂x` at the end `side`, reconstructed (`(∂u/∂ξ)/h`).
    pub fn boundary_gradient(&self, t: f64, y: &[f64], side: Side) -> f64 {
        self.disc.boundary_gradient(&self.field(t, y), side) / self.width(t)
    }

    /// The state at `t0` sampling `u0(x)` at the nodes' physical positions, with Dirichlet
    /// values imposed and algebraic flux rows made consistent ([`consistent_state`](Self::consistent_state)).
    /// For finite volumes the centre value stands for the cell average (second order).
    pub fn initial_state(&self, t0: f64, u0: impl Fn(f64) -> f64) -> Result<Vec<f64>, SpaceError> {
        let u: Vec<f64> = self.positions(t0).into_iter().map(u0).collect();
        let mut y = self.state(t0, &u);
        self.consistent_state(t0, &mut y)?;
        Ok(y)
    }

    /// Adjusts the algebraic components of `y` (boundary nodes) by Newton's method so that the
    /// algebraic rows hold at `t`; the other components are untouched.
    pub fn consistent_state(&self, t: f64, y: &mut [f64]) -> Result<(), SpaceError> {
        let n = self.disc.len();
        if y.len() != n {
            return Err(SpaceError::DimensionMismatch {
                expected: n,
                found: y.len(),
            });
        }
        let rows: Vec<usize> = (0..n).filter(|&k| self.algebraic[k]).collect();
        if rows.is_empty() {
            return Ok(());
        }
        let structure = self.disc.jacobian_structure();
        let mut u = self.field(t, y);
        let mut r = vec![0.0; n];
        let mut jac = Matrix::zeros(n, &structure);
        let scale = 1.0 + u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut residual = f64::INFINITY;
        for _ in 0..MAX_CONSISTENCY_ITERATIONS {
            self.disc.residual(&self.law, t, &u, &mut r)?;
            residual = rows.iter().fold(0.0f64, |m, &k| m.max(r[k].abs()));
            self.disc.residual_jacobian(&self.law, t, &u, &mut jac)?;
            let step = solve_small(&jac, &rows, &r);
            rows.iter().zip(&step).for_each(|(&k, s)| u[k] -= s);
            // Newton converges quadratically: once the step is at round-off level of the
            // field, so is the error (the residual itself only reaches the rounding level
            // of the differentiation, ~N² ε).
            let size = step.iter().fold(0.0f64, |m, s| m.max(s.abs()));
            if residual == 0.0 || size <= 1e-14 * scale {
                let fixed = self.state(t, &u);
                rows.iter().for_each(|&k| y[k] = fixed[k]);
                return Ok(());
            }
        }
        Err(SpaceError::Inconsistent {
            residual,
            iterations: MAX_CONSISTENCY_ITERATIONS,
        })
    }
}

/// Newton step on the (one or two) algebraic unknowns: solves `J[rows, rows] s = r[rows]`.
fn solve_small(jac: &Matrix, rows: &[usize], r: &[f64]) -> Vec<f64> {
    match rows {
        [a] => vec![r[*a] / jac.get(*a, *a)],
        [a, b] => {
            let (j00, j01, j10, j11) = (
                jac.get(*a, *a),
                jac.get(*a, *b),
                jac.get(*b, *a),
                jac.get(*b, *b),
            );
            let det = j00 * j11 - j01 * j10;
            vec![
                (r[*a] * j11 - j01 * r[*b]) / det,
                (j00 * r[*b] - j10 * r[*a]) / det,
            ]
        }
        _ => rows.iter().map(|&k| r[k] / jac.get(k, k)).collect(),
    }
}

/// Multiplies every stored entry of row `i` by `scale(i)`.
fn scale_rows(jac: &mut Matrix, scale: impl Fn(usize) -> f64) {
    match jac {
        Matrix::Dense(m) => {
            for j in 0..m.ncols() {
                for (i, v) in m.col_as_slice_mut(j).iter_mut().enumerate() {
                    *v *= scale(i);
                }
            }
        }
        Matrix::Banded(b) => {
            for j in 0..b.dim() {
                for i in b.column_rows(j) {
                    let v = b.get(i, j) * scale(i);
                    // (i, j) is inside the band by construction of `column_rows`.
                    let _ = b.set(i, j, v);
                }
            }
        }
        Matrix::Sparse(s) => {
            let rows: Vec<usize> = s.pattern().row_indices().to_vec();
            for (v, i) in s.values_mut().iter_mut().zip(rows) {
                *v *= scale(i);
            }
        }
    }
}

impl<L: ConservationLaw, D: Discretisation> OdeSystem for MethodOfLines<L, D> {
    fn dim(&self) -> usize {
        self.disc.len()
    }

    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let domain = crate::law::checked_domain(&self.law, t)?;
        self.with_field(t, y, |u| {
            self.disc.residual(&self.law, t, u, f)?;
            if self.form == StateForm::Primitive {
                let (h, hdot) = (domain.width(), domain.width_rate());
                for (k, fk) in f.iter_mut().enumerate() {
                    if !self.algebraic[k] {
                        *fk = (*fk - hdot * u[k]) / h;
                    }
                }
            }
            Ok(())
        })
    }

    fn mass(&self) -> &MassMatrix {
        &self.mass
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        self.disc.jacobian_structure()
    }

    fn jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        match self.jacobian {
            JacobianSource::Analytic => Some(self.assemble_jacobian(t, y, jac)),
            JacobianSource::FiniteDifference => None,
        }
    }
}

impl<L: ConservationLaw, D: Discretisation> MethodOfLines<L, D> {
    fn assemble_jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Result<(), StateRefused> {
        let domain = crate::law::checked_domain(&self.law, t)?;
        let (h, hdot) = (domain.width(), domain.width_rate());
        self.with_field(t, y, |u| self.disc.residual_jacobian(&self.law, t, u, jac))?;
        let n = y.len();
        match self.form {
            StateForm::Conserved => scale_rows(jac, |_| 1.0 / h),
            StateForm::Primitive => {
                scale_rows(jac, |i| if self.algebraic[i] { 1.0 } else { 1.0 / h });
                if hdot != 0.0 {
                    for k in (0..n).filter(|&k| !self.algebraic[k]) {
                        // The diagonal is inside every structure used here.
                        let _ = jac.add(k, k, -hdot / h);
                    }
                }
            }
        }
        Ok(())
    }
}
