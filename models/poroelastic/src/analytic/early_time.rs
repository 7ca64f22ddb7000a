//! Early-time (semi-infinite) linear-poroelastic solution ("et", paper §3.2, eqs 3.3–3.6).
//!
//! For t ≪ 1/4 the layer behaves as semi-infinite: ψ_t = ψ_xx on x > 0, ψ_x(0, t) = −ȧ,
//! ψ → 0 as x → ∞, with ψ = (φ0 − φ)/(1 − φ0). The response to a unit flux impulse is the
//! kernel e^{−x²/4τ}/√(πτ), so by Duhamel (paper eq. 3.4)
//!
//! ```text
//! ψ(x, t) = ∫₀ᵗ ȧ(t − τ) e^{−x²/4τ}/√(πτ) dτ = (2/√π) ∫₀^{√t} ȧ(t − s²) e^{−x²/4s²} ds,
//! ```
//!
//! where τ = s² removes the τ^{−1/2} singularity (the integrand is smooth, with all
//! derivatives vanishing at s = 0 for x > 0). The displacement u_s = ∫ₓ^∞ ψ (eq. 3.3,
//! kernel erfc(x/2√τ)) is integrated by parts into the Dirichlet form
//! u_s = ∫₀ᵗ a(t − τ) x e^{−x²/4τ}/(2√π τ^{3/2}) dτ and, with τ = x²/(4w²),
//!
//! ```text
//! u_s(x, t) = (2/√π) ∫_{w₀}^∞ a(t − x²/4w²) e^{−w²} dw,   w₀ = x/(2√t),
//! v_s(x, t) = (2/√π) ∫_{w₀}^∞ ȧ(t − x²/4w²) e^{−w²} dw   (= ∂u_s/∂t = −ψ_x),
//! ```
//!
//! truncated at w₀ + 7 (tail < e^{−49}). At the piston, ωτ = πz²/2 turns eq. 3.4 into
//! Fresnel integrals (paper eqs 3.5–3.6): ψ(0, t) = A√(π/T) I(t/T),
//! I(y) = C(2√y) sin 2πy − S(2√y) cos 2πy, with I'(y) = 2π[C(2√y) cos 2πy + S(2√y) sin 2πy]
//! and (C cos + S sin)' = 1/√y − 2πI.

use super::fresnel::fresnel;
use super::linear::check_t;
use super::quadrature::{integrate_from, QuadratureOptions};
use super::AnalyticSolution;
use crate::error::PoroError;
use crate::loading::{CosineLoading, Loading};
use crate::parameters::Parameters;

/// Gaussian truncation of the w integrals: ∫_{w₀+7}^∞ e^{−w²} dw < 1e-22.
const GAUSSIAN_SPAN: f64 = 7.0;

/// The early-time solution for the paper's cosine loading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarlyTime {
    params: Parameters,
    loading: CosineLoading,
}

/// The first maximum and first minimum of I(y) (paper: I(698/1909) ≈ 0.9491,
/// I(310/353) ≈ −0.5406). The maximum is global; later minima decrease towards −1/√2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PistonExtrema {
    /// Location of the first (and global) maximum.
    pub y_max: f64,
    /// I(y_max).
    pub i_max: f64,
    /// Location of the first local minimum.
    pub y_min: f64,
    /// I(y_min).
    pub i_min: f64,
}

fn check_y(y: f64) -> Result<f64, PoroError> {
    if y >= 0.0 && y.is_finite() {
        Ok(y)
    } else {
        Err(PoroError::invalid("y (time / period)", y, "[0, ∞)"))
    }
}

/// I(y) = C(2√y) sin 2πy − S(2√y) cos 2πy.
pub fn piston_integral(y: f64) -> Result<f64, PoroError> {
    let y = check_y(y)?;
    let (c, s) = fresnel(2.0 * y.sqrt());
    let (sn, cs) = (2.0 * std::f64::consts::PI * y).sin_cos();
    Ok(c * sn - s * cs)
}

/// I'(y) = 2π[C(2√y) cos 2πy + S(2√y) sin 2πy].
pub fn piston_integral_derivative(y: f64) -> Result<f64, PoroError> {
    let y = check_y(y)?;
    let (c, s) = fresnel(2.0 * y.sqrt());
    let (sn, cs) = (2.0 * std::f64::consts::PI * y).sin_cos();
    Ok(2.0 * std::f64::consts::PI * (c * cs + s * sn))
}

/// Root of I' in [lo, hi] by bisection (I' changes sign there).
fn critical_point(mut lo: f64, mut hi: f64) -> Result<f64, PoroError> {
    let f_lo = piston_integral_derivative(lo)?;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (piston_integral_derivative(mid)? > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The first maximum (in [1/4, 1/2]) and first minimum (in [3/4, 1]) of I; I' changes
/// sign once in each bracket (I' ≈ 2π(1/2)(cos 2πy + sin 2πy) plus a small correction).
pub fn piston_extrema() -> Result<PistonExtrema, PoroError> {
    let y_max = critical_point(0.25, 0.5)?;
    let y_min = critical_point(0.75, 1.0)?;
    Ok(PistonExtrema {
        y_max,
        i_max: piston_integral(y_max)?,
        y_min,
        i_min: piston_integral(y_min)?,
    })
}

fn check_x(x: f64) -> Result<f64, PoroError> {
    if x >= 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(PoroError::invalid("x (position)", x, "[0, ∞)"))
    }
}

impl EarlyTime {
    /// The solution for parameters (φ0, A, T).
    pub fn new(params: Parameters) -> Self {
        Self {
            params,
            loading: params.loading(),
        }
    }

    /// φ_et(0, t) = φ0 − (1 − φ0) A √(π/T) I(t/T) (paper eq. 3.5).
    pub fn piston_porosity(&self, t: f64) -> Result<f64, PoroError> {
        let t = check_t(t)?;
        let phi0 = self.params.phi0();
        Ok(phi0 - (1.0 - phi0) * self.piston_strain(t)?)
    }

    fn piston_strain(&self, t: f64) -> Result<f64, PoroError> {
        let period = self.params.period();
        Ok(self.params.amplitude()
            * (std::f64::consts::PI / period).sqrt()
            * piston_integral(t / period)?)
    }

    /// Break points for [lo, hi]: geometric from `layer` (a boundary-layer width next to
    /// `lo`, where the integrand changes over a distance ≈ layer) up to lo + 1, then about
    /// two pieces per loading cycle covered by the convolution.
    fn breaks(&self, lo: f64, hi: f64, layer: f64, t: f64) -> Vec<f64> {
        let mut breaks = vec![lo];
        let mut step = layer;
        while step < 1.0 && lo + step < hi {
            breaks.push(lo + step);
            step *= 2.0;
        }
        let start = breaks[breaks.len() - 1];
        let n = (2.0 * t / self.params.period()).ceil().clamp(1.0, 2000.0) as usize;
        let width = (hi - start) / n as f64;
        breaks.extend((1..n).map(|i| start + width * i as f64));
        breaks.push(hi);
        breaks
    }

    fn options(scale: f64) -> QuadratureOptions {
        QuadratureOptions {
            abs_tol: 1e-14 * scale,
            rel_tol: 1e-13,
            initial_pieces: 1,
        }
    }

    /// ψ = (φ0 − φ)/(1 − φ0) by the s-quadrature (x > 0) or eq. 3.5 (x = 0).
    pub fn strain(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        if t == 0.0 {
            return Ok(0.0);
        }
        if x == 0.0 {
            return self.piston_strain(t);
        }
        let rate = std::f64::consts::PI * self.params.amplitude() / self.params.period();
        let integrand = |s: f64| {
            if s == 0.0 {
                0.0
            } else {
                self.loading.velocity(t - s * s) * (-x * x / (4.0 * s * s)).exp()
            }
        };
        // The factor e^{−x²/4s²} switches on at s ≈ x/2: grade the start from x/16.
        let breaks = self.breaks(0.0, t.sqrt(), x / 16.0, t);
        let value = integrate_from(integrand, &breaks, Self::options(rate * t.sqrt()))?;
        Ok(2.0 / std::f64::consts::PI.sqrt() * value)
    }

    /// (2/√π) ∫_{w₀}^{w₀+7} g(t − x²/4w²) e^{−w²} dw for g = a or ȧ.
    fn gaussian_integral(
        &self,
        x: f64,
        t: f64,
        scale: f64,
        g: impl Fn(f64) -> f64,
    ) -> Result<f64, PoroError> {
        let w0 = x / (2.0 * t.sqrt());
        let integrand = |w: f64| g(t - x * x / (4.0 * w * w)) * (-w * w).exp();
        // The argument t − x²/4w² sweeps (0, t) over w ∈ (w₀, ~10 w₀): grade from w₀/16.
        let breaks = self.breaks(w0, w0 + GAUSSIAN_SPAN, w0 / 16.0, t);
        let value = integrate_from(integrand, &breaks, Self::options(scale))?;
        Ok(2.0 / std::f64::consts::PI.sqrt() * value)
    }
}

impl AnalyticSolution for EarlyTime {
    fn porosity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let phi0 = self.params.phi0();
        Ok(phi0 - (1.0 - phi0) * self.strain(x, t)?)
    }

    fn displacement(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        if t == 0.0 || x == 0.0 {
            return Ok(self.loading.position(t));
        }
        self.gaussian_integral(x, t, self.params.amplitude(), |s| self.loading.position(s))
    }

    fn solid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        if t == 0.0 || x == 0.0 {
            return Ok(self.loading.velocity(t));
        }
        let rate = std::f64::consts::PI * self.params.amplitude() / self.params.period();
        self.gaussian_integral(x, t, rate, |s| self.loading.velocity(s))
    }

    fn fluid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let phi0 = self.params.phi0();
        Ok(-(1.0 - phi0) / phi0 * self.solid_velocity(x, t)?)
    }
}
