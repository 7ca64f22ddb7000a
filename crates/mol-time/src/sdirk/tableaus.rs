//! The registered tableaus. Every test of the SDIRK engine loops over [`all_tableaus`], so a
//! tableau listed there is checked (order conditions, stability, convergence orders, the stiff
//! benchmarks) the moment it is added.
//!
//! | name | stages | p(p̂) | stage order | γ | source |
//! |---|---|---|---|---|---|
//! | `sdirk4` | 5 | 4(3) | 1 | 1/4 | Hairer & Wanner, *Solving ODEs II*, §IV.6, Table 6.5 |
//! | `esdirk436l2sa` | 6 (explicit first) | 4(3) | 2 | 1/4 | Kennedy & Carpenter 2016, Table 16 |
//! | `esdirk324l2sa` | 4 (explicit first) | 3(2) | 2 | 0.4358665… | Kennedy & Carpenter 2016 (closed forms in γ) |
//!
//! All three are stiffly accurate and L-stable.

use super::{SdirkTableau, TableauData, TableauError};

/// The registry: every tableau constructor's result, in a fixed order. A test asserts that
/// every entry is `Ok`, so a typo in the data cannot silently drop a tableau.
pub fn tableau_registry() -> Vec<Result<SdirkTableau, TableauError>> {
    vec![sdirk4(), esdirk436l2sa(), esdirk324l2sa()]
}

/// Every registered tableau that passes the checks of [`SdirkTableau::new`] (all of them; see
/// [`tableau_registry`]).
pub fn all_tableaus() -> Vec<SdirkTableau> {
    tableau_registry()
        .into_iter()
        .filter_map(Result::ok)
        .collect()
}

/// The 5-stage, L-stable, stiffly accurate SDIRK method of order 4 with an embedded method of
/// order 3 and `γ = 1/4` (Hairer & Wanner, *Solving ODEs II*, 2nd ed., §IV.6, Table 6.5, eq.
/// (6.16); the method of their code SDIRK4). All coefficients are the book's rationals.
pub fn sdirk4() -> Result<SdirkTableau, TableauError> {
    SdirkTableau::new(sdirk4_data())
}

/// The data of [`sdirk4`].
pub(super) fn sdirk4_data() -> TableauData {
    let a = vec![
        vec![0.25, 0.0, 0.0, 0.0, 0.0],
        vec![0.5, 0.25, 0.0, 0.0, 0.0],
        vec![17.0 / 50.0, -1.0 / 25.0, 0.25, 0.0, 0.0],
        vec![371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.25, 0.0],
        vec![25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25],
    ];
    TableauData {
        name: "sdirk4",
        citation: "E. Hairer, G. Wanner, Solving Ordinary Differential Equations II, 2nd ed., \
                   Springer 1996, Section IV.6, Table 6.5 (eq. 6.16)",
        b: a[4].clone(),
        a,
        b_hat: vec![59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0],
        c: vec![0.25, 0.75, 11.0 / 20.0, 0.5, 1.0],
        order: 4,
        embedded_order: 3,
        stiffly_accurate: true,
        l_stable: true,
    }
}

/// Kennedy & Carpenter's ESDIRK4(3)6L\[2\]SA: six stages with an explicit first one, order 4,
/// embedded order 3, stage order 2, `γ = 1/4`, L-stable and stiffly accurate (C. A. Kennedy,
/// M. H. Carpenter, *Diagonally Implicit Runge–Kutta Methods for Ordinary Differential
/// Equations. A Review*, NASA/TM–2016–219173, §6.4, Table 16). `A` and `b` are the paper's
/// closed forms in `√2`, with `a_i1 = c_i − Σ_{j>1} a_ij`; `b̂` are the paper's 13-digit
/// rationals.
pub fn esdirk436l2sa() -> Result<SdirkTableau, TableauError> {
    SdirkTableau::new(esdirk436l2sa_data())
}

/// The data of [`esdirk436l2sa`].
pub(super) fn esdirk436l2sa_data() -> TableauData {
    let r2 = 2f64.sqrt();
    let g = 0.25;
    let c = vec![0.0, 0.5, (2.0 - r2) / 4.0, 5.0 / 8.0, 26.0 / 25.0, 1.0];
    let b = vec![
        (1181.0 - 987.0 * r2) / 13782.0,
        (1181.0 - 987.0 * r2) / 13782.0,
        47.0 * (-267.0 + 1783.0 * r2) / 273343.0,
        -16.0 * (-22922.0 + 3525.0 * r2) / 571953.0,
        -15625.0 * (97.0 + 376.0 * r2) / 90749876.0,
        g,
    ];
    // Columns 2.. of the rows 2..5; the first column follows from the row sums.
    let tails: [Vec<f64>; 4] = [
        vec![g],
        vec![(1.0 - r2) / 8.0, g],
        vec![(5.0 - 7.0 * r2) / 64.0, 7.0 * (1.0 + r2) / 32.0, g],
        vec![
            -(13796.0 + 54539.0 * r2) / 125000.0,
            (506605.0 + 132109.0 * r2) / 437500.0,
            166.0 * (-97.0 + 376.0 * r2) / 109375.0,
            g,
        ],
    ];
    let mut a = vec![vec![0.0; 6]];
    for (i, tail) in tails.iter().enumerate() {
        let mut row = vec![0.0; 6];
        row[1..=tail.len()].copy_from_slice(tail);
        row[0] = c[i + 1] - tail.iter().sum::<f64>();
        a.push(row);
    }
    a.push(b.clone());
    TableauData {
        name: "esdirk436l2sa",
        citation: "C. A. Kennedy, M. H. Carpenter, Diagonally implicit Runge-Kutta methods for \
                   ordinary differential equations. A review, NASA/TM-2016-219173, Table 16 \
                   (ESDIRK4(3)6L[2]SA)",
        a,
        b,
        b_hat: vec![
            -480923228411.0 / 4982971448372.0,
            -480923228411.0 / 4982971448372.0,
            6709447293961.0 / 12833189095359.0,
            3513175791894.0 / 6748737351361.0,
            -498863281070.0 / 6042575550617.0,
            2077005547802.0 / 8945017530137.0,
        ],
        c,
        order: 4,
        embedded_order: 3,
        stiffly_accurate: true,
        l_stable: true,
    }
}

/// Kennedy & Carpenter's ESDIRK3(2)4L\[2\]SA: four stages with an explicit first one, order 3,
/// embedded order 2, stage order 2, L-stable and stiffly accurate (NASA/TM–2016–219173, the
/// four-stage third-order ESDIRK with `c₃ = 3/5`). `γ` is the root near 0.4359 of `6γ³ − 18γ² + 9γ − 1 = 0` (L-stability), `c₃ = 3/5`,
/// and the remaining coefficients follow from the paper's closed forms in `γ` and `c₃`:
/// `a₃₂ = c₃(c₃ − 2γ)/(4γ)`, `b₂ = (−2 + 3c₃ + 6γ(1 − c₃))/(12γ(c₃ − 2γ))`,
/// `b₃ = (1 − 6γ + 6γ²)/(3c₃(c₃ − 2γ))`, `b₁ = 1 − γ − b₂ − b₃`. `b̂` are the paper's
/// 40-digit decimals.
// The published digits are kept verbatim (for comparison with the paper); they round to f64.
#[allow(clippy::excessive_precision)]
pub fn esdirk324l2sa() -> Result<SdirkTableau, TableauError> {
    let g = 0.435_866_521_508_458_999_416_019_451_193_556_842_529_3;
    let c3 = 0.6;
    let a32 = c3 * (c3 - 2.0 * g) / (4.0 * g);
    let b2 = (-2.0 + 3.0 * c3 + 6.0 * g * (1.0 - c3)) / (12.0 * g * (c3 - 2.0 * g));
    let b3 = (1.0 - 6.0 * g + 6.0 * g * g) / (3.0 * c3 * (c3 - 2.0 * g));
    let b = vec![1.0 - g - b2 - b3, b2, b3, g];
    SdirkTableau::new(TableauData {
        name: "esdirk324l2sa",
        citation: "C. A. Kennedy, M. H. Carpenter, Diagonally implicit Runge-Kutta methods for \
                   ordinary differential equations. A review, NASA/TM-2016-219173 \
                   (ESDIRK3(2)4L[2]SA)",
        a: vec![
            vec![0.0; 4],
            vec![g, g, 0.0, 0.0],
            vec![c3 - a32 - g, a32, g, 0.0],
            b.clone(),
        ],
        b,
        b_hat: vec![
            0.108_896_617_615_864_454_156_130_738_070_496_082_182_4,
            -0.915_325_811_870_712_753_481_638_097_816_818_345_499_1,
            1.271_273_597_302_152_167_844_715_894_135_642_876_535,
            0.535_155_596_952_696_131_480_791_465_610_679_386_781_3,
        ],
        c: vec![0.0, 2.0 * g, c3, 1.0],
        order: 3,
        embedded_order: 2,
        stiffly_accurate: true,
        l_stable: true,
    })
}
