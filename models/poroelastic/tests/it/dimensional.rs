//! The paper's Table 1 converted to dimensionless parameters.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::dimensional::{DimensionalParameters, TABLE_1, WATER_VISCOSITY};

/// Computed T_pe = μL²/(k0 M) with μ = 1e-3 Pa s against the printed "≈" values: brain and
/// scaffold exactly (10 s, 4000 s), cartilage 106.7 s (printed 10²) and disc 5.33e4 s
/// (printed 5×10⁴), i.e. within the one-significant-figure rounding of the table (7%).
#[test]
fn table_1_poroelastic_times() {
    let computed: Vec<f64> = TABLE_1
        .iter()
        .map(|r| r.poroelastic_time(WATER_VISCOSITY))
        .collect();
    let expected = [
        10.0,
        4e-6 / (7.5e-18 * 5e6) * 1e-3,
        1e-4 / (7.5e-19 * 2.5e6) * 1e-3,
        4000.0,
    ];
    for ((row, c), e) in TABLE_1.iter().zip(&computed).zip(expected) {
        assert!(
            abs_diff_eq!(*c, e, epsilon = 1e-12 * e),
            "{}: {c}",
            row.name
        );
        let ratio = c / row.printed_poroelastic_time;
        assert!(
            (0.93..=1.07).contains(&ratio),
            "{}: {c} vs printed {}",
            row.name,
            row.printed_poroelastic_time
        );
    }
    assert_abs_diff_eq!(computed[1], 106.666_666_666_666_67, epsilon = 1e-9);
    assert_abs_diff_eq!(computed[2], 53_333.333_333_333_33, epsilon = 1e-6);
}

/// T̃ = 1/(f T_pe) against the printed T̃/π: every printed value is the computed one
/// rounded to one significant figure (ratio within [0.93, 1.07], from the rounding of
/// T_pe), except the scaffold row, printed 0.1π and 1e-4π where 1/(f T_pe) gives 0.0796π
/// and 7.96e-5π (ratio 1.257; docs/theory.md).
#[test]
fn table_1_dimensionless_periods() {
    let pi = std::f64::consts::PI;
    for row in &TABLE_1 {
        for regime in row.regimes {
            let (lo, hi) = row.period_range(regime, WATER_VISCOSITY);
            let (plo, phi) = regime.printed_period_over_pi;
            let ratios = (plo * pi / lo, phi * pi / hi);
            let scaffold = row.name.starts_with("Cartilage scaffold");
            for r in [ratios.0, ratios.1] {
                if scaffold {
                    assert!(
                        abs_diff_eq!(r, 1.2566, epsilon = 1e-3),
                        "{} {}: ratio {r}",
                        row.name,
                        regime.label
                    );
                } else {
                    assert!(
                        (0.93..=1.07).contains(&r),
                        "{} {}: ratio {r}",
                        row.name,
                        regime.label
                    );
                }
            }
        }
    }
    // Cartilage, running at 1 Hz: T̃ = 1/106.67 = 0.009375 = 0.00298π.
    let cart = &TABLE_1[1];
    let (lo, _) = cart.period_range(&cart.regimes[1], WATER_VISCOSITY);
    assert_abs_diff_eq!(lo, 0.009375, epsilon = 1e-15);
}

#[test]
fn table_rows_convert_to_validated_parameters() {
    // Cartilage at Ã = 0.15, 0.1 Hz: A = 0.15, T = 10 s / 106.67 s = 0.09375.
    let cart = &TABLE_1[1];
    let p = cart
        .dimensional(0.15, 0.1, WATER_VISCOSITY)
        .to_parameters()
        .unwrap();
    assert_abs_diff_eq!(p.amplitude(), 0.15, epsilon = 1e-15);
    assert_abs_diff_eq!(p.period(), 0.09375, epsilon = 1e-15);
    assert_eq!(p.phi0(), 0.8);
    // Brain ECM at its printed upper amplitude Ã = 0.2 = φ0 is outside the model's range
    // A < φ0 (the pores would close), so it is refused; Ã = 0.1 is accepted.
    let brain = &TABLE_1[0];
    let err = brain
        .dimensional(0.2, 1.0, WATER_VISCOSITY)
        .to_parameters()
        .unwrap_err();
    assert!(err.to_string().contains("A (loading amplitude)"), "{err}");
    assert!(brain
        .dimensional(0.1, 1.0, WATER_VISCOSITY)
        .to_parameters()
        .is_ok());
    let bad = DimensionalParameters {
        viscosity: 0.0,
        ..cart.dimensional(0.15, 0.1, 1e-3)
    };
    assert!(bad.to_parameters().is_err());
}
