//! The stability map as a picture: `DIR/stability-map.png` (and `.svg`, `.csv`) through the
//! figure renderer of `poro-figures`. One panel per relaxed porosity φ0; in each, every case
//! is a marker at (T/π, A) on logarithmic axes, coloured by its outcome (blue pass, magenta
//! corrected, red error, black unverified or defect). Then one panel per pair of axes of
//! [`PAIRS`]: the values of each axis are numbered 0, 1, … (the axis label names them in
//! order) and every case is a marker in the unit cell of its two values, placed within the
//! cell by its id (a low-discrepancy sequence, so that the markers of a cell do not overlap),
//! so each cell shows how the cases with that pair of values ended.

use super::case::{Class, Outcome};
use super::covering;
use super::design::PHI0;
use super::report::value_names;
use poro_figures::model::{Accent, Axis, Colour, Figure, LineStyle, Panel, Series};

/// File stem of the picture.
pub const NAME: &str = "stability-map";

fn colour(class: Class) -> Colour {
    match class {
        Class::Pass => Colour::Accent(Accent::Blue),
        Class::Corrected => Colour::Accent(Accent::Magenta),
        Class::Error => Colour::Accent(Accent::Red),
        Class::Unverified | Class::Defect => Colour::Black,
    }
}

/// The figure of a map's outcomes (panels only for the φ0 that occur).
pub fn figure(outcomes: &[Outcome]) -> Figure {
    let classes = [
        Class::Pass,
        Class::Corrected,
        Class::Error,
        Class::Unverified,
        Class::Defect,
    ];
    let mut panels: Vec<Panel> = PHI0
        .iter()
        .filter(|&&phi0| outcomes.iter().any(|o| o.case.phi0 == phi0))
        .map(|&phi0| Panel {
            title: format!("φ0 = {phi0}"),
            x: Axis::log("T/π").with_range(5e-5, 200.0),
            // Up to 5 so that the legend (top right) sits above the largest A = 0.45.
            y: Axis::log("A").with_range(5e-5, 5.0),
            series: classes
                .iter()
                .map(|&class| Series {
                    label: Some(class.name().to_string()),
                    points: outcomes
                        .iter()
                        .filter(|o| o.case.phi0 == phi0 && o.class == class)
                        .map(|o| (o.case.period_over_pi, o.case.amplitude))
                        .collect(),
                    style: LineStyle::None,
                    colour: colour(class),
                    markers: true,
                })
                .filter(|s| !s.points.is_empty())
                .collect(),
        })
        .collect();
    panels.extend(PAIRS.iter().map(|&(x, y)| pair_panel(outcomes, x, y)));
    Figure {
        name: NAME,
        title: format!(
            "Stability map ({} cases): outcome over period and amplitude, and by pairs of axes",
            outcomes.len()
        ),
        columns: 3,
        panels,
        table: None,
        measurements: Vec::new(),
    }
}

/// The pairs of axes (x, y) drawn after the φ0 panels.
pub const PAIRS: [(usize, usize); 4] = [
    (covering::ELASTICITY, covering::PERMEABILITY),
    (covering::PROTOCOL, covering::DRAINAGE),
    (covering::PROTOCOL, covering::LAYERED),
    (covering::INTEGRATOR, covering::DISCRETISATION),
];

/// Short names of the values of `axis` for an axis label, in the order of
/// [`covering::value`] (a prime marks the parameterised variant of the law before it;
/// `docs/stability.md` spells them out).
fn short_names(axis: usize) -> Vec<String> {
    let names: &[&str] = match axis {
        covering::ELASTICITY => &["lin", "Hen", "NH", "NH'", "LNH", "HM", "HM'"],
        covering::PERMEABILITY => &["KC", "PL", "PL'", "const", "HM", "HM'"],
        covering::PROTOCOL => &[
            "d-sine", "d-ramp", "d-table", "s-sine", "s-step", "s-ramp", "s-table",
        ],
        covering::LAYERED => &["homogeneous", "layered"],
        covering::DISCRETISATION => &["cheb", "fv"],
        _ => return value_names(axis),
    };
    names.iter().map(|n| n.to_string()).collect()
}

/// The axis of the values of `axis`, numbered, its label naming them.
fn category_axis(axis: usize) -> Axis {
    let names = short_names(axis);
    let label = names
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{i} {n}"))
        .collect::<Vec<_>>()
        .join(", ");
    Axis::linear(format!("{}: {label}", covering::AXIS_NAMES[axis]))
        .with_range(-0.5, names.len() as f64 - 0.5)
}

/// The place of case `id` within its cell: the additive recurrence of the plastic number
/// (Roberts' R2 sequence), offsets in (−0.4, 0.4)².
fn within_cell(id: usize) -> (f64, f64) {
    const G: f64 = 1.324_717_957_244_746;
    let n = id as f64 + 0.5;
    let (u, v) = ((n / G).fract(), (n / (G * G)).fract());
    (0.8 * u - 0.4, 0.8 * v - 0.4)
}

/// The panel of axes `x` and `y`: every case with a value on both.
fn pair_panel(outcomes: &[Outcome], x: usize, y: usize) -> Panel {
    let classes = [
        Class::Pass,
        Class::Corrected,
        Class::Error,
        Class::Unverified,
        Class::Defect,
    ];
    Panel {
        title: format!("{} × {}", covering::AXIS_NAMES[x], covering::AXIS_NAMES[y]),
        x: category_axis(x),
        y: category_axis(y),
        series: classes
            .iter()
            .map(|&class| Series {
                label: Some(class.name().to_string()),
                points: outcomes
                    .iter()
                    .filter(|o| o.class == class)
                    .filter_map(|o| {
                        let (i, j) = (covering::value(&o.case, x)?, covering::value(&o.case, y)?);
                        let (dx, dy) = within_cell(o.case.id);
                        Some((i as f64 + dx, j as f64 + dy))
                    })
                    .collect(),
                style: LineStyle::None,
                colour: colour(class),
                markers: true,
            })
            .filter(|s| !s.points.is_empty())
            .collect(),
    }
}
