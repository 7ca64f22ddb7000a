//! One PDE, two discretisations: viscous Burgers u_t + (u²/2)_x = ν u_xx with the Cole–Hopf
//! travelling front as exact solution, solved with Chebyshev collocation and with finite
//! volumes by the same generic function. Swapping is changing one value.
//!
//! `cargo run -p mol-examples --example swap_discretisation`

use mol_core::metrics::max_absolute;
use mol_core::StateRefused;
use mol_space::{
    AnyDiscretisation, BoundaryKind, Chebyshev, ConservationLaw, Discretisation, Dual,
    FiniteVolume, MethodOfLines, Side,
};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{solve, Options, OutputSpec};

/// Burgers with ν = 0.05 and the front u = 0.5 − 0.5 tanh((x − 0.3 − 0.5t)/(4ν)).
struct Burgers;

impl Burgers {
    fn exact(x: f64, t: f64) -> f64 {
        0.5 - 0.5 * ((x - 0.3 - 0.5 * t) / 0.2).tanh()
    }
}

impl ConservationLaw for Burgers {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(0.05))
    }
    fn advective_flux(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(0.5 * u * u, u))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Dirichlet
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left => Burgers::exact(0.0, t),
            Side::Right => Burgers::exact(1.0, t),
        }
    }
}

/// End time of the runs.
const T_END: f64 = 0.6;

/// Bound on the Chebyshev error: the time tolerance (rtol = atol = 1e-9 on a solution of size
/// 1); the spatial error of degree 48 on a front of width 4ν = 0.2 is far below it (measured
/// 1.45e-11 at the nodes).
const CHEBYSHEV_TOLERANCE: f64 = 1e-9;

/// Bound on the finite-volume error and on the difference between the two solutions at the
/// sample points. Finite volumes are second order: the error at the cell centres is 5.53e-5
/// with 200 cells and 1.38e-5 with 400 (ratio 4.0). Between centres the linear interpolant
/// adds at most h²/8 · max|u''| = (0.005²/8) · 9.62 = 3.0e-5 (for u = 0.5 − 0.5 tanh(s/w),
/// max|u''| = (1/w²) · 2/(3√3) with w = 0.2). Their sum, 8.5e-5, rounded up gives 1e-4; the
/// Chebyshev error (≤ 1e-9) does not count. Measured: 6.36e-5 against the exact solution and
/// against Chebyshev.
const FINITE_VOLUME_TOLERANCE: f64 = 1e-4;

/// A solution at [`T_END`].
struct Solution {
    /// Largest error at the nodes.
    node_error: f64,
    /// The discretisation's own interpolant at [`sample_points`].
    samples: Vec<f64>,
    /// Accepted steps.
    steps: usize,
}

/// 101 equally spaced points of [0, 1], where the two solutions are compared.
fn sample_points() -> Vec<f64> {
    (0..=100).map(|j| j as f64 / 100.0).collect()
}

/// Solves to t = 0.6 on any discretisation.
fn run<D: Discretisation>(disc: D) -> Result<Solution, Box<dyn std::error::Error>> {
    let sys = MethodOfLines::new(Burgers, disc);
    let y0 = sys.initial_state(0.0, |x| Burgers::exact(x, 0.0))?;
    let options = Options::with_tolerances(1e-9, 1e-9);
    let mut stepper = Radau5::new(&sys, 0.0, &y0, &options, RadauOptions::default())?;
    let sol = solve(&mut stepper, &sys, T_END, &OutputSpec::at(vec![T_END]))?;
    let u = sys.field(T_END, &sol.y[0]);
    let exact: Vec<f64> = sys
        .positions(T_END)
        .iter()
        .map(|&x| Burgers::exact(x, T_END))
        .collect();
    let samples = sample_points()
        .iter()
        .map(|&x| sys.discretisation().interpolate(&u, x))
        .collect();
    Ok(Solution {
        node_error: max_absolute(&u, &exact)?,
        samples,
        steps: sol.stats.accepted_steps,
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let choices: Vec<AnyDiscretisation> = vec![
        Chebyshev::new(48)?.into(),
        FiniteVolume::uniform(200)?.into(),
    ];
    let mut solutions = Vec::new();
    for disc in choices {
        let name = disc.name();
        let unknowns = disc.len();
        let solution = run(disc)?;
        println!(
            "{name:14} {unknowns:4} unknowns: max error {:.2e} after {} steps",
            solution.node_error, solution.steps
        );
        solutions.push(solution);
    }
    let (chebyshev, finite_volume) = (&solutions[0], &solutions[1]);
    let exact: Vec<f64> = sample_points()
        .iter()
        .map(|&x| Burgers::exact(x, T_END))
        .collect();
    let chebyshev_error = max_absolute(&chebyshev.samples, &exact)?;
    let finite_volume_error = max_absolute(&finite_volume.samples, &exact)?;
    let difference = max_absolute(&finite_volume.samples, &chebyshev.samples)?;
    println!(
        "at 101 points: chebyshev error {chebyshev_error:.2e}, finite-volume error \
         {finite_volume_error:.2e}, difference {difference:.2e}"
    );
    assert!(
        chebyshev_error <= CHEBYSHEV_TOLERANCE,
        "Chebyshev error {chebyshev_error:e} above {CHEBYSHEV_TOLERANCE:e}"
    );
    assert!(
        finite_volume_error <= FINITE_VOLUME_TOLERANCE,
        "finite-volume error {finite_volume_error:e} above {FINITE_VOLUME_TOLERANCE:e}"
    );
    assert!(
        difference <= FINITE_VOLUME_TOLERANCE,
        "the discretisations differ by {difference:e}, above {FINITE_VOLUME_TOLERANCE:e}"
    );
    Ok(())
}
