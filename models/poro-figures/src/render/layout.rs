//! Geometry of a drawing: the canvas size, each axis's range, clipping of curves to the axes
//! and tick labels.
//!
//! Ranges and clipping work in axis space: `x` on a linear axis, `log10 x` on a logarithmic one
//! (where non-positive values are not drawn). A fitted range is the data's extent padded by 4 %
//! of its width on each side; an empty or single-valued extent is widened to a unit interval
//! (one decade on a log axis) around it. Curves are clipped to the range by Liang–Barsky
//! segment clipping, so a fixed range never draws outside the plotting area.

use crate::model::{Axis, Figure, Scale};

/// Width of one panel, pixels.
pub const PANEL_WIDTH: u32 = 560;
/// Height of one panel, pixels.
pub const PANEL_HEIGHT: u32 = 420;
/// Height of the figure title band, pixels.
pub const TITLE_HEIGHT: u32 = 44;
/// Height of a table row, pixels.
pub const ROW_HEIGHT: u32 = 28;
/// Margin around a table, pixels.
pub const TABLE_MARGIN: u32 = 20;

const PAD: f64 = 0.04;

/// Number of panel rows of `fig`.
pub fn panel_rows(fig: &Figure) -> usize {
    let columns = fig.columns.max(1);
    fig.panels.len().div_ceil(columns)
}

/// Canvas size of `fig` in pixels, given the table's width in pixels (0 without a table).
pub fn canvas_size(fig: &Figure, table_width: u32) -> (u32, u32) {
    canvas_size_scaled(fig, table_width, 1.0)
}

/// A length of `logical` pixels at scale `k`, in whole pixels.
pub fn scaled(logical: u32, k: f64) -> u32 {
    (f64::from(logical) * k).round() as u32
}

/// Canvas size of `fig` in pixels at scale `k` (every length of the layout times `k`), given
/// the table's width in pixels at that scale (0 without a table).
pub fn canvas_size_scaled(fig: &Figure, table_width: u32, k: f64) -> (u32, u32) {
    let columns = fig.columns.max(1).min(fig.panels.len().max(1)) as u32;
    let rows = panel_rows(fig) as u32;
    let table_height = fig.table.as_ref().map_or(0, |t| {
        scaled((t.rows.len() as u32 + 1) * ROW_HEIGHT + 2 * TABLE_MARGIN, k)
    });
    let width = if fig.panels.is_empty() {
        0
    } else {
        columns * scaled(PANEL_WIDTH, k)
    };
    let width = width
        .max(table_width + scaled(2 * TABLE_MARGIN, k))
        .max(scaled(400, k));
    (
        width,
        scaled(TITLE_HEIGHT, k) + rows * scaled(PANEL_HEIGHT, k) + table_height,
    )
}

/// Maps a value to axis space; `None` if it cannot be drawn on this scale.
pub fn to_axis(scale: Scale, v: f64) -> Option<f64> {
    match scale {
        Scale::Linear if v.is_finite() => Some(v),
        Scale::Log if v.is_finite() && v > 0.0 => Some(v.log10()),
        _ => None,
    }
}

/// Maps a value from axis space back to data.
pub fn from_axis(scale: Scale, v: f64) -> f64 {
    match scale {
        Scale::Linear => v,
        Scale::Log => 10f64.powf(v),
    }
}

/// The range of `axis` in axis space: fixed, or fitted to `values`.
pub fn axis_range(axis: &Axis, values: impl Iterator<Item = f64>) -> (f64, f64) {
    if let Some((lo, hi)) = axis.range {
        if let (Some(a), Some(b)) = (to_axis(axis.scale, lo), to_axis(axis.scale, hi)) {
            if b > a {
                return (a, b);
            }
        }
    }
    let (lo, hi) = values
        .filter_map(|v| to_axis(axis.scale, v))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let width = hi - lo;
    if !(width > 1e-12 * lo.abs().max(hi.abs()).max(1e-300)) {
        return (lo - 0.5, hi + 0.5);
    }
    (lo - PAD * width, hi + PAD * width)
}

/// A clipping box in axis space.
#[derive(Debug, Clone, Copy)]
pub struct ClipBox {
    /// Horizontal range.
    pub x: (f64, f64),
    /// Vertical range.
    pub y: (f64, f64),
}

impl ClipBox {
    /// Whether an axis-space point lies in the box.
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        (self.x.0..=self.x.1).contains(&x) && (self.y.0..=self.y.1).contains(&y)
    }

    /// Liang–Barsky: the part of the segment p→q inside the box, if any.
    fn clip_segment(&self, p: (f64, f64), q: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (den, num) in [
            (-dx, p.0 - self.x.0),
            (dx, self.x.1 - p.0),
            (-dy, p.1 - self.y.0),
            (dy, self.y.1 - p.1),
        ] {
            if den == 0.0 {
                if num < 0.0 {
                    return None;
                }
            } else {
                let t = num / den;
                if den < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        (t0 <= t1).then_some((
            (p.0 + t0 * dx, p.1 + t0 * dy),
            (p.0 + t1 * dx, p.1 + t1 * dy),
        ))
    }
}

/// The drawable pieces of a curve given in axis space (`None` where a point cannot be drawn):
/// maximal runs of drawable points, each clipped to the box.
pub fn clip_polyline(points: &[Option<(f64, f64)>], bx: &ClipBox) -> Vec<Vec<(f64, f64)>> {
    let mut pieces = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut flush = |current: &mut Vec<(f64, f64)>| {
        if current.len() >= 2 {
            pieces.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    for pair in points.windows(2) {
        match (pair[0], pair[1]) {
            (Some(p), Some(q)) => match bx.clip_segment(p, q) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        flush(&mut current);
                        current.push(a);
                    }
                    current.push(b);
                    if b != q {
                        flush(&mut current);
                    }
                }
                None => flush(&mut current),
            },
            _ => flush(&mut current),
        }
    }
    flush(&mut current);
    pieces
}

/// Tick positions in axis space on the range `(lo, hi)`: major (labelled) and minor.
///
/// Linear: steps of 1, 2 or 5 × 10^k giving 4 to 10 major ticks, minor ticks at a fifth of
/// the step. Logarithmic: the decades in range (every n-th decade if there are more than
/// eight), minor ticks at 2…9 × 10^k; a range holding fewer than two decades is labelled at
/// 1, 2 and 5 × 10^k with minor ticks at the other mantissas, or at 1…9 × 10^k if it holds
/// fewer than two of 1, 2, 5, or linearly in data space if it holds fewer than two of those.
pub fn ticks(scale: Scale, (lo, hi): (f64, f64)) -> (Vec<f64>, Vec<f64>) {
    match scale {
        Scale::Linear => {
            let step = nice_step(hi - lo);
            (multiples(lo, hi, step), multiples(lo, hi, step / 5.0))
        }
        Scale::Log => {
            let decades: Vec<f64> = ((lo.ceil() as i64)..=(hi.floor() as i64))
                .map(|k| k as f64)
                .collect();
            let mut mantissas = Vec::new();
            for k in (lo.floor() as i64)..=(hi.ceil() as i64) {
                for m in 1..10 {
                    let v = k as f64 + (m as f64).log10();
                    if (lo..=hi).contains(&v) {
                        mantissas.push(v);
                    }
                }
            }
            if decades.len() >= 2 {
                let every = decades.len().div_ceil(8);
                let major = decades.iter().copied().step_by(every).collect();
                (major, if every == 1 { mantissas } else { decades })
            } else if labelled_mantissas(&mantissas).len() >= 2 {
                // Less than two decades: label 1, 2 and 5 of each (labels of every mantissa
                // collide near the top of a decade, "0.080.090.1"), tick the rest.
                (labelled_mantissas(&mantissas), mantissas)
            } else if mantissas.len() >= 2 {
                (mantissas, Vec::new())
            } else {
                let (a, b) = (from_axis(scale, lo), from_axis(scale, hi));
                let step = nice_step(b - a);
                let major = multiples(a, b, step)
                    .into_iter()
                    .filter(|&v| v > 0.0)
                    .map(f64::log10)
                    .collect();
                (major, Vec::new())
            }
        }
    }
}

/// The mantissas 1, 2 and 5 of `mantissas` (axis-space log10 values).
fn labelled_mantissas(mantissas: &[f64]) -> Vec<f64> {
    mantissas
        .iter()
        .copied()
        .filter(|v| {
            let m = 10f64.powf(v - v.floor()).round();
            m == 1.0 || m == 2.0 || m == 5.0
        })
        .collect()
}

fn nice_step(width: f64) -> f64 {
    if !(width > 0.0 && width.is_finite()) {
        return 1.0;
    }
    let raw = width / 6.0;
    let power = 10f64.powf(raw.log10().floor());
    let m = raw / power;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * power
}

fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label, as markup ([`super::markup`]): at most four decimals with a full stop, powers
/// of ten (`10^{−5}`, `1.2×10^{4}`) from 1e4 up and below 1e-3 (except values exact in four
/// decimals that are not a power of ten, such as 0.0005), and the minus sign
/// U+2212. Linear ticks are integer multiples of the step, so zero is exact; tiny values
/// (decades of a log axis such as 1e-14) keep their exponent.
pub fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    // Four decimals serve down to 1e-4 when they are exact and the value is not a power of ten
    // (0.0005 on a linear axis); powers of ten below 1e-3 (log decades) and anything smaller or
    // not exact in four decimals take the power form.
    let exact = ((a * 1e4).round() - a * 1e4).abs() < 1e-6 * a * 1e4;
    let power_of_ten = (a.log10() - a.log10().round()).abs() < 1e-9;
    let small = a < 1e-3 && (a < 1e-4 || !exact || power_of_ten);
    let text = if small || a >= 1e4 {
        let s = format!("{v:.1e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches(".0");
        let power = format!("10^{{{exponent}}}");
        match mantissa {
            "1" => power,
            "-1" => format!("-{power}"),
            m => format!("{m}×{power}"),
        }
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".into()
        } else {
            s.to_string()
        }
    };
    text.replace('-', "−")
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn fitted_ranges_pad_and_log_drops_non_positive() {
        let lin = axis_range(&Axis::linear("x"), [0.0, 1.0].into_iter());
        assert_eq!(lin, (-0.04, 1.04));
        let log = axis_range(&Axis::log("x"), [-1.0, 0.0, 1e-2, 1e2].into_iter());
        assert_abs_diff_eq!(log.0, -2.16, epsilon = 1e-12);
        assert_abs_diff_eq!(log.1, 2.16, epsilon = 1e-12);
        let fixed = axis_range(&Axis::linear("x").with_range(2.0, 3.0), [0.0].into_iter());
        assert_eq!(fixed, (2.0, 3.0));
        assert_eq!(
            axis_range(&Axis::linear("x"), [5.0].into_iter()),
            (4.5, 5.5)
        );
    }

    #[test]
    fn clipping_cuts_segments_at_the_box() {
        let bx = ClipBox {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
        };
        // A line from (−1, 0.5) to (2, 0.5) keeps x ∈ [0, 1]; a gap (None) splits the curve.
        let pts = [Some((-1.0, 0.5)), Some((2.0, 0.5)), None, Some((0.2, 0.2))];
        let pieces = clip_polyline(&pts, &bx);
        assert_eq!(pieces, vec![vec![(0.0, 0.5), (1.0, 0.5)]]);
        // Leaving and re-entering the box gives two pieces.
        let pts = [Some((0.5, 0.5)), Some((0.5, 2.0)), Some((0.6, 0.5))];
        assert_eq!(clip_polyline(&pts, &bx).len(), 2);
    }

    #[test]
    fn ticks_are_round_numbers_and_decades() {
        let (major, minor) = ticks(Scale::Linear, (-0.04, 1.04));
        assert_eq!(major.len(), 6);
        assert_abs_diff_eq!(major[1], 0.2, epsilon = 1e-12);
        assert!((26..=28).contains(&minor.len()), "{}", minor.len());
        let (major, minor) = ticks(Scale::Log, (-2.2, 1.5));
        assert_eq!(major, vec![-2.0, -1.0, 0.0, 1.0]);
        assert!(minor.contains(&2f64.log10()));
        // One decade (0.02 … 0.2): labels at 0.02, 0.05, 0.1, 0.2 only, ticks at every
        // mantissa.
        let (major, minor) = ticks(Scale::Log, (0.02f64.log10(), 0.21f64.log10()));
        let labels: Vec<String> = major
            .iter()
            .map(|&v| tick_label(from_axis(Scale::Log, v)))
            .collect();
        assert_eq!(labels, ["0.02", "0.05", "0.1", "0.2"]);
        assert_eq!(minor.len(), 10);
    }

    #[test]
    fn tick_labels() {
        assert_eq!(tick_label(0.30000000000000004), "0.3");
        assert_eq!(tick_label(1e-5), "10^{−5}");
        assert_eq!(tick_label(1e-4), "10^{−4}");
        assert_eq!(tick_label(0.0005), "0.0005");
        assert_eq!(tick_label(0.00025), "2.5×10^{−4}");
        assert_eq!(tick_label(-2.0), "−2");
        assert_eq!(tick_label(-0.25), "−0.25");
        assert_eq!(tick_label(12345.0), "1.2×10^{4}");
        assert_eq!(tick_label(-1e-14), "−10^{−14}");
        assert_eq!(tick_label(0.0), "0");
    }
}
