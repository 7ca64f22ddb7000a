//! The Brusselator (Hairer & Wanner II, §IV.1, eq. (1.6)) on both discretisations, against the
//! converged values of `Brusselator::REFERENCE` (Chebyshev degree 64; see its documentation for
//! how they were converged and how finite volumes approach them).

use crate::common::radau;
use mol_space::problems::Brusselator;
use mol_space::{AnyDiscretisation, Chebyshev, Discretisation, FiniteVolume, MethodOfLines};

/// `u(0.25), u(0.5), v(0.25), v(0.5)` at t = 10 on `disc`, Radau5 at rtol = atol = 1e-10.
fn values(disc: AnyDiscretisation) -> [f64; 4] {
    let sys = MethodOfLines::new(Brusselator::default(), disc);
    let y0 = sys.initial_state(0.0, Brusselator::initial).unwrap();
    let sol = radau(&sys, &y0, &[10.0], 1e-10);
    let y = &sol.y[0];
    let at = |field: usize, x: f64| {
        sys.discretisation()
            .interpolate(&sys.field_values(10.0, y, field), x)
    };
    [at(0, 0.25), at(0, 0.5), at(1, 0.25), at(1, 0.5)]
}

fn deviation(v: &[f64; 4]) -> f64 {
    v.iter()
        .zip(Brusselator::REFERENCE)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

#[test]
fn chebyshev_reaches_the_reference_values() {
    // Degree 48 (nodes at 0.25 = sin²(16π/96) and 0.5): measured 5e-14 from the degree-64
    // reference; degree 32, 3.2e-10. Bounds: the expected-error model (1.5× the measured
    // spectral decay plus 100·tol), 1e-8 and 4.6e-10.
    for (degree, bound) in [(32, 4.6e-10), (48, 1e-8)] {
        let d = deviation(&values(Chebyshev::new(degree).unwrap().into()));
        println!("Chebyshev {degree}: deviation {d:.2e}");
        assert!(d <= bound, "degree {degree}: {d:e}");
        assert!(d <= Brusselator::expected_error("chebyshev", degree + 1, 1e-10));
    }
}

#[test]
fn finite_volumes_converge_to_the_reference_at_second_order() {
    // 100, 200, 400 cells: deviations 6.2e-5, 1.5e-5, 3.8e-6 (measured), ratios 4.0 ± 0.1.
    let d: Vec<f64> = [100, 200, 400]
        .iter()
        .map(|&n| deviation(&values(FiniteVolume::uniform(n).unwrap().into())))
        .collect();
    println!("finite volumes: deviations {d:?}");
    for w in d.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((1.9..=2.1).contains(&order), "{d:?}");
    }
    assert!(d[2] <= Brusselator::expected_error("finite-volume", 400, 1e-10));
}
