//! Coefficients of the 3-stage Radau IIA method (order 5, stage order 3) and of the
//! transformation that decouples its Newton system (Hairer & Wanner, *Solving ODEs II*, §IV.8).
//!
//! * Nodes: `c = ((4 − √6)/10, (4 + √6)/10, 1)`; the Butcher matrix `A` is that of collocation at
//!   these nodes (Table IV.5.6); `bᵀ = e₃ᵀA` (stiffly accurate).
//! * `A⁻¹` has one real eigenvalue `γ` and a complex pair `α ± iβ`; with the real matrix `T` of
//!   (IV.8.16), `T⁻¹A⁻¹T = [[γ, 0, 0], [0, α, −β], [0, β, α]]` (the values of `T`, `T⁻¹` are the
//!   ones published with RADAU5; the unit tests check this identity against `A` built from its
//!   closed form).
//! * Embedded error estimate (IV.8.19–8.20), in the scaling used by the integrator:
//!   `err = (γ/h·M − J)⁻¹ [f(t_n, y_n) + M (d₁Z₁ + d₂Z₂ + d₃Z₃)/h]` with
//!   `d = (−(13 + 7√6)/3, (−13 + 7√6)/3, −1/3)` (the book's `e_i = d_i/γ`). For `Z = hAF` the
//!   bracket is `f₀ + Σ_j (dᵀA)_j F_j`, which annihilates polynomials of degree ≤ 2: the
//!   estimate is `O(h⁴)`.

/// First node `(4 − √6)/10`.
pub const C1: f64 = 0.155_051_025_721_682_22;
/// Second node `(4 + √6)/10`.
pub const C2: f64 = 0.644_948_974_278_317_8;
/// Nodes `c`.
pub const C: [f64; 3] = [C1, C2, 1.0];

/// Real eigenvalue `γ` of `A⁻¹`, `γ = 30/(6 + 81^{1/3} − 9^{1/3})`.
pub const GAMMA: f64 = 3.637_834_252_744_496;
/// Real part `α` of the complex eigenvalues of `A⁻¹`.
pub const ALPHA: f64 = 2.681_082_873_627_752_3;
/// Imaginary part `β` of the complex eigenvalues of `A⁻¹`.
pub const BETA: f64 = 3.050_430_199_247_410_5;

/// Error-estimate weights `d = (−(13 + 7√6)/3, (−13 + 7√6)/3, −1/3)`.
pub const D: [f64; 3] = [-10.048_809_399_827_414, 1.382_142_733_160_748, -1.0 / 3.0];

/// `T` (rows), with `T₃₂ = 1`, `T₃₃ = 0`.
// The 20 published digits are kept verbatim; the compiler rounds them to the nearest f64.
#[allow(clippy::excessive_precision)]
pub const T: [[f64; 3]; 3] = [
    [
        9.123_239_487_089_294_279_2e-2,
        -0.141_255_295_020_954_208_43,
        -3.002_919_410_514_742_449_2e-2,
    ],
    [
        0.241_717_932_707_107_018_96,
        0.204_129_352_293_799_931_99,
        0.382_942_112_757_261_937_79,
    ],
    [0.966_048_182_615_092_936_19, 1.0, 0.0],
];

/// `T⁻¹` (rows).
#[allow(clippy::excessive_precision)]
pub const T_INV: [[f64; 3]; 3] = [
    [
        4.325_579_890_063_155_351,
        0.339_199_251_815_809_869_54,
        0.541_770_539_935_874_871_19,
    ],
    [
        -4.178_718_591_551_904_727_3,
        -0.327_682_820_761_062_387_08,
        0.476_623_554_500_550_451_96,
    ],
    [
        -0.502_872_634_945_786_875_95,
        2.571_926_949_855_605_429_2,
        -0.596_039_204_828_224_924_97,
    ],
];

/// `out_i = Σ_j m_ij x_j` for three vectors at once, component by component.
pub fn apply(m: &[[f64; 3]; 3], x: &[Vec<f64>; 3], out: &mut [Vec<f64>; 3]) {
    let n = x[0].len();
    for k in 0..n {
        let (a, b, c) = (x[0][k], x[1][k], x[2][k]);
        for (row, o) in m.iter().zip(out.iter_mut()) {
            o[k] = row[0] * a + row[1] * b + row[2] * c;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{abs_diff_eq, assert_abs_diff_eq, relative_eq};

    /// The Radau IIA matrix from its closed form (Hairer & Wanner, Table IV.5.6).
    fn butcher() -> [[f64; 3]; 3] {
        let s6 = 6f64.sqrt();
        [
            [
                (88.0 - 7.0 * s6) / 360.0,
                (296.0 - 169.0 * s6) / 1800.0,
                (-2.0 + 3.0 * s6) / 225.0,
            ],
            [
                (296.0 + 169.0 * s6) / 1800.0,
                (88.0 + 7.0 * s6) / 360.0,
                (-2.0 - 3.0 * s6) / 225.0,
            ],
            [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0],
        ]
    }

    fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
        let mut c = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    #[test]
    fn constants_match_their_closed_forms() {
        let s6 = 6f64.sqrt();
        // Each constant is the correctly rounded value; 4 ulp leave room for the libm cbrt/sqrt.
        let close =
            |a: f64, b: f64| relative_eq!(a, b, epsilon = 0.0, max_relative = 4.0 * f64::EPSILON);
        assert!(close(C1, (4.0 - s6) / 10.0) && close(C2, (4.0 + s6) / 10.0));
        let (c81, c9) = (81f64.cbrt(), 9f64.cbrt());
        let u1 = (6.0 + c81 - c9) / 30.0;
        let a = (12.0 - c81 + c9) / 60.0;
        let b = (c81 + c9) * 3f64.sqrt() / 60.0;
        assert!(close(GAMMA, 1.0 / u1));
        assert!(close(ALPHA, a / (a * a + b * b)) && close(BETA, b / (a * a + b * b)));
        assert!(close(D[0], -(13.0 + 7.0 * s6) / 3.0) && close(D[1], (-13.0 + 7.0 * s6) / 3.0));
    }

    #[test]
    fn transformation_block_diagonalises_the_inverse_butcher_matrix() {
        // T⁻¹A⁻¹T = Λ  ⇔  T = A·T·Λ, checked without inverting A.
        let a = butcher();
        let lambda = [[GAMMA, 0.0, 0.0], [0.0, ALPHA, -BETA], [0.0, BETA, ALPHA]];
        let lhs = T;
        let rhs = mul(&mul(&a, &T), &lambda);
        let id = mul(&T, &T_INV);
        for i in 0..3 {
            for j in 0..3 {
                // The published 20-digit values agree to round-off (entries are O(1)).
                assert!(
                    abs_diff_eq!(lhs[i][j], rhs[i][j], epsilon = 1e-14),
                    "{i} {j}"
                );
                let e = if i == j { 1.0 } else { 0.0 };
                assert_abs_diff_eq!(id[i][j], e, epsilon = 1e-14);
            }
        }
    }

    #[test]
    fn error_weights_annihilate_quadratics() {
        // err ∝ f(0) + Σ_j (dᵀA)_j f(c_j) must vanish for f = 1, t, t² (an O(h⁴) estimate) and
        // not for t³.
        let a = butcher();
        let w: Vec<f64> = (0..3)
            .map(|j| (0..3).map(|i| D[i] * a[i][j]).sum())
            .collect();
        let moment = |k: i32| -> f64 {
            let f0 = if k == 0 { 1.0 } else { 0.0 };
            f0 + (0..3).map(|j| w[j] * C[j].powi(k)).sum::<f64>()
        };
        for k in 0..3 {
            assert!(
                abs_diff_eq!(moment(k), 0.0, epsilon = 1e-13),
                "degree {k}: {}",
                moment(k)
            );
        }
        assert!(moment(3).abs() > 1e-3);
        // Collocation: A c^{k−1} = c^k / k for k ≤ 3 (stage order 3).
        for k in 1..=3 {
            for i in 0..3 {
                let s: f64 = (0..3).map(|j| a[i][j] * C[j].powi(k - 1)).sum();
                assert_abs_diff_eq!(s, C[i].powi(k) / k as f64, epsilon = 1e-15);
            }
        }
    }
}
