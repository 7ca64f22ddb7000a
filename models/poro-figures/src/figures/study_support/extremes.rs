//! The extremes panels of figures 6 and 9: normalised maxima and minima over a periodic cycle
//! of Δφ/Δφ^M, q_f/q_f* and σ'/A at the piston and at the far side, and the loading/unloading
//! asymmetry |min|/max.

use crate::model::{Accent, Axis, Colour, LineStyle, Panel, Series};
use poroelastic::analytic::Scales;
use poroelastic::simulation::{Extremes, Range};

/// The normalised extremes of one solved case: (Δφ/Δφ^M, q_f/q_f*, σ'/A) ranges at the
/// piston (X = 0) and at the wall (Δφ, σ') or the middle (q_f, X = 1/2), as
/// `[[left min, left max, right min, right max]; 3]`.
pub(crate) fn normalised_extremes(
    amplitude: f64,
    scales: &Scales,
    extremes: &Extremes,
) -> [[f64; 4]; 3] {
    let quad = |l: Range, r: Range, s: f64| [l.min / s, l.max / s, r.min / s, r.max / s];
    [
        quad(
            extremes.dphi_piston,
            extremes.dphi_right,
            scales.porosity_change,
        ),
        quad(extremes.qf_piston, extremes.qf_mid, scales.fluid_flux),
        quad(extremes.sigma_piston, extremes.sigma_right, amplitude),
    ]
}

/// Normalised extremes `[[left min, left max, right min, right max]; 3]` for (Δφ, q_f, σ').
pub(crate) type Quads = [[f64; 4]; 3];

/// One line style's curves of figures 6 and 9: style, legend tag, points (x, extremes).
pub(crate) type ExtremesGroup = (LineStyle, String, Vec<(f64, Quads)>);

/// The three panels of figures 6 and 9: normalised extremes of Δφ, q_f and σ' against the
/// study parameter `x` (log axis), one group of four curves per line style. As the captions
/// say: maxima in dark and minima in light colours, blue at the piston (X = 0) and red at the
/// far side; the legend keys the four colours and, in black, each group's line style.
/// `groups` holds, per style, its legend tag and the solved points `(x, extremes)`.
pub(crate) fn extremes_panels(x_label: &str, groups: &[ExtremesGroup]) -> Vec<Panel> {
    let quantities = [
        ("(a) Δφ", "Δφ/Δφ^M", "X = 1"),
        ("(b) q_f", "q_f/q_f^*", "X = 1/2"),
        ("(c) σ'", "σ'/A", "X = 1"),
    ];
    quantities
        .iter()
        .enumerate()
        .map(|(q, (title, y_label, right))| {
            // Columns of the quadruple: left min, left max, right min, right max.
            let columns = [
                (1, Accent::Blue, "max, X = 0".to_string()),
                (0, Accent::LightBlue, "min, X = 0".to_string()),
                (3, Accent::Red, format!("max, {right}")),
                (2, Accent::LightRed, format!("min, {right}")),
            ];
            let mut series = Vec::new();
            for (style, _, points) in groups {
                for (column, accent, _) in &columns {
                    let curve: Vec<(f64, f64)> =
                        points.iter().map(|(x, e)| (*x, e[q][*column])).collect();
                    series.push(
                        Series::line(curve, Colour::Accent(*accent))
                            .styled(*style)
                            .with_markers(),
                    );
                }
            }
            for (_, accent, label) in columns {
                series.push(Series::line(Vec::new(), Colour::Accent(accent)).labelled(label));
            }
            for (style, tag, _) in groups {
                series.push(Series::key(tag.clone(), *style));
            }
            Panel {
                title: title.to_string(),
                x: Axis::log(x_label),
                y: Axis::linear(*y_label),
                series,
            }
        })
        .collect()
}

/// Largest difference between the piston and the far-side extreme of a quadruple of
/// [`normalised_extremes`] (`[piston min, piston max, far min, far max]`), minima and maxima
/// compared apart.
pub(crate) fn left_right_difference(quad: &[f64; 4]) -> f64 {
    (quad[1] - quad[3]).abs().max((quad[0] - quad[2]).abs())
}

/// Loading/unloading asymmetry `|min|/max` of a normalised quantity at the piston from its
/// quadruple of [`normalised_extremes`] (1 when symmetric; > 1 when the loading extreme,
/// the minimum, is larger in magnitude).
pub(crate) fn asymmetry(quad: &[f64; 4]) -> f64 {
    -quad[0] / quad[1]
}
