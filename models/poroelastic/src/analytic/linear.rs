//! Full linear-poroelastic solution ("lpe", paper §3.3, eqs 3.9–3.11), derived here.
//!
//! With the compressive strain ψ = (φ0 − φ)/(1 − φ0) = −∂u_s/∂x the linearised problem is
//! ψ_t = ψ_xx on 0 < x < 1, ψ_x(0, t) = −ȧ, ψ_x(1, t) = 0, ψ(x, 0) = 0, with
//! a = (A/2)(1 − cos ωt), ω = 2π/T. Projecting on cos nπx gives ψ = a + Σ b_n cos nπx with
//! b_n' + n²π² b_n = 2ȧ, b_n(0) = 0, i.e. the paper's
//! b_n = 2A[2e^{−n²π²t} − 2cos ωt + n²πT sin ωt]/(4 + n⁴π²T²) (eq. 3.10, confirmed).
//! These b_n decay only like 1/n², so the partial sums converge like 1/N at the piston. We
//! therefore sum the periodic part in closed form: it is the periodic solution of the same
//! problem, ψ_p = A/2 − (A/2) Re[κ cosh(κ(1 − x))/sinh κ · e^{iωt}], κ = √(iω) = √(π/T)(1 + i),
//! and only the transient ψ_tr = Σ c_n e^{−n²π²t} cos nπx, c_n = 4A/(4 + n⁴π²T²), is summed
//! (its terms decay like e^{−n²π²t}/n⁴). Hyperbolic ratios are evaluated with decaying
//! exponentials, e.g. cosh(κ(1 − x))/sinh κ = (e^{−κx} + e^{−κ(2−x)})/(1 − e^{−2κ}), so no
//! overflow occurs for small T. The other fields follow from
//! u_s = ∫ₓ¹ ψ dx' (so u_s(0) = a, u_s(1) = 0), v_s = ∂u_s/∂t = −ψ_x, and the linearised
//! eq. 2.20, v_f = −((1 − φ0)/φ0) v_s.

use num_complex::Complex64;

use super::AnalyticSolution;
use crate::error::PoroError;
use crate::loading::Loading;
use crate::parameters::Parameters;

/// Relative accuracy targeted for the transient series.
const SERIES_TOL: f64 = 1e-16;
/// Work limit of the transient series (reached only for t ≲ 1e-14).
const MAX_TERMS: usize = 10_000_000;

/// The linear-poroelastic solution for the paper's cosine loading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPoroelastic {
    params: Parameters,
}

/// Which field the transient series is summed for.
#[derive(Clone, Copy)]
enum Field {
    Strain,
    Displacement,
    Velocity,
}

fn check_x(x: f64) -> Result<f64, PoroError> {
    if (0.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        Err(PoroError::invalid("x (position)", x, "[0, 1]"))
    }
}

pub(crate) fn check_t(t: f64) -> Result<f64, PoroError> {
    if t >= 0.0 && t.is_finite() {
        Ok(t)
    } else {
        Err(PoroError::invalid("t (time)", t, "[0, ∞)"))
    }
}

/// expm1 of a complex argument, accurate for small |z|.
fn expm1(z: Complex64) -> Complex64 {
    let half = (0.5 * z.im).sin();
    Complex64::new(
        z.re.exp_m1() * z.im.cos() - 2.0 * half * half,
        z.re.exp() * z.im.sin(),
    )
}

impl LinearPoroelastic {
    /// The solution for parameters (φ0, A, T).
    pub fn new(params: Parameters) -> Self {
        Self { params }
    }

    fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.params.period()
    }

    fn kappa(&self) -> Complex64 {
        let r = (std::f64::consts::PI / self.params.period()).sqrt();
        Complex64::new(r, r)
    }

    /// (cosh(κ(1 − x))/sinh κ, sinh(κ(1 − x))/sinh κ).
    fn hyperbolic_ratios(&self, x: f64) -> (Complex64, Complex64) {
        let k = self.kappa();
        let e1 = (-k * x).exp();
        let e2 = (-k * (2.0 - x)).exp();
        let d = -expm1(-2.0 * k);
        ((e1 + e2) / d, (e1 - e2) / d)
    }

    fn rotate(&self, z: Complex64, t: f64) -> f64 {
        (z * Complex64::from_polar(1.0, self.omega() * t)).re
    }

    /// Periodic part of ψ = (φ0 − φ)/(1 − φ0).
    fn strain_periodic(&self, x: f64, t: f64) -> f64 {
        let half_a = 0.5 * self.params.amplitude();
        let (ch, _) = self.hyperbolic_ratios(x);
        half_a - half_a * self.rotate(self.kappa() * ch, t)
    }

    fn transient(&self, field: Field, x: f64, t: f64) -> Result<f64, PoroError> {
        let pi = std::f64::consts::PI;
        let a = self.params.amplitude();
        let period = self.params.period();
        let (p, scale) = match field {
            Field::Strain => (0, a),
            Field::Displacement => (-1, a),
            Field::Velocity => (1, a * pi / period),
        };
        let tol = SERIES_TOL * scale;
        let mut sum = 0.0;
        for n in 1..=MAX_TERMS {
            let nf = n as f64;
            let lambda = nf * nf * pi * pi;
            let decay = (-lambda * t).exp();
            let c = 4.0 * a / (4.0 + lambda * lambda * period * period / (pi * pi));
            let npi = nf * pi;
            let angle = npi * x;
            sum += match field {
                Field::Strain => c * decay * angle.cos(),
                Field::Displacement => -c * decay * angle.sin() / npi,
                Field::Velocity => c * decay * npi * angle.sin(),
            };
            if transient_tail(a, period, p, nf, t) <= tol {
                return Ok(sum);
            }
        }
        Err(PoroError::NotConverged {
            what: "linear-poroelastic transient series",
            tolerance: tol,
            limit: MAX_TERMS,
            unit: "terms",
        })
    }

    /// The paper's eq. 3.10 summed literally to `terms` terms (for checking the printed
    /// formula; converges like 1/terms at x = 0).
    pub fn porosity_partial_sum(&self, x: f64, t: f64, terms: usize) -> f64 {
        let (phi0, a, period) = (
            self.params.phi0(),
            self.params.amplitude(),
            self.params.period(),
        );
        let pi = std::f64::consts::PI;
        let (c, s) = ((self.omega() * t).cos(), (self.omega() * t).sin());
        let mut sum = 0.0;
        for n in 1..=terms {
            let n2 = (n * n) as f64;
            let num = 2.0 * (-n2 * pi * pi * t).exp() - 2.0 * c + n2 * pi * period * s;
            let den = 4.0 + n2 * n2 * pi * pi * period * period;
            sum += 2.0 * a * (n as f64 * pi * x).cos() * num / den;
        }
        phi0 - (1.0 - phi0) * (self.params.loading().position(t) + sum)
    }

    /// The paper's eq. 3.11 for v_f summed literally to `terms` terms.
    pub fn fluid_velocity_partial_sum(&self, x: f64, t: f64, terms: usize) -> f64 {
        let (phi0, a, period) = (
            self.params.phi0(),
            self.params.amplitude(),
            self.params.period(),
        );
        let pi = std::f64::consts::PI;
        let (c, s) = ((self.omega() * t).cos(), (self.omega() * t).sin());
        let mut sum = 0.0;
        for n in 1..=terms {
            let nf = n as f64;
            let n2 = nf * nf;
            let num = -n2 * pi * (-n2 * pi * pi * t).exp() + 2.0 / period * s + n2 * pi * c;
            let den = nf * (4.0 + n2 * n2 * pi * pi * period * period);
            sum += 4.0 * a * (nf * pi * x).sin() * num / den;
        }
        let adot = self.params.loading().velocity(t);
        -(1.0 - phi0) / phi0 * (adot * (1.0 - x) - sum)
    }

    /// The periodic (t → ∞) part of the porosity, without the transient.
    pub fn periodic_porosity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let x = check_x(x)?;
        let phi0 = self.params.phi0();
        Ok(phi0 - (1.0 - phi0) * self.strain_periodic(x, t))
    }

    fn strain(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        if t == 0.0 {
            return Ok(0.0);
        }
        Ok(self.strain_periodic(x, t) + self.transient(Field::Strain, x, t)?)
    }
}

/// Upper bound on Σ_{m>n} c_m (mπ)^p e^{−m²π²t}, c_m = 4A/(4 + m⁴π²T²) ≤ min(A, 4A/(m⁴π²T²)),
/// for p ∈ {−1, 0, 1}: the smaller of the algebraic bound
/// 4Aπ^{p−2}T^{−2} e^{−(n+1)²π²t} n^{p−3}/(3 − p) and, once m e^{−m²π²t} decreases on
/// [n, ∞), the Gaussian bound Aπ^p e^{−n²π²t}/(2π²t).
fn transient_tail(a: f64, period: f64, p: i32, n: f64, t: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let algebraic = 4.0 * a * pi.powi(p - 2) / (period * period)
        * (-(n + 1.0) * (n + 1.0) * pi * pi * t).exp()
        * n.powi(p - 3)
        / f64::from(3 - p);
    if t > 0.0 && n * pi * (2.0 * t).sqrt() >= 1.0 {
        let gaussian = a * pi.powi(p) * (-n * n * pi * pi * t).exp() / (2.0 * pi * pi * t);
        algebraic.min(gaussian)
    } else {
        algebraic
    }
}

impl AnalyticSolution for LinearPoroelastic {
    fn porosity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        let phi0 = self.params.phi0();
        Ok(phi0 - (1.0 - phi0) * self.strain(x, t)?)
    }

    fn displacement(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        if t == 0.0 {
            return Ok(0.0);
        }
        let half_a = 0.5 * self.params.amplitude();
        let (_, sh) = self.hyperbolic_ratios(x);
        let periodic = half_a * (1.0 - x) - half_a * self.rotate(sh, t);
        Ok(periodic + self.transient(Field::Displacement, x, t)?)
    }

    fn solid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        if t == 0.0 {
            return Ok(0.0);
        }
        let half_a = 0.5 * self.params.amplitude();
        let (_, sh) = self.hyperbolic_ratios(x);
        let periodic = -half_a * self.rotate(Complex64::new(0.0, self.omega()) * sh, t);
        Ok(periodic + self.transient(Field::Velocity, x, t)?)
    }

    fn fluid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let phi0 = self.params.phi0();
        Ok(-(1.0 - phi0) / phi0 * self.solid_velocity(x, t)?)
    }
}
