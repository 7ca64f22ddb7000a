//! Robin and periodic ends against exact solutions, on both discretisations: the heat equation
//! with `u_x(1) + H u(1) = 0` (two eigenfunctions of the Robin problem) and advection–diffusion
//! on the periodic unit interval (two Fourier modes).

use crate::common::{max_diff, orders, radau};
use mol_space::problems::{PeriodicAdvection, RobinHeat};
use mol_space::{
    Chebyshev, ChebyshevBoundary, Discretisation, Domain, FiniteVolume, Geometry, MethodOfLines,
    PdeSystem,
};

/// Max error at `t` against the exact point values (Chebyshev) or exact cell averages (finite
/// volumes).
fn error<S, D>(sys: S, disc: D, exact: impl Fn(f64, f64) -> f64, t: f64) -> f64
where
    S: PdeSystem<1>,
    D: Discretisation + Clone,
{
    let mol = MethodOfLines::new(sys, disc.clone());
    let y0 = mol.initial_state(0.0, |x| exact(x, 0.0)).unwrap();
    let sol = radau(&mol, &y0, &[t], 1e-11);
    let reference =
        disc.initial_values(Geometry::Cartesian, &Domain::UNIT, &|x: f64| [exact(x, t)]);
    max_diff(&mol.field(t, &sol.y[0]), &reference)
}

#[test]
fn robin_end_matches_the_eigenfunctions() {
    let p = RobinHeat { h: 2.0 };
    // The eigenvalues solve μ cos μ + H sin μ = 0 to rounding, in ((n − ½)π, nπ).
    for n in [1, 2] {
        let m = p.eigenvalue(n);
        assert!((m * m.cos() + 2.0 * m.sin()).abs() <= 1e-14, "{m}");
        assert!(m > (n as f64 - 0.5) * std::f64::consts::PI && m < n as f64 * std::f64::consts::PI);
    }
    let exact = |x, t| p.exact(x, t);
    let e: Vec<f64> = [40, 80, 160, 320]
        .iter()
        .map(|&n| error(p, FiniteVolume::uniform(n).unwrap(), exact, 0.1))
        .collect();
    let o = orders(&e);
    println!("Robin FV: errors {e:?}, orders {o:.3?}");
    assert!(o.iter().all(|o| (1.9..=2.1).contains(o)), "{o:?}");
    for mode in [ChebyshevBoundary::Substituted, ChebyshevBoundary::Algebraic] {
        let c = error(
            p,
            Chebyshev::new(16).unwrap().with_boundary(mode),
            exact,
            0.1,
        );
        println!("Robin Chebyshev 16 {mode:?}: {c:.2e}");
        assert!(c <= 1e-9, "{mode:?}: {c}");
    }
}

#[test]
fn periodic_advection_diffusion_matches_the_fourier_solution() {
    let p = PeriodicAdvection {
        speed: 1.0,
        nu: 0.01,
    };
    let exact = |x, t| p.exact(x, t);
    // One period of transport; finite volumes with n mod 3 = 0, 1, 2 (the wrap-around colourings).
    let e: Vec<f64> = [40, 80, 160, 320]
        .iter()
        .map(|&n| error(p, FiniteVolume::uniform(n).unwrap(), exact, 1.0))
        .collect();
    let o = orders(&e);
    println!("periodic FV: errors {e:?}, orders {o:.3?}");
    assert!(o.iter().all(|o| (1.9..=2.1).contains(o)), "{o:?}");
    let c = error(p, Chebyshev::new(40).unwrap(), exact, 1.0);
    println!("periodic Chebyshev 40: {c:.2e}");
    assert!(c <= 1e-8, "{c}");
}
