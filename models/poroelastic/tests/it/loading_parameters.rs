//! Loadings (a, ȧ, period) and the validation of the dimensionless parameters.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::{CosineLoading, Loading, Parameters, PoroError, RampHold};

/// ȧ against central differences of a, h = 1e-6 (truncation h²ω²/6·|ȧ| with ω ≤ 2π/0.3 ≈ 21:
/// 7e-11 relative; rounding ε A/h ≈ 1e-10 A), asserted 1e-8 of the velocity scale.
fn check_velocity(load: &impl Loading, t: f64, scale: f64) {
    let h = 1e-6;
    let fd = (load.position(t + h) - load.position(t - h)) / (2.0 * h);
    assert!(
        abs_diff_eq!(fd, load.velocity(t), epsilon = 1e-8 * scale),
        "t = {t}: {fd} vs {}",
        load.velocity(t)
    );
}

#[test]
fn cosine_loading_is_the_papers_eq_2_1() {
    let load = CosineLoading::new(0.2, 0.3 * std::f64::consts::PI).unwrap();
    let period = load.period().unwrap();
    assert_eq!(load.position(0.0), 0.0);
    assert_eq!(load.velocity(0.0), 0.0);
    assert_abs_diff_eq!(load.position(0.5 * period), 0.2, epsilon = 1e-16);
    assert_abs_diff_eq!(load.position(0.25 * period), 0.1, epsilon = 1e-16);
    assert_abs_diff_eq!(
        load.velocity(0.25 * period),
        std::f64::consts::PI * 0.2 / period,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        load.position(3.3 * period),
        load.position(0.3 * period),
        epsilon = 1e-15
    );
    assert_eq!(load.max_position(), 0.2);
    for k in 0..50 {
        check_velocity(&load, 0.037 * k as f64, std::f64::consts::PI * 0.2 / period);
    }
}

#[test]
fn ramp_and_hold_is_smooth_and_holds() {
    let ramp = RampHold::new(0.1, 2.0).unwrap();
    assert_eq!(ramp.period(), None);
    assert_eq!(ramp.position(0.0), 0.0);
    assert_eq!(ramp.position(-1.0), 0.0);
    assert_abs_diff_eq!(ramp.position(1.0), 0.05, epsilon = 1e-16); // s(1/2) = 1/2
    assert_abs_diff_eq!(ramp.position(2.0), 0.1, epsilon = 1e-16);
    assert_eq!(ramp.position(7.0), 0.1);
    assert_eq!(ramp.velocity(7.0), 0.0);
    // Peak speed 30 (1/4)² A/τ = 1.875 A/τ at mid-ramp.
    assert_abs_diff_eq!(ramp.velocity(1.0), 1.875 * 0.1 / 2.0, epsilon = 1e-16);
    for k in 1..60 {
        check_velocity(&ramp, 0.041 * k as f64, 0.1);
    }
    // ȧ and ä vanish at both ends of the ramp: ȧ(τ ± δ) = O(δ²).
    let d = 1e-4;
    assert!(ramp.velocity(2.0 - d) < 1e-7 && ramp.velocity(d) < 1e-7);
    assert!(RampHold::new(0.1, 0.0).is_err());
}

#[test]
fn parameters_are_validated_with_named_errors() {
    let p = Parameters::new(0.75, 0.2, 0.3 * std::f64::consts::PI).unwrap();
    assert_eq!(p, Parameters::figure2());
    assert_eq!(p.loading().amplitude(), 0.2);
    let cases = [
        ((1.0, 0.2, 1.0), "φ0", "(0, 1)"),
        ((0.0, 0.2, 1.0), "φ0", "(0, 1)"),
        ((0.5, 0.5, 1.0), "A", "(0, 0.5)"),
        ((0.5, 0.0, 1.0), "A", "(0, 0.5)"),
        ((0.5, 0.2, 0.0), "T", "(0, ∞)"),
        ((0.5, 0.2, f64::INFINITY), "T", "(0, ∞)"),
        ((0.5, f64::NAN, 1.0), "A", "(0, 0.5)"),
    ];
    for ((phi0, a, t), name, range) in cases {
        let err = Parameters::new(phi0, a, t).unwrap_err();
        assert!(matches!(err, PoroError::InvalidParameter { .. }));
        let msg = err.to_string();
        assert!(msg.starts_with(&format!("parameter {name}")), "{msg}");
        assert!(msg.contains(range), "{msg}");
    }
    assert!(CosineLoading::new(1.0, 1.0).is_err());
}

/// Deserialisation goes through the same validation (serde `try_from`).
#[test]
fn deserialised_parameters_are_validated() {
    use serde::de::value::{Error, MapDeserializer};
    use serde::Deserialize;
    let de = |a: f64| {
        let fields = vec![("phi0", 0.75), ("amplitude", a), ("period", 2.0)];
        Parameters::deserialize(MapDeserializer::<_, Error>::new(fields.into_iter()))
    };
    assert_eq!(de(0.2).unwrap(), Parameters::new(0.75, 0.2, 2.0).unwrap());
    let msg = de(0.8).unwrap_err().to_string();
    assert!(
        msg.contains("A (loading amplitude) = 0.8") && msg.contains("(0, 0.75)"),
        "{msg}"
    );
}

/// The ramped cosine: a(t) = s(t/τ)(A/2)(1 − cos 2πt/T), τ = N T. Its velocity is the
/// derivative of its position (same central-difference bound as above), it starts at rest,
/// reaches half the envelope at τ/2 (s(½) = ½) and equals the cosine loading from τ on.
#[test]
fn ramped_cosine_grows_smoothly_and_settles_after_n_cycles() {
    use poroelastic::Ramped;
    let period = 0.3 * std::f64::consts::PI;
    let cosine = CosineLoading::new(0.2, period).unwrap();
    let ramped = Ramped::over_cycles(cosine, 4);
    let tau = 4.0 * period;
    assert_abs_diff_eq!(ramped.ramp_time(), tau, epsilon = 1e-15);
    assert_abs_diff_eq!(ramped.settled_time(), tau, epsilon = 1e-15);
    assert_eq!(ramped.period(), Some(period));
    assert_eq!(ramped.position(0.0), 0.0);
    assert_eq!(ramped.velocity(0.0), 0.0);
    // Mid-ramp, at a cycle's peak compression (t = 2.5 T, s(0.625) = 0.7734375 ... ): the
    // smooth step at u = 5/8.
    let u: f64 = 0.625;
    let s = u.powi(3) * (10.0 - 15.0 * u + 6.0 * u * u);
    assert_abs_diff_eq!(ramped.position(2.5 * period), 0.2 * s, epsilon = 1e-15);
    for k in 0..80 {
        let t = 0.061 * k as f64;
        check_velocity(&ramped, t, std::f64::consts::PI * 0.2 / period);
        if t >= tau {
            assert_eq!(ramped.position(t), cosine.position(t));
            assert_eq!(ramped.velocity(t), cosine.velocity(t));
        }
        assert!(ramped.position(t) <= cosine.position(t) + 1e-16);
    }
    let none = Ramped::over_cycles(cosine, 0);
    assert_eq!(none.settled_time(), 0.0);
    assert_eq!(none.position(0.37), cosine.position(0.37));
    assert_eq!(none.velocity(0.37), cosine.velocity(0.37));
    assert!(Ramped::new(cosine, -1.0).is_err());
    assert!(Ramped::new(cosine, f64::NAN).is_err());
}
