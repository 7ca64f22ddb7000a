//! Where a panel's legend goes: the candidate position whose box covers the least of the data.
//!
//! The legend box is sized in logical pixels from its entries (one row of [`ROW`] pixels per
//! entry, the measured width of the longest label plus the [`SAMPLE`] of the line) and
//! placed, [`MARGIN`] pixels from the edges, at each of eight positions of the plotting area
//! (the four corners, then the middles of the four sides). The cost of a position is the
//! number of points of the curves inside its box, each segment sampled at [`SAMPLES`] points
//! so that a line crossing the box counts even between its data points; the cheapest
//! position wins, ties going to the earlier candidate (upper right first). When even the
//! cheapest covers some of the data, the panel puts the legend outside, right of the plot
//! ([`super::panel`]).

use super::layout::ClipBox;
use plotters::chart::SeriesLabelPosition;

/// Height of one legend row, pixels (the 11.5 px label font, its scripts and spacing).
pub const ROW: f64 = 19.0;
/// Length of the line sample, pixels.
pub const SAMPLE_LENGTH: f64 = 24.0;
/// Width of the line sample and the padding around it and the label, pixels.
pub const SAMPLE: f64 = SAMPLE_LENGTH + 3.0 * 8.0;
/// Distance of the legend from the plotting area's edges, pixels.
pub const MARGIN: f64 = 10.0;
/// Points per segment when counting what a box covers.
pub const SAMPLES: usize = 8;

/// The candidates, in order of preference.
const CANDIDATES: [SeriesLabelPosition; 8] = [
    SeriesLabelPosition::UpperRight,
    SeriesLabelPosition::UpperLeft,
    SeriesLabelPosition::LowerRight,
    SeriesLabelPosition::LowerLeft,
    SeriesLabelPosition::MiddleRight,
    SeriesLabelPosition::MiddleLeft,
    SeriesLabelPosition::UpperMiddle,
    SeriesLabelPosition::LowerMiddle,
];

/// The top-left corner and size of a legend of `size` (w, h) pixels at `position` in an area
/// of `area` pixels, in pixels from the area's top-left corner.
pub fn legend_box(
    position: &SeriesLabelPosition,
    (w, h): (f64, f64),
    area: (f64, f64),
) -> ((f64, f64), (f64, f64)) {
    use SeriesLabelPosition as P;
    let (aw, ah) = area;
    let x0 = match position {
        P::UpperLeft | P::MiddleLeft | P::LowerLeft => MARGIN,
        P::UpperMiddle | P::MiddleMiddle | P::LowerMiddle => (aw - w) / 2.0,
        _ => aw - w - MARGIN,
    };
    let top = match position {
        P::UpperLeft | P::UpperMiddle | P::UpperRight => MARGIN,
        P::MiddleLeft | P::MiddleMiddle | P::MiddleRight => (ah - h) / 2.0,
        _ => ah - h - MARGIN,
    };
    ((x0, top), (w, h))
}

/// The box of a legend as fractions of the area ((x0, x1), (y0, y1)), y measured upward.
fn fraction_box(
    position: &SeriesLabelPosition,
    size: (f64, f64),
    area: (f64, f64),
) -> ((f64, f64), (f64, f64)) {
    let ((x0, top), (w, h)) = legend_box(position, size, area);
    let (aw, ah) = area;
    (
        (x0 / aw, (x0 + w) / aw),
        (1.0 - (top + h) / ah, 1.0 - top / ah),
    )
}

/// The legend size in pixels for labels of the measured `widths` (pixels).
pub fn legend_size(widths: &[f64]) -> (f64, f64) {
    let longest = widths.iter().copied().fold(0.0, f64::max);
    (SAMPLE + longest, ROW * widths.len() as f64 + 8.0)
}

/// The position of a legend of `size` pixels in a plotting area of `area` pixels covering the
/// fewest points of `curves` (axis-space polylines inside `bx`; `None` breaks a curve), and
/// how many it covers (0: no curve passes under the legend).
pub fn best_position(
    curves: &[Vec<Option<(f64, f64)>>],
    bx: &ClipBox,
    size: (f64, f64),
    area: (f64, f64),
) -> (SeriesLabelPosition, usize) {
    let (wx, wy) = (bx.x.1 - bx.x.0, bx.y.1 - bx.y.0);
    let mut points = Vec::new();
    for curve in curves {
        for pair in curve.windows(2) {
            match (pair[0], pair[1]) {
                (Some(a), Some(b)) => points.extend((0..SAMPLES).map(|k| {
                    let s = k as f64 / SAMPLES as f64;
                    (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1))
                })),
                (Some(a), None) => points.push(a),
                _ => {}
            }
        }
        points.extend(curve.last().copied().flatten());
    }
    let fractions: Vec<(f64, f64)> = points
        .into_iter()
        .filter(|&p| bx.contains(p))
        .map(|(x, y)| ((x - bx.x.0) / wx, (y - bx.y.0) / wy))
        .collect();
    let cost = |position: &SeriesLabelPosition| {
        let ((x0, x1), (y0, y1)) = fraction_box(position, size, area);
        fractions
            .iter()
            .filter(|&&(x, y)| (x0..=x1).contains(&x) && (y0..=y1).contains(&y))
            .count()
    };
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for candidate in CANDIDATES {
        let c = cost(&candidate);
        if c < best.1 {
            best = (candidate, c);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn name(p: SeriesLabelPosition) -> &'static str {
        match p {
            SeriesLabelPosition::UpperRight => "upper right",
            SeriesLabelPosition::UpperLeft => "upper left",
            SeriesLabelPosition::LowerRight => "lower right",
            SeriesLabelPosition::LowerLeft => "lower left",
            _ => "other",
        }
    }

    #[test]
    fn the_legend_goes_where_no_curve_is() {
        let bx = ClipBox {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
        };
        let size = (150.0, 60.0);
        let area = (480.0, 340.0);
        // A rising line through the lower left and the upper right leaves the upper left free.
        let rising = vec![vec![Some((0.0, 0.0)), Some((1.0, 1.0))]];
        let (position, covered) = best_position(&rising, &bx, size, area);
        assert_eq!((name(position), covered), ("upper left", 0));
        // A falling line leaves the upper right free: the first preference.
        let falling = vec![vec![Some((0.0, 1.0)), Some((1.0, 0.0))]];
        assert_eq!(
            name(best_position(&falling, &bx, size, area).0),
            "upper right"
        );
        // A curve along the top edge pushes the legend down.
        let top = vec![vec![Some((0.0, 0.97)), Some((1.0, 0.97))]];
        assert_eq!(name(best_position(&top, &bx, size, area).0), "lower right");
        // A legend as large as the area covers the curve wherever it goes.
        let (_, covered) = best_position(&rising, &bx, (460.0, 320.0), area);
        assert!(covered > 0);
    }

    #[test]
    fn the_size_counts_rows_and_the_longest_label() {
        let (w, h) = legend_size(&[40.0, 65.5]);
        assert_eq!(w, SAMPLE + 65.5);
        assert_eq!(h, 2.0 * ROW + 8.0);
    }
}
