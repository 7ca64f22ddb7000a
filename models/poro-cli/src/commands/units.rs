//! `poro units`: the poroelastic time scale T_pe = μL²/(k0 M) of SI inputs and the dimensionless
//! amplitude A = amplitude/L (the peak compression) and period T = (1/f)/T_pe (paper §2.8, Table 1).

use crate::console::Console;
use crate::error::CliError;
use clap::Args;
use poroelastic::dimensional::DimensionalParameters;

/// `poro units` (SI inputs).
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct UnitsArgs {
    /// Relaxed length of the layer L (m).
    #[arg(long)]
    pub length: f64,
    /// Reference permeability k0 (m²).
    #[arg(long)]
    pub permeability: f64,
    /// Oedometric modulus M (Pa).
    #[arg(long)]
    pub modulus: f64,
    /// Fluid viscosity μ (Pa s) (default: water, 1e-3).
    #[arg(long, default_value_t = 1e-3)]
    pub viscosity: f64,
    /// Loading frequency f (Hz).
    #[arg(long)]
    pub frequency: f64,
    /// Peak piston compression (m): the amplitude of a(t) = (A/2)(1 − cos 2πft) in metres
    /// (mean half of it).
    #[arg(long)]
    pub amplitude: f64,
    /// Relaxed porosity φ0.
    #[arg(long)]
    pub porosity: f64,
}

/// The time scale and the dimensionless loading of SI inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// The poroelastic time T_pe = μL²/(k0 M), in seconds.
    pub t_pe: f64,
    /// The dimensionless amplitude A = amplitude/L.
    pub amplitude: f64,
    /// The dimensionless period T = (1/f)/T_pe.
    pub period: f64,
}

/// Converts the SI inputs of `args`.
pub fn convert(args: &UnitsArgs) -> Result<Units, CliError> {
    let problem = DimensionalParameters {
        length: args.length,
        amplitude: args.amplitude,
        relaxed_porosity: args.porosity,
        permeability: args.permeability,
        modulus: args.modulus,
        viscosity: args.viscosity,
        frequency: args.frequency,
    };
    let t_pe = problem.poroelastic_time().map_err(CliError::Model)?;
    let parameters = problem.to_parameters().map_err(CliError::Model)?;
    Ok(Units {
        t_pe,
        amplitude: parameters.amplitude(),
        period: parameters.period(),
    })
}

/// Runs `poro units`.
pub fn execute(args: &UnitsArgs, console: &dyn Console) -> Result<(), CliError> {
    let units = convert(args)?;
    say!(console, "T_pe = {:.6e} s", units.t_pe);
    say!(console, "A = {:.6e}", units.amplitude);
    say!(
        console,
        "T = {:.6e} (= {:.6e} pi)",
        units.period,
        units.period / std::f64::consts::PI
    );
    Ok(())
}
