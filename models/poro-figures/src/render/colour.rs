//! Colours of curves: the sequential map for [`Colour::Shade`] and the accent colours.
//!
//! The sequential map is viridis (van der Walt & Smith, matplotlib 2.0), dark purple → yellow,
//! interpolated linearly between its values at nine equally spaced positions and used on
//! [0, 0.9] of its range so that the lightest shade stays visible on white.

use crate::model::{Accent, Colour};
use plotters::style::RGBColor;

/// Viridis at 0, 1/8, …, 1.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// Fraction of the map used by `Shade(1)`.
const LIGHTEST: f64 = 0.9;

/// The RGB colour of `colour`.
pub fn rgb(colour: Colour) -> RGBColor {
    match colour {
        Colour::Shade(t) => shade(t),
        Colour::Black => RGBColor(0, 0, 0),
        Colour::Accent(Accent::Blue) => RGBColor(31, 119, 180),
        Colour::Accent(Accent::LightBlue) => RGBColor(133, 186, 228),
        Colour::Accent(Accent::Red) => RGBColor(214, 39, 40),
        Colour::Accent(Accent::LightRed) => RGBColor(247, 143, 133),
        Colour::Accent(Accent::Magenta) => RGBColor(204, 0, 204),
        Colour::Accent(Accent::Grey) => RGBColor(128, 128, 128),
    }
}

/// Position `t ∈ [0, 1]` (clamped; NaN is 0) on the sequential map.
pub fn shade(t: f64) -> RGBColor {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) } * LIGHTEST;
    let s = t * (VIRIDIS.len() - 1) as f64;
    let i = (s.floor() as usize).min(VIRIDIS.len() - 2);
    let f = s - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn luminance(c: RGBColor) -> f64 {
        0.2126 * c.0 as f64 + 0.7152 * c.1 as f64 + 0.0722 * c.2 as f64
    }

    #[test]
    fn shades_go_dark_to_light() {
        assert_eq!(shade(0.0), RGBColor(68, 1, 84));
        let l: Vec<f64> = (0..=10)
            .map(|k| luminance(shade(k as f64 / 10.0)))
            .collect();
        assert!(l.windows(2).all(|w| w[1] > w[0]), "{l:?}");
        assert_eq!(shade(2.0), shade(1.0));
    }
}
