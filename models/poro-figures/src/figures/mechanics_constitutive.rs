//! Figure 17 of the paper (`mechanics-constitutive`, appendix E): A = 0.09, T = 0.03π,
//! φ0 = 0.75 with four constitutive pairs, one column each: Hencky / Kozeny–Carman, linear /
//! Kozeny–Carman, Hencky / constant, linear / constant permeability.
//!
//! Rows ("as in figure 5"): profiles of u_s/A and Δφ/Δφ^M against X at phases 0, 0.1, …, 1;
//! q_f/q_f* against t at X = 0, 0.1, …, 1; the σ'(a, t) phase portrait from rest to 20T.
//!
//! Measurements (claim 8 of docs/figures.md): `qf_asymmetry_<elasticity>_<permeability>` = |min q_f(a, t)| /
//! max q_f(a, t) over the periodic cycle. The paper: the asymmetry exists even for linear /
//! constant (kinematic nonlinearity), is strongly amplified by Kozeny–Carman and slightly
//! moderated by Hencky. Also `dphi_asymmetry_…` (the same for Δφ(a, t)).

use crate::common::{
    asymmetry, column_figure, displacement, fluid_flux, measurement, porosity_change, Case, Row,
};
use crate::model::{Figure, Quality};
use crate::FigureError;

const NAME: &str = "mechanics-constitutive";

/// The constitutive pairs of the columns (elasticity, permeability), in the paper's order.
pub const PAIRS: [(&str, &str); 4] = [
    ("hencky", "kozeny-carman"),
    ("linear", "kozeny-carman"),
    ("hencky", "constant"),
    ("linear", "constant"),
];

/// Computes `mechanics-constitutive`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<(Case, String)> = PAIRS
        .iter()
        .map(|&(e, k)| {
            (
                Case::paper(0.75, 0.09, 0.03).with_laws(e, k),
                format!("{e} / {k}"),
            )
        })
        .collect();
    let rows: &[Row] = match quality {
        Quality::Full => &[
            Row::Profile("u_s/A", "u_s/A", displacement),
            Row::Profile("Δφ/Δφ^M", "Δφ/Δφ^M", porosity_change),
            Row::TimeSeries("q_f/q_f^*", "q_f/q_f^*", fluid_flux),
            Row::Portrait,
        ],
        Quality::Quick => &[
            Row::Profile("Δφ/Δφ^M", "Δφ/Δφ^M", porosity_change),
            Row::TimeSeries("q_f/q_f^*", "q_f/q_f^*", fluid_flux),
        ],
    };
    let (panels, runs) = column_figure(&cases, rows, quality, NAME)?;
    let mut measurements = Vec::new();
    for r in &runs {
        let (e, k) = (r.case.elasticity, r.case.permeability);
        let s = &r.periodic.samples;
        measurements.push(measurement(
            format!("qf_asymmetry_{e}_{k}"),
            asymmetry(s.iter().map(|s| s.piston.q_f)),
            "|min| / max of q_f(a,t) over the periodic cycle",
        ));
        measurements.push(measurement(
            format!("dphi_asymmetry_{e}_{k}"),
            asymmetry(s.iter().map(|s| s.piston.dphi)),
            "|min| / max of Δφ(a,t) over the periodic cycle",
        ));
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 17: φ_0 = 0.75, A = 0.09, T = 0.03π, four constitutive pairs".into(),
        columns: cases.len(),
        panels,
        table: None,
        measurements,
    })
}
