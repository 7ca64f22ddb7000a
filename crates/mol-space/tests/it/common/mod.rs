//! Conservation laws with exact solutions, shared by the integration tests.
#![allow(dead_code)] // each test file uses a subset

use mol_core::{OdeSystem, StateRefused};
use mol_space::{BoundaryKind, ConservationLaw, Domain, Dual, Side};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{solve, Options, OutputSpec, Solution};
use std::f64::consts::PI;

/// Integrates `sys` from `(0, y0)` with Radau5 at `rtol = atol = tol`, output at `times`.
pub fn radau<S: OdeSystem>(sys: &S, y0: &[f64], times: &[f64], tol: f64) -> Solution {
    let options = Options::with_tolerances(tol, tol);
    let mut stepper = Radau5::new(sys, 0.0, y0, &options, RadauOptions::default()).unwrap();
    let t_end = *times.last().unwrap();
    solve(&mut stepper, sys, t_end, &OutputSpec::at(times.to_vec())).unwrap()
}

/// Integrates `sys` from `(t0, y0)` with Radau5 at `rtol = atol = tol`, output at `times`.
pub fn radau_from<S: OdeSystem>(sys: &S, t0: f64, y0: &[f64], times: &[f64], tol: f64) -> Solution {
    let options = Options::with_tolerances(tol, tol);
    let mut stepper = Radau5::new(sys, t0, y0, &options, RadauOptions::default()).unwrap();
    let t_end = *times.last().unwrap();
    solve(&mut stepper, sys, t_end, &OutputSpec::at(times.to_vec())).unwrap()
}

/// `log2(e_k / e_{k+1})` of errors at successive doublings.
pub fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// Max-norm of a − b.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Heat equation u_t = u_xx on [0, 1], u = 0 at both ends, u(x, 0) = x(1 − x):
/// u = Σ_{n odd} 8/(n³π³) sin(nπx) e^{−n²π²t}.
pub struct Heat;

impl Heat {
    pub fn exact(x: f64, t: f64) -> f64 {
        (0..400)
            .map(|m| {
                let n = (2 * m + 1) as f64;
                8.0 / (n * PI).powi(3) * (n * PI * x).sin() * (-(n * PI).powi(2) * t).exp()
            })
            .sum()
    }
}

impl ConservationLaw for Heat {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(1.0))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Dirichlet
    }
    fn boundary_value(&self, _side: Side, _t: f64) -> f64 {
        0.0
    }
}

/// Heat equation with flux conditions: u = e^{−π²t} cos(πx) + x²/2 + t, so G = −u_x equals 0
/// at x = 0 and −1 at x = 1 (a constant influx of 1 through the right end).
pub struct HeatFlux;

impl HeatFlux {
    pub fn exact(x: f64, t: f64) -> f64 {
        (-PI * PI * t).exp() * (PI * x).cos() + 0.5 * x * x + t
    }
}

impl ConservationLaw for HeatFlux {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(1.0))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, side: Side, _t: f64) -> f64 {
        match side {
            Side::Left => 0.0,
            Side::Right => -1.0,
        }
    }
}

/// Stokes' second problem u_t = ν u_xx, u(0, t) = cos ωt: the periodic solution
/// u = e^{−kx} cos(ωt − kx), k = √(ω/2ν), exact on any interval. Left: Dirichlet (the
/// oscillating boundary); right: the exact flux −ν u_x at x = 1 (or Dirichlet).
#[derive(Clone, Copy)]
pub struct Stokes {
    pub nu: f64,
    pub omega: f64,
    pub right: BoundaryKind,
}

impl Stokes {
    pub fn k(&self) -> f64 {
        (self.omega / (2.0 * self.nu)).sqrt()
    }
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        let k = self.k();
        (-k * x).exp() * (self.omega * t - k * x).cos()
    }
    fn flux(&self, x: f64, t: f64) -> f64 {
        // u_x = −k e^{−kx} [cos(ωt − kx) − sin(ωt − kx)]
        let k = self.k();
        let p = self.omega * t - k * x;
        let ux = -k * (-k * x).exp() * (p.cos() - p.sin());
        -self.nu * ux
    }
}

impl ConservationLaw for Stokes {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(self.nu))
    }
    fn boundary_kind(&self, side: Side) -> BoundaryKind {
        match side {
            Side::Left => BoundaryKind::Dirichlet,
            Side::Right => self.right,
        }
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match (side, self.right) {
            (Side::Left, _) => self.exact(0.0, t),
            (Side::Right, BoundaryKind::Dirichlet) => self.exact(1.0, t),
            (Side::Right, BoundaryKind::Flux) => self.flux(1.0, t),
        }
    }
}

/// Viscous Burgers u_t + (u²/2)_x = ν u_xx: the Cole–Hopf travelling front
/// u = c − α tanh(α (x − x0 − c t)/(2ν)), Dirichlet data from the exact solution.
#[derive(Clone, Copy)]
pub struct Burgers {
    pub nu: f64,
    pub alpha: f64,
    pub c: f64,
    pub x0: f64,
}

impl Burgers {
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        self.c - self.alpha * (self.alpha * (x - self.x0 - self.c * t) / (2.0 * self.nu)).tanh()
    }
}

impl ConservationLaw for Burgers {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(self.nu))
    }
    fn advective_flux(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(0.5 * u * u, u))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Dirichlet
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left => self.exact(0.0, t),
            Side::Right => self.exact(1.0, t),
        }
    }
}

/// The piston motion of the poroelastic model, a(t) = A sin²(πt/T).
pub fn piston(amplitude: f64, period: f64, t: f64) -> Domain {
    let w = PI / period;
    Domain::piston(
        amplitude * (w * t).sin().powi(2),
        amplitude * w * (2.0 * w * t).sin(),
    )
}

/// A layer a(t) ≤ x ≤ 1 compressed uniformly: the material velocity is ȧ (1 − x)/(1 − a), so
/// F = −D(u) u_x + v u with D(u) = 1 + u² (any D works), zero flux through both (material)
/// ends. The exact solution is spatially uniform, u = u0 (1 − a(0))/(1 − a(t)).
pub struct CompressedLayer {
    pub amplitude: f64,
    pub period: f64,
}

impl ConservationLaw for CompressedLayer {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(1.0 + u * u, 2.0 * u))
    }
    fn advective_flux(&self, x: f64, t: f64, u: f64) -> Result<Dual, StateRefused> {
        let d = self.domain(t);
        let v = d.left_velocity * (1.0 - x) / (1.0 - d.left);
        Ok(Dual::new(v * u, v))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, _side: Side, _t: f64) -> f64 {
        0.0
    }
    fn domain(&self, t: f64) -> Domain {
        piston(self.amplitude, self.period, t)
    }
}

/// The poroelastic-like problem: nonlinear diffusion D(u) = (1 − u)/(1 − u0) (linear
/// elasticity, constant permeability) on a(t) ≤ x ≤ 1 with the piston flux G(0) = −ȧ (or 0
/// for an impermeable piston) and an impermeable wall G(1) = 0; refuses u outside (0, 1).
pub struct Poro {
    pub phi0: f64,
    pub amplitude: f64,
    pub period: f64,
    pub permeable: bool,
}

impl ConservationLaw for Poro {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        if !(u > 0.0 && u < 1.0) {
            return Err(StateRefused {
                index: 0,
                value: u,
                reason: "porosity must lie in (0, 1)",
            });
        }
        Ok(Dual::new(
            (1.0 - u) / (1.0 - self.phi0),
            -1.0 / (1.0 - self.phi0),
        ))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left if self.permeable => -self.domain(t).left_velocity,
            _ => 0.0,
        }
    }
    fn domain(&self, t: f64) -> Domain {
        piston(self.amplitude, self.period, t)
    }
}

/// A law exercising every term, for Jacobian checks: D = (1 + x²)(1 + u²) e^{−t},
/// A = sin(x) u² + t u, both ends moving, boundary kinds chosen by the caller.
pub struct Everything {
    pub left: BoundaryKind,
    pub right: BoundaryKind,
}

impl ConservationLaw for Everything {
    fn diffusivity(&self, x: f64, t: f64, u: f64) -> Result<Dual, StateRefused> {
        let s = (1.0 + x * x) * (-t).exp();
        Ok(Dual::new(s * (1.0 + u * u), s * 2.0 * u))
    }
    fn advective_flux(&self, x: f64, t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(x.sin() * u * u + t * u, 2.0 * x.sin() * u + t))
    }
    fn boundary_kind(&self, side: Side) -> BoundaryKind {
        match side {
            Side::Left => self.left,
            Side::Right => self.right,
        }
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left => 0.3 + 0.1 * t,
            Side::Right => -0.2 * t.cos(),
        }
    }
    fn domain(&self, t: f64) -> Domain {
        Domain {
            left: 0.1 * t.sin(),
            left_velocity: 0.1 * t.cos(),
            right: 1.5 + 0.2 * t,
            right_velocity: 0.2,
        }
    }
}

/// The heat equation u_t = u_xx on a moving interval a(t) = 0.1 sin 2t ≤ x ≤ b(t) = 1 + 0.3 t,
/// exact solution u = e^{−π²t} cos(πx) + x²/2 + t (valid for any domain). Left: the exact
/// flux through the moving end, G = −u_x − ȧ u; right: the exact value.
pub struct MovingHeat;

impl MovingHeat {
    pub fn exact(x: f64, t: f64) -> f64 {
        HeatFlux::exact(x, t)
    }
    fn ux(x: f64, t: f64) -> f64 {
        -PI * (-PI * PI * t).exp() * (PI * x).sin() + x
    }
}

impl ConservationLaw for MovingHeat {
    fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::constant(1.0))
    }
    fn boundary_kind(&self, side: Side) -> BoundaryKind {
        match side {
            Side::Left => BoundaryKind::Flux,
            Side::Right => BoundaryKind::Dirichlet,
        }
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        let d = self.domain(t);
        match side {
            Side::Left => -Self::ux(d.left, t) - d.left_velocity * Self::exact(d.left, t),
            Side::Right => Self::exact(d.right, t),
        }
    }
    fn domain(&self, t: f64) -> Domain {
        Domain {
            left: 0.1 * (2.0 * t).sin(),
            left_velocity: 0.2 * (2.0 * t).cos(),
            right: 1.0 + 0.3 * t,
            right_velocity: 0.3,
        }
    }
}

/// The porous-medium equation u_t = (u²)_xx = (2u u_x)_x on [−1, 1] (zero flux), whose
/// Barenblatt solution u = τ^{−1/3} (C − x² / (12 τ^{2/3}))₊, τ = t + t0, has a front at
/// x_f = √(12 C) τ^{1/3} and degenerate diffusivity D = 2u outside its support.
pub struct Barenblatt {
    pub c: f64,
    pub t0: f64,
}

impl Barenblatt {
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        let tau = t + self.t0;
        tau.powf(-1.0 / 3.0) * (self.c - x * x / (12.0 * tau.powf(2.0 / 3.0))).max(0.0)
    }
}

impl ConservationLaw for Barenblatt {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(2.0 * u.max(0.0), if u > 0.0 { 2.0 } else { 0.0 }))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, _side: Side, _t: f64) -> f64 {
        0.0
    }
    fn domain(&self, _t: f64) -> Domain {
        Domain::fixed(-1.0, 1.0)
    }
}
