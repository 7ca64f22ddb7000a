//! Fresnel integrals and the early-time piston function I(y) against published values.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::analytic::fresnel::{fresnel, fresnel_c, fresnel_s};
use poroelastic::analytic::{piston_extrema, piston_integral, piston_integral_derivative};

/// (z, C(z), S(z)) from mpmath 1.3 `fresnelc`/`fresnels` at 30 digits (same normalisation
/// ∫₀ᶻ cos(πt²/2) dt as Abramowitz & Stegun table 7.7; C(1), S(1) from the same table).
const REFERENCE: [(f64, f64, f64); 8] = [
    (0.5, 0.492_344_225_871_446_4, 0.064_732_432_859_999_28),
    (1.0, 0.779_893_400_376_822_8, 0.438_259_147_390_354_8),
    (1.5, 0.445_261_176_039_821_5, 0.697_504_960_082_093),
    (2.0, 0.488_253_406_075_340_75, 0.343_415_678_363_698_24),
    (3.0, 0.605_720_789_297_685_6, 0.496_312_998_967_375),
    (5.0, 0.563_631_188_704_012_2, 0.499_191_381_917_116_9),
    (10.0, 0.499_898_694_205_515_7, 0.468_169_978_584_882_4),
    (30.0, 0.499_996_247_370_609_9, 0.489_389_674_442_193_8),
];

#[test]
fn fresnel_matches_reference_values_to_1e_15() {
    // 1e-15 absolute: a few ulps of values of size 0.5; both expansions converge to 1e-17.
    for (z, c, s) in REFERENCE {
        let (cc, ss) = fresnel(z);
        assert!(
            abs_diff_eq!(cc, c, epsilon = 1e-15),
            "C({z}) = {cc}, expected {c}"
        );
        assert!(
            abs_diff_eq!(ss, s, epsilon = 1e-15),
            "S({z}) = {ss}, expected {s}"
        );
        assert_eq!(fresnel(-z), (-cc, -ss));
    }
    assert_eq!(fresnel_c(1.0), fresnel(1.0).0);
    assert_eq!(fresnel_s(1.0), fresnel(1.0).1);
    assert_eq!(fresnel(0.0), (0.0, 0.0));
    assert_eq!(fresnel(f64::INFINITY), (0.5, 0.5));
}

#[test]
fn fresnel_is_continuous_across_the_switch_and_has_the_right_derivative() {
    // Series (z ≤ 1.5) and continued fraction (z > 1.5) agree to rounding at the switch.
    let below = fresnel(1.5);
    let above = fresnel(1.5 + 1e-15);
    assert_abs_diff_eq!(below.0, above.0, epsilon = 5e-15);
    assert_abs_diff_eq!(below.1, above.1, epsilon = 5e-15);
    // C' = cos(πz²/2), S' = sin(πz²/2): central differences with h = 1e-5 have truncation
    // error h² π² z²/6·|f'''| ~ 1e-9 at z ≤ 4 and rounding 1e-16/h = 1e-11.
    for i in 1..80 {
        let z = 0.05 * i as f64;
        let h = 1e-5;
        let dc = (fresnel(z + h).0 - fresnel(z - h).0) / (2.0 * h);
        let ds = (fresnel(z + h).1 - fresnel(z - h).1) / (2.0 * h);
        let arg = std::f64::consts::FRAC_PI_2 * z * z;
        assert!(abs_diff_eq!(dc, arg.cos(), epsilon = 1e-8), "C'({z})");
        assert!(abs_diff_eq!(ds, arg.sin(), epsilon = 1e-8), "S'({z})");
    }
    // Large argument: C(z) − 1/2 ≈ sin(πz²/2)/(πz) (A&S 7.3.9); at z = 1e4 + 0.1 the next
    // term is O(1/(π²z³)) ≈ 1e-13. z² = 1e8 + 2000 + 0.01 ≡ 0.01 (mod 4), so the phase is
    // π·0.01/2; the representation error of z (1e-12) shifts it by ~1e-8, i.e. 3e-13 in C.
    let z = 1e4 + 0.1;
    let phase = std::f64::consts::FRAC_PI_2 * 0.01;
    let (c, s) = fresnel(z);
    let pz = std::f64::consts::PI * z;
    assert!(
        abs_diff_eq!(c - 0.5, phase.sin() / pz, epsilon = 1e-12),
        "C({z}) = {c}"
    );
    assert!(
        abs_diff_eq!(s - 0.5 + phase.cos() / pz, 0.0, epsilon = 1e-12),
        "S({z}) = {s}"
    );
}

#[test]
fn piston_function_reproduces_the_papers_extrema() {
    // Paper §3.2: I_max = I(698/1909) ≈ 0.9491, I_min = I(310/353) ≈ −0.5406.
    let i_max = piston_integral(698.0 / 1909.0).unwrap();
    let i_min = piston_integral(310.0 / 353.0).unwrap();
    assert!(
        abs_diff_eq!(i_max, 0.9491, epsilon = 5e-5),
        "I_max = {i_max}"
    );
    assert!(
        abs_diff_eq!(i_min + 0.5406, 0.0, epsilon = 5e-5),
        "I_min = {i_min}"
    );
    // mpmath (30 digits): I(698/1909) = 0.94905646458753186, I(310/353) = −0.54056142572501218.
    assert_abs_diff_eq!(i_max, 0.949_056_464_587_531_9, epsilon = 2e-15);
    assert_abs_diff_eq!(i_min + 0.540_561_425_725_012_2, 0.0, epsilon = 2e-15);
    // The true critical points (mpmath findroot on C cos + S sin = 0):
    // y = 0.36564886459467167 (I = 0.94905646667108637) and
    // y = 0.87815631900616264 (I = −0.54056143889810636); the paper's fractions are 2e-5
    // and 3e-5 away from them.
    let ext = piston_extrema().unwrap();
    assert!(
        abs_diff_eq!(ext.y_max, 0.365_648_864_594_671_7, epsilon = 1e-12),
        "{ext:?}"
    );
    assert_abs_diff_eq!(ext.i_max, 0.949_056_466_671_086_4, epsilon = 1e-14);
    assert_abs_diff_eq!(ext.y_min, 0.878_156_319_006_162_6, epsilon = 1e-12);
    assert_abs_diff_eq!(ext.i_min + 0.540_561_438_898_106_4, 0.0, epsilon = 1e-14);
    // The first minimum is not the global one: the next is I(1.8760821853542152) =
    // −0.59148670047418202 and minima tend to −1/√2 (docs/theory.md).
    let next = piston_integral(1.876_082_185_354_215_2).unwrap();
    assert_abs_diff_eq!(next + 0.591_486_700_474_182, 0.0, epsilon = 1e-14);
    assert!(
        piston_integral_derivative(1.876_082_185_354_215_2)
            .unwrap()
            .abs()
            < 1e-12
    );
    assert!(piston_integral(-1.0).is_err());
}
