//! The coordinate of one axis in axis space ([`super::layout`]), with the tick positions of
//! [`super::layout::ticks`]. Its tick labels are empty: [`super::panel`] draws them as markup
//! and thins them where they would overlap.

use super::layout::ticks;
use crate::model::Scale;
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use std::ops::Range;

/// An axis: linear map of `[lo, hi]` (axis space) onto pixels, with fixed ticks.
#[derive(Debug, Clone)]
pub struct AxisCoord {
    lo: f64,
    hi: f64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl AxisCoord {
    /// The axis of scale `scale` over `(lo, hi)` in axis space (`lo < hi`).
    pub fn new(scale: Scale, (lo, hi): (f64, f64)) -> Self {
        let (major, minor) = ticks(scale, (lo, hi));
        Self {
            lo,
            hi,
            major,
            minor,
        }
    }
}

impl Ranged for AxisCoord {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = (value - self.lo) / (self.hi - self.lo);
        (limit.0 as f64 + f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for AxisCoord {
    fn format_ext(&self, _: &f64) -> String {
        String::new()
    }
}
