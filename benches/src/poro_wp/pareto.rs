//! Pareto fronts of measured points: a point is on the front when no other point is both at
//! most as slow and strictly more accurate (RMS relative error of φ(a, t)). Sorting by time and
//! keeping each point more accurate than every faster one gives the front in `O(n log n)`; read
//! at an error level `E`, the front's first point with `error ≤ E` is the cheapest
//! configuration measured to reach `E`.

use crate::wp_csv::WpRecord;

/// The Pareto front of `points` by (`seconds_median`, `error_rms`), fastest first.
pub fn front(points: &[WpRecord]) -> Vec<WpRecord> {
    front_by(points, |r| r.error_rms)
}

/// The Pareto front of `points` by (`seconds_median`, `error(point)`), fastest first; points
/// with a non-finite error or time are ignored.
pub fn front_by(points: &[WpRecord], error: impl Fn(&WpRecord) -> f64) -> Vec<WpRecord> {
    let mut sorted: Vec<&WpRecord> = points
        .iter()
        .filter(|r| error(r).is_finite() && r.seconds_median.is_finite())
        .collect();
    sorted.sort_by(|a, b| {
        a.seconds_median
            .total_cmp(&b.seconds_median)
            .then(error(a).total_cmp(&error(b)))
    });
    let mut best = f64::INFINITY;
    let mut out = Vec::new();
    for r in sorted {
        if error(r) < best {
            best = error(r);
            out.push(r.clone());
        }
    }
    out
}

/// The cheapest point of `front` (fastest first) with `error_rms ≤ level`.
pub fn cheapest_at(front: &[WpRecord], level: f64) -> Option<&WpRecord> {
    front.iter().find(|r| r.error_rms <= level)
}

/// The time to reach `level` on a front (fastest first), interpolated linearly in
/// (log error, log time) between the two front points that bracket it; `None` when the front
/// does not reach `level`; the first point's time when it is already below.
pub fn time_to_reach(front: &[WpRecord], level: f64) -> Option<f64> {
    let first = front.first()?;
    if first.error_rms <= level {
        return Some(first.seconds_median);
    }
    front.windows(2).find_map(|w| {
        let (a, b) = (&w[0], &w[1]);
        if !(a.error_rms > level && b.error_rms <= level) {
            return None;
        }
        let s = (level.ln() - a.error_rms.ln()) / (b.error_rms.ln() - a.error_rms.ln());
        let (ta, tb) = (a.seconds_median.ln(), b.seconds_median.ln());
        Some((ta + s * (tb - ta)).exp())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn point(seconds: f64, error: f64) -> WpRecord {
        WpRecord {
            case: "c".into(),
            method: "m".into(),
            discretisation: "d".into(),
            n: 1,
            rtol: 1e-6,
            atol: 1e-8,
            error_rms: error,
            error_max: error,
            seconds_median: seconds,
            runs: 5,
            steps: 0,
            rhs_evals: 0,
            jacobian_evals: 0,
            factorizations: 0,
        }
    }

    #[test]
    fn dominated_points_are_dropped_and_levels_are_read_off() {
        let points = [
            point(1.0, 1e-4),
            point(2.0, 1e-3), // slower and less accurate than the first: dominated
            point(3.0, 1e-6),
            point(0.5, 1e-2),
            point(4.0, 1e-6), // as accurate as a faster one: dominated
        ];
        let f = front(&points);
        let pairs: Vec<(f64, f64)> = f.iter().map(|r| (r.seconds_median, r.error_rms)).collect();
        assert_eq!(pairs, vec![(0.5, 1e-2), (1.0, 1e-4), (3.0, 1e-6)]);
        assert_eq!(cheapest_at(&f, 1e-5).map(|r| r.seconds_median), Some(3.0));
        assert!(cheapest_at(&f, 1e-7).is_none());
        // 1e-5 is halfway between 1e-4 and 1e-6 in log error: time √(1·3).
        let t = time_to_reach(&f, 1e-5).unwrap();
        assert_abs_diff_eq!(t, 3f64.sqrt(), epsilon = 1e-12);
    }
}
