//! Failure modes: singular matrices, solving before factorising, structure violations.

use crate::common::*;
use faer::c64;
use mol_core::{
    BandMatrix, JacobianStructure, MassMatrix, Matrix, SparsityPattern, StructureError,
};
use mol_linalg::{IterationMatrix, LinalgError};

fn all_structures(n: usize) -> Vec<JacobianStructure> {
    let tridiagonal: Vec<(usize, usize)> = (0..n)
        .flat_map(|j| (j.saturating_sub(1)..(j + 2).min(n)).map(move |i| (i, j)))
        .collect();
    vec![
        JacobianStructure::Dense,
        JacobianStructure::Banded { lower: 1, upper: 1 },
        JacobianStructure::Sparse(SparsityPattern::from_entries(n, &tridiagonal).unwrap()),
    ]
}

/// `E = −J` with rows 0 and 1 of `J` proportional (`[1 2 0]`, `[2 4 0]`): elimination of
/// column 0 leaves an exact zero (powers of two) at the pivot of column 1.
fn rank_deficient<T: TestScalar>() {
    for structure in all_structures(3) {
        let mut jac = Matrix::zeros(3, &structure);
        for (i, j, v) in [
            (0, 0, 1.0),
            (0, 1, 2.0),
            (1, 0, 2.0),
            (1, 1, 4.0),
            (2, 2, 1.0),
        ] {
            jac.set(i, j, v).unwrap();
        }
        let mass = MassMatrix::Diagonal(vec![0.0; 3]);
        let mut lu = IterationMatrix::<T>::new(3, &structure);
        let err = lu.factor(T::from_f64(1.0), &mass, &jac).unwrap_err();
        match (&structure, err) {
            // Sparse: the column ordering may eliminate column 0 or 1 first; either is singular.
            (JacobianStructure::Sparse(_), LinalgError::Singular { column, pivot }) => {
                assert!(column < 2 && pivot == 0.0, "column {column}, pivot {pivot}")
            }
            (_, LinalgError::Singular { column, pivot }) => {
                assert_eq!((column, pivot), (1, 0.0), "{structure:?}")
            }
            (_, e) => panic!("{structure:?}: unexpected {e:?}"),
        }
        // A failed factorisation leaves nothing to solve with.
        let mut b = vec![T::from_f64(1.0); 3];
        assert_eq!(lu.solve_in_place(&mut b), Err(LinalgError::NotFactorised));
    }
}

#[test]
fn singular_matrices_are_reported_real() {
    rank_deficient::<f64>();
}

#[test]
fn singular_matrices_are_reported_complex() {
    rank_deficient::<c64>();
}

/// A zero column (an algebraic variable that no equation involves) and a NaN in the Jacobian
/// are both singular pivots, in every storage, at the column concerned.
#[test]
fn zero_column_and_nan_give_singular() {
    let n = 6;
    for structure in all_structures(n) {
        let mut rng = Rng::new(5);
        let mut jac = random_jacobian(n, &structure, &mut rng);
        for i in 0..n {
            if structure.contains(i, 3) {
                jac.set(i, 3, 0.0).unwrap();
            }
        }
        let mut mass = vec![1.0; n];
        mass[3] = 0.0;
        let mut lu = IterationMatrix::<f64>::new(n, &structure);
        let err = lu
            .factor(4.0, &MassMatrix::Diagonal(mass), &jac)
            .unwrap_err();
        assert_eq!(
            err,
            LinalgError::Singular {
                column: 3,
                pivot: 0.0
            },
            "{structure:?}"
        );

        let mut jac = random_jacobian(n, &structure, &mut rng);
        jac.set(2, 2, f64::NAN).unwrap_or(());
        let err = lu.factor(4.0, &MassMatrix::Identity, &jac).unwrap_err();
        assert!(
            matches!(err, LinalgError::Singular { pivot, .. } if pivot.is_nan()),
            "{structure:?}: {err:?}"
        );
    }
}

#[test]
fn solve_before_factor_is_refused() {
    for (structure, storage) in all_structures(4).iter().zip(["dense", "banded", "sparse"]) {
        let lu = IterationMatrix::<c64>::new(4, structure);
        assert_eq!(lu.storage_name(), storage);
        let mut b = vec![c64::new(1.0, 0.0); 4];
        assert_eq!(lu.solve_in_place(&mut b), Err(LinalgError::NotFactorised));
        assert_eq!(lu.dim(), 4);
    }
}

#[test]
fn structure_violations_are_reported() {
    let n = 5;
    for structure in all_structures(n) {
        let mut lu = IterationMatrix::<f64>::new(n, &structure);
        // A general mass with an entry outside the tridiagonal structure.
        let mut far = Matrix::Dense(faer::Mat::identity(n, n));
        far.set(0, 4, 0.5).unwrap();
        let result = lu.factor(
            1.0,
            &MassMatrix::General(far),
            &Matrix::zeros(n, &structure),
        );
        match structure {
            JacobianStructure::Dense => assert_eq!(result, Ok(())),
            _ => assert_eq!(
                result,
                Err(StructureError::OutsideStructure { row: 0, col: 4 }.into())
            ),
        }
        // Wrong dimensions of the Jacobian, the mass and the right-hand side.
        let small = Matrix::zeros(n - 1, &JacobianStructure::Dense);
        let mismatch = Err(StructureError::DimensionMismatch {
            expected: n,
            found: n - 1,
        }
        .into());
        assert_eq!(lu.factor(1.0, &MassMatrix::Identity, &small), mismatch);
        let diag = MassMatrix::Diagonal(vec![1.0; n - 1]);
        assert_eq!(
            lu.factor(1.0, &diag, &Matrix::zeros(n, &structure)),
            mismatch
        );
        lu.factor(1.0, &MassMatrix::Identity, &Matrix::zeros(n, &structure))
            .unwrap();
        assert_eq!(lu.solve_in_place(&mut [0.0; 4]), mismatch);
    }
}

/// A band Jacobian wider than the declared band is accepted when its extra diagonals are zero
/// and rejected otherwise.
#[test]
fn band_jacobian_must_fit_the_declared_band() {
    let n = 4;
    let mut lu = IterationMatrix::<f64>::new(n, &JacobianStructure::Banded { lower: 1, upper: 0 });
    assert_eq!(lu.storage_name(), "banded");
    let mut wide = BandMatrix::zeros(n, 2, 2);
    wide.set(1, 0, -1.0).unwrap();
    lu.factor(2.0, &MassMatrix::Identity, &Matrix::Banded(wide.clone()))
        .unwrap();
    // E = 2I + (unit sub-diagonal entry at (1, 0)): E x = (2, 3, 2, 2) gives x = (1, 1, 1, 1).
    let mut b = [2.0, 3.0, 2.0, 2.0];
    lu.solve_in_place(&mut b).unwrap();
    assert_eq!(b, [1.0; 4]);
    wide.set(0, 2, 1.0).unwrap();
    assert_eq!(
        lu.factor(2.0, &MassMatrix::Identity, &Matrix::Banded(wide)),
        Err(StructureError::OutsideStructure { row: 0, col: 2 }.into())
    );
}
