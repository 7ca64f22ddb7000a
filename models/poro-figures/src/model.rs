//! What a figure is, as data: panels of curves (or a table), independent of how it is drawn.
//!
//! A figure definition (one module per figure in [`crate::figures`]) computes a [`Figure`];
//! the renderer draws any [`Figure`] as PNG and SVG and writes every plotted curve to CSV, so a
//! definition never touches the plotting crate. Curves follow the paper's conventions: shade from
//! dark to light along a parameter ([`Colour::Shade`]), loading half solid and unloading half
//! dashed ([`LineStyle`]).

use crate::FigureError;
use serde::Serialize;

/// One figure (or Table 1) of the paper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figure {
    /// The paper's label, e.g. `example` (also the output file stem).
    pub name: &'static str,
    /// One-line title as markup (the paper's figure number and what it shows).
    pub title: String,
    /// Number of panel columns of the grid; panels fill it row by row.
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
    /// A table (Table 1), drawn below the panels.
    pub table: Option<Table>,
    /// Numbers measured on the figure for `docs/figures.md` (e.g. a fitted slope), by name.
    pub measurements: Vec<Measurement>,
}

impl Figure {
    /// The value of the measurement `name`; [`FigureError::UnknownMeasurement`] if the figure
    /// has none of that name.
    pub fn measurement(&self, name: &str) -> Result<f64, FigureError> {
        self.measurements
            .iter()
            .find(|m| m.name == name)
            .map(|m| m.value)
            .ok_or_else(|| FigureError::UnknownMeasurement {
                figure: self.name,
                name: name.to_string(),
            })
    }
}

/// A named number measured on a figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measurement {
    /// Name, e.g. `slope_a_squared_T=0.1pi`.
    pub name: String,
    /// Value.
    pub value: f64,
    /// What it is, in words.
    pub description: String,
}

/// One panel: axes and curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Panel {
    /// Panel title as markup (e.g. `(a) u_s/A`); may be empty.
    pub title: String,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// The curves.
    pub series: Vec<Series>,
}

/// An axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    /// Label as markup ([`crate::render::markup`]), e.g. `X` or `Δφ/Δφ^M`.
    pub label: String,
    /// Linear or logarithmic.
    pub scale: Scale,
    /// Fixed range; `None` fits the data.
    pub range: Option<(f64, f64)>,
    /// On a vertical axis: the colour bar drawn right of the plot, saying what the shades of
    /// the panel's curves ([`Colour::Shade`]) stand for.
    pub colour_bar: Option<ColourBar>,
}

/// A colour bar: the quantity that [`Colour::Shade`] encodes in a panel, with its values at
/// `Shade(0)` and `Shade(1)` (linear in between).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ColourBar {
    /// Label (markup), e.g. `t/T − n`.
    pub label: String,
    /// Values at `Shade(0)` (darkest) and `Shade(1)` (lightest).
    pub range: (f64, f64),
}

impl Axis {
    /// A linear axis fitted to the data.
    pub fn linear(label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Linear,
            range: None,
            colour_bar: None,
        }
    }

    /// A logarithmic axis fitted to the data.
    pub fn log(label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Log,
            range: None,
            colour_bar: None,
        }
    }

    /// The same axis with a fixed range.
    pub fn with_range(mut self, min: f64, max: f64) -> Self {
        self.range = Some((min, max));
        self
    }

    /// The same (vertical) axis with a colour bar: the shades stand for `label` from `darkest`
    /// (`Shade(0)`) to `lightest` (`Shade(1)`).
    pub fn with_colour_bar(
        mut self,
        label: impl Into<String>,
        darkest: f64,
        lightest: f64,
    ) -> Self {
        self.colour_bar = Some(ColourBar {
            label: label.into(),
            range: (darkest, lightest),
        });
        self
    }
}

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic (non-positive values are not drawn).
    Log,
}

/// One curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    /// Legend entry (markup); `None` keeps it out of the legend. A labelled series without
    /// points is a key: it only explains a colour or line style in the legend.
    pub label: Option<String>,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Line style.
    pub style: LineStyle,
    /// Colour.
    pub colour: Colour,
    /// Draw a marker at each point as well.
    pub markers: bool,
}

impl Series {
    /// A solid line without legend entry.
    pub fn line(points: Vec<(f64, f64)>, colour: Colour) -> Self {
        Self {
            label: None,
            points,
            style: LineStyle::Solid,
            colour,
            markers: false,
        }
    }

    /// A key: a legend entry `label` for the line style `style`, in black, with no points
    /// (e.g. "loading" solid, "unloading" dashed).
    pub fn key(label: impl Into<String>, style: LineStyle) -> Self {
        Self::line(Vec::new(), Colour::Black)
            .styled(style)
            .labelled(label)
    }

    /// The same series with a legend entry.
    pub fn labelled(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// The same series in another line style.
    pub fn styled(mut self, style: LineStyle) -> Self {
        self.style = style;
        self
    }

    /// The same series with markers.
    pub fn with_markers(mut self) -> Self {
        self.markers = true;
        self
    }
}

/// Line style: the paper draws loading (ȧ > 0) solid and unloading (ȧ < 0) dashed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum LineStyle {
    /// Solid.
    Solid,
    /// Dashed.
    Dashed,
    /// Dotted.
    Dotted,
    /// No line (markers only).
    None,
}

/// Colour of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Colour {
    /// Position `t ∈ [0, 1]` on the figure's sequential colour map, dark (0) to light (1): the
    /// paper's "dark to light" along a parameter.
    Shade(f64),
    /// Black.
    Black,
    /// A named accent colour.
    Accent(Accent),
}

/// Accent colours for reference curves (analytical solutions, trends).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Accent {
    /// Blue.
    Blue,
    /// Light blue (the light partner of [`Accent::Blue`]).
    LightBlue,
    /// Red.
    Red,
    /// Light red (the light partner of [`Accent::Red`]).
    LightRed,
    /// Magenta.
    Magenta,
    /// Grey.
    Grey,
}

/// A table of text cells (Table 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// Column headers.
    pub header: Vec<String>,
    /// Rows of cells, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

/// How much work a figure may spend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quality {
    /// The paper's resolution and tolerances (`poro figure`).
    Full,
    /// Coarser grids of parameters and resolution that still show each claim (tests, CI).
    Quick,
}
