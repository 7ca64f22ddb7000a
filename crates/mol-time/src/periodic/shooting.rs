//! Newton–Krylov shooting for the periodic state `Φ_T(y0) = y0`: the method is described in
//! the module documentation of [`super`].

use super::gmres::gmres;
use super::linearisation::Linearisation;
use crate::error::invalid;
use crate::{Options, SolverError, Stepper};
use mol_core::OdeSystem;

/// Newton stops (and plain cycles take over) when a step reduces the cycle-to-cycle difference
/// by less than this factor: the difference has reached the noise of the integrator, which
/// restarts at every Newton iterate, while consecutive plain cycles of one integration see
/// (nearly) the same step sequence and keep converging at the rate of the transient.
const STAGNATION: f64 = 0.5;

/// Halvings of a Newton step whose cycle cannot be integrated before giving up.
const MAX_HALVINGS: usize = 6;

/// Settings of [`shoot`].
#[derive(Debug, Clone, PartialEq)]
pub struct ShootingSettings {
    /// Stop when the measured difference of two consecutive plain cycles is below this.
    pub tolerance: f64,
    /// Newton steps at most. Default 30.
    pub max_newton_iterations: usize,
    /// GMRES stops at `‖r − (I − M̂)d‖ ≤ krylov_tolerance·‖r‖`. Default 1e-4, well below the
    /// ~1e-2 relative error of `M̂` (so the linear solve never limits the Newton rate).
    pub krylov_tolerance: f64,
    /// GMRES iterations per Newton step at most. Default 200.
    pub max_krylov_iterations: usize,
    /// Backward-Euler steps `K` of the variational equation per period. Default 64.
    pub variational_steps: usize,
    /// Budget of cycles integrated (all kinds). Default 10 000.
    pub max_period_integrations: usize,
    /// Linear invariants `ℓ` (`ℓᵀ f ≡ 0`), each of the system's dimension; kept fixed at
    /// their values in the starting state.
    pub invariants: Vec<Vec<f64>>,
}

impl ShootingSettings {
    /// Defaults with the given tolerance and no invariants.
    pub fn with_tolerance(tolerance: f64) -> Self {
        Self {
            tolerance,
            max_newton_iterations: 30,
            krylov_tolerance: 1e-4,
            max_krylov_iterations: 200,
            variational_steps: 64,
            max_period_integrations: 10_000,
            invariants: Vec::new(),
        }
    }
}

/// What [`shoot`] reports.
#[derive(Debug, Clone, PartialEq)]
pub struct ShootingReport {
    /// Newton steps taken.
    pub newton_iterations: usize,
    /// GMRES iterations (products `M̂ v`) over all Newton steps.
    pub krylov_iterations: usize,
    /// Cycles of the nonlinear system integrated (plain cycles, Newton trial cycles and
    /// halved retries included).
    pub period_integrations: usize,
    /// The measured difference of the last two plain cycles.
    pub periodic_rms: f64,
    /// That difference at every comparison.
    pub history: Vec<f64>,
    /// Whether it fell below the tolerance.
    pub converged: bool,
    /// Times of the samples of the last cycle.
    pub times: Vec<f64>,
    /// States at those times.
    pub states: Vec<Vec<f64>>,
    /// The state at the start of the last cycle.
    pub start: Vec<f64>,
    /// Jacobian evaluations spent on the linearisations.
    pub jacobian_evals: usize,
}

/// Phases closer than this are one phase.
const PHASE_MATCH: f64 = 1e-12;

/// One cycle: the samples at the caller's phases and the end state.
struct Cycle {
    start: Vec<f64>,
    samples: Vec<Vec<f64>>,
    end: Vec<f64>,
}

struct Runner<'a, St, S: ?Sized> {
    stepper: &'a mut St,
    sys: &'a S,
    t0: f64,
    period: f64,
    /// All phases, sorted: the caller's and the variational steps' ends.
    phases: Vec<f64>,
    /// Index into `phases` of each caller phase.
    user: Vec<usize>,
    /// Index into `phases` of the end of each variational step.
    steps: Vec<usize>,
    integrations: usize,
}

impl<St: Stepper, S: OdeSystem + ?Sized> Runner<'_, St, S> {
    /// Integrates one cycle from `y`; with `lin`, factorises the variational steps along it.
    ///
    /// With `y = None` the cycle continues the stepper's integration (as the cycle runner
    /// does); otherwise the stepper restarts from `y` at its current time.
    fn cycle(
        &mut self,
        y: Option<&[f64]>,
        lin: Option<&mut Linearisation>,
    ) -> Result<Cycle, SolverError> {
        self.integrations += 1;
        self.t0 = self.stepper.t();
        if let Some(y) = y {
            self.stepper.reset(self.t0, y)?;
        }
        let start = self.stepper.y().to_vec();
        let end = self.t0 + self.period;
        let n = start.len();
        let mut states = vec![vec![0.0; n]; self.phases.len()];
        for (k, &phase) in self.phases.iter().enumerate() {
            let t = if phase == 1.0 {
                end
            } else {
                self.t0 + phase * self.period
            };
            while self.stepper.t() < t {
                self.stepper.step(self.sys, end)?;
            }
            if t == self.stepper.t() {
                states[k].copy_from_slice(self.stepper.y());
            } else {
                self.stepper.interpolate(t, &mut states[k])?;
            }
        }
        while self.stepper.t() < end {
            self.stepper.step(self.sys, end)?;
        }
        if let Some(lin) = lin {
            for (k, &index) in self.steps.iter().enumerate() {
                let t = if k + 1 == self.steps.len() {
                    end
                } else {
                    self.t0 + self.phases[index] * self.period
                };
                lin.factor_step(self.sys, k + 1, t, &states[index])?;
            }
        }
        Ok(Cycle {
            start,
            samples: self.user.iter().map(|&i| states[i].clone()).collect(),
            end: self.stepper.y().to_vec(),
        })
    }

    fn times(&self) -> Vec<f64> {
        self.user
            .iter()
            .map(|&i| {
                if self.phases[i] == 1.0 {
                    self.t0 + self.period
                } else {
                    self.t0 + self.phases[i] * self.period
                }
            })
            .collect()
    }
}

fn check_settings(n: usize, phases: &[f64], s: &ShootingSettings) -> Result<(), SolverError> {
    if !(s.tolerance > 0.0 && s.tolerance.is_finite()) {
        return invalid("tolerance", s.tolerance, "finite and > 0");
    }
    if !(s.krylov_tolerance > 0.0 && s.krylov_tolerance < 1.0) {
        return invalid("krylov_tolerance", s.krylov_tolerance, "in (0, 1)");
    }
    if s.max_krylov_iterations == 0 {
        return invalid("max_krylov_iterations", 0.0, ">= 1");
    }
    if s.max_period_integrations < 2 {
        return invalid(
            "max_period_integrations",
            s.max_period_integrations as f64,
            ">= 2 (two cycles are compared)",
        );
    }
    if s.variational_steps == 0 {
        return invalid("variational_steps", 0.0, ">= 1");
    }
    if let Some(l) = s.invariants.iter().find(|l| l.len() != n) {
        return invalid(
            "invariant (length)",
            l.len() as f64,
            "equal to the system dimension",
        );
    }
    if phases.is_empty() {
        return invalid("phases", 0.0, "at least one phase in [0, 1]");
    }
    if let Some(&bad) = phases.iter().find(|&&p| !(0.0..=1.0).contains(&p)) {
        return invalid("phase", bad, "in [0, 1]");
    }
    if phases.windows(2).any(|w| w[1] < w[0]) {
        return invalid("phases", f64::NAN, "increasing");
    }
    Ok(())
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Orthonormalises the invariants (Gram–Schmidt twice); dependent ones are an error.
fn orthonormal(invariants: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, SolverError> {
    let mut q: Vec<Vec<f64>> = Vec::new();
    for (i, l) in invariants.iter().enumerate() {
        let scale = dot(l, l).sqrt();
        let mut v = l.clone();
        for _ in 0..2 {
            for u in &q {
                let c = dot(&v, u);
                v.iter_mut().zip(u).for_each(|(vi, ui)| *vi -= c * ui);
            }
        }
        let norm = dot(&v, &v).sqrt();
        if !(norm > 1e-10 * scale) {
            return invalid(
                "invariants",
                i as f64,
                "linearly independent, nonzero vectors (this index depends on the previous ones)",
            );
        }
        q.push(v.into_iter().map(|x| x / norm).collect());
    }
    Ok(q)
}

/// Finds the periodic state of `sys` forced with period `period`, starting from the stepper's
/// current `(t0, y)` as the first guess; see the module documentation of [`super`]. `phases` (in `[0, 1]`,
/// increasing) are where the cycles are sampled and compared by `measure`, as in
/// [`crate::cycles::run_cycles`]. `options` are the integrator's (for the increments of a
/// finite-difference Jacobian).
pub fn shoot<St, S, M>(
    stepper: &mut St,
    sys: &S,
    options: &Options,
    period: f64,
    phases: &[f64],
    settings: &ShootingSettings,
    measure: M,
) -> Result<ShootingReport, SolverError>
where
    St: Stepper,
    S: OdeSystem + ?Sized,
    M: Fn(&[Vec<f64>], &[Vec<f64>]) -> f64,
{
    if !(period > 0.0 && period.is_finite()) {
        return invalid("period", period, "finite and > 0");
    }
    let n = sys.dim();
    check_settings(n, phases, settings)?;
    let q = orthonormal(&settings.invariants)?;
    let t0 = stepper.t();
    let y_start = stepper.y().to_vec();
    let targets: Vec<f64> = q.iter().map(|qj| dot(qj, &y_start)).collect();
    let project = |x: &mut [f64]| {
        for (qj, &c) in q.iter().zip(&targets) {
            let e = dot(qj, x) - c;
            x.iter_mut().zip(qj).for_each(|(xi, qi)| *xi -= e * qi);
        }
    };

    let k = settings.variational_steps;
    let step_phases: Vec<f64> = (1..=k).map(|j| j as f64 / k as f64).collect();
    let mut all: Vec<f64> = phases.iter().chain(&step_phases).copied().collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|a, b| (*a - *b).abs() < PHASE_MATCH);
    let find = |p: f64| {
        all.iter()
            .position(|&a| (a - p).abs() < PHASE_MATCH)
            .unwrap_or(0)
    };
    let user = phases.iter().map(|&p| find(p)).collect();
    let steps = step_phases.iter().map(|&p| find(p)).collect();
    let mut runner = Runner {
        stepper,
        sys,
        t0,
        period,
        phases: all,
        user,
        steps,
        integrations: 0,
    };
    let mut lin = Linearisation::new(sys, period, k, options);

    let mut history: Vec<f64> = Vec::new();
    let mut newton_iterations = 0;
    let mut krylov_iterations = 0;
    // Newton until it stops contracting (the integrator's noise floor), then plain cycles.
    let mut newton = settings.max_newton_iterations > 0;
    let mut a = runner.cycle(Some(&y_start), None)?;
    loop {
        let b = runner.cycle(None, newton.then_some(&mut lin))?;
        let delta = measure(&b.samples, &a.samples);
        let converged = delta < settings.tolerance;
        if newton {
            if let Some(&previous) = history.last() {
                newton = delta < STAGNATION * previous;
            }
            newton &= newton_iterations < settings.max_newton_iterations;
        }
        history.push(delta);
        if converged || runner.integrations + 1 >= settings.max_period_integrations {
            return Ok(ShootingReport {
                newton_iterations,
                krylov_iterations,
                period_integrations: runner.integrations,
                periodic_rms: delta,
                history,
                converged,
                times: runner.times(),
                states: b.samples,
                start: b.start,
                jacobian_evals: lin.stats().jacobian_evals,
            });
        }
        if !newton {
            a = b;
            continue;
        }
        // Newton from x = start of B: r = Φ(x) − x.
        let r: Vec<f64> = b.end.iter().zip(&b.start).map(|(e, s)| e - s).collect();
        let mut mv = vec![0.0; n];
        let t_reached = runner.stepper.t();
        let outcome = gmres(
            &r,
            |v: &[f64], out: &mut [f64]| -> Result<(), SolverError> {
                options.check_wall_clock(t_reached)?;
                lin.apply(v, &mut mv)?;
                for i in 0..n {
                    out[i] = v[i] - mv[i];
                }
                for qj in &q {
                    let c = dot(qj, v);
                    out.iter_mut().zip(qj).for_each(|(o, qi)| *o += c * qi);
                }
                Ok(())
            },
            settings.krylov_tolerance,
            settings.max_krylov_iterations,
        )?;
        newton_iterations += 1;
        krylov_iterations += outcome.iterations;
        let mut scale = 1.0;
        let mut halvings = 0;
        a = loop {
            let mut x: Vec<f64> = b
                .start
                .iter()
                .zip(&outcome.x)
                .map(|(s, d)| s + scale * d)
                .collect();
            project(&mut x);
            match runner.cycle(Some(&x), None) {
                Ok(cycle) => break cycle,
                Err(e)
                    if halvings == MAX_HALVINGS || matches!(e, SolverError::WallClock { .. }) =>
                {
                    return Err(e)
                }
                Err(_) => {
                    halvings += 1;
                    scale *= 0.5;
                }
            }
        };
    }
}
