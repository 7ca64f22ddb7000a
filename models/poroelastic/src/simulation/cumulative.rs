//! Running integrals `I(ξ) = ∫₀^ξ g(ξ') dξ'` of a function of an interpolated field, and their
//! inverse.
//!
//! The table holds `I` at `M + 1` equispaced points (composite Simpson on each sub-interval,
//! error `O(M⁻⁴)`); between table points `I` is completed by 3-point Gauss–Legendre on the
//! partial interval (exact for quintics), so that `I` can be evaluated anywhere to about the
//! accuracy of the table. The inverse `ξ(I)` (for monotone `I`) is found by locating the interval
//! and a few Newton steps with `I' = g`.

/// `I(ξ)` tabulated for an integrand `g`.
pub struct Cumulative<G: Fn(f64) -> f64> {
    g: G,
    step: f64,
    table: Vec<f64>,
}

const GAUSS_NODES: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
const GAUSS_WEIGHTS: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];

impl<G: Fn(f64) -> f64> Cumulative<G> {
    /// Tabulates `∫₀^ξ g` on `intervals` equal sub-intervals of [0, 1].
    pub fn new(g: G, intervals: usize) -> Self {
        let m = intervals.max(1);
        let step = 1.0 / m as f64;
        let mut table = Vec::with_capacity(m + 1);
        table.push(0.0);
        let mut left = g(0.0);
        let mut sum = 0.0;
        for j in 0..m {
            let a = j as f64 * step;
            let mid = g(a + 0.5 * step);
            let right = g(a + step);
            sum += step / 6.0 * (left + 4.0 * mid + right);
            table.push(sum);
            left = right;
        }
        Self { g, step, table }
    }

    /// `∫₀¹ g`.
    pub fn total(&self) -> f64 {
        self.table[self.table.len() - 1]
    }

    fn partial(&self, from: f64, to: f64) -> f64 {
        let half = 0.5 * (to - from);
        let centre = 0.5 * (to + from);
        GAUSS_NODES
            .iter()
            .zip(GAUSS_WEIGHTS)
            .map(|(&z, w)| w * (self.g)(centre + half * z))
            .sum::<f64>()
            * half
    }

    fn interval(&self, xi: f64) -> usize {
        ((xi / self.step).floor().max(0.0) as usize).min(self.table.len() - 2)
    }

    /// `I(ξ)` for `ξ ∈ [0, 1]`.
    pub fn value(&self, xi: f64) -> f64 {
        let xi = xi.clamp(0.0, 1.0);
        let j = self.interval(xi);
        self.table[j] + self.partial(j as f64 * self.step, xi)
    }

    /// The `ξ` with `I(ξ) = target`, for `g > 0` (monotone `I`); clamped to [0, 1].
    pub fn inverse(&self, target: f64) -> f64 {
        if target <= 0.0 {
            return 0.0;
        }
        if target >= self.total() {
            return 1.0;
        }
        let j = self
            .table
            .partition_point(|&v| v <= target)
            .saturating_sub(1);
        let j = j.min(self.table.len() - 2);
        let (a, b) = (j as f64 * self.step, (j + 1) as f64 * self.step);
        let span = self.table[j + 1] - self.table[j];
        let mut xi = if span > 0.0 {
            a + (target - self.table[j]) / span * self.step
        } else {
            a
        };
        for _ in 0..8 {
            let residual = self.table[j] + self.partial(a, xi) - target;
            let slope = (self.g)(xi);
            if !(slope > 0.0) {
                break;
            }
            let next = (xi - residual / slope).clamp(a, b);
            let done = (next - xi).abs() <= 1e-15;
            xi = next;
            if done {
                break;
            }
        }
        xi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_and_inverts_a_smooth_positive_function() {
        // g = 1 + 0.5 cos(3ξ): I(ξ) = ξ + sin(3ξ)/6.
        let c = Cumulative::new(|x: f64| 1.0 + 0.5 * (3.0 * x).cos(), 200);
        let exact = |x: f64| x + (3.0 * x).sin() / 6.0;
        for &x in &[0.0, 0.123, 0.5, 0.77, 1.0] {
            // Simpson with step 5e-3: error ≤ step⁴/180·max|g''''| = 40.5/180·6.25e-10 ≈ 1.4e-10.
            assert!((c.value(x) - exact(x)).abs() < 2e-10);
            assert!((c.inverse(exact(x)) - x).abs() < 1e-9);
        }
    }
}
