//! Shared helpers of the integration tests: a deterministic generator, random matrices in every
//! storage, the explicit `E = c·M − J` and the LAPACK-style residual ratio.

use faer::c64;
use mol_core::{JacobianStructure, MassMatrix, Matrix, SparsityPattern};
use mol_linalg::LuScalar;

/// LAPACK's test threshold for the scaled residual `‖E x − b‖∞ / (n ε ‖E‖∞ ‖x‖∞)` of an LU
/// solve (`THRESH = 30` in LAPACK's `dtest.in`, ratios of `xGET02`/`xGBT02`). Backward
/// stability of partial pivoting (Higham, *Accuracy and Stability of Numerical Algorithms*,
/// 2nd ed., Thm. 9.4: `|ΔE| ≤ γ₃ₙ |L||U|`) makes the ratio `O(growth)`, and the growth factor of
/// these small random matrices is a small constant.
pub const RESIDUAL_THRESHOLD: f64 = 30.0;

/// The scalars under test, with a constructor from real and imaginary parts.
pub trait TestScalar: LuScalar {
    fn from_parts(re: f64, im: f64) -> Self;
}

impl TestScalar for f64 {
    fn from_parts(re: f64, _im: f64) -> Self {
        re
    }
}

impl TestScalar for c64 {
    fn from_parts(re: f64, im: f64) -> Self {
        c64::new(re, im)
    }
}

/// xorshift64* (Vigna 2016): deterministic, good enough for test matrices.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in `[-1, 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    pub fn vector<T: TestScalar>(&mut self, n: usize) -> Vec<T> {
        (0..n)
            .map(|_| T::from_parts(self.uniform(), self.uniform()))
            .collect()
    }
}

/// A Jacobian with uniform `[-1, 1)` entries at every position of `structure`.
pub fn random_jacobian(n: usize, structure: &JacobianStructure, rng: &mut Rng) -> Matrix {
    let mut j = Matrix::zeros(n, structure);
    for col in 0..n {
        for row in 0..n {
            if structure.contains(row, col) {
                j.set(row, col, rng.uniform()).unwrap();
            }
        }
    }
    j
}

/// The pattern of a 5-point stencil on an `nx × ny` grid, *without* the diagonal.
pub fn grid_pattern(nx: usize, ny: usize) -> SparsityPattern {
    let mut entries = Vec::new();
    for y in 0..ny {
        for x in 0..nx {
            let k = y * nx + x;
            if x > 0 {
                entries.push((k - 1, k));
            }
            if x + 1 < nx {
                entries.push((k + 1, k));
            }
            if y > 0 {
                entries.push((k - nx, k));
            }
            if y + 1 < ny {
                entries.push((k + nx, k));
            }
        }
    }
    SparsityPattern::from_entries(nx * ny, &entries).unwrap()
}

/// `E = c·M − J`, column-major.
pub fn explicit_e<T: TestScalar>(c: T, mass: &MassMatrix, jac: &Matrix) -> Vec<T> {
    let n = jac.dim();
    let mut e = Vec::with_capacity(n * n);
    for col in 0..n {
        for row in 0..n {
            e.push(c * mass.get(row, col) - T::from_f64(jac.get(row, col)));
        }
    }
    e
}

/// `‖E x − b‖∞ / (n ε ‖E‖∞ ‖x‖∞)`.
pub fn residual_ratio<T: TestScalar>(e: &[T], x: &[T], b: &[T]) -> f64 {
    let n = b.len();
    let mut r: Vec<T> = b.iter().map(|&v| -v).collect();
    let mut row_sums = vec![0.0; n];
    for col in 0..n {
        for row in 0..n {
            let a = e[col * n + row];
            r[row] += a * x[col];
            row_sums[row] += a.modulus();
        }
    }
    let norm_r = r.iter().map(|v| v.modulus()).fold(0.0, f64::max);
    let norm_e = row_sums.iter().copied().fold(0.0, f64::max);
    let norm_x = x.iter().map(|v| v.modulus()).fold(0.0, f64::max);
    norm_r / (n as f64 * f64::EPSILON * norm_e * norm_x)
}

/// `‖x − y‖∞ / ‖y‖∞`.
pub fn relative_difference<T: TestScalar>(x: &[T], y: &[T]) -> f64 {
    let diff = x
        .iter()
        .zip(y)
        .map(|(&a, &b)| (a - b).modulus())
        .fold(0.0, f64::max);
    diff / y.iter().map(|v| v.modulus()).fold(0.0, f64::max)
}
