//! Banded LU vs faer's sparse LU vs dense LU for band matrices (`lower = upper = 1, 2`), through
//! the public `IterationMatrix` so that the assembly of `E = c·M − J` is included.
//!
//! Run: `cargo bench -p mol-linalg --bench band_vs_sparse -- --warm-up-time 1 --measurement-time 2`.

use criterion::{criterion_main, BenchmarkId, Criterion};
use faer::c64;
use mol_core::{JacobianStructure, MassMatrix, Matrix, SparsityPattern};
use mol_linalg::{IterationMatrix, LuScalar};
use std::hint::black_box;

/// Jacobian with entries `sin(7i + 3j + 1)` inside the band: deterministic, not diagonally
/// dominant against `|c| = 1`, so the factorisations pivot.
fn band_jacobian(n: usize, w: usize) -> Matrix {
    let mut j = Matrix::zeros(n, &JacobianStructure::Banded { lower: w, upper: w });
    for col in 0..n {
        for row in col.saturating_sub(w)..(col + w + 1).min(n) {
            let v = ((7 * row + 3 * col + 1) as f64).sin();
            j.set(row, col, v).unwrap_or(());
        }
    }
    j
}

fn band_pattern(n: usize, w: usize) -> SparsityPattern {
    let entries: Vec<(usize, usize)> = (0..n)
        .flat_map(|col| (col.saturating_sub(w)..(col + w + 1).min(n)).map(move |row| (row, col)))
        .collect();
    SparsityPattern::from_entries(n, &entries).unwrap_or_else(|_| unreachable!())
}

fn bench_scalar<T: LuScalar>(crit: &mut Criterion, scalar: &str, c: T) {
    let mass = MassMatrix::Identity;
    for w in [1, 2] {
        let band = if w == 1 {
            "tridiagonal"
        } else {
            "pentadiagonal"
        };
        for n in [64, 300, 1000] {
            let band_jac = band_jacobian(n, w);
            let pattern = band_pattern(n, w);
            let mut sparse_jac = mol_core::CscMatrix::zeros(pattern.clone());
            for (row, col) in pattern.iter() {
                sparse_jac
                    .set(row, col, band_jac.get(row, col))
                    .unwrap_or(());
            }
            let cases = [
                (
                    "banded",
                    JacobianStructure::Banded { lower: w, upper: w },
                    band_jac.clone(),
                ),
                (
                    "sparse",
                    JacobianStructure::Sparse(pattern),
                    Matrix::Sparse(sparse_jac),
                ),
                (
                    "dense",
                    JacobianStructure::Dense,
                    Matrix::Dense(band_jac.to_dense()),
                ),
            ];
            for (name, structure, jac) in cases {
                let mut lu = IterationMatrix::<T>::new(n, &structure);
                lu.factor(c, &mass, &jac).unwrap_or(());
                let mut group = crit.benchmark_group(format!("{scalar}/{band}/{name}"));
                if name == "dense" && n >= 300 {
                    group.sample_size(10);
                }
                group.bench_with_input(BenchmarkId::new("factor", n), &n, |bch, _| {
                    bch.iter(|| lu.factor(black_box(c), &mass, &jac).unwrap_or(()))
                });
                let b: Vec<T> = (0..n).map(|i| T::from_f64((i as f64).cos())).collect();
                let mut x = b.clone();
                group.bench_with_input(BenchmarkId::new("solve", n), &n, |bch, _| {
                    bch.iter(|| {
                        x.copy_from_slice(&b);
                        lu.solve_in_place(black_box(&mut x)).unwrap_or(())
                    })
                });
                group.finish();
            }
        }
    }
}

fn benches(crit: &mut Criterion) {
    bench_scalar::<f64>(crit, "real", 1.0);
    bench_scalar::<c64>(crit, "complex", c64::new(0.6, 0.8));
}

/// Runs every bench of this file with criterion's command-line configuration.
pub fn band_lu() {
    let mut criterion = Criterion::default().configure_from_args();
    benches(&mut criterion);
}
criterion_main!(band_lu);
