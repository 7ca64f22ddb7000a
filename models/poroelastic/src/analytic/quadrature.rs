//! Globally adaptive Gauss–Kronrod (7, 15) quadrature on a finite interval.
//!
//! Each subinterval is integrated with the 15-point Kronrod rule (exact for polynomials of
//! degree 22); the difference to the embedded 7-point Gauss rule (degree 13), scaled as in
//! QUADPACK's qk15 (the Kronrod value is far more accurate than the Gauss one once the two
//! agree), is its error estimate. The subinterval with the largest estimate is bisected
//! until the summed estimate is below max(abs_tol, rel_tol·|integral|). Tolerances below
//! about ε ∫|f| cannot be met (rounding) and end in [`PoroError::NotConverged`]. Nodes and weights: Kronrod (1965) as
//! tabulated in QUADPACK (Piessens et al. 1983).

use crate::error::PoroError;

/// Kronrod abscissae on [−1, 1] (positive half; odd indices are the Gauss nodes).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for the nodes XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Maximum number of subintervals before giving up.
const MAX_SUBINTERVALS: usize = 20_000;

/// Tolerances and the initial uniform partition for [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadratureOptions {
    /// Absolute tolerance on the integral.
    pub abs_tol: f64,
    /// Relative tolerance on the integral.
    pub rel_tol: f64,
    /// Number of equal pieces to start from (≥ 1); use about one per oscillation.
    pub initial_pieces: usize,
}

impl Default for QuadratureOptions {
    fn default() -> Self {
        Self {
            abs_tol: 1e-15,
            rel_tol: 1e-13,
            initial_pieces: 1,
        }
    }
}

struct Piece {
    a: f64,
    b: f64,
    value: f64,
    error: f64,
}

fn kronrod<F: Fn(f64) -> f64>(f: &F, a: f64, b: f64) -> Piece {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let mut values = [0.0; 15];
    values[7] = f(centre);
    for i in 0..7 {
        let dx = half * XGK[i];
        values[i] = f(centre - dx);
        values[14 - i] = f(centre + dx);
    }
    let mut k = WGK[7] * values[7];
    let mut g = WG[3] * values[7];
    for i in 0..7 {
        let pair = values[i] + values[14 - i];
        k += WGK[i] * pair;
        if i % 2 == 1 {
            g += WG[i / 2] * pair;
        }
    }
    // QUADPACK's scaling of |K − G| (Piessens et al. 1983, qk15): with
    // resasc = ∫|f − mean|, error = resasc · min(1, (200 |K − G| / resasc)^{3/2}).
    let mean = 0.5 * k;
    let mut resasc = WGK[7] * (values[7] - mean).abs();
    for i in 0..7 {
        resasc += WGK[i] * ((values[i] - mean).abs() + (values[14 - i] - mean).abs());
    }
    let raw = ((k - g) * half).abs();
    let resasc = resasc * half.abs();
    let error = if resasc > 0.0 && raw > 0.0 {
        resasc * (200.0 * raw / resasc).powf(1.5).min(1.0)
    } else {
        raw
    };
    Piece {
        a,
        b,
        value: k * half,
        error,
    }
}

/// ∫ₐᵇ f(x) dx by globally adaptive Gauss–Kronrod (7, 15), starting from
/// `options.initial_pieces` equal pieces.
pub fn integrate<F: Fn(f64) -> f64>(
    f: F,
    a: f64,
    b: f64,
    options: QuadratureOptions,
) -> Result<f64, PoroError> {
    let n0 = options.initial_pieces.max(1);
    let width = (b - a) / n0 as f64;
    let breaks: Vec<f64> = (0..=n0)
        .map(|i| if i == n0 { b } else { a + width * i as f64 })
        .collect();
    integrate_from(f, &breaks, options)
}

/// ∫ f over `[breaks[0], breaks[last]]`, starting from the pieces between consecutive
/// (increasing) break points, e.g. a geometric grading towards a boundary layer that a
/// uniform start would miss (`options.initial_pieces` is ignored).
pub fn integrate_from<F: Fn(f64) -> f64>(
    f: F,
    breaks: &[f64],
    options: QuadratureOptions,
) -> Result<f64, PoroError> {
    let mut pieces: Vec<Piece> = breaks
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| kronrod(&f, w[0], w[1]))
        .collect();
    if pieces.is_empty() {
        return Ok(0.0);
    }
    loop {
        let value: f64 = pieces.iter().map(|p| p.value).sum();
        let error: f64 = pieces.iter().map(|p| p.error).sum();
        if !value.is_finite() {
            return Err(PoroError::NotConverged {
                what: "adaptive quadrature (non-finite integrand)",
                tolerance: options.abs_tol,
                limit: pieces.len(),
                unit: "subintervals",
            });
        }
        if error <= options.abs_tol.max(options.rel_tol * value.abs()) {
            return Ok(value);
        }
        if pieces.len() >= MAX_SUBINTERVALS {
            return Err(PoroError::NotConverged {
                what: "adaptive quadrature",
                tolerance: options.abs_tol.max(options.rel_tol * value.abs()),
                limit: MAX_SUBINTERVALS,
                unit: "subintervals",
            });
        }
        let (worst, _) = pieces
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (i, p)| {
                if p.error > best.1 {
                    (i, p.error)
                } else {
                    best
                }
            });
        let p = pieces.swap_remove(worst);
        let mid = 0.5 * (p.a + p.b);
        pieces.push(kronrod(&f, p.a, mid));
        pieces.push(kronrod(&f, mid, p.b));
    }
}
