//! Residuals `‖E x − b‖∞ ≤ 30·n·ε·‖E‖∞‖x‖∞` (see [`RESIDUAL_THRESHOLD`]) for every storage and
//! both scalars, and agreement of the banded and sparse solutions with the dense one.

use crate::common::*;
use faer::c64;
use mol_core::{BandMatrix, CscMatrix, JacobianStructure, MassMatrix, Matrix};
use mol_linalg::IterationMatrix;

/// Factorises `E = c·M − J` (after a first factorisation with another `c`, so that reuse of the
/// workspace is exercised), solves `E x = b` for a random `b` and returns `(x, residual ratio)`.
fn solve<T: TestScalar>(
    structure: &JacobianStructure,
    c: T,
    mass: &MassMatrix,
    jac: &Matrix,
    rng: &mut Rng,
) -> (Vec<T>, f64) {
    let n = jac.dim();
    let mut lu = IterationMatrix::<T>::new(n, structure);
    lu.factor(c * 3.0 + T::from_f64(1.0), mass, jac).unwrap();
    lu.factor(c, mass, jac).unwrap();
    let b: Vec<T> = rng.vector(n);
    let mut x = b.clone();
    lu.solve_in_place(&mut x).unwrap();
    let ratio = residual_ratio(&explicit_e(c, mass, jac), &x, &b);
    (x, ratio)
}

fn check_residual<T: TestScalar>(structure: &JacobianStructure, n: usize, c: T, mass: &MassMatrix) {
    let mut rng = Rng::new(n as u64 + 17);
    let jac = random_jacobian(n, structure, &mut rng);
    let (_, ratio) = solve(structure, c, mass, &jac, &mut rng);
    assert!(
        ratio <= RESIDUAL_THRESHOLD,
        "{structure:?}, n = {n}: residual ratio {ratio}"
    );
}

/// `c = 0.6 + 0.8i` (complex, `|c| = 1`) or `0.6` (real): with `J` uniform in `[-1, 1)` the
/// diagonal does not dominate, so the factorisations must pivot.
fn unit_c<T: TestScalar>() -> T {
    T::from_parts(0.6, 0.8)
}

fn bands() -> Vec<JacobianStructure> {
    [(1, 1), (2, 2), (3, 1), (0, 2), (2, 0), (5, 5)]
        .into_iter()
        .map(|(lower, upper)| JacobianStructure::Banded { lower, upper })
        .collect()
}

fn residuals_for<T: TestScalar>() {
    let identity = MassMatrix::Identity;
    for n in [1, 2, 7, 50] {
        check_residual(&JacobianStructure::Dense, n, unit_c::<T>(), &identity);
    }
    for structure in bands() {
        for n in [1, 6, 40] {
            check_residual(&structure, n, unit_c::<T>(), &identity);
        }
    }
    let grid = JacobianStructure::Sparse(grid_pattern(8, 6));
    check_residual(&grid, 48, unit_c::<T>(), &identity);
}

#[test]
fn residuals_are_at_rounding_level_real() {
    residuals_for::<f64>();
}

#[test]
fn residuals_are_at_rounding_level_complex() {
    residuals_for::<c64>();
}

/// A diagonal mass with zeros (every third row algebraic) and a general banded mass (the
/// linear finite-element mass `tridiag(1/6, 2/3, 1/6)`), in every storage.
fn mass_variants<T: TestScalar>() {
    let n = 30;
    let diag = MassMatrix::Diagonal((0..n).map(|i| f64::from(i % 3 != 0)).collect());
    let mut fe = BandMatrix::zeros(n, 1, 1);
    for i in 0..n {
        fe.set(i, i, 2.0 / 3.0).unwrap();
        if i > 0 {
            fe.set(i, i - 1, 1.0 / 6.0).unwrap();
            fe.set(i - 1, i, 1.0 / 6.0).unwrap();
        }
    }
    let structures = [
        JacobianStructure::Dense,
        JacobianStructure::Banded { lower: 1, upper: 2 },
        JacobianStructure::Sparse(grid_pattern(5, 6)),
    ];
    for structure in &structures {
        check_residual(structure, n, unit_c::<T>(), &diag);
        // The mass in its own storage: the band (1, 1) for the banded Jacobian (narrower than the
        // Jacobian's band), dense, or the grid pattern plus the diagonal (entries of the FE mass
        // outside that pattern dropped).
        let mass = match structure {
            JacobianStructure::Dense => Matrix::Dense(Matrix::Banded(fe.clone()).to_dense()),
            JacobianStructure::Banded { .. } => Matrix::Banded(fe.clone()),
            JacobianStructure::Sparse(p) => {
                let mut m = CscMatrix::zeros(p.with_diagonal());
                for (i, j) in p.with_diagonal().iter() {
                    m.set(i, j, fe.get(i, j)).unwrap();
                }
                Matrix::Sparse(m)
            }
        };
        check_residual(structure, n, unit_c::<T>(), &MassMatrix::General(mass));
    }
}

#[test]
fn algebraic_rows_and_general_mass_real() {
    mass_variants::<f64>();
}

#[test]
fn algebraic_rows_and_general_mass_complex() {
    mass_variants::<c64>();
}

/// `κ∞(E) = ‖E‖∞ ‖E⁻¹‖∞`, with `E⁻¹` computed column by column by the dense factorisation.
fn condition_number<T: TestScalar>(c: T, mass: &MassMatrix, jac: &Matrix) -> f64 {
    let n = jac.dim();
    let e = explicit_e(c, mass, jac);
    let mut lu = IterationMatrix::<T>::new(n, &JacobianStructure::Dense);
    lu.factor(c, mass, &Matrix::Dense(jac.to_dense())).unwrap();
    let mut inverse_row_sums = vec![0.0; n];
    for k in 0..n {
        let mut col = vec![T::from_f64(0.0); n];
        col[k] = T::from_f64(1.0);
        lu.solve_in_place(&mut col).unwrap();
        for (s, v) in inverse_row_sums.iter_mut().zip(&col) {
            *s += v.modulus();
        }
    }
    let norm_e = (0..n)
        .map(|i| (0..n).map(|j| e[j * n + i].modulus()).sum::<f64>())
        .fold(0.0, f64::max);
    norm_e * inverse_row_sums.into_iter().fold(0.0, f64::max)
}

/// The banded and the sparse solutions agree with the dense one. Each has backward error at most
/// `η = 30 n ε` (the residual threshold), so each relative forward error is at most
/// `κ∞(E) η / (1 − κ∞(E) η)` (Higham, Thm. 7.2) and two of them differ by at most twice that;
/// `κ∞(E)` is computed. `|c| = 1` makes the eliminations pivot.
fn agreement<T: TestScalar>() {
    let n = 60;
    let mass = MassMatrix::Identity;
    let c = unit_c::<T>();
    for structure in bands() {
        // The first seed whose matrix has κ∞(E) < 10⁴: random |c| = 1 matrices are sometimes
        // nearly singular, and the bound is only informative for well-conditioned ones.
        let (band_jac, kappa) = (0..)
            .map(|seed| {
                let jac = random_jacobian(n, &structure, &mut Rng::new(seed));
                let kappa = condition_number(c, &mass, &jac);
                (jac, kappa)
            })
            .find(|(_, kappa)| *kappa < 1e4)
            .unwrap();
        let entries: Vec<(usize, usize)> = (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .filter(|&(i, j)| structure.contains(i, j))
            .collect();
        let pattern = mol_core::SparsityPattern::from_entries(n, &entries).unwrap();
        let mut sparse_jac = CscMatrix::zeros(pattern.clone());
        for (i, j) in pattern.iter() {
            sparse_jac.set(i, j, band_jac.get(i, j)).unwrap();
        }
        let dense_jac = Matrix::Dense(band_jac.to_dense());
        let eta = RESIDUAL_THRESHOLD * n as f64 * f64::EPSILON;
        let bound = 2.0 * kappa * eta / (1.0 - kappa * eta);

        let mut solutions = Vec::new();
        for (s, jac) in [
            (JacobianStructure::Dense, dense_jac),
            (structure.clone(), band_jac),
            (
                JacobianStructure::Sparse(pattern),
                Matrix::Sparse(sparse_jac),
            ),
        ] {
            let mut rng = Rng::new(99);
            let (x, ratio) = solve(&s, c, &mass, &jac, &mut rng);
            assert!(ratio <= RESIDUAL_THRESHOLD, "{s:?}: residual ratio {ratio}");
            solutions.push(x);
        }
        for x in &solutions[1..] {
            let d = relative_difference(x, &solutions[0]);
            assert!(
                d <= bound,
                "{structure:?}: difference {d} > bound {bound} (κ = {kappa})"
            );
        }
    }
}

#[test]
fn banded_and_sparse_agree_with_dense_real() {
    agreement::<f64>();
}

#[test]
fn banded_and_sparse_agree_with_dense_complex() {
    agreement::<c64>();
}
