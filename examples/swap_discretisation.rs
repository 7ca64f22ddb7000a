//! One PDE, two discretisations: viscous Burgers u_t + (u²/2)_x = ν u_xx with the Cole–Hopf
//! travelling front as exact solution, solved with Chebyshev collocation and with finite
//! volumes by the same generic function. Swapping is changing one value.
//!
//! `cargo run -p mol-examples --example swap_discretisation`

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

/// Solves to t = 0.6 on any discretisation; returns the max error and the step count.
fn run<D: Discretisation>(disc: D) -> Result<(f64, usize), Box<dyn std::error::Error>> {
    let sys = MethodOfLines::new(Burgers, disc);
    let y0 = sys.initial_state(0.0, |x| Burgers::exact(x, 0.0))?;
    let options = Options::with_tolerances(1e-9, 1e-9);
    let mut stepper = Radau5::new(&sys, 0.0, &y0, &options, RadauOptions::default())?;
    let sol = solve(&mut stepper, &sys, 0.6, &OutputSpec::at(vec![0.6]))?;
    let u = sys.field(0.6, &sol.y[0]);
    let error = sys
        .positions(0.6)
        .iter()
        .zip(&u)
        .map(|(&x, v)| (v - Burgers::exact(x, 0.6)).abs())
        .fold(0.0, f64::max);
    Ok((error, sol.stats.accepted_steps))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let choices: Vec<AnyDiscretisation> = vec![
        Chebyshev::new(48)?.into(),
        FiniteVolume::uniform(200)?.into(),
    ];
    for disc in choices {
        let name = disc.name();
        let unknowns = disc.len();
        let (error, steps) = run(disc)?;
        println!("{name:14} {unknowns:4} unknowns: max error {error:.2e} after {steps} steps");
    }
    Ok(())
}
