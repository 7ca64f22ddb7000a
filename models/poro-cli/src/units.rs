//! `poro units`: the poroelastic time scale T_pe = μL²/(k0 M) of SI inputs and the dimensionless
//! amplitude A = amplitude/L and period T = (1/f)/T_pe (paper §2.8, Table 1).

use crate::args::UnitsArgs;
use crate::CliError;
use poroelastic::dimensional::DimensionalParameters;

/// Runs `poro units`.
pub fn execute(args: &UnitsArgs) -> Result<(), CliError> {
    let problem = DimensionalParameters {
        length: args.length,
        amplitude: args.amplitude,
        relaxed_porosity: args.porosity,
        permeability: args.permeability,
        modulus: args.modulus,
        viscosity: args.viscosity,
        frequency: args.frequency,
    };
    let t_pe = problem
        .poroelastic_time()
        .map_err(|e| CliError::Input(e.to_string()))?;
    let parameters = problem
        .to_parameters()
        .map_err(|e| CliError::Input(e.to_string()))?;
    say!("T_pe = {t_pe:.6e} s");
    say!("A = {:.6e}", parameters.amplitude());
    say!(
        "T = {:.6e} (= {:.6e} pi)",
        parameters.period(),
        parameters.period() / std::f64::consts::PI
    );
    Ok(())
}
