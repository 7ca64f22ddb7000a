//! Butcher tableaus of (E)SDIRK methods as checked data.
//!
//! An `s`-stage singly diagonally implicit Runge–Kutta method with an embedded pair is given by
//!
//! ```text
//!     c₁ │ γ                        (or 0 for an explicit first stage: ESDIRK)
//!     c₂ │ a₂₁  γ
//!      ⋮ │  ⋮        ⋱
//!     c_s│ a_s1  …  a_s,s−1  γ
//!     ───┼──────────────────────
//!        │ b₁   …           b_s     (order p)
//!        │ b̂₁   …           b̂_s     (embedded order p̂)
//! ```
//!
//! [`SdirkTableau::new`] checks what the engine relies on: `A` lower triangular with the
//! constant diagonal `γ > 0` (except an explicit first row, `a₁₁ = 0`), row sums `Σ_j a_ij = c_i`,
//! `Σ b_j = 1`, `Σ b̂_j = 1`, `b ≠ b̂` (otherwise there is no error estimate), "stiffly accurate"
//! declared exactly when the last row of `A` equals `b`, and "L-stable" declared only if the
//! stability function `R(z) = 1 + z bᵀ(I − zA)⁻¹𝟙` vanishes at infinity. The stage order `q`
//! (largest `q` with `Σ_j a_ij c_j^{k−1} = c_i^k / k` for `k ≤ q` and every row) is derived, not
//! declared; it governs the order reduction on stiff problems (Prothero & Robinson 1974;
//! Hairer & Wanner, *Solving ODEs II*, §IV.15).
//!
//! Adding a method is data only: build it with [`SdirkTableau::new`] and, to have every test run
//! on it, list it in [`all_tableaus`](crate::sdirk::all_tableaus) (see `docs/sdirk-tableaus.md`).
//!
//! ```
//! use mol_core::{OdeSystem, StateRefused};
//! use mol_time::sdirk::{Sdirk, SdirkOptions, SdirkTableau, TableauData};
//! use mol_time::{Options, OutputSpec};
//!
//! // Alexander's 2-stage, L-stable, stiffly accurate SDIRK of order 2 (γ = 1 − √2/2),
//! // with backward Euler from the first stage, b̂ = (1, 0), as the order-1 embedding.
//! let g = 1.0 - 0.5 * 2f64.sqrt();
//! let tableau = SdirkTableau::new(TableauData {
//!     name: "alexander2",
//!     citation: "R. Alexander, SIAM J. Numer. Anal. 14 (1977) 1006–1021, eq. (2.3)",
//!     a: vec![vec![g, 0.0], vec![1.0 - g, g]],
//!     b: vec![1.0 - g, g],
//!     b_hat: vec![1.0, 0.0],
//!     c: vec![g, 1.0],
//!     order: 2,
//!     embedded_order: 1,
//!     stiffly_accurate: true,
//!     l_stable: true,
//! })
//! .unwrap();
//! assert_eq!(tableau.stage_order(), 1);
//!
//! struct Decay;
//! impl OdeSystem for Decay {
//!     fn dim(&self) -> usize { 1 }
//!     fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
//!         f[0] = -y[0];
//!         Ok(())
//!     }
//! }
//! let sdirk = SdirkOptions { tableau, ..SdirkOptions::default() };
//! let options = Options::with_tolerances(1e-6, 1e-9);
//! let mut stepper = Sdirk::new(&Decay, 0.0, &[1.0], &options, sdirk).unwrap();
//! let sol = mol_time::solve(&mut stepper, &Decay, 1.0, &OutputSpec::at(vec![1.0])).unwrap();
//! assert!((sol.y[0][0] - (-1f64).exp()).abs() < 1e-5);
//! ```

use faer::c64;
use thiserror::Error;

/// The raw coefficients and declared properties of a tableau, as published.
#[derive(Debug, Clone, PartialEq)]
pub struct TableauData {
    /// Short name, e.g. `"sdirk4"`; reported by [`Stepper::name`](crate::Stepper::name).
    pub name: &'static str,
    /// Where the coefficients come from (paper, table, equation).
    pub citation: &'static str,
    /// `A`, as `s` rows of length `s` (zeros above the diagonal).
    pub a: Vec<Vec<f64>>,
    /// Weights `b` of the method.
    pub b: Vec<f64>,
    /// Weights `b̂` of the embedded method.
    pub b_hat: Vec<f64>,
    /// Nodes `c`.
    pub c: Vec<f64>,
    /// Classical order `p` of `(A, b, c)`.
    pub order: usize,
    /// Classical order `p̂` of `(A, b̂, c)`.
    pub embedded_order: usize,
    /// Whether the last row of `A` equals `b` (checked).
    pub stiffly_accurate: bool,
    /// Whether the method is L-stable (checked: `R(∞) = 0`).
    pub l_stable: bool,
}

/// A tableau that violates one of the checks of [`SdirkTableau::new`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TableauError {
    /// A length inconsistent with the number of stages.
    #[error("tableau `{name}`: {what} has length {found}, expected {expected}")]
    Shape {
        /// The tableau's name.
        name: &'static str,
        /// Which coefficients (`a`, `b`, `b_hat`, `c`).
        what: &'static str,
        /// The length given.
        found: usize,
        /// The number of stages.
        expected: usize,
    },
    /// A NaN or infinite coefficient.
    #[error("tableau `{name}`: non-finite coefficient in {what}")]
    NonFinite {
        /// The tableau's name.
        name: &'static str,
        /// Which coefficients (`a`, `b`, `b_hat`, `c`).
        what: &'static str,
    },
    /// A nonzero entry above the diagonal.
    #[error("tableau `{name}`: a[{row}][{col}] = {value} above the diagonal")]
    NotLowerTriangular {
        /// The tableau's name.
        name: &'static str,
        /// Row of `A` (from 0).
        row: usize,
        /// Column of `A` (from 0).
        col: usize,
        /// The entry.
        value: f64,
    },
    /// A diagonal entry different from `γ` (only `a₁₁ = 0` may differ), or `γ ≤ 0`.
    #[error(
        "tableau `{name}`: a[{row}][{row}] = {value}, but the diagonal must be γ = {gamma} > 0"
    )]
    Diagonal {
        /// The tableau's name.
        name: &'static str,
        /// Row of `A` (from 0).
        row: usize,
        /// The entry.
        value: f64,
        /// The diagonal `γ` of the other implicit stages.
        gamma: f64,
    },
    /// `Σ_j a_ij ≠ c_i`.
    #[error("tableau `{name}`: row {row} of A sums to {sum}, but c[{row}] = {c}")]
    RowSum {
        /// The tableau's name.
        name: &'static str,
        /// Row of `A` (from 0).
        row: usize,
        /// The sum.
        sum: f64,
        /// The node `c_i`.
        c: f64,
    },
    /// `Σ b ≠ 1` or `Σ b̂ ≠ 1`.
    #[error("tableau `{name}`: the weights {what} sum to {sum}, not 1")]
    WeightSum {
        /// The tableau's name.
        name: &'static str,
        /// Which coefficients (`a`, `b`, `b_hat`, `c`).
        what: &'static str,
        /// The sum.
        sum: f64,
    },
    /// `b = b̂`: no error estimate.
    #[error("tableau `{name}`: b and b̂ coincide, so there is no error estimate")]
    NoEmbedding {
        /// The tableau's name.
        name: &'static str,
    },
    /// The declared stiff accuracy disagrees with the data.
    #[error("tableau `{name}`: declared stiffly accurate = {declared}, but the last row of A {relation} b")]
    StifflyAccurate {
        /// The tableau's name.
        name: &'static str,
        /// The declared property.
        declared: bool,
        /// How the last row of `A` relates to `b` (`equals` or `differs from`).
        relation: &'static str,
    },
    /// Declared L-stable, but `R(∞) ≠ 0`.
    #[error("tableau `{name}`: declared L-stable, but R(∞) = {r_infinity}")]
    NotLStable {
        /// The tableau's name.
        name: &'static str,
        /// `R(∞)`.
        r_infinity: f64,
    },
    /// An order of zero.
    #[error("tableau `{name}`: orders must be at least 1 (order {order}, embedded {embedded})")]
    Order {
        /// The tableau's name.
        name: &'static str,
        /// The declared order.
        order: usize,
        /// The declared embedded order.
        embedded: usize,
    },
}

/// A checked (E)SDIRK tableau with an embedded pair; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct SdirkTableau {
    data: TableauData,
    gamma: f64,
    explicit_first_stage: bool,
    stage_order: usize,
}

/// Absolute tolerance of the consistency checks, relative to the size of the coefficients
/// involved: published coefficients are rationals or 13+ significant digits, so their identities
/// hold to a few ulps of the largest term (coefficients reach ~10 in magnitude, e.g. SDIRK4's
/// 125/16), far below 1e-10.
fn tolerance(scale: f64) -> f64 {
    1e-10 * scale.max(1.0)
}

/// `Σ` and `Σ|·|` of a slice.
fn sum_and_scale(v: &[f64]) -> (f64, f64) {
    (v.iter().sum(), v.iter().map(|x| x.abs()).sum())
}

impl SdirkTableau {
    /// Checks `data` (see the module documentation) and derives `γ` and the stage order.
    pub fn new(data: TableauData) -> Result<Self, TableauError> {
        let name = data.name;
        let s = data.c.len();
        let shape = |what, found| TableauError::Shape {
            name,
            what,
            found,
            expected: s,
        };
        if s == 0 {
            return Err(shape("c", 0));
        }
        if data.a.len() != s {
            return Err(shape("A (rows)", data.a.len()));
        }
        if let Some(row) = data.a.iter().find(|r| r.len() != s) {
            return Err(shape("a row of A", row.len()));
        }
        if data.b.len() != s {
            return Err(shape("b", data.b.len()));
        }
        if data.b_hat.len() != s {
            return Err(shape("b_hat", data.b_hat.len()));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        for (what, ok) in [
            ("A", data.a.iter().all(|r| finite(r))),
            ("b", finite(&data.b)),
            ("b_hat", finite(&data.b_hat)),
            ("c", finite(&data.c)),
        ] {
            if !ok {
                return Err(TableauError::NonFinite { name, what });
            }
        }
        if data.order == 0 || data.embedded_order == 0 {
            return Err(TableauError::Order {
                name,
                order: data.order,
                embedded: data.embedded_order,
            });
        }
        let a = &data.a;
        for (row, r) in a.iter().enumerate() {
            if let Some(col) = (row + 1..s).find(|&j| r[j] != 0.0) {
                return Err(TableauError::NotLowerTriangular {
                    name,
                    row,
                    col,
                    value: r[col],
                });
            }
        }
        let gamma = a[s - 1][s - 1];
        let explicit_first_stage = s > 1 && a[0][0] == 0.0;
        for row in 0..s {
            let value = a[row][row];
            let allowed_zero = row == 0 && explicit_first_stage;
            if !(gamma > 0.0) || (!allowed_zero && (value - gamma).abs() > tolerance(gamma)) {
                return Err(TableauError::Diagonal {
                    name,
                    row,
                    value,
                    gamma,
                });
            }
        }
        for (row, r) in a.iter().enumerate() {
            let (sum, scale) = sum_and_scale(r);
            if (sum - data.c[row]).abs() > tolerance(scale) {
                return Err(TableauError::RowSum {
                    name,
                    row,
                    sum,
                    c: data.c[row],
                });
            }
        }
        for (what, w) in [("b", &data.b), ("b_hat", &data.b_hat)] {
            let (sum, scale) = sum_and_scale(w);
            if (sum - 1.0).abs() > tolerance(scale) {
                return Err(TableauError::WeightSum { name, what, sum });
            }
        }
        let (_, b_scale) = sum_and_scale(&data.b);
        if data
            .b
            .iter()
            .zip(&data.b_hat)
            .all(|(x, y)| (x - y).abs() <= tolerance(b_scale))
        {
            return Err(TableauError::NoEmbedding { name });
        }
        let last_row_is_b = a[s - 1]
            .iter()
            .zip(&data.b)
            .all(|(x, y)| (x - y).abs() <= tolerance(b_scale));
        if last_row_is_b != data.stiffly_accurate {
            return Err(TableauError::StifflyAccurate {
                name,
                declared: data.stiffly_accurate,
                relation: if last_row_is_b {
                    "equals"
                } else {
                    "differs from"
                },
            });
        }
        let tableau = Self::unchecked(data);
        if tableau.data.l_stable {
            let r_infinity = tableau.r_infinity();
            if r_infinity.abs() > 1e-8 {
                return Err(TableauError::NotLStable { name, r_infinity });
            }
        }
        Ok(tableau)
    }

    /// The tableau without the checks (`γ`, the first-stage kind and the stage order derived as
    /// in [`new`](Self::new)); only for data the tests have checked.
    pub(super) fn unchecked(data: TableauData) -> Self {
        let s = data.c.len();
        let gamma = data.a.last().and_then(|r| r.last()).copied().unwrap_or(0.0);
        let explicit_first_stage = s > 1 && data.a[0][0] == 0.0;
        let mut tableau = Self {
            data,
            gamma,
            explicit_first_stage,
            stage_order: 0,
        };
        tableau.stage_order = tableau.derive_stage_order();
        tableau
    }

    /// Largest `q ≤ p` with `Σ_j a_ij c_j^{k−1} = c_i^k / k` for all rows and `k ≤ q`.
    fn derive_stage_order(&self) -> usize {
        let (a, c) = (&self.data.a, &self.data.c);
        let holds = |k: i32| {
            a.iter().zip(c).all(|(row, &ci)| {
                let terms: Vec<f64> = row
                    .iter()
                    .zip(c)
                    .map(|(x, cj)| x * cj.powi(k - 1))
                    .collect();
                let (sum, scale) = sum_and_scale(&terms);
                (sum - ci.powi(k) / f64::from(k)).abs() <= tolerance(scale)
            })
        };
        (1..=self.data.order)
            .take_while(|&k| holds(k as i32))
            .count()
    }

    /// `R(∞)`, from `R(z)` at `z = −10¹⁰` (`R(z) − R(∞) = O(1/z)`).
    fn r_infinity(&self) -> f64 {
        self.stability_function(c64::new(-1e10, 0.0)).re
    }

    /// The stability function `R(z) = 1 + z bᵀ (I − zA)⁻¹ 𝟙`, by forward substitution.
    pub fn stability_function(&self, z: c64) -> c64 {
        let s = self.stages();
        let one = c64::new(1.0, 0.0);
        let mut stage = vec![one; s];
        for i in 0..s {
            let mut acc = one;
            for j in 0..i {
                acc += z * self.data.a[i][j] * stage[j];
            }
            stage[i] = acc / (one - z * self.data.a[i][i]);
        }
        let mut r = one;
        for j in 0..s {
            r += z * self.data.b[j] * stage[j];
        }
        r
    }

    /// Name, e.g. `"sdirk4"`.
    pub fn name(&self) -> &'static str {
        self.data.name
    }
    /// Source of the coefficients.
    pub fn citation(&self) -> &'static str {
        self.data.citation
    }
    /// Number of stages `s`.
    pub fn stages(&self) -> usize {
        self.data.c.len()
    }
    /// `a_ij`.
    pub fn a(&self, i: usize, j: usize) -> f64 {
        self.data.a[i][j]
    }
    /// Weights `b`.
    pub fn b(&self) -> &[f64] {
        &self.data.b
    }
    /// Embedded weights `b̂`.
    pub fn b_hat(&self) -> &[f64] {
        &self.data.b_hat
    }
    /// Nodes `c`.
    pub fn c(&self) -> &[f64] {
        &self.data.c
    }
    /// The diagonal `γ`.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    /// Order `p`.
    pub fn order(&self) -> usize {
        self.data.order
    }
    /// Order `p̂` of the embedded method.
    pub fn embedded_order(&self) -> usize {
        self.data.embedded_order
    }
    /// Stage order `q` (derived).
    pub fn stage_order(&self) -> usize {
        self.stage_order
    }
    /// Whether the last row of `A` is `b` (then `y_{n+1}` is the last stage).
    pub fn stiffly_accurate(&self) -> bool {
        self.data.stiffly_accurate
    }
    /// Whether the method is L-stable (`R(∞) = 0` checked).
    pub fn l_stable(&self) -> bool {
        self.data.l_stable
    }
    /// Whether `a₁₁ = 0` (ESDIRK): the first stage is `y_n` itself.
    pub fn explicit_first_stage(&self) -> bool {
        self.explicit_first_stage
    }
    /// The data the tableau was built from.
    pub fn data(&self) -> &TableauData {
        &self.data
    }
}
