//! The figure definitions, one module per figure of the paper, and their registry.
//!
//! Each module's `figure(quality)` runs the model for the figure's cases and returns the
//! [`Figure`] as data; [`build`] finds a figure by the paper's label.

use crate::model::{Figure, Quality};
use crate::FigureError;

pub mod a_impact;
pub mod constitutive;
pub mod convergence_nx;
pub mod different_a;
pub mod different_phi0;
pub mod different_t;
pub mod early_time;
pub mod example;
pub mod localisation_a;
pub mod localisation_t;
pub mod logar_lpe;
pub mod logar_qs;
pub mod mechanics_constitutive;
mod numerics_support;
pub mod phi0_impact;
mod study_support;
pub mod table_tpe;
pub mod tolerances;
pub mod transition;

/// The paper's labels of figures 2–17 and Table 1, in the paper's order, with the paper's
/// numbering.
pub const FIGURES: [(&str, &str); 17] = [
    ("example", "Figure 2"),
    ("logar-lpe", "Figure 3"),
    ("logar-qs", "Figure 4"),
    ("different-t", "Figure 5"),
    ("localisation-t", "Figure 6"),
    ("a-impact", "Figure 7"),
    ("different-a", "Figure 8"),
    ("localisation-a", "Figure 9"),
    ("phi0-impact", "Figure 10"),
    ("different-phi0", "Figure 11"),
    ("table-tpe", "Table 1"),
    ("constitutive", "Figure 12"),
    ("early-time", "Figure 13"),
    ("transition", "Figure 14"),
    ("convergence-nx", "Figure 15"),
    ("tolerances", "Figure 16"),
    ("mechanics-constitutive", "Figure 17"),
];

/// Computes the figure called `name` (one of [`FIGURES`]).
pub fn build(name: &str, quality: Quality) -> Result<Figure, FigureError> {
    match name {
        "example" => example::figure(quality),
        "logar-lpe" => logar_lpe::figure(quality),
        "logar-qs" => logar_qs::figure(quality),
        "different-t" => different_t::figure(quality),
        "localisation-t" => localisation_t::figure(quality),
        "a-impact" => a_impact::figure(quality),
        "different-a" => different_a::figure(quality),
        "localisation-a" => localisation_a::figure(quality),
        "phi0-impact" => phi0_impact::figure(quality),
        "different-phi0" => different_phi0::figure(quality),
        "table-tpe" => table_tpe::figure(quality),
        "constitutive" => constitutive::figure(quality),
        "early-time" => early_time::figure(quality),
        "transition" => transition::figure(quality),
        "convergence-nx" => convergence_nx::figure(quality),
        "tolerances" => tolerances::figure(quality),
        "mechanics-constitutive" => mechanics_constitutive::figure(quality),
        _ => Err(FigureError::UnknownFigure {
            name: name.to_string(),
            allowed: FIGURES.map(|(n, _)| n).join(", "),
        }),
    }
}
