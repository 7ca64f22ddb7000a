//! The linear-poroelastic solutions: lpe against its PDE, boundary and initial conditions and
//! mass balance; the paper's printed series against the closed form; vf against the
//! periodic part of lpe for small T; et against lpe at early times.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::analytic::quadrature::{integrate, QuadratureOptions};
use poroelastic::analytic::{AnalyticSolution, EarlyTime, LinearPoroelastic, VeryFast};
use poroelastic::{Loading, Parameters};

fn lpe(phi0: f64, a: f64, period: f64) -> (Parameters, LinearPoroelastic) {
    let p = Parameters::new(phi0, a, period).unwrap();
    (p, LinearPoroelastic::new(p))
}

/// φ_t = φ_xx by central differences at t ≥ 0.05: in x with h = 1e-3, whose truncation
/// error h²/12 φ_xxxx is ≲ (h/ℓ)²/12 ≈ 2e-6 of the size |φ_t| + |φ − φ0|/ℓ² since the
/// solution varies on lengths ℓ ≥ min(√t, √(T/π)) ≥ 0.2 (rounding ε/h² ≈ 1e-10); in t with
/// h_t = 1e-4 min(t, T/2π) (the transient varies on the time scale t, the periodic part on
/// T/2π), truncation ≈ 2e-9. Asserted 1e-5.
#[test]
fn lpe_satisfies_the_linearised_diffusion_equation() {
    let h = 1e-3;
    for period in [0.3 * std::f64::consts::PI, 2.0, 10.0] {
        let (_, s) = lpe(0.75, 0.05, period);
        let phi = |x: f64, t: f64| s.porosity(x, t).unwrap();
        for t in [0.05_f64, 0.21, 0.8, 3.3] {
            for i in 1..10 {
                let x = 0.1 * i as f64;
                let ht = 1e-4 * t.min(period / (2.0 * std::f64::consts::PI));
                let phi_t = (phi(x, t + ht) - phi(x, t - ht)) / (2.0 * ht);
                let phi_xx = (phi(x + h, t) - 2.0 * phi(x, t) + phi(x - h, t)) / (h * h);
                let ell2 = t.min(period / std::f64::consts::PI);
                let size = phi_t.abs() + (phi(x, t) - 0.75).abs() / ell2;
                // Plus the rounding of the second difference, 4ε φ/h² ≈ 3e-10.
                let rounding = 4.0 * f64::EPSILON * 0.75 / (h * h);
                assert!(
                    abs_diff_eq!(phi_t, phi_xx, epsilon = 1e-5 * size + rounding),
                    "T = {period}, x = {x}, t = {t}: φ_t = {phi_t}, φ_xx = {phi_xx}"
                );
            }
        }
    }
}

/// Boundary conditions: v_s(0) = ȧ, u_s(0) = a, u_s(1) = v_s(1) = 0 (closed forms, to
/// rounding); φ_x(0) = (1 − φ0)ȧ and φ_x(1) = 0 by second-order one-sided differences
/// (h = 1e-4: truncation h²/3 φ_xxx ≲ 1e-8/ℓ³ relative, ℓ ≥ 0.2).
#[test]
fn lpe_satisfies_its_boundary_conditions() {
    let (p, s) = lpe(0.6, 0.04, 0.5);
    let load = p.loading();
    let h = 1e-4;
    for t in [0.07_f64, 0.4, 1.13, 2.9] {
        let adot = load.velocity(t);
        let scale = std::f64::consts::PI * 0.04 / 0.5;
        assert_abs_diff_eq!(
            s.solid_velocity(0.0, t).unwrap(),
            adot,
            epsilon = 1e-14 * scale
        );
        assert_abs_diff_eq!(
            s.displacement(0.0, t).unwrap(),
            load.position(t),
            epsilon = 1e-15
        );
        assert!(s.displacement(1.0, t).unwrap().abs() < 1e-15);
        assert!(s.solid_velocity(1.0, t).unwrap().abs() < 1e-14 * scale);
        let phi = |x: f64| s.porosity(x, t).unwrap();
        let left = (-3.0 * phi(0.0) + 4.0 * phi(h) - phi(2.0 * h)) / (2.0 * h);
        let right = (3.0 * phi(1.0) - 4.0 * phi(1.0 - h) + phi(1.0 - 2.0 * h)) / (2.0 * h);
        assert!(
            abs_diff_eq!(left, 0.4 * adot, epsilon = 1e-6 * 0.4 * scale),
            "t = {t}: {left} vs {}",
            0.4 * adot
        );
        assert!(
            right.abs() < 1e-6 * 0.4 * scale,
            "t = {t}: φ_x(1) = {right}"
        );
        // Kinematics: u_x = (φ − φ0)/(1 − φ0) (central difference, h = 1e-4) and u_t = v_s
        // (h_t = 1e-4 min(t, T/2π), the shorter of the transient and loading time scales:
        // truncation ≈ (1e-4)²/6 ≈ 2e-9 relative).
        for x in [0.2, 0.5, 0.8] {
            let u = |x: f64, t: f64| s.displacement(x, t).unwrap();
            let ux = (u(x + h, t) - u(x - h, t)) / (2.0 * h);
            assert_abs_diff_eq!(ux, (phi(x) - 0.6) / 0.4, epsilon = 1e-8);
            let ht = 1e-4 * t.min(0.5 / (2.0 * std::f64::consts::PI));
            let ut = (u(x, t + ht) - u(x, t - ht)) / (2.0 * ht);
            let vs = s.solid_velocity(x, t).unwrap();
            assert!(
                abs_diff_eq!(ut, vs, epsilon = 1e-7 * scale),
                "x = {x}, t = {t}: u_t = {ut}, v_s = {vs}"
            );
            let vf = s.fluid_velocity(x, t).unwrap();
            assert_abs_diff_eq!(
                vf + 0.4 / 0.6 * s.solid_velocity(x, t).unwrap(),
                0.0,
                epsilon = 1e-16
            );
        }
    }
}

/// ∫₀¹ φ dx = φ0 − (1 − φ0) a(t) (linearised mass balance), by adaptive quadrature to 1e-14.
#[test]
fn lpe_conserves_mass_and_starts_from_rest() {
    let (p, s) = lpe(0.75, 0.1, 0.3 * std::f64::consts::PI);
    for t in [1e-3, 0.1, 0.47, 2.0] {
        let mass = integrate(
            |x| s.porosity(x, t).unwrap(),
            0.0,
            1.0,
            QuadratureOptions::default(),
        )
        .unwrap();
        let expected = 0.75 - 0.25 * p.loading().position(t);
        assert!(
            abs_diff_eq!(mass, expected, epsilon = 1e-13),
            "t = {t}: {mass} vs {expected}"
        );
    }
    // Initial state: exactly at rest at t = 0; at t = 1e-6 the piston strain is
    // A√(π/T) I(t/T) with I(y) ≈ (8π/3) y^{3/2}, i.e. about 1.4e-10 here; the series (≈ 2000
    // terms) cancels the O(A) periodic part to 1e-16 A.
    assert_eq!(s.porosity(0.3, 0.0).unwrap(), 0.75);
    let et = EarlyTime::new(p);
    let t = 1e-6;
    let d_lpe = s.porosity(0.0, t).unwrap() - 0.75;
    let d_et = et.porosity(0.0, t).unwrap() - 0.75;
    assert!(d_et.abs() > 1e-11 && d_et.abs() < 1e-9, "{d_et}");
    assert!(
        abs_diff_eq!(d_lpe, d_et, epsilon = 1e-15),
        "{d_lpe} vs {d_et}"
    );
}

/// The paper's eq. 3.10 partial sums converge to the closed form like 1/N at the piston:
/// the tail Σ_{n>N} 2A sin ωt/(n²πT) gives φ error ≈ (1 − φ0) 2A |sin ωt|/(NπT)
/// (to O(1/N²)), and much faster in the interior. Eq. 3.11 (v_f) converges like 1/N² and
/// agrees to 1e-8 at N = 4000.
#[test]
fn printed_series_converge_to_the_closed_form() {
    let (p, s) = lpe(0.75, 0.1, 0.3 * std::f64::consts::PI);
    let t = 3.7;
    let exact = s.porosity(0.0, t).unwrap();
    let omega = 2.0 * std::f64::consts::PI / p.period();
    let predicted = |n: usize| {
        0.25 * 2.0 * 0.1 * (omega * t).sin().abs() / (n as f64 * std::f64::consts::PI * p.period())
    };
    for n in [100, 400, 1600] {
        let err = (s.porosity_partial_sum(0.0, t, n) - exact).abs();
        assert!(
            abs_diff_eq!(err / predicted(n), 1.0, epsilon = 0.01),
            "N = {n}: {err} vs {}",
            predicted(n)
        );
    }
    for x in [0.25, 0.5, 0.9] {
        let err = (s.porosity_partial_sum(x, t, 4000) - s.porosity(x, t).unwrap()).abs();
        assert!(err < 1e-8, "x = {x}: {err}");
        let vf = s.fluid_velocity(x, t).unwrap();
        let err = (s.fluid_velocity_partial_sum(x, t, 4000) - vf).abs();
        assert!(err < 1e-8, "v_f at x = {x}: {err}");
    }
    // Early times (transient included): same agreement in the interior.
    let err = (s.porosity_partial_sum(0.5, 0.05, 4000) - s.porosity(0.5, 0.05).unwrap()).abs();
    assert!(err < 1e-8, "{err}");
}

/// For T = 0.001π, β = √(π/T) = 31.6: lpe's periodic part differs from vf by terms of
/// relative size e^{−2β(1−x)} and absolute size ≲ A β e^{−β} ≈ 6e-15 at x = 1; the
/// transient is e^{−π² t} ≈ 1e-21 at t = 5.
#[test]
fn very_fast_solution_is_the_periodic_lpe_for_small_period() {
    let (p, s) = lpe(0.75, 0.01, 0.001 * std::f64::consts::PI);
    let vf = VeryFast::new(p);
    for k in 0..10 {
        let t = 5.0 + 0.1 * k as f64 * p.period();
        for i in 0..=20 {
            let x = 0.05 * i as f64;
            let d = (s.porosity(x, t).unwrap() - vf.porosity(x, t).unwrap()).abs();
            assert!(d < 1e-13, "φ at x = {x}, t = {t}: {d}");
            let d = (s.periodic_porosity(x, t).unwrap() - vf.porosity(x, t).unwrap()).abs();
            assert!(d < 1e-13);
            let d = (s.displacement(x, t).unwrap() - vf.displacement(x, t).unwrap()).abs();
            assert!(d < 1e-14, "u at x = {x}: {d}");
            let scale = 0.01 * std::f64::consts::PI / p.period();
            let d = (s.solid_velocity(x, t).unwrap() - vf.solid_velocity(x, t).unwrap()).abs();
            assert!(d < 1e-13 * scale, "v_s at x = {x}: {d}");
        }
    }
    // For a moderate period the bounded-domain correction is visible: β = √10, and at the
    // piston ψ differs by (A/2)|2κe^{−2κ}/(1 − e^{−2κ})| ≈ 8e-5, i.e. φ by ≈ 2e-5.
    let (p, s) = lpe(0.75, 0.01, 0.1 * std::f64::consts::PI);
    let vf = VeryFast::new(p);
    let d = (0..20)
        .map(|k| {
            let t = 1.0 + 0.05 * k as f64 * p.period();
            (s.periodic_porosity(0.0, t).unwrap() - vf.porosity(0.0, t).unwrap()).abs()
        })
        .fold(0.0, f64::max);
    assert!(d > 1e-5 && d < 3e-5, "{d}");
}

/// et equals lpe until the response reaches the wall: the image terms are
/// ≲ A erfc((2 − x)/(2√t)) < 1e-12 A for x ≤ 0.5, t ≤ 0.02.
#[test]
fn early_time_solution_matches_lpe_at_early_times() {
    let (p, s) = lpe(0.75, 0.01, 0.1);
    let et = EarlyTime::new(p);
    let rate = std::f64::consts::PI * 0.01 / 0.1;
    for t in [0.002, 0.01, 0.02] {
        for x in [0.0, 1e-12, 0.05, 0.1, 0.2, 0.35, 0.5] {
            let d = (s.porosity(x, t).unwrap() - et.porosity(x, t).unwrap()).abs();
            assert!(d < 1e-13, "φ at x = {x}, t = {t}: {d}");
            let d = (s.displacement(x, t).unwrap() - et.displacement(x, t).unwrap()).abs();
            assert!(d < 1e-13, "u at x = {x}, t = {t}: {d}");
            let d = (s.solid_velocity(x, t).unwrap() - et.solid_velocity(x, t).unwrap()).abs();
            assert!(d < 1e-12 * rate, "v_s at x = {x}, t = {t}: {d}");
        }
    }
    // Many loading cycles inside the convolution (T = 1e-4, t = 0.02: 200 cycles).
    let (p, s) = lpe(0.75, 0.001, 1e-4);
    let et2 = EarlyTime::new(p);
    for x in [0.0, 0.003, 0.01, 0.05] {
        let d = (s.porosity(x, 0.02).unwrap() - et2.porosity(x, 0.02).unwrap()).abs();
        assert!(d < 1e-13, "T = 1e-4, x = {x}: {d}");
    }
    // After the response spans the layer (t = 1) the two differ at O(A).
    let d = (s.porosity(0.9, 1.0).unwrap() - et.porosity(0.9, 1.0).unwrap()).abs();
    assert!(d > 1e-4, "{d}");
}
