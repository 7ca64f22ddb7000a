//! A manufactured solution of a two-field system with a full nonlinear diffusion matrix, a
//! nonlinear reaction and an algebraic second field (`CrossDiffusion`): orders of convergence of
//! both fields on both discretisations.

use crate::common::radau;
use mol_core::OdeSystem;
use mol_space::problems::CrossDiffusion;
use mol_space::{Chebyshev, Discretisation, Domain, FiniteVolume, Geometry, MethodOfLines};

const T: f64 = 0.5;

/// Max errors `(u, w)` at t = 0.5.
fn errors<D: Discretisation + Clone>(disc: D) -> [f64; 2] {
    let sys = MethodOfLines::new(CrossDiffusion, disc.clone());
    let y0 = sys
        .initial_state(0.0, |x| CrossDiffusion::exact(x, 0.0))
        .unwrap();
    // The algebraic field makes the mass matrix singular.
    assert!(sys.mass().algebraic_rows().len() >= disc.len());
    let sol = radau(&sys, &y0, &[T], 1e-11);
    let reference = disc.initial_values(Geometry::Cartesian, &Domain::UNIT, &|x: f64| {
        CrossDiffusion::exact(x, T)
    });
    let u = sys.field(T, &sol.y[0]);
    let mut e = [0.0f64; 2];
    for (i, (a, b)) in u.iter().zip(&reference).enumerate() {
        e[i % 2] = e[i % 2].max((a - b).abs());
    }
    e
}

#[test]
fn finite_volumes_are_second_order_in_both_fields() {
    let e: Vec<[f64; 2]> = [20, 40, 80, 160]
        .iter()
        .map(|&n| errors(FiniteVolume::uniform(n).unwrap()))
        .collect();
    for field in 0..2 {
        let o: Vec<f64> = e
            .windows(2)
            .map(|w| (w[0][field] / w[1][field]).log2())
            .collect();
        println!(
            "field {field}: errors {:?}, orders {o:.3?}",
            e.iter().map(|v| v[field]).collect::<Vec<_>>()
        );
        assert!(
            o.iter().all(|o| (1.9..=2.1).contains(o)),
            "field {field}: {o:?}"
        );
    }
}

#[test]
fn chebyshev_converges_spectrally_in_both_fields() {
    let e: Vec<[f64; 2]> = [6, 10, 16]
        .iter()
        .map(|&n| errors(Chebyshev::new(n).unwrap()))
        .collect();
    // Geometric decay: measured factors 500 from degree 6 to 10 and 8e4 from 10 to 16 (down
    // to 5e-11 at 16, the integrator's tolerance level); bounds 100, 1e4 and 1e-9.
    println!("Chebyshev: errors {e:?}");
    for field in 0..2 {
        assert!(e[1][field] <= 1e-2 * e[0][field], "{e:?}");
        assert!(
            e[2][field] <= 1e-4 * e[1][field] && e[2][field] <= 1e-9,
            "{e:?}"
        );
    }
}
