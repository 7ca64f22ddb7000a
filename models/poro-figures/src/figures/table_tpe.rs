//! Table 1 of the paper (`table-tpe`, label `t_pe-values`, §5.4): material and loading
//! parameters of four biological tissues, with the poroelastic time and the dimensionless
//! loading period recomputed beside the printed values.
//!
//! T_pe = μL²/(k0 M) (paper §2.9) with μ = 1e-3 Pa s (water; the paper does not state μ, and
//! this value reproduces its printed T_pe), and T̃ = T/T_pe = 1/(f T_pe) over the printed
//! frequency range f (the highest frequency gives the smallest T̃). The printed values come from
//! [`poroelastic::dimensional::TABLE_1`]; the measurements are the computed T_pe of each tissue
//! and the largest relative deviation of a computed T̃ from its printed value.

use crate::model::{Figure, Measurement, Quality, Table};
use crate::FigureError;
use poroelastic::dimensional::{Tissue, TABLE_1, WATER_VISCOSITY};
use std::f64::consts::PI;

const NAME: &str = "table-tpe";

/// The column headers of the table.
pub const HEADER: [&str; 11] = [
    "Tissue",
    "regime",
    "L [m]",
    "Ã = A/L",
    "φ_0",
    "k_0 [m²]",
    "M [Pa]",
    "T_{pe} [s] (paper)",
    "T_{pe} [s] (μ = 10^{−3} Pa s)",
    "frequency [Hz]",
    "T̃/π paper | computed",
];

/// `x` rounded to `digits` significant digits: decimal from 1e-3 to 1e5, exponent form outside.
fn significant(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = x.abs().log10().floor() as i32;
    if !(-3..5).contains(&exponent) {
        return format!("{x:.*e}", (digits - 1) as usize);
    }
    let unit = 10f64.powi(exponent + 1 - digits);
    let rounded = (x / unit).round() * unit;
    format!("{rounded:.*}", (digits - 1 - exponent).max(0) as usize)
}

/// `x` to two significant digits.
fn two_digits(x: f64) -> String {
    significant(x, 2)
}

/// A printed range `lo – hi`, or one value when both ends agree.
fn range(lo: f64, hi: f64, format: impl Fn(f64) -> String) -> String {
    if lo == hi {
        format(lo)
    } else {
        format!("{} – {}", format(lo), format(hi))
    }
}

/// Largest relative deviation of the computed T̃ ends of `tissue` from the printed ones.
fn period_deviation(tissue: &Tissue) -> f64 {
    tissue
        .regimes
        .iter()
        .flat_map(|regime| {
            let (lo, hi) = tissue.period_range(regime, WATER_VISCOSITY);
            let (p_lo, p_hi) = regime.printed_period_over_pi;
            [(lo / PI - p_lo) / p_lo, (hi / PI - p_hi) / p_hi]
        })
        .fold(0.0, |m: f64, d| m.max(d.abs()))
}

/// Computes `table-tpe`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    let mut rows = Vec::new();
    let mut measurements = Vec::new();
    for tissue in &TABLE_1 {
        let t_pe = tissue.poroelastic_time(WATER_VISCOSITY);
        for regime in tissue.regimes {
            let (lo, hi) = tissue.period_range(regime, WATER_VISCOSITY);
            let (p_lo, p_hi) = regime.printed_period_over_pi;
            rows.push(vec![
                tissue.name.to_string(),
                regime.label.to_string(),
                format!("{:e}", tissue.length),
                range(tissue.amplitude_ratio.0, tissue.amplitude_ratio.1, |x| {
                    format!("{x}")
                }),
                format!("{}", tissue.relaxed_porosity),
                format!("{:e}", tissue.permeability),
                format!("{:e}", tissue.modulus),
                format!("≈ {:e}", tissue.printed_poroelastic_time),
                significant(t_pe, 3),
                range(regime.frequency.0, regime.frequency.1, |x| format!("{x}")),
                format!(
                    "{} | {}",
                    range(p_lo, p_hi, |x| format!("{x}")),
                    range(lo / PI, hi / PI, two_digits)
                ),
            ]);
        }
        measurements.push(Measurement {
            name: format!("t_pe_seconds_{}", tissue.name),
            value: t_pe,
            description: format!(
                "T_pe = μL²/(k0 M) of {} (paper ≈ {:e} s)",
                tissue.name, tissue.printed_poroelastic_time
            ),
        });
        measurements.push(Measurement {
            name: format!("period_max_relative_deviation_{}", tissue.name),
            value: period_deviation(tissue),
            description: format!(
                "largest |computed − printed|/printed of the T̃ range ends of {}",
                tissue.name
            ),
        });
    }
    Ok(Figure {
        name: NAME,
        title: "Table 1: material and loading parameters of biological tissues".to_string(),
        columns: 1,
        panels: Vec::new(),
        table: Some(Table {
            header: HEADER.iter().map(|h| h.to_string()).collect(),
            rows,
        }),
        measurements,
    })
}

#[cfg(test)]
mod tests {
    use super::{significant, two_digits};

    #[test]
    fn significant_digits() {
        assert_eq!(significant(106.66, 3), "107");
        assert_eq!(two_digits(106.66), "110");
        assert_eq!(two_digits(0.002984), "0.0030");
        assert_eq!(two_digits(5.968e-5), "6.0e-5");
        assert_eq!(two_digits(53333.0), "53000");
    }
}
