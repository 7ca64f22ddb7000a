//! The stability map as a picture: `DIR/stability-map.png` (and `.svg`, `.csv`) through the
//! figure renderer of `poro-figures`. One panel per relaxed porosity φ0; in each, every case
//! is a marker at (T/π, A) on logarithmic axes, coloured by its outcome (blue pass, magenta
//! corrected, red error, black unverified or defect).

use super::case::{Class, Outcome};
use super::design::PHI0;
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
    let panels = PHI0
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
    Figure {
        name: NAME,
        title: format!(
            "Stability map ({} cases): outcome over period and amplitude",
            outcomes.len()
        ),
        columns: 3,
        panels,
        table: None,
        measurements: Vec::new(),
    }
}
