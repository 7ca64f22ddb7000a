//! Drawing one panel: axes with ticks and labels, the curves, and a legend of the labelled
//! curves where it covers the least of them ([`super::legend`]).
//!
//! Coordinates are axis space ([`super::layout`]): a logarithmic axis is drawn as a linear
//! axis of `log10` of the data with ticks at decades labelled by their value, so one chart type
//! serves every combination of scales. Line styles: solid; dashed (8 px dashes, 5 px gaps);
//! dotted (2 px dots, 4 px gaps); none (markers only, which are also drawn when asked for).

use super::colour::rgb;
use super::coord::AxisCoord;
use super::font::FAMILY;
use super::layout::{axis_range, clip_polyline, to_axis, ClipBox};
use super::legend::{best_position, legend_size};
use crate::model::{LineStyle, Panel, Series};
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::DrawingErrorKind;

/// Stroke width of curves, pixels.
const STROKE: u32 = 2;
/// Marker radius, pixels.
const MARKER: i32 = 3;

/// Draws `panel` filling `area`.
pub fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let xr = axis_range(
        &panel.x,
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0)),
    );
    // The vertical range fits the points inside the horizontal range.
    let in_x = |x: f64| to_axis(panel.x.scale, x).is_some_and(|v| (xr.0..=xr.1).contains(&v));
    let yr = axis_range(
        &panel.y,
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().filter(|p| in_x(p.0)).map(|p| p.1)),
    );
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FAMILY, 18))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(
            AxisCoord::new(panel.x.scale, xr),
            AxisCoord::new(panel.y.scale, yr),
        )
        .map_err(|e| err(&e))?;
    let (xs, ys) = (panel.x.scale, panel.y.scale);
    chart
        .configure_mesh()
        .x_desc(panel.x.label.as_str())
        .y_desc(panel.y.label.as_str())
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .bold_line_style(RGBColor(215, 215, 215))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(|e| err(&e))?;
    let bx = ClipBox { x: xr, y: yr };
    let curves: Vec<Vec<Option<(f64, f64)>>> = panel
        .series
        .iter()
        .map(|series| {
            series
                .points
                .iter()
                .map(|&(x, y)| Some((to_axis(xs, x)?, to_axis(ys, y)?)))
                .collect()
        })
        .collect();
    let mut any_label = false;
    for (series, axis_points) in panel.series.iter().zip(&curves) {
        let style = ShapeStyle {
            color: rgb(series.colour).to_rgba(),
            filled: false,
            stroke_width: STROKE,
        };
        let pieces = clip_polyline(axis_points, &bx);
        for piece in pieces {
            match series.style {
                LineStyle::Solid => chart
                    .draw_series(std::iter::once(PathElement::new(piece, style)))
                    .map(|_| ()),
                LineStyle::Dashed => chart
                    .draw_series(std::iter::once(DashedPathElement::new(piece, 8, 5, style)))
                    .map(|_| ()),
                LineStyle::Dotted => chart
                    .draw_series(std::iter::once(DashedPathElement::new(piece, 2, 4, style)))
                    .map(|_| ()),
                LineStyle::None => Ok(()),
            }
            .map_err(|e| err(&e))?;
        }
        if series.markers || series.style == LineStyle::None {
            let fill = style.filled();
            chart
                .draw_series(
                    axis_points
                        .iter()
                        .flatten()
                        .filter(|p| bx.contains(**p))
                        .map(|&p| Circle::new(p, MARKER, fill)),
                )
                .map_err(|e| err(&e))?;
        }
        if let Some(label) = &series.label {
            any_label = true;
            add_legend_entry(&mut chart, series, label, style).map_err(|e| err(&e))?;
        }
    }
    if any_label {
        let (w, h) = chart.plotting_area().dim_in_pixel();
        let size = legend_size(panel.series.iter().filter_map(|s| s.label.as_deref()));
        let position = best_position(&curves, &bx, size, (f64::from(w), f64::from(h)));
        chart
            .configure_series_labels()
            .label_font((FAMILY, 13))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .position(position)
            .draw()
            .map_err(|e| err(&e))?;
    }
    Ok(())
}

/// Registers a legend entry for `series` drawn as a short sample of its line and markers; the
/// entry is attached to an empty series so that it adds nothing to the plot.
fn add_legend_entry<DB: DrawingBackend, C: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'_, DB, C>,
    series: &Series,
    label: &str,
    style: ShapeStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let line = series.style;
    let markers = series.markers || line == LineStyle::None;
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label(label)
        .legend(move |pos| legend_sample(pos, line, markers, style));
    Ok(())
}

/// A legend sample: 24 pixels of a line style (and a marker at its middle) from `pos`.
///
/// One element type for every style (the plotting crate's composed elements would tie the
/// legend to a `'static` backend).
fn legend_sample(
    pos: (i32, i32),
    line: LineStyle,
    markers: bool,
    style: ShapeStyle,
) -> LegendSample {
    LegendSample {
        ends: [pos, (pos.0 + 24, pos.1)],
        line,
        markers,
        style,
    }
}

/// See [`legend_sample`].
struct LegendSample {
    ends: [(i32, i32); 2],
    line: LineStyle,
    markers: bool,
    style: ShapeStyle,
}

impl<'a> PointCollection<'a, (i32, i32)> for &'a LegendSample {
    type Point = &'a (i32, i32);
    type IntoIter = &'a [(i32, i32); 2];
    fn point_iter(self) -> Self::IntoIter {
        &self.ends
    }
}

impl<DB: DrawingBackend> Drawable<DB> for LegendSample {
    fn draw<I: Iterator<Item = (i32, i32)>>(
        &self,
        points: I,
        backend: &mut DB,
        parent_dim: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let ends: Vec<(i32, i32)> = points.collect();
        let [a, b] = [ends[0], ends[ends.len() - 1]];
        let dashes = match self.line {
            LineStyle::Solid => Some((24, 0)),
            LineStyle::Dashed => Some((7, 4)),
            LineStyle::Dotted => Some((2, 3)),
            LineStyle::None => None,
        };
        if let Some((size, gap)) = dashes {
            if gap == 0 {
                backend.draw_path([a, b], &self.style)?;
            } else {
                DashedPathElement::new([a, b], size, gap, self.style).draw(
                    [a, b].into_iter(),
                    backend,
                    parent_dim,
                )?;
            }
        }
        if self.markers {
            let mid = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
            backend.draw_circle(mid, MARKER as u32, &self.style.filled(), true)?;
        }
        Ok(())
    }
}
