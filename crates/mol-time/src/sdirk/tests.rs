//! Tableau invariants, order conditions and stability, for every registered tableau.

use super::dense::hermite;
use super::*;
use approx::{abs_diff_eq, assert_abs_diff_eq};
use faer::c64;

/// The order conditions of Butcher's rooted trees up to order 4 for `(A, w, c)`: pairs of
/// (order, residual `Φ(t)·γ(t) − 1`... written as `Φ(t) − 1/γ(t)`).
fn order_conditions(t: &SdirkTableau, w: &[f64]) -> Vec<(usize, f64)> {
    let s = t.stages();
    let c = t.c();
    let a = |i: usize, j: usize| t.a(i, j);
    let av = |v: &[f64]| -> Vec<f64> {
        (0..s)
            .map(|i| (0..s).map(|j| a(i, j) * v[j]).sum())
            .collect()
    };
    let dot = |u: &[f64], v: &[f64]| -> f64 { u.iter().zip(v).map(|(x, y)| x * y).sum() };
    let pow = |k: i32| -> Vec<f64> { c.iter().map(|x| x.powi(k)).collect() };
    let one = vec![1.0; s];
    let ac = av(c);
    let ac2 = av(&pow(2));
    let aac = av(&ac);
    let c_ac: Vec<f64> = c.iter().zip(&ac).map(|(x, y)| x * y).collect();
    vec![
        (1, dot(w, &one) - 1.0),
        (2, dot(w, c) - 1.0 / 2.0),
        (3, dot(w, &pow(2)) - 1.0 / 3.0),
        (3, dot(w, &ac) - 1.0 / 6.0),
        (4, dot(w, &pow(3)) - 1.0 / 4.0),
        (4, dot(w, &c_ac) - 1.0 / 8.0),
        (4, dot(w, &ac2) - 1.0 / 12.0),
        (4, dot(w, &aac) - 1.0 / 24.0),
    ]
}

#[test]
fn every_registered_tableau_passes_the_checks() {
    let registry = tableau_registry();
    for entry in &registry {
        assert!(entry.is_ok(), "registered tableau rejected: {entry:?}");
    }
    assert_eq!(all_tableaus().len(), registry.len());
    assert!(all_tableaus().len() >= 3);
}

#[test]
fn order_conditions_hold_up_to_the_claimed_orders() {
    for t in all_tableaus() {
        // The conditions are written out to order 4 only.
        assert!(t.order() <= 4, "{}: add the order-5 trees", t.name());
        for (w, p, label) in [
            (t.b(), t.order(), "b"),
            (t.b_hat(), t.embedded_order(), "b_hat"),
        ] {
            for (order, residual) in order_conditions(&t, w) {
                // Exact rationals (sdirk4) satisfy the conditions to round-off; the
                // ESDIRK embeddings are published as 13-digit rationals, whose residuals
                // are ~1e-13. 1e-11 separates both from a wrong digit (≥ 1e-10 here).
                if order <= p {
                    assert!(
                        abs_diff_eq!(residual, 0.0, epsilon = 1e-11),
                        "{} {label}: order-{order} condition residual {residual:e}",
                        t.name()
                    );
                }
            }
            // The embedded method is not accidentally of the main method's order (else the
            // estimate would be of higher order than the controller assumes).
            if label == "b_hat" {
                let worst = order_conditions(&t, w)
                    .iter()
                    .filter(|(o, _)| *o == p + 1)
                    .map(|(_, r)| r.abs())
                    .fold(0.0, f64::max);
                assert!(worst > 1e-6, "{}: b_hat of order {}", t.name(), p + 1);
            }
        }
    }
}

#[test]
fn stage_order_is_derived_and_matches_the_literature() {
    for t in all_tableaus() {
        let q = t.stage_order();
        let expected = if t.explicit_first_stage() { 2 } else { 1 };
        // SDIRK4 has stage order 1; the "[2]" ESDIRKs (a_21 = a_22 = γ) stage order 2.
        assert_eq!(q, expected, "{}", t.name());
        // The stage-order condition of order q + 1 fails in some row.
        let k = q as i32 + 1;
        let worst = (0..t.stages())
            .map(|i| {
                let lhs: f64 = (0..t.stages())
                    .map(|j| t.a(i, j) * t.c()[j].powi(k - 1))
                    .sum();
                (lhs - t.c()[i].powi(k) / f64::from(k)).abs()
            })
            .fold(0.0, f64::max);
        assert!(worst > 1e-6, "{}", t.name());
    }
}

#[test]
fn tableaus_are_l_stable_and_stiffly_accurate() {
    for t in all_tableaus() {
        assert!(t.stiffly_accurate() && t.l_stable(), "{}", t.name());
        let s = t.stages();
        for j in 0..s {
            assert_eq!(t.a(s - 1, j), t.b()[j]);
        }
        assert!(t.stability_function(c64::new(-1e12, 0.0)).norm() < 1e-8);
        // A-stability on the imaginary axis and the negative real axis: |R| ≤ 1 (the poles
        // 1/γ lie in the right half-plane, so the maximum principle covers the left half
        // plane). Round-off in R is ~1e-14; 1e-12 allows for it.
        for k in 0..4000 {
            let x = 10f64.powf(-4.0 + 12.0 * f64::from(k) / 4000.0);
            for z in [c64::new(0.0, x), c64::new(-x, 0.0)] {
                let r = t.stability_function(z).norm();
                assert!(r <= 1.0 + 1e-12, "{}: |R({z})| = {r}", t.name());
            }
        }
    }
}

#[test]
fn esdirk324_gamma_is_the_l_stability_root() {
    let g = esdirk324l2sa().map(|t| t.gamma()).unwrap_or(0.0);
    // 40 published digits, rounded to f64: the cubic vanishes to round-off (terms ~ 3).
    assert_abs_diff_eq!(
        6.0 * g.powi(3) - 18.0 * g * g + 9.0 * g - 1.0,
        0.0,
        epsilon = 1e-14
    );
}

fn alexander() -> TableauData {
    let g = 1.0 - 0.5 * 2f64.sqrt();
    TableauData {
        name: "alexander2",
        citation: "Alexander 1977",
        a: vec![vec![g, 0.0], vec![1.0 - g, g]],
        b: vec![1.0 - g, g],
        b_hat: vec![1.0, 0.0],
        c: vec![g, 1.0],
        order: 2,
        embedded_order: 1,
        stiffly_accurate: true,
        l_stable: true,
    }
}

#[test]
fn malformed_tableaus_are_rejected_with_the_reason() {
    assert!(SdirkTableau::new(alexander()).is_ok());
    let check = |edit: fn(&mut TableauData), expected: fn(&TableauError) -> bool| {
        let mut d = alexander();
        edit(&mut d);
        match SdirkTableau::new(d) {
            Err(e) => assert!(expected(&e), "unexpected error {e}"),
            Ok(_) => panic!("malformed tableau accepted"),
        }
    };
    check(
        |d| d.b.push(0.0),
        |e| matches!(e, TableauError::Shape { .. }),
    );
    check(
        |d| d.a[0][1] = 0.1,
        |e| matches!(e, TableauError::NotLowerTriangular { row: 0, col: 1, .. }),
    );
    check(
        |d| d.a[0][0] = 0.3,
        |e| matches!(e, TableauError::Diagonal { row: 0, .. }),
    );
    check(
        |d| d.c[0] = 0.5,
        |e| matches!(e, TableauError::RowSum { row: 0, .. }),
    );
    check(
        |d| d.b_hat = vec![0.9, 0.0],
        |e| matches!(e, TableauError::WeightSum { what: "b_hat", .. }),
    );
    check(
        |d| d.b_hat = d.b.clone(),
        |e| matches!(e, TableauError::NoEmbedding { .. }),
    );
    check(
        |d| d.stiffly_accurate = false,
        |e| {
            matches!(
                e,
                TableauError::StifflyAccurate {
                    declared: false,
                    ..
                }
            )
        },
    );
    check(
        |d| d.a[1][1] = f64::NAN,
        |e| matches!(e, TableauError::NonFinite { .. }),
    );
    check(|d| d.order = 0, |e| matches!(e, TableauError::Order { .. }));
    // The trapezoidal rule as an ESDIRK (R(∞) = −1), with an Euler embedding.
    let trapezoid = TableauData {
        name: "trapezoid",
        citation: "",
        a: vec![vec![0.0, 0.0], vec![0.5, 0.5]],
        b: vec![0.5, 0.5],
        b_hat: vec![1.0, 0.0],
        c: vec![0.0, 1.0],
        order: 2,
        embedded_order: 1,
        stiffly_accurate: true,
        l_stable: true,
    };
    match SdirkTableau::new(trapezoid) {
        Err(TableauError::NotLStable { r_infinity, .. }) => {
            assert_abs_diff_eq!(r_infinity, -1.0, epsilon = 1e-8)
        }
        other => panic!("expected NotLStable, got {other:?}"),
    }
}

#[test]
fn hermite_interpolant_reproduces_cubics() {
    // u(t) = 1 − 2t + t² + 3t³ on [0.5, 1.25] is reproduced exactly (to round-off).
    let u = |t: f64| 1.0 - 2.0 * t + t * t + 3.0 * t.powi(3);
    let du = |t: f64| -2.0 + 2.0 * t + 9.0 * t * t;
    let (t0, h) = (0.5, 0.75);
    let mut out = [0.0];
    for k in 0..=10 {
        let theta = f64::from(k) / 10.0;
        hermite(
            theta,
            h,
            (&[u(t0)], &[du(t0)]),
            (&[u(t0 + h)], &[du(t0 + h)]),
            &mut out,
        );
        assert_abs_diff_eq!(out[0], u(t0 + theta * h), epsilon = 1e-13);
    }
}
