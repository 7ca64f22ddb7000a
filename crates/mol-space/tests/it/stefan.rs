//! The one-phase Stefan problem against Neumann's similarity solution: the front as a global
//! unknown, its velocity as an algebraic global, on both discretisations.

use crate::common::radau_from;
use mol_space::problems::Stefan;
use mol_space::{Chebyshev, Discretisation, FiniteVolume, MethodOfLines};

const T0: f64 = 0.1;

/// The front `s(1)` from the similarity solution at t = 0.1, and `λ`.
fn front<D: Discretisation>(disc: D) -> f64 {
    let p = Stefan { beta: 1.0 };
    let sys = MethodOfLines::new(p, disc);
    let z0 = [p.front(T0), p.front_velocity(T0)];
    let y0 = sys.initial_state_with(T0, |x| p.exact(x, T0), &z0).unwrap();
    let sol = radau_from(&sys, T0, &y0, &[1.0], 1e-11);
    sys.globals(&sol.y[0])[0]
}

#[test]
fn neumann_lambda_solves_its_equation() {
    // λ e^{λ²} erf λ = β/√π: the residual of the root is at rounding level, and for β = 1 the
    // root agrees with a bisection on the C library's erf (0.6200626333135955) to 2 ulps.
    for beta in [0.1, 1.0, 3.0] {
        let l = Stefan { beta }.lambda();
        let residual =
            l * (l * l).exp() * mol_space::problems::erf(l) - beta / std::f64::consts::PI.sqrt();
        assert!(
            residual.abs() <= 8.0 * f64::EPSILON * beta,
            "β = {beta}: {residual}"
        );
    }
    let l = Stefan { beta: 1.0 }.lambda();
    assert!((l - 0.620_062_633_313_595_5).abs() <= 2e-16, "{l}");
}

#[test]
fn front_follows_neumanns_solution() {
    let exact = Stefan { beta: 1.0 }.front(1.0);
    let e: Vec<f64> = [40, 80, 160]
        .iter()
        .map(|&n| (front(FiniteVolume::uniform(n).unwrap()) - exact).abs())
        .collect();
    let o = crate::common::orders(&e);
    println!("Stefan FV: s(1) errors {e:?}, orders {o:.3?}");
    assert!(o.iter().all(|o| (1.9..=2.1).contains(o)), "{o:?}");
    let c = (front(Chebyshev::new(16).unwrap()) - exact).abs();
    println!("Stefan Chebyshev 16: s(1) error {c:.2e}");
    assert!(c <= 1e-9, "{c}");
}
