//! The bordered band backend: chosen for band-plus-border patterns, backward stable (the LAPACK
//! residual test of [`RESIDUAL_THRESHOLD`]) over both scalars, with periodic corners, global
//! rows and columns and algebraic rows, and falling back to the sparse LU when the band block
//! alone is singular.

use crate::common::*;
use faer::c64;
use mol_core::{JacobianStructure, MassMatrix, Matrix, SparsityPattern};
use mol_linalg::IterationMatrix;

/// A block-tridiagonal pattern of `cells` blocks of `m` fields, optionally periodic, plus `g`
/// dense trailing rows and columns: the shape of a finite-volume system with global unknowns.
fn fv_pattern(cells: usize, m: usize, periodic: bool, g: usize) -> SparsityPattern {
    let n = cells * m + g;
    let mut e = Vec::new();
    for i in 0..cells {
        let neighbours = [
            i.checked_sub(1),
            Some(i),
            Some(i + 1).filter(|&j| j < cells),
        ];
        let wrapped = [(i + cells - 1) % cells, i, (i + 1) % cells];
        for (k, near) in neighbours.into_iter().enumerate() {
            let Some(j) = (if periodic { Some(wrapped[k]) } else { near }) else {
                continue;
            };
            for a in 0..m {
                for b in 0..m {
                    e.push((i * m + a, j * m + b));
                }
            }
        }
    }
    for k in cells * m..n {
        for j in 0..n {
            e.push((k, j));
            e.push((j, k));
        }
    }
    SparsityPattern::from_entries(n, &e).unwrap()
}

fn solve_and_check<T: TestScalar>(pattern: SparsityPattern, mass: &MassMatrix, seed: u64) {
    let n = pattern.dim();
    let structure = JacobianStructure::Sparse(pattern);
    let mut rng = Rng::new(seed);
    let jac = random_jacobian(n, &structure, &mut rng);
    let c = T::from_parts(0.6, 0.8);
    let mut lu = IterationMatrix::<T>::new(n, &structure);
    assert_eq!(lu.storage_name(), "bordered-band");
    lu.factor(c * 2.0, mass, &jac).unwrap();
    lu.factor(c, mass, &jac).unwrap();
    let b: Vec<T> = rng.vector(n);
    let mut x = b.clone();
    lu.solve_in_place(&mut x).unwrap();
    let e = explicit_e(c, mass, &jac);
    let ratio = residual_ratio(&e, &x, &b);
    assert!(
        ratio <= RESIDUAL_THRESHOLD,
        "n = {n}: residual ratio {ratio}"
    );
    // The dense LU of the same matrix gives the same solution to a few condition-number ulps.
    let mut dense = IterationMatrix::<T>::new(n, &JacobianStructure::Dense);
    dense
        .factor(c, mass, &Matrix::Dense(jac.to_dense()))
        .unwrap();
    let mut y = b.clone();
    dense.solve_in_place(&mut y).unwrap();
    let diff = relative_difference(&x, &y);
    assert!(
        diff <= 1e-9,
        "n = {n}: bordered and dense solutions differ by {diff}"
    );
}

fn shapes<T: TestScalar>() {
    let identity = MassMatrix::Identity;
    for (cells, m, periodic, g) in [
        (60, 1, false, 1),
        (60, 2, false, 2),
        (40, 2, true, 0),
        (50, 3, true, 2),
    ] {
        solve_and_check::<T>(
            fv_pattern(cells, m, periodic, g),
            &identity,
            (cells * m + g) as u64,
        );
    }
    // Every fifth row algebraic, the last global algebraic too.
    let pattern = fv_pattern(60, 2, false, 2);
    let n = pattern.dim();
    let mass = MassMatrix::Diagonal(
        (0..n)
            .map(|i| f64::from(i % 5 != 0 && i != n - 1))
            .collect(),
    );
    solve_and_check::<T>(pattern, &mass, 3);
}

#[test]
fn bordered_band_residuals_real() {
    shapes::<f64>();
}

#[test]
fn bordered_band_residuals_complex() {
    shapes::<c64>();
}

#[test]
fn singular_band_block_falls_back_to_the_sparse_lu() {
    // A = 0 on the leading block's first row except through the border: E[0][0] = 0 and the
    // row couples only to the global column, so the band LU of A meets a zero pivot, while E
    // (a permuted triangular-plus-identity matrix) is invertible.
    let cells = 30;
    let pattern = fv_pattern(cells, 1, false, 1);
    let n = pattern.dim();
    let structure = JacobianStructure::Sparse(pattern);
    let mut jac = Matrix::zeros(n, &structure);
    for i in 1..n - 1 {
        jac.set(i, i, -1.0).unwrap();
    }
    // Row 0: 0 = z (algebraic row with no own-unknown entry); row z: 0 = u_0 + z.
    jac.set(0, n - 1, 1.0).unwrap();
    jac.set(n - 1, 0, 1.0).unwrap();
    jac.set(n - 1, n - 1, 1.0).unwrap();
    let mass = MassMatrix::Diagonal((0..n).map(|i| f64::from(i != 0 && i != n - 1)).collect());
    let mut lu = IterationMatrix::<f64>::new(n, &structure);
    lu.factor(1.0, &mass, &jac).unwrap();
    let b: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
    let mut x = b.clone();
    lu.solve_in_place(&mut x).unwrap();
    let ratio = residual_ratio(&explicit_e(1.0, &mass, &jac), &x, &b);
    assert!(ratio <= RESIDUAL_THRESHOLD, "{ratio}");
}
