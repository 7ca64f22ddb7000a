//! A [`PdeSystem`] on a [`Discretisation`], as the time layer's [`OdeSystem`].
//!
//! The state is `y = (y_field, z)`: the fields node by node (`M` values per node), then the `G`
//! global unknowns. With `r(t, u, z)` the discretisation's residual (`d(μ_k u_k)/dt = r_k` on
//! balance rows, `0 = r_k` on algebraic rows) and `μ_k` the node's metric (`h` on a slab), the
//! field part of `y` is either the field itself or the conserved variable ([`StateForm`]):
//!
//! ```text
//!     Primitive:  y = u,     u_k' = (r_k − μ̇_k u_k) / μ_k,     ∂f/∂y = (∂r/∂u − μ̇ I) / μ  (rows),
//!     Conserved:  y = μ u,   y_k' = r_k,                       ∂f/∂y = ∂r/∂u · diag(1/μ)  (columns),
//! ```
//!
//! (algebraic rows: `f_k = r_k`; algebraic fields are never scaled), and the globals follow
//! `ż_j = Z_j` or `0 = Z_j` ([`PdeSystem::global_equation`]). The mass matrix is the identity,
//! or diagonal with zeros on the algebraic rows; the Jacobian structure is the
//! discretisation's, bordered by dense rows and columns for the globals; the Jacobian is
//! analytic unless [`JacobianSource::FiniteDifference`] is chosen:
//!
//! * field rows × field columns: the discretisation's (automatic differentiation of the
//!   system's functions, see [`Discretisation::field_jacobian`]);
//! * every row × the column of `z_l`: one evaluation of `f` in dual numbers with `z_l` seeded;
//! * global rows × field columns: `∂Z/∂u = (∂Z/∂p)(∂p/∂u)` over the probes `p`, the first
//!   factor by dual numbers on `Z`, the second by dual numbers on the probes at the nodes they
//!   depend on, plus the integration weights elsewhere.
//!
//! In conserved form the finite-volume total `Σ V_k y_k` is a linear invariant with constant
//! weights, which Runge–Kutta and BDF methods preserve; with the analytic Jacobian (whose
//! weighted column sums vanish) the simplified Newton iterates preserve it too, so
//! `∫ h u dξ` changes only by the boundary fluxes, to round-off, even when the domain moves.

use crate::check::{check_jacobian, JacobianCheck};
use crate::scalar::seeded;
use crate::scratch::with_scratch;
use crate::{Condition, Discretisation, Geometry, PdeSystem, Probes, Scalar, Side, SpaceError};
use faer::linalg::solvers::{PartialPivLu, Solve};
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, SparsityPattern, StateRefused};
use num_dual::Dual64;
use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

thread_local! {
    /// The dual-number state and right-hand side of the passes over the global unknowns.
    static PASSES: RefCell<(Vec<Dual64>, Vec<Dual64>)> = const { RefCell::new((Vec::new(), Vec::new())) };
}

/// The state variable of a [`MethodOfLines`] system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StateForm {
    /// `y = u` (the default).
    #[default]
    Primitive,
    /// `y = μ(t) u`: exact discrete conservation on a moving domain.
    Conserved,
}

/// Where the integrator's Jacobian comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JacobianSource {
    /// Assembled from the system's derivatives, by automatic differentiation (the default).
    #[default]
    Analytic,
    /// None offered: the time layer builds a coloured finite-difference Jacobian over the
    /// declared structure (3 evaluations of `f` per field for finite volumes, `n` for
    /// Chebyshev).
    FiniteDifference,
}

/// Values a closure may give for the `M` fields at one point: an `f64` (one field) or an
/// array.
pub trait FieldValues<const M: usize> {
    /// The values as an array.
    fn into_fields(self) -> [f64; M];
}

impl FieldValues<1> for f64 {
    fn into_fields(self) -> [f64; 1] {
        [self]
    }
}

impl<const M: usize> FieldValues<M> for [f64; M] {
    fn into_fields(self) -> [f64; M] {
        self
    }
}

/// The opt-in check of the first analytic Jacobian against finite differences.
#[derive(Debug, Default)]
struct FirstJacobianCheck {
    enabled: bool,
    started: AtomicBool,
    report: OnceLock<JacobianCheck>,
}

impl Clone for FirstJacobianCheck {
    fn clone(&self) -> Self {
        Self {
            enabled: self.enabled,
            started: AtomicBool::new(false),
            report: OnceLock::new(),
        }
    }
}

/// The relative error above which the first-Jacobian check warns: a correct Jacobian measures
/// 1e-10 – 1e-7 against central differences (truncation `δ²|f'''|`, rounding `ε|f|/δ`,
/// `δ = ε^{1/3}`), a wrong derivative typically 1e-3 or more.
pub const JACOBIAN_WARNING: f64 = 1e-5;

/// The semi-discrete system of `sys` on `disc`; see the module documentation.
#[derive(Debug, Clone)]
pub struct MethodOfLines<S, D, const M: usize = 1> {
    sys: S,
    disc: D,
    form: StateForm,
    jacobian: JacobianSource,
    mass: MassMatrix,
    /// Whether each state component's row is algebraic.
    algebraic: Vec<bool>,
    /// Whether each field is algebraic.
    algebraic_field: [bool; M],
    check: FirstJacobianCheck,
}

const MAX_CONSISTENCY_ITERATIONS: usize = 30;
/// Largest Newton step of the consistency iteration, relative to the state, that is taken for
/// the rounding floor once it stops shrinking ([`MethodOfLines::consistent_state`]).
const ROUNDING_FLOOR: f64 = 1e-10;

impl<S: PdeSystem<M>, D: Discretisation, const M: usize> MethodOfLines<S, D, M> {
    /// The system `sys` on `disc`, in primitive form.
    pub fn new(sys: S, disc: D) -> Self {
        let n = disc.len() * M + sys.globals();
        let mut algebraic = vec![false; n];
        for (i, a) in algebraic.iter_mut().enumerate().take(disc.len() * M) {
            *a = sys.algebraic(i % M);
        }
        for k in disc.algebraic_rows(&sys) {
            algebraic[k] = true;
        }
        for j in 0..sys.globals() {
            algebraic[disc.len() * M + j] = sys.algebraic_global(j);
        }
        let mass = if algebraic.iter().any(|&a| a) {
            MassMatrix::Diagonal(
                algebraic
                    .iter()
                    .map(|&a| if a { 0.0 } else { 1.0 })
                    .collect(),
            )
        } else {
            MassMatrix::Identity
        };
        let algebraic_field = std::array::from_fn(|a| sys.algebraic(a));
        Self {
            sys,
            disc,
            form: StateForm::default(),
            jacobian: JacobianSource::default(),
            mass,
            algebraic,
            algebraic_field,
            check: FirstJacobianCheck::default(),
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

    /// The same system, checking its first analytic Jacobian against finite differences
    /// ([`check_jacobian`]) and warning on standard error when an entry differs by more than
    /// [`JACOBIAN_WARNING`] of its row's scale; the result is kept ([`jacobian_check`](Self::jacobian_check)).
    pub fn with_jacobian_check(mut self, enabled: bool) -> Self {
        self.check = FirstJacobianCheck {
            enabled,
            ..FirstJacobianCheck::default()
        };
        self
    }

    /// The result of the first-Jacobian check, once it has run.
    pub fn jacobian_check(&self) -> Option<&JacobianCheck> {
        self.check.report.get()
    }

    /// The Jacobian source.
    pub fn jacobian_source(&self) -> JacobianSource {
        self.jacobian
    }

    /// The system.
    pub fn law(&self) -> &S {
        &self.sys
    }

    /// The discretisation.
    pub fn discretisation(&self) -> &D {
        &self.disc
    }

    /// The state variable.
    pub fn state_form(&self) -> StateForm {
        self.form
    }

    /// Number of field unknowns `N M`.
    fn field_len(&self) -> usize {
        self.disc.len() * M
    }

    /// The global unknowns of the state `y`.
    pub fn globals<'y>(&self, y: &'y [f64]) -> &'y [f64] {
        &y[self.field_len()..]
    }

    /// Whether the conserved form scales component `i` by its node's metric.
    fn scaled(&self, i: usize) -> bool {
        self.form == StateForm::Conserved && !self.algebraic_field[i % M]
    }

    /// `(μ_k, μ̇_k)` of the node of state component `i`, evaluated once when uniform.
    fn metrics<'a, T: Scalar>(
        &'a self,
        domain: &'a crate::Domain<T>,
    ) -> impl Fn(usize) -> (T, T) + 'a {
        let geometry = self.sys.geometry();
        let uniform = self
            .disc
            .uniform_metric(geometry)
            .then(|| self.disc.metric(geometry, domain, 0));
        move |i| uniform.unwrap_or_else(|| self.disc.metric(geometry, domain, i / M))
    }

    /// The field `u` (node by node) from the state `y` at time `t`.
    pub fn field(&self, t: f64, y: &[f64]) -> Vec<f64> {
        let (yf, z) = y.split_at(self.field_len());
        let domain = self.sys.interval(t, z);
        let geometry = self.sys.geometry();
        yf.iter()
            .enumerate()
            .map(|(i, &v)| {
                if self.scaled(i) {
                    v / self.disc.metric(geometry, &domain, i / M).0
                } else {
                    v
                }
            })
            .collect()
    }

    /// The values of `field` at the nodes, from the state `y` at time `t`.
    pub fn field_values(&self, t: f64, y: &[f64], field: usize) -> Vec<f64> {
        self.field(t, y)
            .into_iter()
            .skip(field)
            .step_by(M)
            .collect()
    }

    /// The state `(y_field, z)` from the field `u` (node by node) and the globals `z` at `t`.
    pub fn state_with(&self, t: f64, u: &[f64], z: &[f64]) -> Vec<f64> {
        let domain = self.sys.interval(t, z);
        let geometry = self.sys.geometry();
        let mut y: Vec<f64> = u
            .iter()
            .enumerate()
            .map(|(i, &v)| {
                if self.scaled(i) {
                    v * self.disc.metric(geometry, &domain, i / M).0
                } else {
                    v
                }
            })
            .collect();
        y.extend_from_slice(z);
        y
    }

    /// The state from the field `u`, with zero globals (for systems without global unknowns,
    /// or whose domain does not depend on them).
    pub fn state(&self, t: f64, u: &[f64]) -> Vec<f64> {
        self.state_with(t, u, &vec![0.0; self.sys.globals()])
    }

    /// Physical positions `x_k = a + h ξ_k` of the nodes at time `t`, with zero globals (see
    /// [`positions_at`](Self::positions_at) for a domain that depends on them).
    pub fn positions(&self, t: f64) -> Vec<f64> {
        let z = vec![0.0; self.sys.globals()];
        self.positions_in(t, &z)
    }

    /// Physical positions of the nodes in the state `y` at time `t`.
    pub fn positions_at(&self, t: f64, y: &[f64]) -> Vec<f64> {
        self.positions_in(t, self.globals(y))
    }

    fn positions_in(&self, t: f64, z: &[f64]) -> Vec<f64> {
        let d = self.sys.interval(t, z);
        self.disc.nodes().iter().map(|&xi| d.x(xi)).collect()
    }

    /// `∫_a^b x^k u dx` of `field` in the state `y` at time `t`.
    pub fn integral(&self, t: f64, y: &[f64], field: usize) -> f64 {
        let u = self.field(t, y);
        let z = self.globals(y);
        let domain = self.sys.interval(t, z);
        let geometry = self.sys.geometry();
        if geometry == Geometry::Cartesian {
            return domain.width()
                * self
                    .disc
                    .weights()
                    .iter()
                    .zip(u.iter().skip(field).step_by(M))
                    .map(|(w, v)| w * v)
                    .sum::<f64>();
        }
        (0..self.disc.len())
            .map(|k| self.disc.integration_weight(geometry, &domain, k) * u[k * M + field])
            .sum()
    }

    /// `∫_a^b u dx = h Σ_k w_k u_k` of the first field, the conserved total.
    pub fn total(&self, t: f64, y: &[f64]) -> f64 {
        self.integral(t, y, 0)
    }

    /// The first field at the end `side`: the prescribed value at a Dirichlet end, otherwise
    /// reconstructed from the nodes.
    pub fn boundary_value(&self, t: f64, y: &[f64], side: Side) -> f64 {
        match self.sys.condition(side, 0) {
            Condition::Dirichlet => self.sys.boundary_data(side, 0, t, self.globals(y)),
            _ => self.disc.boundary_value(&self.field_values(t, y, 0), side),
        }
    }

    /// `∂u/∂x` of the first field at the end `side`, reconstructed from the nodes
    /// (`(∂u/∂ξ)/h`).
    pub fn boundary_gradient(&self, t: f64, y: &[f64], side: Side) -> f64 {
        let h = self.sys.interval(t, self.globals(y)).width();
        self.disc
            .boundary_gradient(&self.field_values(t, y, 0), side)
            / h
    }

    /// The probes (boundary values, gradients, fluxes, integrals) of the state `y` at `t`, as
    /// the global equations see them.
    pub fn probes(&self, t: f64, y: &[f64]) -> Result<Probes<f64, M>, StateRefused> {
        let u = self.field(t, y);
        self.disc.probes(&self.sys, t, &u, self.globals(y))
    }

    /// Checks the boundary conditions and the geometry at time `t` with globals `z`.
    pub fn validate(&self, t: f64, z: &[f64]) -> Result<(), SpaceError> {
        let bad = |side, field, reason| {
            Err(SpaceError::InvalidCondition {
                side,
                field,
                reason,
            })
        };
        let periodic = |side, a| self.sys.condition(side, a) == Condition::Periodic;
        let all = periodic(Side::Left, 0);
        let domain = self.sys.interval(t, z);
        for a in 0..M {
            for side in Side::BOTH {
                if periodic(side, a) != all {
                    return bad(
                        side,
                        a,
                        "periodic ends must be set at both ends of every field",
                    );
                }
                match self.sys.condition(side, a) {
                    Condition::Robin { beta, .. } if !(beta != 0.0 && beta.is_finite()) => {
                        return Err(SpaceError::InvalidParameter {
                            name: "Robin beta",
                            value: beta,
                            allowed: "non-zero and finite (β = 0 is a Dirichlet condition)",
                        });
                    }
                    Condition::Symmetry => {
                        if side == Side::Right || self.sys.geometry() == Geometry::Cartesian {
                            return bad(side, a, "a symmetry condition is the axis x = 0 of a cylinder or sphere, at the left end");
                        }
                        if domain.left != 0.0 {
                            return bad(
                                side,
                                a,
                                "a symmetry condition needs the left end at x = 0",
                            );
                        }
                    }
                    _ => {}
                }
            }
        }
        if self.sys.geometry() != Geometry::Cartesian
            && self.sys.condition(Side::Left, 0) != Condition::Symmetry
            && !(domain.left > 0.0)
        {
            return bad(
                Side::Left,
                0,
                "radial geometry needs x > 0 on the domain, or a symmetry condition at x = 0",
            );
        }
        Ok(())
    }

    /// The state at `t0` from the fields `u0(x)` (point values for collocation, cell averages
    /// by Gauss–Legendre quadrature for finite volumes), with algebraic rows made consistent
    /// ([`consistent_state`](Self::consistent_state)); for systems without global unknowns.
    pub fn initial_state<V: FieldValues<M>>(
        &self,
        t0: f64,
        u0: impl Fn(f64) -> V,
    ) -> Result<Vec<f64>, SpaceError> {
        self.initial_state_with(t0, u0, &[])
    }

    /// The state at `t0` from the fields `u0(x)` and the global unknowns `z0` (the algebraic
    /// ones are then made consistent with the rest).
    pub fn initial_state_with<V: FieldValues<M>>(
        &self,
        t0: f64,
        u0: impl Fn(f64) -> V,
        z0: &[f64],
    ) -> Result<Vec<f64>, SpaceError> {
        if z0.len() != self.sys.globals() {
            return Err(SpaceError::DimensionMismatch {
                expected: self.sys.globals(),
                found: z0.len(),
            });
        }
        self.validate(t0, z0)?;
        let domain = self.sys.interval(t0, z0);
        let values = |x: f64| u0(x).into_fields();
        let u = self
            .disc
            .initial_values(self.sys.geometry(), &domain, &values);
        let mut y = self.state_with(t0, &u, z0);
        self.consistent_state(t0, &mut y)?;
        Ok(y)
    }

    /// Adjusts the algebraic components of `y` (boundary rows, algebraic fields and globals) by
    /// Newton's method so that the algebraic rows hold at `t`; the other components are
    /// untouched.
    pub fn consistent_state(&self, t: f64, y: &mut [f64]) -> Result<(), SpaceError> {
        let n = self.dim();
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
        let structure = self.jacobian_structure();
        let mut f = vec![0.0; n];
        let mut jac = Matrix::zeros(n, &structure);
        let scale = 1.0 + y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut residual = f64::INFINITY;
        let mut previous = f64::INFINITY;
        for _ in 0..MAX_CONSISTENCY_ITERATIONS {
            self.rhs(t, y, &mut f)?;
            residual = rows.iter().fold(0.0f64, |m, &k| m.max(f[k].abs()));
            self.assemble_jacobian(t, y, &mut jac)?;
            let step = solve_rows(&jac, &rows, &f);
            rows.iter().zip(&step).for_each(|(&k, s)| y[k] -= s);
            // Newton converges quadratically: once the step is at round-off level of the
            // state, so is the error (the residual itself only reaches the rounding level
            // of the differentiation, ~N² ε). Where the rows are flat in an unknown (a soft
            // law), that level is a step of up to 1/slope times the residual's rounding: a
            // small step that no longer shrinks (at most halving) is that floor.
            let size = step.iter().fold(0.0f64, |m, s| m.max(s.abs()));
            if !size.is_finite() {
                break;
            }
            let stalled = size <= ROUNDING_FLOOR * scale && size > 0.5 * previous;
            if residual == 0.0 || size <= 1e-14 * scale || stalled {
                return Ok(());
            }
            previous = size;
        }
        Err(SpaceError::Inconsistent {
            residual,
            iterations: MAX_CONSISTENCY_ITERATIONS,
        })
    }

    /// `f(t, y)` in the scalar `T`; see the module documentation.
    fn evaluate<T: Scalar>(&self, t: f64, y: &[T], f: &mut [T]) -> Result<(), StateRefused> {
        let nf = self.field_len();
        let (yf, z) = y.split_at(nf);
        let domain = self.sys.interval(t, z).checked()?;
        let metric = self.metrics(&domain);
        let finish = |u: &[T], f: &mut [T]| -> Result<(), StateRefused> {
            self.disc.field_residual(&self.sys, t, u, z, &mut f[..nf])?;
            if self.form == StateForm::Primitive {
                for (i, fi) in f[..nf].iter_mut().enumerate() {
                    if !self.algebraic[i] {
                        let (mu, mu_dot) = metric(i);
                        *fi = (*fi - mu_dot * u[i]).quotient(mu);
                    }
                }
            }
            if self.sys.globals() > 0 {
                let probes = self.disc.probes(&self.sys, t, u, z)?;
                for (j, fj) in f[nf..].iter_mut().enumerate() {
                    *fj = self.sys.global_equation(j, t, z, &probes)?;
                }
            }
            Ok(())
        };
        if self.form == StateForm::Primitive {
            return finish(yf, f);
        }
        T::with_state_pool(|pool| {
            let u = &mut pool.vectors[0];
            u.clear();
            u.extend(yf.iter().enumerate().map(
                |(i, &v)| {
                    if self.scaled(i) {
                        v / metric(i).0
                    } else {
                        v
                    }
                },
            ));
            finish(u, f)
        })
    }

    fn assemble_jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Result<(), StateRefused> {
        let nf = self.field_len();
        let z = self.globals(y);
        let domain = self.sys.interval(t, z).checked()?;
        let metric = self.metrics(&domain);
        f64::with_state_pool(|pool| {
            let u = &mut pool.vectors[0];
            u.clear();
            u.extend(y[..nf].iter().enumerate().map(|(i, &v)| {
                if self.scaled(i) {
                    v / metric(i).0
                } else {
                    v
                }
            }));
            self.disc.field_jacobian(&self.sys, t, u, z, jac)?;
            match self.form {
                StateForm::Conserved => scale_entries(jac, nf, |_, j| {
                    if self.scaled(j) {
                        1.0 / metric(j).0
                    } else {
                        1.0
                    }
                }),
                StateForm::Primitive => {
                    scale_entries(jac, nf, |i, _| {
                        if self.algebraic[i] {
                            1.0
                        } else {
                            1.0 / metric(i).0
                        }
                    });
                    for i in (0..nf).filter(|&i| !self.algebraic[i]) {
                        let (mu, mu_dot) = metric(i);
                        if mu_dot != 0.0 {
                            // The diagonal is inside every structure used here.
                            let _ = jac.add(i, i, -mu_dot / mu);
                        }
                    }
                }
            }
            if self.sys.globals() > 0 {
                self.global_columns(t, y, jac)?;
                self.global_rows(t, u, z, jac)?;
            }
            Ok(())
        })
    }

    /// The columns of the global unknowns, one dual-number evaluation of `f` each.
    fn global_columns(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Result<(), StateRefused> {
        let nf = self.field_len();
        with_scratch(&PASSES, |(yd, fd)| {
            for l in 0..self.sys.globals() {
                yd.clear();
                yd.extend(
                    y.iter()
                        .enumerate()
                        .map(|(i, &v)| seeded(v, f64::from(i == nf + l))),
                );
                fd.resize(y.len(), Dual64::from(0.0));
                self.evaluate(t, yd, fd)?;
                for (i, v) in fd.iter().enumerate() {
                    let _ = jac.set(i, nf + l, v.eps);
                }
            }
            Ok(())
        })
    }

    /// The field columns of the global rows, `(∂Z/∂p)(∂p/∂u)`.
    fn global_rows(
        &self,
        t: f64,
        u: &[f64],
        z: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        let nf = self.field_len();
        let g = self.sys.globals();
        let zd: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
        let probes = self.disc.probes(&self.sys, t, u, z)?;
        let len = Probes::<f64, M>::LEN;
        // ∂Z_j/∂p_q.
        let mut zp = vec![0.0; g * len];
        for q in 0..len {
            let mut pd = Probes::<Dual64, M>::zero();
            for (k, (d, &v)) in pd.entries_mut().zip(probes.entries()).enumerate() {
                *d = seeded(v, f64::from(k == q));
            }
            for j in 0..g {
                zp[j * len + q] = self.sys.global_equation(j, t, &zd, &pd)?.eps;
            }
        }
        let domain = self.sys.interval(t, z);
        let geometry = self.sys.geometry();
        let support = self.disc.probe_support();
        let in_support = |k: usize| support.iter().any(|r| r.contains(&k));
        let ud: Vec<Dual64> = u.iter().map(|&v| Dual64::from(v)).collect();
        let mut ud = ud;
        for k in 0..self.disc.len() {
            for b in 0..M {
                let col = k * M + b;
                let scale = if self.scaled(col) {
                    1.0 / self.disc.metric(geometry, &domain, k).0
                } else {
                    1.0
                };
                let mut dp = vec![0.0; len];
                if in_support(k) {
                    ud[col] = seeded(u[col], 1.0);
                    let pd = self.disc.probes(&self.sys, t, &ud, &zd)?;
                    ud[col] = Dual64::from(u[col]);
                    for (d, v) in dp.iter_mut().zip(pd.entries()) {
                        *d = v.eps;
                    }
                } else {
                    dp[Probes::<f64, M>::integral_index(b)] =
                        self.disc.integration_weight(geometry, &domain, k);
                }
                for j in 0..g {
                    let v: f64 = (0..len).map(|q| zp[j * len + q] * dp[q]).sum();
                    let _ = jac.set(nf + j, col, v * scale);
                }
            }
        }
        Ok(())
    }
}

/// Newton step on the algebraic unknowns: solves `J[rows, rows] s = f[rows]`.
fn solve_rows(jac: &Matrix, rows: &[usize], f: &[f64]) -> Vec<f64> {
    if let [a] = rows {
        return vec![f[*a] / jac.get(*a, *a)];
    }
    let m = rows.len();
    let sub = faer::Mat::from_fn(m, m, |i, j| jac.get(rows[i], rows[j]));
    let rhs = faer::Mat::from_fn(m, 1, |i, _| f[rows[i]]);
    let s = PartialPivLu::new(sub.as_ref()).solve(rhs);
    (0..m).map(|i| s[(i, 0)]).collect()
}

/// Multiplies every stored entry `(i, j)` with `i, j < n` by `scale(i, j)`.
fn scale_entries(jac: &mut Matrix, n: usize, scale: impl Fn(usize, usize) -> f64) {
    match jac {
        Matrix::Dense(m) => {
            for j in 0..n {
                for (i, v) in m.col_as_slice_mut(j).iter_mut().enumerate().take(n) {
                    *v *= scale(i, j);
                }
            }
        }
        Matrix::Banded(b) => {
            // Entry (i, j) of the band is data[j·ld + upper + i − j] (mol_core::BandMatrix).
            let (ld, upper) = (b.leading_dim(), b.upper());
            let columns = n.min(b.dim());
            for j in 0..columns {
                let range = b.column_rows(j);
                let data = b.data_mut();
                for i in range.filter(|&i| i < n) {
                    data[j * ld + upper + i - j] *= scale(i, j);
                }
            }
        }
        Matrix::Sparse(s) => {
            let positions: Vec<(usize, usize)> = s.pattern().iter().collect();
            for (v, (i, j)) in s.values_mut().iter_mut().zip(positions) {
                if i < n && j < n {
                    *v *= scale(i, j);
                }
            }
        }
    }
}

impl<S: PdeSystem<M>, D: Discretisation, const M: usize> OdeSystem for MethodOfLines<S, D, M> {
    fn dim(&self) -> usize {
        self.field_len() + self.sys.globals()
    }

    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        self.evaluate(t, y, f)
    }

    fn mass(&self) -> &MassMatrix {
        &self.mass
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        let periodic = self.sys.condition(Side::Left, 0) == Condition::Periodic;
        let field = self.disc.field_structure(M, periodic);
        let g = self.sys.globals();
        if g == 0 {
            return field;
        }
        let nf = self.field_len();
        let n = nf + g;
        let mut entries: Vec<(usize, usize)> = match &field {
            JacobianStructure::Dense => return JacobianStructure::Dense,
            JacobianStructure::Banded { lower, upper } => (0..nf)
                .flat_map(|j| {
                    (j.saturating_sub(*upper)..(j + lower + 1).min(nf)).map(move |i| (i, j))
                })
                .collect(),
            JacobianStructure::Sparse(p) => p.iter().collect(),
        };
        for k in nf..n {
            for j in 0..n {
                entries.push((k, j));
                entries.push((j, k));
            }
        }
        match SparsityPattern::from_entries(n, &entries) {
            Ok(p) => JacobianStructure::Sparse(p),
            Err(_) => JacobianStructure::Dense,
        }
    }

    fn jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        if self.jacobian == JacobianSource::FiniteDifference {
            return None;
        }
        let result = self.assemble_jacobian(t, y, jac);
        if result.is_ok() && self.check.enabled && !self.check.started.swap(true, Ordering::SeqCst)
        {
            if let Ok(Some(report)) = check_jacobian(self, t, y) {
                if report.relative_error > JACOBIAN_WARNING {
                    eprintln!("mol-space: warning: {report}");
                }
                let _ = self.check.report.set(report);
            }
        }
        Some(result)
    }
}
