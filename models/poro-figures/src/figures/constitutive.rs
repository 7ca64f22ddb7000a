//! Figure 12 of the paper (`constitutive`, label `fig:constitutive`, appendix A): the
//! constitutive laws against φ in compression, φ0 = 0.75, Λ/G = 0.515.
//!
//! Panel (a): σ'(φ) (scaled by M) for linear, Hencky, Neo-Hookean and log-Neo-Hookean
//! elasticity; (b): k(φ)/k0 for Kozeny–Carman and the power law (φ/φ0)³; (c): the diffusivity
//! D(φ) = (1 − φ) k(φ) dσ'/dφ for the eight pairs (colour: elasticity; solid: Kozeny–Carman,
//! dashed: power law). The laws are those of `poroelastic::constitutive` (formulas in its module
//! docs), sampled on φ ∈ [0.005, φ0] with φ0 itself the last point, where every pair has
//! σ' = 0, k = 1, D = 1 by the normalisation. No model run is needed.
//!
//! Measurements: σ'(0.25) of each law (how much stiffer Hencky is in strong compression), and
//! D(0.25), D(0.5) of each pair with the rank of Hencky–Kozeny–Carman among the eight (the
//! paper: "roughly in the middle of this family").

use crate::model::{Accent, Axis, Colour, Figure, LineStyle, Measurement, Panel, Quality, Series};
use crate::FigureError;
use poroelastic::{
    Constitutive, Elasticity, ElasticityKind, ElasticityLaw, Permeability, PermeabilityKind,
    PermeabilityLaw, PoroError,
};

const NAME: &str = "constitutive";
/// Relaxed porosity of the figure.
pub const PHI0: f64 = 0.75;
/// Smallest porosity plotted.
pub const PHI_MIN: f64 = 0.005;
/// The elasticity laws, in the paper's order.
pub const ELASTICITY: [ElasticityKind; 4] = [
    ElasticityKind::Linear,
    ElasticityKind::Hencky,
    ElasticityKind::NeoHookean,
    ElasticityKind::LogNeoHookean,
];
/// The permeability laws of the figure.
pub const PERMEABILITY: [PermeabilityKind; 2] =
    [PermeabilityKind::KozenyCarman, PermeabilityKind::PowerLaw];

fn colour(kind: ElasticityKind) -> Colour {
    match kind {
        ElasticityKind::Linear => Colour::Black,
        ElasticityKind::Hencky => Colour::Accent(Accent::Blue),
        ElasticityKind::NeoHookean => Colour::Accent(Accent::Red),
        ElasticityKind::LogNeoHookean => Colour::Accent(Accent::Magenta),
        // Not in the paper's figure (`ELASTICITY`).
        ElasticityKind::HolmesMow => Colour::Accent(Accent::Grey),
    }
}

fn style(kind: PermeabilityKind) -> LineStyle {
    match kind {
        PermeabilityKind::KozenyCarman => LineStyle::Solid,
        _ => LineStyle::Dashed,
    }
}

/// `f` on `points` porosities from [`PHI_MIN`] to φ0 (inclusive).
fn sample(
    points: usize,
    f: impl Fn(f64) -> Result<f64, PoroError>,
) -> Result<Vec<(f64, f64)>, PoroError> {
    (0..points)
        .map(|i| {
            let phi = PHI_MIN + (PHI0 - PHI_MIN) * i as f64 / (points - 1) as f64;
            Ok((phi, f(phi)?))
        })
        .collect()
}

/// Computes `constitutive`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let points = match quality {
        Quality::Full => 300,
        Quality::Quick => 60,
    };
    let err = |source: PoroError| FigureError::Run {
        figure: NAME,
        case: format!("φ0 = {PHI0}"),
        source: Box::new(source),
    };
    let mut measurements = Vec::new();

    let mut stress = Vec::new();
    for kind in ELASTICITY {
        let law = ElasticityLaw::new(kind, PHI0).map_err(&err)?;
        stress.push(
            Series::line(
                sample(points, |p| law.stress(p)).map_err(&err)?,
                colour(kind),
            )
            .labelled(kind.name()),
        );
        measurements.push(Measurement {
            name: format!("stress_at_phi=0.25_{}", kind.name()),
            value: law.stress(0.25).map_err(&err)?,
            description: format!("σ'(φ = 0.25)/M of {} elasticity", kind.name()),
        });
    }

    let mut permeability = Vec::new();
    for kind in PERMEABILITY {
        let law = PermeabilityLaw::new(kind, PHI0).map_err(&err)?;
        permeability.push(
            Series::line(
                sample(points, |p| law.permeability(p)).map_err(&err)?,
                Colour::Black,
            )
            .styled(style(kind))
            .labelled(kind.name()),
        );
    }

    let mut diffusivity = Vec::new();
    let mut at_half = Vec::new();
    for e in ELASTICITY {
        for k in PERMEABILITY {
            let pair = Constitutive::new(
                ElasticityLaw::new(e, PHI0).map_err(&err)?,
                PermeabilityLaw::new(k, PHI0).map_err(&err)?,
            )
            .map_err(&err)?;
            let label = format!("{} + {}", e.name(), k.name());
            diffusivity.push(
                Series::line(
                    sample(points, |p| pair.diffusivity(p)).map_err(&err)?,
                    colour(e),
                )
                .styled(style(k))
                .labelled(label.clone()),
            );
            for phi in [0.25, 0.5] {
                let d = pair.diffusivity(phi).map_err(&err)?;
                if phi == 0.5 {
                    at_half.push((label.clone(), d));
                }
                measurements.push(Measurement {
                    name: format!("diffusivity_at_phi={phi}_{label}"),
                    value: d,
                    description: format!("D(φ = {phi}) of {label}"),
                });
            }
        }
    }
    at_half.sort_by(|a, b| b.1.total_cmp(&a.1));
    if let Some(rank) = at_half
        .iter()
        .position(|(l, _)| l == "hencky + kozeny-carman")
    {
        measurements.push(Measurement {
            name: "rank_hencky_kozeny_carman_at_phi=0.5".to_string(),
            value: (rank + 1) as f64,
            description: "rank (1 = largest) of D(0.5) of Hencky + Kozeny–Carman among the 8 pairs"
                .to_string(),
        });
    }

    let phi_axis = || Axis::linear("φ").with_range(0.0, PHI0);
    Ok(Figure {
        name: NAME,
        title: "Figure 12: constitutive laws, φ_0 = 0.75, Λ/G = 0.515".to_string(),
        columns: 1,
        panels: vec![
            Panel {
                title: "(a) effective stress".to_string(),
                x: phi_axis(),
                y: Axis::linear("σ'/M"),
                series: stress,
            },
            Panel {
                title: "(b) permeability".to_string(),
                x: phi_axis(),
                y: Axis::linear("k/k_0"),
                series: permeability,
            },
            Panel {
                title: "(c) poroelastic diffusivity".to_string(),
                x: phi_axis(),
                y: Axis::linear("D"),
                series: diffusivity,
            },
        ],
        table: None,
        measurements,
    })
}
