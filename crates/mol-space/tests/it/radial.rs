//! Radial heat conduction in a cylinder (`k = 1`, `J₀(j₀₁x)e^{−j₀₁²t}`) and a sphere (`k = 2`,
//! `sin(πx)/(πx) e^{−π²t}`) with the symmetry condition at the axis, on both discretisations:
//! errors at t = 0.1 and their convergence.

use crate::common::{max_diff, orders, radau};
use mol_space::problems::RadialHeat;
use mol_space::{Chebyshev, Discretisation, FiniteVolume, Geometry, MethodOfLines, PdeSystem};

const T: f64 = 0.1;

/// Max error at t = 0.1 against the exact point values (Chebyshev) or the exact `x^k`-weighted
/// cell averages (finite volumes).
fn error<D: Discretisation + Clone>(problem: RadialHeat, disc: D) -> f64 {
    let sys = MethodOfLines::new(problem, disc.clone());
    let y0 = sys.initial_state(0.0, |x| problem.exact(x, 0.0)).unwrap();
    let sol = radau(&sys, &y0, &[T], 1e-11);
    let exact = disc.initial_values(problem.geometry(), &mol_space::Domain::UNIT, &|x: f64| {
        [problem.exact(x, T)]
    });
    max_diff(&sys.field(T, &sol.y[0]), &exact)
}

#[test]
fn finite_volumes_are_second_order_in_cylinders_and_spheres() {
    for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
        let problem = RadialHeat { geometry };
        let e: Vec<f64> = [20, 40, 80, 160]
            .iter()
            .map(|&n| error(problem, FiniteVolume::uniform(n).unwrap()))
            .collect();
        let p = orders(&e);
        println!("{geometry:?} FV: errors {e:?}, orders {p:.3?}");
        assert!(
            p.iter().all(|o| (1.9..=2.1).contains(o)),
            "{geometry:?}: {p:?}"
        );
    }
}

#[test]
fn chebyshev_converges_spectrally_in_cylinders_and_spheres() {
    for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
        let problem = RadialHeat { geometry };
        let e: Vec<f64> = [6, 10, 14]
            .iter()
            .map(|&n| error(problem, Chebyshev::new(n).unwrap()))
            .collect();
        println!("{geometry:?} Chebyshev: errors {e:?}");
        assert!(e[1] <= 1e-3 * e[0] && e[2] <= 1e-9, "{geometry:?}: {e:?}");
    }
}
