//! Drawing one panel: its title, axes with ticks, tick labels and axis labels, the curves, a
//! colour bar when the vertical axis carries one, and a legend of the labelled curves: inside
//! the plot where it covers none of them ([`super::legend`]), else outside, right of the plot
//! (and of the colour bar), the plot narrowed to make room.
//!
//! Coordinates are axis space ([`super::layout`]): a logarithmic axis is drawn as a linear
//! axis of `log10` of the data with ticks at decades labelled by their value, so one chart type
//! serves every combination of scales. The plotting crate draws the frame, grid and tick marks;
//! every text (title, labels, tick labels, legend) is markup drawn by [`super::text`]. Tick
//! labels that would overlap are thinned ([`thin`]). Lengths are logical pixels times the
//! scale `k` of the drawing (dots per inch over 100, times the supersampling of
//! [`super::png_at`]). Line styles: solid; dashed (8 px dashes, 5 px gaps); dotted (2 px dots,
//! 4 px gaps); none (markers only, which are also drawn when asked for).

use super::colour::{rgb, shade};
use super::coord::AxisCoord;
use super::layout::{axis_range, clip_polyline, from_axis, tick_label, ticks, to_axis, ClipBox};
use super::legend::{best_position, legend_box, legend_size, ROW, SAMPLE_LENGTH};
use super::text::{draw_markup, measure, Look};
use crate::model::{ColourBar, LineStyle, Panel, Scale, Series};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Stroke width of curves, logical pixels.
const STROKE: f64 = 2.0;
/// Marker radius, logical pixels.
const MARKER: f64 = 3.0;
/// Em size of the panel title.
pub const TITLE_SIZE: f64 = 15.5;
/// Em size of axis labels.
pub const LABEL_SIZE: f64 = 13.0;
/// Em size of tick labels and legend entries.
pub const TICK_SIZE: f64 = 11.5;
/// Height of the band holding the panel title.
const TITLE_BAND: f64 = 30.0;
/// Margin around the chart.
const MARGIN: f64 = 12.0;
/// Height of the area below the plot for tick labels and the axis label.
const X_LABEL_AREA: f64 = 48.0;
/// Width of the area left of the plot for tick labels and the axis label.
const Y_LABEL_AREA: f64 = 76.0;
/// Width reserved right of the plot for a colour bar, its tick labels and its label.
const BAR_AREA: f64 = 74.0;
/// Distance of the colour bar from the plot, and its width.
const BAR_GAP: f64 = 12.0;
const BAR_WIDTH: f64 = 12.0;
/// Space between the plot (or its colour bar) and a legend outside it.
const LEGEND_GAP: f64 = 10.0;
/// Length of tick marks.
const TICK_MARK: f64 = 5.0;
/// Distance of a tick label from its tick mark's end.
const TICK_GAP: f64 = 3.0;
/// Least space between neighbouring tick labels, as a fraction of the label size.
const LABEL_SPACING: f64 = 0.6;

/// Draws `panel` filling `area`, lengths scaled by `k`.
pub fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    k: f64,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let px = |v: f64| (v * k).round() as i32;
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
    let (aw, _) = area.dim_in_pixel();
    draw_markup(
        area,
        &panel.title,
        Look::new(TITLE_SIZE * k),
        (aw as i32 / 2, px(TITLE_BAND / 2.0 + 4.0)),
        Pos::new(HPos::Center, VPos::Center),
    )?;
    let bar = panel.y.colour_bar.as_ref();
    let bar_area = if bar.is_some() { BAR_AREA } else { 0.0 };
    let (xs, ys) = (panel.x.scale, panel.y.scale);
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
    let labelled: Vec<&Series> = panel.series.iter().filter(|s| s.label.is_some()).collect();
    let widths = labelled
        .iter()
        .map(|s| measure(s.label.as_deref().unwrap_or(""), TICK_SIZE).map(|l| l.width))
        .collect::<Result<Vec<f64>, String>>()?;
    let legend = legend_size(&widths);
    // The legend inside the plot (in logical pixels) if it can cover no curve there.
    let (_, ah) = area.dim_in_pixel();
    let inside_plot = (
        f64::from(aw) / k - Y_LABEL_AREA - 2.0 * MARGIN - bar_area,
        f64::from(ah) / k - TITLE_BAND - MARGIN - X_LABEL_AREA,
    );
    let outside = !labelled.is_empty() && best_position(&curves, &bx, legend, inside_plot).1 > 0;
    let right = MARGIN + bar_area + if outside { legend.0 + LEGEND_GAP } else { 0.0 };
    let mut chart = ChartBuilder::on(area)
        .margin(px(MARGIN))
        .margin_top(px(TITLE_BAND))
        .margin_right(px(right))
        .x_label_area_size(px(X_LABEL_AREA))
        .y_label_area_size(px(Y_LABEL_AREA))
        .build_cartesian_2d(
            AxisCoord::new(panel.x.scale, xr),
            AxisCoord::new(panel.y.scale, yr),
        )
        .map_err(|e| err(&e))?;
    let line = |c: RGBColor| ShapeStyle::from(c).stroke_width(px(1.0).max(1) as u32);
    chart
        .configure_mesh()
        .set_all_tick_mark_size(px(TICK_MARK))
        .axis_style(line(BLACK))
        .bold_line_style(line(RGBColor(215, 215, 215)))
        .light_line_style(line(RGBColor(240, 240, 240)))
        .draw()
        .map_err(|e| err(&e))?;
    let (left, top, right_px) = {
        let base = area.get_base_pixel();
        let to_area = |p: (f64, f64)| {
            let c = chart.backend_coord(&p);
            (c.0 - base.0, c.1 - base.1)
        };
        let (left, top) = to_area((xr.0, yr.1));
        let (right_px, bottom) = to_area((xr.1, yr.0));
        draw_tick_labels(area, panel, (xr, yr), &to_area, k)?;
        draw_axis_labels(
            area,
            panel,
            (xr, yr),
            (left, top, right_px, bottom),
            &to_area,
            k,
        )?;
        if let Some(bar) = bar {
            draw_colour_bar(area, bar, (right_px, top, bottom), k)?;
        }
        (left, top, right_px)
    };
    for (series, axis_points) in panel.series.iter().zip(&curves) {
        let style = curve_style(series, k);
        for piece in clip_polyline(axis_points, &bx) {
            match dashes(series.style, k) {
                Some((_, 0)) => chart
                    .draw_series(std::iter::once(PathElement::new(piece, style)))
                    .map(|_| ()),
                Some((dash, gap)) => chart
                    .draw_series(std::iter::once(DashedPathElement::new(
                        piece, dash, gap, style,
                    )))
                    .map(|_| ()),
                None => Ok(()),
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
                        .map(|&p| Circle::new(p, px(MARKER), fill)),
                )
                .map_err(|e| err(&e))?;
        }
    }
    if outside {
        let at = (right_px + px(bar_area + LEGEND_GAP), top);
        draw_legend(area, &labelled, at, legend, k)?;
    } else if !labelled.is_empty() {
        let (w, h) = chart.plotting_area().dim_in_pixel();
        let plot_logical = (f64::from(w) / k, f64::from(h) / k);
        let (position, _) = best_position(&curves, &bx, legend, plot_logical);
        let ((x0, y0), _) = legend_box(&position, legend, plot_logical);
        draw_legend(area, &labelled, (left + px(x0), top + px(y0)), legend, k)?;
    }
    Ok(())
}

/// Stroke of a series' curve.
fn curve_style(series: &Series, k: f64) -> ShapeStyle {
    ShapeStyle {
        color: rgb(series.colour).to_rgba(),
        filled: false,
        stroke_width: (STROKE * k).round().max(1.0) as u32,
    }
}

/// Dash and gap lengths of a line style (gap 0: solid; `None`: no line), pixels.
fn dashes(style: LineStyle, k: f64) -> Option<(u32, u32)> {
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    match style {
        LineStyle::Solid => Some((1, 0)),
        LineStyle::Dashed => Some((px(8.0), px(5.0))),
        LineStyle::Dotted => Some((px(2.0), px(4.0))),
        LineStyle::None => None,
    }
}

/// Which of `n` labels to draw, given the extent of each along the axis (`(start, end)` in
/// pixels, increasing along the axis): every `m`-th from the first, `m` the smallest stride
/// that leaves at least `spacing` pixels between neighbours.
pub fn thin(extents: &[(f64, f64)], spacing: f64) -> Vec<usize> {
    let mut sorted: Vec<usize> = (0..extents.len()).collect();
    sorted.sort_by(|&a, &b| extents[a].0.total_cmp(&extents[b].0));
    for stride in 1..=extents.len().max(1) {
        let kept: Vec<usize> = sorted.iter().copied().step_by(stride).collect();
        if kept
            .windows(2)
            .all(|w| extents[w[1]].0 - extents[w[0]].1 >= spacing)
        {
            return kept;
        }
    }
    sorted.into_iter().take(1).collect()
}

/// The labels of the major ticks of an axis in axis space. On a logarithmic axis labelled at
/// decades, all of them are powers of ten as soon as one needs that form (not "0.01" beside
/// "10^{−4}").
fn labels(scale: Scale, range: (f64, f64)) -> Vec<(f64, String)> {
    let major = ticks(scale, range).0;
    let decades = scale == Scale::Log && major.iter().all(|v| (v - v.round()).abs() < 1e-9);
    let plain: Vec<String> = major
        .iter()
        .map(|&v| tick_label(from_axis(scale, v)))
        .collect();
    let powers = decades && plain.iter().any(|l| l.contains("10^{"));
    major
        .iter()
        .zip(plain)
        .map(|(&v, l)| {
            let power = format!("10^{{{}}}", v.round() as i64).replace('-', "−");
            (v, if powers { power } else { l })
        })
        .collect()
}

type ToArea<'a> = dyn Fn((f64, f64)) -> (i32, i32) + 'a;

/// Tick labels below the horizontal and left of the vertical axis, thinned so none overlap.
fn draw_tick_labels<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    (xr, yr): ((f64, f64), (f64, f64)),
    to_area: &ToArea<'_>,
    k: f64,
) -> Result<(), String> {
    let size = TICK_SIZE * k;
    let offset = ((TICK_MARK + TICK_GAP) * k).round() as i32;
    let xl = labels(panel.x.scale, xr);
    let mut extents = Vec::new();
    for (v, text) in &xl {
        let w = measure(text, size)?.width;
        let c = f64::from(to_area((*v, yr.0)).0);
        extents.push((c - w / 2.0, c + w / 2.0));
    }
    for i in thin(&extents, LABEL_SPACING * size) {
        let (x, y) = to_area((xl[i].0, yr.0));
        let at = (x, y + offset);
        draw_markup(
            area,
            &xl[i].1,
            Look::new(size),
            at,
            Pos::new(HPos::Center, VPos::Top),
        )?;
    }
    let yl = labels(panel.y.scale, yr);
    let mut extents = Vec::new();
    for (v, text) in &yl {
        let l = measure(text, size)?;
        let c = -f64::from(to_area((xr.0, *v)).1);
        let h = l.ascent + l.descent;
        extents.push((c - h / 2.0, c + h / 2.0));
    }
    for i in thin(&extents, 0.3 * LABEL_SPACING * size) {
        let (x, y) = to_area((xr.0, yl[i].0));
        let at = (x - offset, y);
        draw_markup(
            area,
            &yl[i].1,
            Look::new(size),
            at,
            Pos::new(HPos::Right, VPos::Center),
        )?;
    }
    Ok(())
}

/// The axis labels: centred below the plot, and reading upward left of the widest tick label.
fn draw_axis_labels<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    (xr, yr): ((f64, f64), (f64, f64)),
    (left, top, right, bottom): (i32, i32, i32, i32),
    to_area: &ToArea<'_>,
    k: f64,
) -> Result<(), String> {
    let size = LABEL_SIZE * k;
    let tick = TICK_SIZE * k;
    let below = bottom + ((TICK_MARK + TICK_GAP + 4.0) * k + 1.25 * tick).round() as i32;
    draw_markup(
        area,
        &panel.x.label,
        Look::new(size),
        ((left + right) / 2, below),
        Pos::new(HPos::Center, VPos::Top),
    )?;
    let widest = labels(panel.y.scale, yr)
        .iter()
        .map(|(_, t)| measure(t, tick).map(|l| l.width))
        .collect::<Result<Vec<f64>, String>>()?
        .into_iter()
        .fold(0.0, f64::max);
    let (x0, _) = to_area((xr.0, yr.0));
    let x = (f64::from(x0) - (TICK_MARK + TICK_GAP + 6.0) * k - widest).round() as i32;
    draw_markup(
        area,
        &panel.y.label,
        Look::new(size).upward(),
        (x.max((2.0 * k) as i32 + size as i32), (top + bottom) / 2),
        Pos::new(HPos::Center, VPos::Bottom),
    )
}

/// A colour bar right of the plot from its top to its bottom: the sequential map from
/// `Shade(0)` (bottom) to `Shade(1)` (top), ticks of the values it stands for, and its label
/// reading upward beside them.
fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    bar: &ColourBar,
    (plot_right, top, bottom): (i32, i32, i32),
    k: f64,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let x0 = plot_right + (BAR_GAP * k).round() as i32;
    let x1 = x0 + (BAR_WIDTH * k).round() as i32;
    let height = (bottom - top).max(1);
    for row in 0..height {
        let t = 1.0 - (f64::from(row) + 0.5) / f64::from(height);
        area.draw(&Rectangle::new(
            [(x0, top + row), (x1, top + row + 1)],
            shade(t).filled(),
        ))
        .map_err(|e| err(&e))?;
    }
    let frame = ShapeStyle::from(BLACK).stroke_width((k.round() as u32).max(1));
    area.draw(&Rectangle::new([(x0, top), (x1, bottom)], frame))
        .map_err(|e| err(&e))?;
    let (lo, hi) = bar.range;
    let size = TICK_SIZE * k;
    let y_of = |v: f64| bottom - ((v - lo) / (hi - lo) * f64::from(height)).round() as i32;
    let mark = (TICK_MARK * k).round() as i32;
    let mut widest = 0.0f64;
    for v in ticks(Scale::Linear, (lo.min(hi), lo.max(hi))).0 {
        let y = y_of(v);
        area.draw(&PathElement::new(vec![(x1, y), (x1 + mark, y)], frame))
            .map_err(|e| err(&e))?;
        let text = tick_label(v);
        widest = widest.max(measure(&text, size)?.width);
        let at = (x1 + mark + (TICK_GAP * k).round() as i32, y);
        draw_markup(
            area,
            &text,
            Look::new(size),
            at,
            Pos::new(HPos::Left, VPos::Center),
        )?;
    }
    let x = x1 + mark + ((TICK_GAP + 5.0) * k + widest).round() as i32;
    draw_markup(
        area,
        &bar.label,
        Look::new(LABEL_SIZE * k).upward(),
        (x, (top + bottom) / 2),
        Pos::new(HPos::Center, VPos::Top),
    )
}

/// The legend: a framed, mostly opaque box with one row per labelled series (a sample of its
/// line and markers, then its label), top-left corner at `at`, `size` in logical pixels.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labelled: &[&Series],
    at: (i32, i32),
    size: (f64, f64),
    k: f64,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let px = |v: f64| (v * k).round() as i32;
    let corner = (at.0 + px(size.0), at.1 + px(size.1));
    area.draw(&Rectangle::new([at, corner], WHITE.mix(0.85).filled()))
        .map_err(|e| err(&e))?;
    let frame = ShapeStyle::from(RGBColor(160, 160, 160)).stroke_width((k.round() as u32).max(1));
    area.draw(&Rectangle::new([at, corner], frame))
        .map_err(|e| err(&e))?;
    for (i, series) in labelled.iter().enumerate() {
        let y = at.1 + px(4.0 + ROW * (i as f64 + 0.5));
        let (a, b) = ((at.0 + px(8.0), y), (at.0 + px(8.0 + SAMPLE_LENGTH), y));
        let style = curve_style(series, k);
        match dashes(series.style, k) {
            Some((_, 0)) => area.draw(&PathElement::new(vec![a, b], style)),
            Some((dash, gap)) => area.draw(&DashedPathElement::new(vec![a, b], dash, gap, style)),
            None => Ok(()),
        }
        .map_err(|e| err(&e))?;
        if series.markers || series.style == LineStyle::None {
            let mid = ((a.0 + b.0) / 2, y);
            area.draw(&Circle::new(mid, px(MARKER), style.filled()))
                .map_err(|e| err(&e))?;
        }
        let label = series.label.as_deref().unwrap_or("");
        let at = (b.0 + px(8.0), y);
        draw_markup(
            area,
            label,
            Look::new(TICK_SIZE * k),
            at,
            Pos::new(HPos::Left, VPos::Center),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_every_label_that_fits_and_a_regular_stride_otherwise() {
        // Four labels 20 px wide at 30 px spacing: 10 px apart, kept with spacing 6.
        let spaced: Vec<(f64, f64)> = (0..4)
            .map(|i| (30.0 * i as f64, 30.0 * i as f64 + 20.0))
            .collect();
        assert_eq!(thin(&spaced, 6.0), [0, 1, 2, 3]);
        // Spacing 12 needs every second: 0 and 2 are 40 px apart.
        assert_eq!(thin(&spaced, 12.0), [0, 2]);
        // Spacing 45 needs every third.
        assert_eq!(thin(&spaced, 45.0), [0, 3]);
        // "0.08 0.09 0.1": the last two nearly touch (log axis near a decade).
        let crowded = [(0.0, 24.0), (40.0, 64.0), (60.0, 78.0)];
        assert_eq!(thin(&crowded, 7.0), [0, 2]);
    }
}
