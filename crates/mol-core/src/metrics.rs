//! Measures of agreement between a computed series and a reference, and measured rates.
//!
//! One definition for every test, benchmark and figure of the workspace. For a computed series
//! `c` and a reference `r` of the same length `n`:
//!
//! ```text
//!     rms_relative(c, r) = sqrt( (1/n) Σᵢ ((cᵢ − rᵢ)/s(rᵢ))² )
//!     max_relative(c, r) = maxᵢ |cᵢ − rᵢ| / s(rᵢ)
//!     rms_absolute(c, r) = sqrt( (1/n) Σᵢ (cᵢ − rᵢ)² )
//!     max_absolute(c, r) = maxᵢ |cᵢ − rᵢ|
//! ```
//!
//! The scale is the *reference*: `s(r) = |r|`, with the floor `s(0) = 1`, so that a component
//! whose reference is exactly zero is compared absolutely (the rule of
//! `mol_time::cycles::rms_relative_difference`). The RMS relative difference is the measure of
//! the paper for two porosity series (Fiori, Pramanik & MacMinn, figures 3 and 4:
//! `sqrt(mean(((φ₁ − φ₂)/φ₂)²))`, φ₂ the reference).
//!
//! Rates are slopes of least-squares lines (the regression coefficient of y on x,
//! `b = Σ(xᵢ − x̄)(yᵢ − ȳ) / Σ(xᵢ − x̄)²`):
//!
//! - [`least_squares_slope`]`(x, y)` is `b` itself, e.g. a decay rate `−b` fitted to
//!   `(t, ln δ)`;
//! - [`log_log_slope`]`(x, y)` is `b` of `(ln x, ln y)`, the exponent `p` of `y ≈ C xᵖ`;
//! - [`pairwise_log_log_slopes`]`(x, y)` are the slopes `ln(yᵢ₊₁/yᵢ) / ln(xᵢ₊₁/xᵢ)` between
//!   consecutive points, the observed orders of a refinement study: errors against step sizes
//!   halving give `log₂(eᵢ/eᵢ₊₁)`, the classical convergence-order test.
//!
//! Every function checks its input and returns a [`MetricsError`] naming what is wrong (unequal
//! lengths, too few points, a value that is not finite, a logarithm of a non-positive value,
//! equal abscissae) instead of a NaN.

use thiserror::Error;

/// Why a measure could not be computed from its input.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum MetricsError {
    /// The two series compared have different lengths.
    #[error("the series have {first} and {second} values: they must be equally long")]
    LengthMismatch {
        /// Length of the first series (the computed one, or the abscissae).
        first: usize,
        /// Length of the second series (the reference, or the ordinates).
        second: usize,
    },
    /// Fewer values than the measure needs.
    #[error("{found} values given: the measure needs at least {needed}")]
    TooFewValues {
        /// Values given.
        found: usize,
        /// Values needed: 1 for a difference, 2 for a slope.
        needed: usize,
    },
    /// A value is NaN or infinite.
    #[error("value {value} at index {index} is not finite")]
    NotFinite {
        /// Index of the value in its series.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A value whose logarithm is taken is zero or negative.
    #[error("value {value} at index {index} must be positive: its logarithm is taken")]
    NotPositive {
        /// Index of the value in its series.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The abscissae do not determine a slope: all equal (least squares) or two consecutive
    /// ones equal (pairwise slopes).
    #[error("abscissa {value} at index {index} repeats: the slope is undefined")]
    EqualAbscissae {
        /// Index of the abscissa equal to its predecessor (pairwise) or to all others (1).
        index: usize,
        /// The repeated abscissa.
        value: f64,
    },
}

/// RMS relative difference `sqrt(mean(((cᵢ − rᵢ)/s(rᵢ))²))` of `computed` to `reference`,
/// with `s(r) = |r|` and `s(0) = 1` (module documentation).
pub fn rms_relative(computed: &[f64], reference: &[f64]) -> Result<f64, MetricsError> {
    let terms = relative_differences(computed, reference)?;
    Ok(root_mean_square(&terms))
}

/// Largest relative difference `max |cᵢ − rᵢ|/s(rᵢ)` of `computed` to `reference`, with
/// `s(r) = |r|` and `s(0) = 1` (module documentation).
pub fn max_relative(computed: &[f64], reference: &[f64]) -> Result<f64, MetricsError> {
    let terms = relative_differences(computed, reference)?;
    Ok(largest_magnitude(&terms))
}

/// RMS difference `sqrt(mean((cᵢ − rᵢ)²))` of `computed` to `reference`.
pub fn rms_absolute(computed: &[f64], reference: &[f64]) -> Result<f64, MetricsError> {
    let terms = absolute_differences(computed, reference)?;
    Ok(root_mean_square(&terms))
}

/// Largest difference `max |cᵢ − rᵢ|` of `computed` to `reference`.
pub fn max_absolute(computed: &[f64], reference: &[f64]) -> Result<f64, MetricsError> {
    let terms = absolute_differences(computed, reference)?;
    Ok(largest_magnitude(&terms))
}

/// Slope `Σ(xᵢ − x̄)(yᵢ − ȳ) / Σ(xᵢ − x̄)²` of the least-squares line through the points
/// `(xᵢ, yᵢ)`; needs two points and two distinct abscissae.
pub fn least_squares_slope(x: &[f64], y: &[f64]) -> Result<f64, MetricsError> {
    check_pairs(x, y, 2)?;
    let n = x.len() as f64;
    let x_mean = x.iter().sum::<f64>() / n;
    let y_mean = y.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|xi| (xi - x_mean).powi(2)).sum();
    if sxx == 0.0 {
        return Err(MetricsError::EqualAbscissae {
            index: 1,
            value: x[0],
        });
    }
    let sxy: f64 = x
        .iter()
        .zip(y)
        .map(|(xi, yi)| (xi - x_mean) * (yi - y_mean))
        .sum();
    Ok(sxy / sxx)
}

/// Least-squares slope of `ln y` against `ln x`: the exponent `p` of a power law `y ≈ C xᵖ`.
/// Every value must be positive.
pub fn log_log_slope(x: &[f64], y: &[f64]) -> Result<f64, MetricsError> {
    check_pairs(x, y, 2)?;
    least_squares_slope(&logarithms(x)?, &logarithms(y)?)
}

/// Slopes `ln(yᵢ₊₁/yᵢ) / ln(xᵢ₊₁/xᵢ)` between consecutive points (one fewer than the points):
/// the observed orders of a refinement study. Every value must be positive and consecutive
/// abscissae distinct.
pub fn pairwise_log_log_slopes(x: &[f64], y: &[f64]) -> Result<Vec<f64>, MetricsError> {
    check_pairs(x, y, 2)?;
    let (lx, ly) = (logarithms(x)?, logarithms(y)?);
    (1..lx.len())
        .map(|i| {
            let dx = lx[i] - lx[i - 1];
            if dx == 0.0 {
                Err(MetricsError::EqualAbscissae {
                    index: i,
                    value: x[i],
                })
            } else {
                Ok((ly[i] - ly[i - 1]) / dx)
            }
        })
        .collect()
}

/// `(cᵢ − rᵢ)/s(rᵢ)` with `s(r) = |r|`, `s(0) = 1`.
fn relative_differences(computed: &[f64], reference: &[f64]) -> Result<Vec<f64>, MetricsError> {
    check_pairs(computed, reference, 1)?;
    Ok(computed
        .iter()
        .zip(reference)
        .map(|(c, r)| {
            let scale = if *r == 0.0 { 1.0 } else { r.abs() };
            (c - r) / scale
        })
        .collect())
}

/// `cᵢ − rᵢ`.
fn absolute_differences(computed: &[f64], reference: &[f64]) -> Result<Vec<f64>, MetricsError> {
    check_pairs(computed, reference, 1)?;
    Ok(computed.iter().zip(reference).map(|(c, r)| c - r).collect())
}

/// `sqrt(mean(tᵢ²))` of a non-empty list.
fn root_mean_square(terms: &[f64]) -> f64 {
    (terms.iter().map(|t| t * t).sum::<f64>() / terms.len() as f64).sqrt()
}

/// `max |tᵢ|`.
fn largest_magnitude(terms: &[f64]) -> f64 {
    terms.iter().fold(0.0, |m, t| m.max(t.abs()))
}

/// Natural logarithms of positive values.
fn logarithms(values: &[f64]) -> Result<Vec<f64>, MetricsError> {
    values
        .iter()
        .enumerate()
        .map(|(index, &value)| {
            if value > 0.0 {
                Ok(value.ln())
            } else {
                Err(MetricsError::NotPositive { index, value })
            }
        })
        .collect()
}

/// Equal lengths, at least `needed` values, all finite.
fn check_pairs(first: &[f64], second: &[f64], needed: usize) -> Result<(), MetricsError> {
    if first.len() != second.len() {
        return Err(MetricsError::LengthMismatch {
            first: first.len(),
            second: second.len(),
        });
    }
    if first.len() < needed {
        return Err(MetricsError::TooFewValues {
            found: first.len(),
            needed,
        });
    }
    for series in [first, second] {
        if let Some((index, &value)) = series.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(MetricsError::NotFinite { index, value });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rms_relative_divides_by_the_reference() {
        // Twice the reference: every relative difference is 1. Dividing by the computed
        // series instead would give 1/2.
        let reference = [0.25, 0.5, 0.75];
        let computed = reference.map(|r| 2.0 * r);
        assert_eq!(rms_relative(&computed, &reference), Ok(1.0));
        assert_eq!(max_relative(&computed, &reference), Ok(1.0));
        // Differences 1/2, 1/4, −1/4 relative to 1, 2, 4: sqrt((1/4 + 1/16 + 1/16)/3) = √(1/8).
        let rms = rms_relative(&[1.5, 2.5, 3.0], &[1.0, 2.0, 4.0]).unwrap();
        assert_relative_eq!(rms, 0.125_f64.sqrt(), max_relative = 1e-15);
        assert_eq!(max_relative(&[1.5, 2.5, 3.0], &[1.0, 2.0, 4.0]), Ok(0.5));
    }

    #[test]
    fn a_zero_reference_is_compared_absolutely() {
        // Scale 1 for the zero reference, 2 for the other: both differences are 1/2.
        assert_eq!(rms_relative(&[0.5, 3.0], &[0.0, 2.0]), Ok(0.5));
        assert_eq!(max_relative(&[-0.5, 3.0], &[0.0, 2.0]), Ok(0.5));
        // A negative reference scales by its magnitude.
        assert_eq!(max_relative(&[-3.0], &[-2.0]), Ok(0.5));
    }

    #[test]
    fn absolute_measures() {
        // Differences 3 and −4: RMS sqrt(25/2), largest 4.
        let rms = rms_absolute(&[3.0, 0.0], &[0.0, 4.0]).unwrap();
        assert_relative_eq!(rms, 12.5_f64.sqrt(), max_relative = 1e-15);
        assert_eq!(max_absolute(&[3.0, 0.0], &[0.0, 4.0]), Ok(4.0));
        assert_eq!(rms_absolute(&[1.0, 2.0], &[1.0, 2.0]), Ok(0.0));
    }

    #[test]
    fn least_squares_slope_of_three_points() {
        // Points (0, 1), (1, 2), (2, 2): x̄ = 1, ȳ = 5/3, Sxy = 2/3 + 1/3 = 1, Sxx = 2.
        let slope = least_squares_slope(&[0.0, 1.0, 2.0], &[1.0, 2.0, 2.0]).unwrap();
        assert_relative_eq!(slope, 0.5, max_relative = 1e-15);
    }

    #[test]
    fn log_log_slope_of_a_power_law_is_its_exponent() {
        let x = [0.25, 1.0, 4.0, 16.0];
        let y = x.map(|v: f64| 5.0 * v.powf(-0.5));
        assert_relative_eq!(log_log_slope(&x, &y).unwrap(), -0.5, max_relative = 1e-14);
    }

    #[test]
    fn pairwise_slopes_are_the_observed_orders() {
        // Step sizes halving, errors falling by 8 then by 4: orders 3 and 2.
        let slopes = pairwise_log_log_slopes(&[4.0, 2.0, 1.0], &[8.0, 1.0, 0.25]).unwrap();
        assert_eq!(slopes.len(), 2);
        assert_relative_eq!(slopes[0], 3.0, max_relative = 1e-15);
        assert_relative_eq!(slopes[1], 2.0, max_relative = 1e-15);
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        assert_eq!(
            rms_relative(&[1.0, 2.0], &[1.0]),
            Err(MetricsError::LengthMismatch {
                first: 2,
                second: 1
            })
        );
        assert_eq!(
            rms_absolute(&[], &[]),
            Err(MetricsError::TooFewValues {
                found: 0,
                needed: 1
            })
        );
        assert_eq!(
            log_log_slope(&[1.0], &[1.0]),
            Err(MetricsError::TooFewValues {
                found: 1,
                needed: 2
            })
        );
        assert_eq!(
            max_absolute(&[1.0, f64::INFINITY], &[1.0, 1.0]),
            Err(MetricsError::NotFinite {
                index: 1,
                value: f64::INFINITY
            })
        );
        assert!(matches!(
            rms_relative(&[1.0], &[f64::NAN]),
            Err(MetricsError::NotFinite { index: 0, .. })
        ));
        assert_eq!(
            log_log_slope(&[1.0, 2.0], &[1.0, 0.0]),
            Err(MetricsError::NotPositive {
                index: 1,
                value: 0.0
            })
        );
        assert_eq!(
            least_squares_slope(&[3.0, 3.0], &[1.0, 2.0]),
            Err(MetricsError::EqualAbscissae {
                index: 1,
                value: 3.0
            })
        );
        assert_eq!(
            pairwise_log_log_slopes(&[1.0, 2.0, 2.0], &[1.0, 2.0, 3.0]),
            Err(MetricsError::EqualAbscissae {
                index: 2,
                value: 2.0
            })
        );
    }
}
