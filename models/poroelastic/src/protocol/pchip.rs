//! Monotone piecewise cubic Hermite interpolation (PCHIP) of knots `(t_k, f_k)`.
//!
//! On `[t_k, t_{k+1}]`, with `h_k = t_{k+1} − t_k`, `δ_k = (f_{k+1} − f_k)/h_k` and
//! `s = (t − t_k)/h_k`, the interpolant is the cubic Hermite polynomial
//!
//! ```text
//!     p(t) = f_k H00(s) + h_k d_k H10(s) + f_{k+1} H01(s) + h_k d_{k+1} H11(s),
//!     H00 = 2s³ − 3s² + 1,  H10 = s³ − 2s² + s,  H01 = −2s³ + 3s²,  H11 = s³ − s²,
//! ```
//!
//! exact at the knots and continuously differentiable. The slopes `d_k` are those of
//! Fritsch & Butland (1984), the weighted harmonic mean of the adjacent secants,
//!
//! ```text
//!     d_k = 0                                   if δ_{k−1} δ_k ≤ 0,
//!     d_k = (w1 + w2) / (w1/δ_{k−1} + w2/δ_k),  w1 = 2h_k + h_{k−1},  w2 = h_k + 2h_{k−1},
//! ```
//!
//! and at the two ends the one-sided three-point slope, set to 0 if its sign differs from the
//! end secant's and limited to 3δ where the data change direction. These slopes satisfy the
//! sufficient condition of Fritsch & Carlson, "Monotone piecewise cubic interpolation", SIAM
//! J. Numer. Anal. 17 (1980) 238–246 (0 ≤ d_k/δ ≤ 3 on each interval), so the interpolant is
//! monotone wherever the data are: it never overshoots a knot value, and its extremes are
//! knot values. (The same slopes as MATLAB's `pchip`; Moler, *Numerical Computing with
//! MATLAB* (2004) §3.4.) With two knots it is the straight line. Before the first knot the
//! first value is held, beyond the last the last value (derivative 0).

/// A monotone piecewise cubic through increasing knots; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct MonotoneCubic {
    t: Vec<f64>,
    f: Vec<f64>,
    d: Vec<f64>,
}

impl MonotoneCubic {
    /// The interpolant of `(t_k, f_k)`: at least two knots, `t` strictly increasing, all
    /// finite (checked by the caller, e.g. [`super::table::parse_table`]; `None` otherwise).
    pub fn new(t: Vec<f64>, f: Vec<f64>) -> Option<Self> {
        let valid = t.len() == f.len()
            && t.len() >= 2
            && t.iter().chain(&f).all(|v| v.is_finite())
            && t.windows(2).all(|w| w[1] > w[0]);
        if !valid {
            return None;
        }
        let d = slopes(&t, &f);
        Some(Self { t, f, d })
    }

    /// The knot times.
    pub fn knots(&self) -> &[f64] {
        &self.t
    }

    /// The knot values.
    pub fn values(&self) -> &[f64] {
        &self.f
    }

    /// The smallest and largest knot value (the interpolant's range).
    pub fn range(&self) -> (f64, f64) {
        self.f
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            })
    }

    /// p(t) and p'(t).
    pub fn evaluate(&self, t: f64) -> (f64, f64) {
        let last = self.t.len() - 1;
        if t <= self.t[0] {
            return (self.f[0], 0.0);
        }
        if t >= self.t[last] {
            return (self.f[last], 0.0);
        }
        // The interval [t_k, t_{k+1}) containing t.
        let k = self.t.partition_point(|&x| x <= t) - 1;
        let h = self.t[k + 1] - self.t[k];
        let s = (t - self.t[k]) / h;
        let (f0, f1, d0, d1) = (self.f[k], self.f[k + 1], self.d[k], self.d[k + 1]);
        let s2 = s * s;
        let s3 = s2 * s;
        let value = f0 * (2.0 * s3 - 3.0 * s2 + 1.0)
            + h * d0 * (s3 - 2.0 * s2 + s)
            + f1 * (-2.0 * s3 + 3.0 * s2)
            + h * d1 * (s3 - s2);
        let rate = (f0 - f1) * (6.0 * s2 - 6.0 * s) / h
            + d0 * (3.0 * s2 - 4.0 * s + 1.0)
            + d1 * (3.0 * s2 - 2.0 * s);
        (value, rate)
    }
}

/// The Fritsch–Butland slopes with shape-preserving ends (module documentation).
fn slopes(t: &[f64], f: &[f64]) -> Vec<f64> {
    let n = t.len();
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|k| (f[k + 1] - f[k]) / h[k]).collect();
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (a, b) = (delta[k - 1], delta[k]);
        if a * b > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            d[k] = (w1 + w2) / (w1 / a + w2 / b);
        }
    }
    d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
    d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    d
}

/// The three-point slope at an end, with `h0`, `delta0` the end interval and `h1`, `delta1`
/// its neighbour, made shape-preserving.
fn end_slope(h0: f64, h1: f64, delta0: f64, delta1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * delta0 - h0 * delta1) / (h0 + h1);
    if d * delta0 <= 0.0 {
        0.0
    } else if delta0 * delta1 < 0.0 && d.abs() > 3.0 * delta0.abs() {
        3.0 * delta0
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_at_knots_monotone_between_and_held_beyond() {
        // Data with a flat stretch and a sharp rise: a natural cubic spline overshoots here.
        let t = vec![0.0, 1.0, 2.0, 2.5, 4.0, 6.0];
        let f = vec![0.0, 0.1, 0.1, 0.9, 1.0, 0.4];
        let p = MonotoneCubic::new(t.clone(), f.clone()).unwrap();
        for (tk, fk) in t.iter().zip(&f) {
            assert_eq!(p.evaluate(*tk).0, *fk);
        }
        for k in 0..t.len() - 1 {
            let (lo, hi) = (f[k].min(f[k + 1]), f[k].max(f[k + 1]));
            let mut previous = f[k];
            for i in 1..=200 {
                let s = t[k] + (t[k + 1] - t[k]) * i as f64 / 200.0;
                let (v, rate) = p.evaluate(s);
                assert!(v >= lo - 1e-15 && v <= hi + 1e-15, "{s}: {v}");
                // Monotone in the direction of the data on every interval.
                assert!((v - previous) * (f[k + 1] - f[k]) >= -1e-15, "{s}");
                assert!(rate * (f[k + 1] - f[k]) >= -1e-12, "{s}: rate {rate}");
                previous = v;
            }
        }
        // The flat stretch stays flat: both slopes are 0 there.
        assert_eq!(p.evaluate(1.5), (0.1, 0.0));
        assert_eq!(p.evaluate(10.0), (0.4, 0.0));
        assert_eq!(p.evaluate(-1.0), (0.0, 0.0));
    }

    #[test]
    fn reproduces_a_straight_line_and_its_derivative() {
        // Collinear data have equal secants, so every slope is that secant: p is the line.
        let t = vec![0.0, 0.3, 1.0, 1.2];
        let f: Vec<f64> = t.iter().map(|x| 2.0 - 0.5 * x).collect();
        let p = MonotoneCubic::new(t, f).unwrap();
        for s in [0.1, 0.5, 0.77, 1.1] {
            let (v, rate) = p.evaluate(s);
            assert!((v - (2.0 - 0.5 * s)).abs() < 1e-15);
            assert!((rate + 0.5).abs() < 1e-14);
        }
    }

    #[test]
    fn derivative_matches_finite_differences() {
        let t = vec![0.0, 0.5, 1.5, 2.0, 3.0];
        let f = vec![0.0, 0.2, 0.25, 0.6, 0.7];
        let p = MonotoneCubic::new(t, f).unwrap();
        let h = 1e-6;
        for s in [0.2, 0.9, 1.7, 2.4, 2.9] {
            let fd = (p.evaluate(s + h).0 - p.evaluate(s - h).0) / (2.0 * h);
            assert!((fd - p.evaluate(s).1).abs() < 1e-8, "{s}");
        }
    }

    #[test]
    fn refuses_bad_knots() {
        assert!(MonotoneCubic::new(vec![0.0], vec![1.0]).is_none());
        assert!(MonotoneCubic::new(vec![0.0, 0.0], vec![1.0, 2.0]).is_none());
        assert!(MonotoneCubic::new(vec![0.0, f64::NAN], vec![1.0, 2.0]).is_none());
    }
}
