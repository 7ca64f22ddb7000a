//! Counters every integrator keeps.

/// Work statistics of an integration (cumulative).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Steps rejected by the error test.
    pub rejected_steps: usize,
    /// Right-hand side evaluations, excluding those spent on finite-difference Jacobians.
    pub rhs_evals: usize,
    /// Right-hand side evaluations spent on finite-difference Jacobians: one per colour, plus,
    /// for BDF (which never evaluates `f` at an accepted state), the `f(t_n, y_n)` the
    /// difference quotients are taken around (so a tridiagonal Jacobian costs 4 there and 3
    /// in Radau5; `benches/src/jacobian_cost.rs` counts the calls).
    pub jacobian_rhs_evals: usize,
    /// Jacobian evaluations (analytic or finite-difference).
    pub jacobian_evals: usize,
    /// LU factorisations (a complex one counts once).
    pub lu_factorisations: usize,
    /// Newton iterations.
    pub newton_iterations: usize,
    /// Newton convergence failures (each leads to a retry with a smaller step or fresh Jacobian).
    pub newton_failures: usize,
    /// States refused by the right-hand side.
    pub refusals: usize,
}

impl Stats {
    /// Total right-hand side evaluations, Jacobian ones included.
    pub fn total_rhs_evals(&self) -> usize {
        self.rhs_evals + self.jacobian_rhs_evals
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "steps {} (+{} rejected), f evals {} (+{} for Jacobians), Jacobians {}, LU {}, Newton {} ({} failed)",
            self.accepted_steps,
            self.rejected_steps,
            self.rhs_evals,
            self.jacobian_rhs_evals,
            self.jacobian_evals,
            self.lu_factorisations,
            self.newton_iterations,
            self.newton_failures
        )
    }
}
