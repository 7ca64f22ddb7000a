//! Fresnel integrals in the normalisation C(z) = ∫₀ᶻ cos(πs²/2) ds, S(z) = ∫₀ᶻ sin(πs²/2) ds
//! (Abramowitz & Stegun 7.3.1–7.3.2), the one that reproduces the paper's I_max and I_min.
//!
//! - |z| ≤ 1.5: the power series C + iS = z Σ_k (iπz²/2)^k / (k! (2k + 1)) (A&S 7.3.11–12);
//!   its largest term is about e^{πz²/2}/√(πz²) ≈ 7 at z = 1.5, so cancellation costs under
//!   one digit.
//! - |z| > 1.5: C + iS = ((1 + i)/2) erf(w), w = √π (1 − i) z/2, with erfc(w) from the
//!   even contraction of its continued fraction (A&S 7.1.14),
//!   erfc(w) = (e^{−w²}/√π) · 2w/(2w² + 1 − 1·2/(2w² + 5 − 3·4/(2w² + 9 − …))).
//!   Here 2w² = −iπz², which gives
//!   C + iS = (1 + i)/2 − z e^{iπz²/2} K,  K = 1/(b₀ − 1·2/(b₁ − 3·4/(b₂ − …))),
//!   b_n = 4n + 1 − iπz², evaluated by the modified Lentz method.
//!
//! The phase πz²/2 is reduced exactly (z² split into a rounded product and its fma error,
//! the product reduced mod 4) so large arguments keep full accuracy. C and S are odd.

use num_complex::Complex64;

/// Switch between the series and the continued fraction.
const SERIES_LIMIT: f64 = 1.5;
/// Relative convergence threshold of both expansions.
const EPS: f64 = 1e-17;
/// Work limit; the series needs < 40 terms and the fraction < 100 levels at the switch.
const MAX_TERMS: usize = 500;

/// (C(z), S(z)).
pub fn fresnel(z: f64) -> (f64, f64) {
    if z.is_nan() {
        return (f64::NAN, f64::NAN);
    }
    let x = z.abs();
    let (c, s) = if x.is_infinite() {
        (0.5, 0.5)
    } else if x <= SERIES_LIMIT {
        series(x)
    } else {
        continued_fraction(x)
    };
    if z < 0.0 {
        (-c, -s)
    } else {
        (c, s)
    }
}

/// Fresnel cosine integral C(z).
pub fn fresnel_c(z: f64) -> f64 {
    fresnel(z).0
}

/// Fresnel sine integral S(z).
pub fn fresnel_s(z: f64) -> f64 {
    fresnel(z).1
}

/// The phase πz²/2 reduced to [0, 2π), accurate for large z.
fn phase(x: f64) -> f64 {
    let hi = x * x;
    let lo = x.mul_add(x, -hi);
    let reduced = hi.rem_euclid(4.0) + lo;
    0.5 * std::f64::consts::PI * reduced
}

fn series(x: f64) -> (f64, f64) {
    let t = 0.5 * std::f64::consts::PI * x * x;
    // power = (i t)^k / k!, accumulated with its sign pattern in (re, im).
    let mut power = Complex64::new(1.0, 0.0);
    let mut sum = Complex64::new(1.0, 0.0);
    for k in 1..MAX_TERMS {
        power *= Complex64::new(0.0, t / k as f64);
        let term = power / (2 * k + 1) as f64;
        sum += term;
        if term.norm() <= EPS * sum.norm() {
            break;
        }
    }
    (x * sum.re, x * sum.im)
}

fn continued_fraction(x: f64) -> (f64, f64) {
    let tiny = 1e-300;
    let pz2 = std::f64::consts::PI * x * x;
    let mut b = Complex64::new(1.0, -pz2);
    let mut f = b;
    let mut c = f;
    let mut d = Complex64::new(0.0, 0.0);
    for n in 1..MAX_TERMS {
        let a = -(((2 * n - 1) * (2 * n)) as f64);
        b += 4.0;
        d = b + a * d;
        if d.norm() < tiny {
            d = Complex64::new(tiny, 0.0);
        }
        d = d.inv();
        c = b + a / c;
        if c.norm() < tiny {
            c = Complex64::new(tiny, 0.0);
        }
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).norm() <= EPS {
            break;
        }
    }
    let k = f.inv();
    let e = Complex64::from_polar(1.0, phase(x));
    let r = Complex64::new(0.5, 0.5) - x * e * k;
    (r.re, r.im)
}
