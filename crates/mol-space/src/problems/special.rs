//! The special functions of the exact solutions: `J₀`, its first zero, and `erf`.

use std::f64::consts::PI;

/// The first positive zero of `J₀` (Abramowitz & Stegun, *Handbook of Mathematical Functions*,
/// table 9.5).
pub const J0_FIRST_ZERO: f64 = 2.404_825_557_695_773;

/// `J₀(x) = Σ_m (−1)^m (x/2)^{2m} / (m!)²` (A&S 9.1.10), summed until the terms stop
/// contributing; accurate to a few ulps for `|x| ≤ 4`, which the radial tests need.
pub fn bessel_j0(x: f64) -> f64 {
    let q = -0.25 * x * x;
    let (mut term, mut sum) = (1.0, 1.0);
    for m in 1..60 {
        term *= q / (m * m) as f64;
        sum += term;
        if term.abs() <= 1e-17 * sum.abs() {
            break;
        }
    }
    sum
}

/// `erf(x) = (2/√π) Σ_n (−1)^n x^{2n+1} / (n! (2n + 1))` (A&S 7.1.5); accurate to a few ulps
/// for `|x| ≤ 2` (the terms' cancellation costs `e^{x²}` ulps).
pub fn erf(x: f64) -> f64 {
    let q = -x * x;
    let (mut power, mut sum) = (x, x);
    for n in 1..100 {
        power *= q / n as f64;
        let term = power / (2 * n + 1) as f64;
        sum += term;
        if term.abs() <= 1e-17 * sum.abs() {
            break;
        }
    }
    2.0 / PI.sqrt() * sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_match_the_tables() {
        // A&S table 9.1: J0(1) = 0.7651976866, J0(2) = 0.2238907791; table 7.1: erf(0.5) =
        // 0.5204998778, erf(1) = 0.8427007929 (10 digits).
        assert!((bessel_j0(1.0) - 0.765_197_686_6).abs() < 1e-10);
        assert!((bessel_j0(2.0) - 0.223_890_779_1).abs() < 1e-10);
        assert!(bessel_j0(J0_FIRST_ZERO).abs() < 1e-15);
        assert!((erf(0.5) - 0.520_499_877_8).abs() < 1e-10);
        assert!((erf(1.0) - 0.842_700_792_9).abs() < 1e-10);
    }
}
