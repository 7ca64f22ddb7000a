//! Discrete conservation over long runs, the two Chebyshev boundary treatments compared on
//! the poroelastic problem (the figures quoted in docs/discretisations.md), and the mass of
//! finite-volume initial states (cell averages by quadrature).

use crate::common::{radau, HeatFlux, Poro};
use mol_core::OdeSystem;
use mol_space::{
    AnyDiscretisation, Chebyshev, ChebyshevBoundary, ConservationLaw, FiniteVolume, MethodOfLines,
    Side, StateForm,
};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{solve, Options, OutputSpec};
use std::time::Instant;

fn poro(permeable: bool) -> Poro {
    Poro {
        phi0: 0.75,
        amplitude: 0.2,
        period: 1.0,
        permeable,
    }
}

/// Max over the outputs of |total(t) − expected(t)| / total(0).
fn drift<S: OdeSystem>(
    sys: &S,
    total: impl Fn(f64, &[f64]) -> f64,
    expected: impl Fn(f64) -> f64,
    y0: &[f64],
    times: &[f64],
    tol: f64,
) -> f64 {
    let sol = radau(sys, y0, times, tol);
    let m0 = total(0.0, y0);
    sol.t
        .iter()
        .zip(&sol.y)
        .map(|(t, y)| ((total(*t, y) - expected(*t)) / m0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn finite_volume_mass_is_conserved_to_round_off_over_ten_cycles() {
    // Conserved state form, impermeable piston moving over 10 cycles (a = 0.2 sin²(πt)), so
    // the mean of φ oscillates between 0.5 and 0.625,
    // nonlinear diffusion, clustered grid: ∫ h φ dξ = Σ V_k y_k is a linear invariant with
    // constant weights, preserved by Radau IIA and (with the analytic Jacobian, whose weighted
    // column sums vanish) by every simplified Newton iterate. Only round-off accumulates:
    // ~1e-16 per step over ~1e3 steps. Bound 1e-12 relative (the brief).
    let sys = MethodOfLines::new(
        poro(false),
        FiniteVolume::clustered(100, Side::Left, 2.0).unwrap(),
    )
    .with_state_form(StateForm::Conserved);
    let y0 = sys
        .initial_state(0.0, |x| 0.5 + 0.1 * (std::f64::consts::PI * x).cos())
        .unwrap();
    let m0 = sys.total(0.0, &y0);
    let times: Vec<f64> = (1..=40).map(|k| 0.25 * k as f64).collect();
    let d = drift(&sys, |t, y| sys.total(t, y), |_| m0, &y0, &times, 1e-8);
    println!("FV closed piston, 10 cycles: relative drift {d:.2e}");
    assert!(d <= 1e-12, "{d}");

    // A constant influx of 1 through the right end: total(t) = total(0) + t exactly (the
    // boundary flux is constant, so the method's quadrature of it is exact).
    let sys = MethodOfLines::new(HeatFlux, FiniteVolume::uniform(100).unwrap());
    let y0 = sys.initial_state(0.0, |x| HeatFlux::exact(x, 0.0)).unwrap();
    let m0 = sys.total(0.0, &y0);
    let times: Vec<f64> = (1..=20).map(|k| k as f64).collect();
    let d = drift(&sys, |t, y| sys.total(t, y), |t| m0 + t, &y0, &times, 1e-8);
    println!("FV constant influx to t = 20: relative drift {d:.2e}");
    assert!(d <= 1e-12, "{d}");
}

#[test]
fn chebyshev_substituted_fluxes_conserve_clenshaw_curtis_mass() {
    // With substituted boundary fluxes Σ w_k (D G̃)_k = G̃(1) − G̃(0) exactly (Clenshaw–Curtis is
    // exact for the degree-(N − 1) polynomial D G̃), so the CC total is conserved like the FV
    // one: bound 1e-12 relative over 10 cycles. The algebraic treatment has no such identity:
    // its boundary values move with the constraint, not with the balance, and the total drifts
    // by the size of the spatial truncation error, which an under-resolved run makes visible:
    // N = 8 and a sharper initial profile cos(3πx) (measured drift 8.4e-8; substituted 7e-16).
    let times: Vec<f64> = (1..=40).map(|k| 0.25 * k as f64).collect();
    let mut drifts = Vec::new();
    for mode in [ChebyshevBoundary::Substituted, ChebyshevBoundary::Algebraic] {
        let sys = MethodOfLines::new(poro(false), Chebyshev::new(8).unwrap().with_boundary(mode))
            .with_state_form(StateForm::Conserved);
        let y0 = sys
            .initial_state(0.0, |x| 0.5 + 0.1 * (3.0 * std::f64::consts::PI * x).cos())
            .unwrap();
        let m0 = sys.total(0.0, &y0);
        let d = drift(&sys, |t, y| sys.total(t, y), |_| m0, &y0, &times, 1e-8);
        println!("Chebyshev {mode:?}, closed piston, 10 cycles: relative drift {d:.2e}");
        drifts.push(d);
    }
    assert!(drifts[0] <= 1e-12, "{}", drifts[0]);
    assert!(drifts[1] > 100.0 * drifts[0]);
}

#[test]
fn chebyshev_boundary_treatments_on_the_poroelastic_problem() {
    // The paper's setting (φ0 = 0.75, A = 0.2, T = 1, permeable piston G(0) = −ȧ), two cycles,
    // rtol = atol = 1e-8. Reference: substituted, N = 96. For each treatment and N = 16, 32, 64:
    // the max error of φ at the piston over the outputs, accepted steps, Jacobians and the
    // drift of ∫hφ from φ0 − a(t). Both treatments converge spectrally to the same solution
    // (errors ≤ 1e-6 at N = 32, within the time tolerance's reach at N = 64).
    let times: Vec<f64> = (1..=16).map(|k| 0.125 * k as f64).collect();
    let run = |disc: AnyDiscretisation| {
        let sys = MethodOfLines::new(poro(true), disc).with_state_form(StateForm::Conserved);
        let y0 = sys.initial_state(0.0, |_| 0.75).unwrap();
        let options = Options::with_tolerances(1e-8, 1e-8);
        let start = Instant::now();
        let mut stepper = Radau5::new(&sys, 0.0, &y0, &options, RadauOptions::default()).unwrap();
        let sol = solve(&mut stepper, &sys, 2.0, &OutputSpec::at(times.clone())).unwrap();
        let elapsed = start.elapsed().as_secs_f64();
        let piston: Vec<f64> = sol
            .t
            .iter()
            .zip(&sol.y)
            .map(|(t, y)| sys.boundary_value(*t, y, Side::Left))
            .collect();
        let mass = sol
            .t
            .iter()
            .zip(&sol.y)
            .map(|(t, y)| (sys.total(*t, y) - (0.75 - sys.law().domain(*t).left)).abs())
            .fold(0.0, f64::max);
        (piston, sol.stats, mass, elapsed)
    };
    let (reference, ..) = run(Chebyshev::new(96).unwrap().into());
    for n in [16usize, 32, 64] {
        for mode in [ChebyshevBoundary::Substituted, ChebyshevBoundary::Algebraic] {
            let (p, stats, mass, secs) = run(Chebyshev::new(n).unwrap().with_boundary(mode).into());
            let err = crate::common::max_diff(&p, &reference);
            println!(
                "N = {n:3} {mode:?}: piston error {err:.2e}, steps {}, jacobians {}, LU {}, mass drift {mass:.2e}, {secs:.3} s",
                stats.accepted_steps, stats.jacobian_evals, stats.lu_factorisations
            );
            if n >= 32 {
                assert!(err <= 1e-6, "N = {n} {mode:?}: {err}");
            }
        }
    }
    let fv = FiniteVolume::clustered(200, Side::Left, 2.0).unwrap();
    let (p, stats, mass, secs) = run(fv.into());
    let err = crate::common::max_diff(&p, &reference);
    println!(
        "FV 200 clustered: piston error {err:.2e}, steps {}, jacobians {}, mass drift {mass:.2e}, {secs:.3} s",
        stats.accepted_steps, stats.jacobian_evals
    );
    // FV 200 cells, clustered: second-order error with a boundary-layer scale √T ≈ 1: ≤ 1e-4.
    assert!(err <= 1e-4, "{err}");
}

/// `Σ V_i ū_i` of the finite-volume initial state of `u0` on `cells` clustered cells.
fn initial_mass(geometry: mol_space::Geometry, cells: usize, u0: fn(f64) -> f64) -> f64 {
    let disc = FiniteVolume::clustered(cells, Side::Right, 1.5).unwrap();
    let sys = MethodOfLines::new(mol_space::problems::RadialHeat { geometry }, disc);
    let y0 = sys.initial_state(0.0, u0).unwrap();
    sys.integral(0.0, &y0, 0)
}

#[test]
fn finite_volume_initial_states_are_cell_averages() {
    use mol_space::Geometry::{Cylindrical, Spherical};
    // Three-point Gauss–Legendre is exact for degree 5, so for a cubic u0 on a sphere
    // (x²·u0 of degree 5) the discrete mass is the exact integral to rounding:
    // ∫₀¹ x²(1 + x − 2x² + x³/2) dx = 1/3 + 1/4 − 2/5 + 1/12 = 4/15.
    let cubic = |x: f64| 1.0 + x - 2.0 * x * x + 0.5 * x * x * x;
    let m = initial_mass(Spherical, 17, cubic);
    approx::assert_relative_eq!(m, 4.0 / 15.0, max_relative = 4.0 * f64::EPSILON);
    // A smooth non-polynomial u0 = cos(πx/2) in a cylinder, ∫₀¹ x cos(πx/2) dx = 2/π − 4/π²:
    // the error of the quadrature falls as h⁶ (the rule's order), where point values at the
    // centres would give the midpoint rule's h².
    let exact = 2.0 / std::f64::consts::PI - 4.0 / std::f64::consts::PI.powi(2);
    let e: Vec<f64> = [10, 20, 40]
        .iter()
        .map(|&n| {
            (initial_mass(Cylindrical, n, |x| (0.5 * std::f64::consts::PI * x).cos()) - exact).abs()
        })
        .collect();
    let orders = crate::common::orders(&e);
    println!("cell-average mass errors {e:?}, orders {orders:.2?}");
    assert!(orders.iter().all(|o| (5.7..=6.3).contains(o)), "{e:?}");
}
