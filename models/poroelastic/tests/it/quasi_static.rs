//! Quasi-static solution, mean porosity and scales.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::analytic::quadrature::{integrate, QuadratureOptions};
use poroelastic::analytic::{
    spatial_mean_porosity, AnalyticSolution, LinearPoroelastic, QuasiStatic, Scales,
};
use poroelastic::{Loading, Parameters, RampHold};

fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    integrate(f, a, b, QuadratureOptions::default()).unwrap()
}

/// ∫_a^1 φ_qs dx = φ0 − a (solid volume 1 − φ0 in a layer of length 1 − a), by quadrature
/// to 1e-15.
#[test]
fn quasi_static_conserves_mass() {
    let p = Parameters::figure2();
    let qs = QuasiStatic::from_parameters(p);
    let load = p.loading();
    for k in 0..8 {
        let t = 0.13 * k as f64 * p.period();
        let a = load.position(t);
        let mass = quad(|x| qs.porosity(x, t).unwrap(), a, 1.0);
        assert!(
            abs_diff_eq!(mass, (p.phi0() - a), epsilon = 1e-14),
            "t = {t}: {mass}"
        );
    }
}

/// Kinematics and boundary conditions of eqs 3.14–3.16 as derived: u_s(a) = a, u_s(1) = 0,
/// ∂u_s/∂x = (φ − φ0)/(1 − φ0), v_s(a) = ȧ, v_s(1) = 0, zero total flux
/// q = φ v_f + (1 − φ) v_s, and the solid continuity equation ∂φ/∂t = ∂[(1 − φ) v_s]/∂x
/// (central difference in t, h = 1e-5 T/2π: truncation ≈ 2e-11 relative).
#[test]
fn quasi_static_fields_satisfy_the_model() {
    let p = Parameters::figure2();
    let qs = QuasiStatic::from_parameters(p);
    let load = p.loading();
    for k in 1..10 {
        let t = 0.1 * k as f64 * p.period();
        let (a, adot) = (load.position(t), load.velocity(t));
        assert_abs_diff_eq!(qs.displacement(a, t).unwrap(), a, epsilon = 1e-16);
        assert_eq!(qs.displacement(1.0, t).unwrap(), 0.0);
        assert_abs_diff_eq!(
            qs.solid_velocity(a, t).unwrap(),
            adot,
            epsilon = 1e-15 * adot.abs().max(1.0)
        );
        assert_eq!(qs.solid_velocity(1.0, t).unwrap(), 0.0);
        let phi = qs.uniform_porosity(t).unwrap();
        let du_dx = -a / (1.0 - a);
        assert_abs_diff_eq!(du_dx, (phi - 0.75) / 0.25, epsilon = 1e-15);
        let h = 1e-5 * p.period() / (2.0 * std::f64::consts::PI);
        let phi_t =
            (qs.uniform_porosity(t + h).unwrap() - qs.uniform_porosity(t - h).unwrap()) / (2.0 * h);
        // (1 − φ) v_s is linear in x with slope −(1 − φ) ȧ/(1 − a).
        let flux_x = -(1.0 - phi) * adot / (1.0 - a);
        assert!(
            abs_diff_eq!(phi_t, flux_x, epsilon = 1e-9 * flux_x.abs().max(1e-3)),
            "t = {t}"
        );
        for x in [a, 0.5 * (1.0 + a), 0.9] {
            let vs = qs.solid_velocity(x, t).unwrap();
            let vf = qs.fluid_velocity(x, t).unwrap();
            assert!(
                abs_diff_eq!(phi * vf + (1.0 - phi) * vs, 0.0, epsilon = 1e-15),
                "q ≠ 0 at x = {x}"
            );
        }
    }
    assert!(qs.porosity(0.0, 0.25 * p.period()).is_err()); // x < a(t)
}

/// The paper's printed eq. 3.16 has (1 − a)² where the derivation has (1 − a): at the
/// piston it gives v_f(a) = −((1 − φ0)/(φ0 − a)) ȧ/(1 − a), which violates q = 0 there
/// (v_s(a) = ȧ, φ v_f = −(1 − φ) ȧ). Figure-2 case at t = T/4 (a = 0.1): 11% too large.
#[test]
fn printed_quasi_static_fluid_velocity_is_off_by_one_over_one_minus_a() {
    let p = Parameters::figure2();
    let qs = QuasiStatic::from_parameters(p);
    let t = 0.25 * p.period();
    let (a, adot) = (p.loading().position(t), p.loading().velocity(t));
    assert_abs_diff_eq!(a, 0.1, epsilon = 1e-15);
    let printed = -(0.25 / (0.75 - a)) * (1.0 - a) / ((1.0 - a) * (1.0 - a)) * adot;
    let derived = qs.fluid_velocity(a, t).unwrap();
    let phi = qs.uniform_porosity(t).unwrap();
    assert_abs_diff_eq!(phi * derived + (1.0 - phi) * adot, 0.0, epsilon = 1e-15);
    assert_abs_diff_eq!(printed / derived, 1.0 / 0.9, epsilon = 1e-14);
}

/// ⟨φ̄⟩ = 1 − (1 − φ0)/√(1 − A): the cycle mean of the quasi-static porosity by quadrature
/// (tolerance 1e-14; the integrand is smooth and periodic).
#[test]
fn mean_porosity_formula_matches_quadrature_of_the_quasi_static_solution() {
    for (phi0, amp) in [
        (0.75, 0.2),
        (0.75, 0.02),
        (0.5, 0.1),
        (0.25, 0.24),
        (0.9, 0.6),
    ] {
        let p = Parameters::new(phi0, amp, 2.0).unwrap();
        let qs = QuasiStatic::from_parameters(p);
        let period = p.period();
        let mean = quad(
            |t| qs.uniform_porosity(t).unwrap(),
            3.0 * period,
            4.0 * period,
        ) / period;
        let scales = Scales::new(&p);
        assert!(
            abs_diff_eq!(mean, scales.mean_porosity, epsilon = 1e-14),
            "φ0 = {phi0}, A = {amp}: {mean} vs {}",
            scales.mean_porosity
        );
        // Δφ^M is the mid-cycle deficit; the paper's expression without |·| is negative.
        let mid = spatial_mean_porosity(phi0, amp) - scales.mean_porosity;
        assert!(mid < 0.0);
        assert_abs_diff_eq!(scales.porosity_change, -mid, epsilon = 1e-16);
    }
    // Figure-2 numbers: ⟨φ̄⟩ = 1 − 0.25/√0.8 = 0.72049150281252629, Δφ^M = 0.03299150281252629.
    let s = Scales::new(&Parameters::figure2());
    assert_abs_diff_eq!(s.mean_porosity, 0.720_491_502_812_526_3, epsilon = 1e-15);
    assert_abs_diff_eq!(s.porosity_change, 0.032_991_502_812_526_3, epsilon = 1e-15);
    let t = 0.3 * std::f64::consts::PI;
    assert_abs_diff_eq!(s.solid_velocity, 0.4 / t, epsilon = 1e-15);
    assert_abs_diff_eq!(s.fluid_velocity, 0.4 / (3.0 * t), epsilon = 1e-15);
    assert_abs_diff_eq!(s.fluid_flux, 0.75 * 0.4 / (3.0 * t), epsilon = 1e-15);
}

/// lpe tends to the linearised quasi-static state φ0 − (1 − φ0) a(t) like 1/T: the
/// leading correction of ψ_p is ȧ (x²/2 − x + 1/3) ∝ A/T.
#[test]
fn lpe_approaches_the_linearised_quasi_static_state_like_one_over_t() {
    let diff = |period: f64| {
        let p = Parameters::new(0.75, 0.01, period).unwrap();
        let s = LinearPoroelastic::new(p);
        let t = 10.0 * period + 0.25 * period; // ȧ maximal, transient gone
        let qs_lin = 0.75 - 0.25 * p.loading().position(t);
        (s.porosity(0.0, t).unwrap() - qs_lin).abs()
    };
    let (d1, d2) = (diff(100.0), diff(1000.0));
    // d = (1 − φ0)(πA/T)/3 at x = 0 to O(1/T²).
    let predicted = 0.25 * std::f64::consts::PI * 0.01 / 1000.0 / 3.0;
    assert!(
        abs_diff_eq!(d2 / predicted, 1.0, epsilon = 1e-3),
        "{d2} vs {predicted}"
    );
    assert!(abs_diff_eq!(d1 / d2, 10.0, epsilon = 0.01), "{d1} {d2}");
}

/// With the ramp-and-hold loading the quasi-static state ends at (φ0 − A)/(1 − A).
#[test]
fn quasi_static_under_ramp_and_hold() {
    let ramp = RampHold::new(0.3, 2.0).unwrap();
    let qs = QuasiStatic::new(0.75, ramp).unwrap();
    assert_abs_diff_eq!(
        qs.uniform_porosity(5.0).unwrap(),
        0.45 / 0.7,
        epsilon = 1e-15
    );
    assert_eq!(qs.uniform_porosity(0.0).unwrap(), 0.75);
    assert!(QuasiStatic::new(0.25, ramp).is_err()); // A = 0.3 ≥ φ0 closes the pores
}
