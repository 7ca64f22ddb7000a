//! `poro units`: the poroelastic time scale T_pe = μL²/(k0 H_A) = L²/(k_h H_A) of SI inputs and
//! the dimensionless amplitude A = amplitude/L (the peak compression) and period
//! T = (1/f)/T_pe (paper §2.8, Table 1), with the `poro run` line of the dimensionless case.
//!
//! The permeability is either intrinsic, k0 (m²) (`--permeability`, with the fluid viscosity μ
//! [Pa·s], `--viscosity`, water by default), or hydraulic, k_h = k0/μ [m⁴/(N·s)]
//! (`--hydraulic-permeability`), the form in which cartilage permeabilities are usually
//! reported. The modulus is the aggregate (oedometric, confined-compression) modulus
//! H_A = Λ + 2G, the model's M. Every value may carry a unit (`crate::quantity`: `2mm`,
//! `0.5MPa`, `1Hz`, `2s`, `1e-15m^4/Ns`); a bare number is in SI units.
//!
//! **A hydraulic permeability passed as an intrinsic one** gives a T_pe smaller by μ (1000×
//! for water). The two cannot be told apart by value alone (Table 1 has intrinsic
//! permeabilities from 7.5e-19 to 2e-15 m²; cartilage's hydraulic permeability is of order
//! 1e-15 m⁴/(N·s)), so the mistake is made visible: a bare `--permeability` (no unit) is
//! followed by a note that names both readings and the T_pe of the other one, and an intrinsic
//! permeability above [`MAX_PLAUSIBLE_INTRINSIC_PERMEABILITY`] = 1e-12 m² (about one darcy, a
//! fine sand; 500× the most permeable tissue of Table 1, brain ECM at 2e-15 m²) is warned of as
//! implausible for a soft porous material.

use crate::console::Console;
use crate::error::CliError;
use crate::quantity::{parse_quantity, Dimension, Quantity};
use clap::Args;
use poroelastic::dimensional::{DimensionalParameters, WATER_VISCOSITY};

/// Intrinsic permeabilities above this (m²) are warned of as implausible for a soft porous
/// material (module documentation).
pub const MAX_PLAUSIBLE_INTRINSIC_PERMEABILITY: f64 = 1e-12;

fn reader(dimension: Dimension) -> impl Fn(&str) -> Result<Quantity, String> + Clone {
    move |text| parse_quantity(text, dimension)
}

fn si_reader(dimension: Dimension) -> impl Fn(&str) -> Result<f64, String> + Clone {
    move |text| parse_quantity(text, dimension).map(|q| q.si)
}

/// `poro units` (SI inputs; each value may carry a unit).
#[derive(Debug, Clone, Args)]
#[command(allow_negative_numbers = true)]
pub struct UnitsArgs {
    /// Relaxed thickness of the layer L (m), e.g. 2mm.
    #[arg(long, value_parser = si_reader(Dimension::Length))]
    pub length: f64,
    /// Intrinsic permeability k0 (m²), e.g. 7.5e-18m^2 (with --viscosity); or give
    /// --hydraulic-permeability.
    #[arg(long, value_parser = reader(Dimension::IntrinsicPermeability))]
    pub permeability: Option<Quantity>,
    /// Hydraulic permeability k0/μ [m⁴/(N·s)], e.g. 1e-15m^4/Ns (as usually reported for
    /// cartilage); replaces --permeability and --viscosity.
    #[arg(long, value_parser = si_reader(Dimension::HydraulicPermeability))]
    pub hydraulic_permeability: Option<f64>,
    /// Aggregate (oedometric, confined-compression) modulus H_A = M (Pa), e.g. 0.5MPa.
    #[arg(long, visible_alias = "aggregate-modulus", value_parser = si_reader(Dimension::Pressure))]
    pub modulus: f64,
    /// Fluid viscosity μ [Pa·s] (default: water, 1e-3), with --permeability.
    #[arg(long, default_value_t = WATER_VISCOSITY, value_parser = si_reader(Dimension::Viscosity))]
    pub viscosity: f64,
    /// Loading frequency f (Hz), e.g. 1Hz, or the loading period with a time unit, e.g. 2s.
    #[arg(long, value_parser = si_reader(Dimension::Frequency))]
    pub frequency: f64,
    /// Peak piston compression (m), e.g. 0.3mm: the amplitude of a(t) = (A/2)(1 − cos 2πft) in
    /// metres (mean half of it).
    #[arg(long, value_parser = si_reader(Dimension::Length))]
    pub amplitude: f64,
    /// Relaxed porosity φ0.
    #[arg(long)]
    pub porosity: f64,
}

/// The time scale and the dimensionless loading of SI inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Units {
    /// The poroelastic time T_pe = μL²/(k0 M) = L²/(k_h M), in seconds.
    pub t_pe: f64,
    /// The dimensionless amplitude A = amplitude/L.
    pub amplitude: f64,
    /// The dimensionless period T = (1/f)/T_pe.
    pub period: f64,
    /// The hydraulic permeability k_h = k0/μ used, m⁴/(N·s).
    pub hydraulic_permeability: f64,
    /// The aggregate modulus H_A = M used, Pa.
    pub aggregate_modulus: f64,
    /// Warnings and notes about the inputs (module documentation), one line each.
    pub notes: Vec<String>,
    /// The `poro run` line of the dimensionless case.
    pub run_line: String,
}

/// The intrinsic permeability k0 (m²) and viscosity of `args`: one of the two permeabilities,
/// the hydraulic one as k0 = k_h μ with μ = 1 Pa·s (T_pe depends on k0/μ only).
fn permeability(args: &UnitsArgs) -> Result<(f64, f64), CliError> {
    match (args.permeability, args.hydraulic_permeability) {
        (Some(k0), None) => Ok((k0.si, args.viscosity)),
        (None, Some(kh)) => Ok((kh, 1.0)),
        (Some(k0), Some(_)) => Err(CliError::out_of_range(
            "permeability",
            k0.si,
            "either --permeability (intrinsic, m²) or --hydraulic-permeability (m⁴/(N·s)), \
             not both",
        )),
        (None, None) => Err(CliError::out_of_range(
            "permeability",
            "none",
            "--permeability K0 (intrinsic, m², with --viscosity) or \
             --hydraulic-permeability KH (m⁴/(N·s))",
        )),
    }
}

/// Converts the SI inputs of `args`.
pub fn convert(args: &UnitsArgs) -> Result<Units, CliError> {
    let (k0, viscosity) = permeability(args)?;
    let problem = DimensionalParameters {
        length: args.length,
        amplitude: args.amplitude,
        relaxed_porosity: args.porosity,
        permeability: k0,
        modulus: args.modulus,
        viscosity,
        frequency: args.frequency,
    };
    let t_pe = problem.poroelastic_time().map_err(CliError::Model)?;
    let parameters = problem.to_parameters().map_err(CliError::Model)?;
    let hydraulic = k0 / viscosity;
    let mut notes = Vec::new();
    if let Some(k) = args.permeability {
        if k.si > MAX_PLAUSIBLE_INTRINSIC_PERMEABILITY {
            notes.push(format!(
                "warning: an intrinsic permeability k0 = {:e} m² is implausible for a soft \
                 porous material (above {MAX_PLAUSIBLE_INTRINSIC_PERMEABILITY:e} m², a fine \
                 sand); a hydraulic permeability [m⁴/(N·s)] goes in --hydraulic-permeability",
                k.si
            ));
        }
        if !k.unit_given {
            notes.push(format!(
                "note: --permeability {0:e} is read as an intrinsic permeability k0 = {0:e} m² \
                 (hydraulic k0/μ = {1:e} m⁴/(N·s) with μ = {2} Pa·s); if {0:e} is a hydraulic \
                 permeability [m⁴/(N·s)], as tissue permeabilities are often reported, pass \
                 --hydraulic-permeability {0:e} instead (T_pe = {3:.6e} s, {4}× larger). Write \
                 {0:e}m^2 to state the unit.",
                k.si,
                hydraulic,
                viscosity,
                t_pe / viscosity,
                1.0 / viscosity
            ));
        }
    }
    let run_line = format!(
        "poro run --phi0 {} --amplitude {} --period {}",
        parameters.phi0(),
        parameters.amplitude(),
        parameters.period()
    );
    Ok(Units {
        t_pe,
        amplitude: parameters.amplitude(),
        period: parameters.period(),
        hydraulic_permeability: hydraulic,
        aggregate_modulus: args.modulus,
        notes,
        run_line,
    })
}

/// Runs `poro units`.
pub fn execute(args: &UnitsArgs, console: &dyn Console) -> Result<(), CliError> {
    let units = convert(args)?;
    for note in &units.notes {
        console.complain(note);
    }
    say!(console, "T_pe = {:.6e} s", units.t_pe);
    say!(console, "A = {:.6e}", units.amplitude);
    say!(
        console,
        "T = {:.6e} (= {:.6e} pi)",
        units.period,
        units.period / std::f64::consts::PI
    );
    say!(
        console,
        "with the aggregate (oedometric) modulus H_A = M = {:e} Pa and the hydraulic \
         permeability k0/μ = {:e} m⁴/(N·s)",
        units.aggregate_modulus,
        units.hydraulic_permeability
    );
    say!(console, "{}", units.run_line);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Command {
        #[command(flatten)]
        units: UnitsArgs,
    }

    fn args(line: &[&str]) -> UnitsArgs {
        Command::try_parse_from(std::iter::once("units").chain(line.iter().copied()))
            .unwrap()
            .units
    }

    /// Table 1's cartilage row: L = 2 mm, k0 = 7.5e-18 m², M = 5 MPa, μ = 1e-3 Pa·s:
    /// T_pe = 1e-3·(2e-3)²/(7.5e-18·5e6) = 106.67 s.
    const CARTILAGE_T_PE: f64 = 1e-3 * 4e-6 / (7.5e-18 * 5e6);

    #[test]
    fn hydraulic_and_intrinsic_permeabilities_with_units_agree() {
        let common = [
            "--length",
            "2mm",
            "--modulus",
            "5MPa",
            "--frequency",
            "10s",
            "--amplitude",
            "0.3mm",
            "--porosity",
            "0.8",
        ];
        let intrinsic = [&common[..], &["--permeability", "7.5e-18m^2"]].concat();
        let hydraulic = [&common[..], &["--hydraulic-permeability", "7.5e-15m^4/Ns"]].concat();
        let a = convert(&args(&intrinsic)).unwrap();
        let b = convert(&args(&hydraulic)).unwrap();
        approx::assert_relative_eq!(a.t_pe, CARTILAGE_T_PE, max_relative = 1e-15);
        approx::assert_relative_eq!(b.t_pe, CARTILAGE_T_PE, max_relative = 1e-15);
        approx::assert_relative_eq!(a.amplitude, 0.15, max_relative = 1e-15);
        approx::assert_relative_eq!(a.period, 10.0 / CARTILAGE_T_PE, max_relative = 1e-15);
        assert!(a.notes.is_empty() && b.notes.is_empty(), "{:?}", a.notes);
        assert_eq!(
            a.run_line,
            format!(
                "poro run --phi0 0.8 --amplitude {} --period {}",
                a.amplitude, a.period
            )
        );
    }

    #[test]
    fn a_hydraulic_permeability_passed_as_intrinsic_is_made_visible() {
        // A new user's mistake: cartilage's hydraulic permeability 1e-15 m⁴/(N·s) passed as
        // --permeability gives T_pe 1000× too small; the note says so and gives the other T_pe.
        let line = [
            "--length",
            "2mm",
            "--modulus",
            "0.5MPa",
            "--frequency",
            "1Hz",
            "--amplitude",
            "0.2mm",
            "--porosity",
            "0.8",
            "--permeability",
            "1e-15",
        ];
        let units = convert(&args(&line)).unwrap();
        approx::assert_relative_eq!(
            units.t_pe,
            1e-3 * 4e-6 / (1e-15 * 5e5),
            max_relative = 1e-15
        );
        assert_eq!(units.notes.len(), 1, "{:?}", units.notes);
        let note = &units.notes[0];
        assert!(
            note.contains("--hydraulic-permeability 1e-15 instead"),
            "{note}"
        );
        assert!(
            note.contains(&format!("T_pe = {:.6e} s", 1000.0 * units.t_pe)),
            "{note}"
        );
        assert!(note.contains("1000× larger"), "{note}");
        // An implausible intrinsic permeability is warned of even with its unit.
        let line = [
            "--length",
            "2mm",
            "--modulus",
            "0.5MPa",
            "--frequency",
            "1Hz",
            "--amplitude",
            "0.2mm",
            "--porosity",
            "0.8",
            "--permeability",
            "1e-10m^2",
        ];
        let units = convert(&args(&line)).unwrap();
        assert_eq!(units.notes.len(), 1);
        assert!(units.notes[0].starts_with("warning: an intrinsic permeability k0 = 1e-10"));
    }

    #[test]
    fn exactly_one_permeability_is_required() {
        let base = [
            "--length",
            "1mm",
            "--modulus",
            "1e4",
            "--frequency",
            "0.01",
            "--amplitude",
            "1e-4",
            "--porosity",
            "0.5",
        ];
        let neither = convert(&args(&base)).unwrap_err().to_string();
        assert!(neither.contains("--hydraulic-permeability"), "{neither}");
        let both = [
            &base[..],
            &[
                "--permeability",
                "1e-15",
                "--hydraulic-permeability",
                "1e-12",
            ],
        ]
        .concat();
        let both = convert(&args(&both)).unwrap_err().to_string();
        assert!(both.contains("not both"), "{both}");
        assert!(Command::try_parse_from(
            ["units"]
                .iter()
                .chain(&base)
                .chain(&["--permeability", "1e-15kg"])
                .copied()
        )
        .is_err());
    }
}
