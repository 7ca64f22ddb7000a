//! The limits quoted with a breakdown of `poro run`: when the pores close at the piston, the
//! error names the largest amplitude a run from rest survives and the largest with a periodic
//! state at the run's period ([`search`](super::search)), computed within [`QUOTE_SECONDS`], or
//! the `poro limits` command that computes them.

use super::search::Search;
use crate::error::CliError;
use crate::scenario::{PiNumber, Scenario, ScenarioFile};
use poroelastic::simulation::is_breakdown;

/// Wall-clock seconds that the limits quoted with a breakdown may take.
pub const QUOTE_SECONDS: f64 = 10.0;

/// The scenario's φ0, laws and numerics as a file (the resolution only when it was given, so
/// that the defaults follow the amplitude and period of each run of a search).
fn numerics_file(s: &Scenario) -> ScenarioFile {
    ScenarioFile {
        phi0: Some(s.phi0),
        amplitude: Some(s.amplitude),
        period: Some(PiNumber::Number(s.period)),
        elasticity: Some(s.laws.elasticity),
        permeability: Some(s.laws.permeability),
        formulation: Some(s.formulation),
        discretisation: Some(s.discretisation),
        n: (!s.n_default).then_some(s.n),
        integrator: Some(s.integrator),
        rtol: Some(s.rtol),
        atol: Some(s.atol),
        max_cycles: Some(s.max_cycles),
        periodic: Some(s.periodic),
        ..ScenarioFile::default()
    }
}

/// A breakdown of `poro run` (the pores closing at the piston) with the limits of its period
/// appended: the largest amplitude a run from rest survives and the largest with a periodic
/// state, computed within [`QUOTE_SECONDS`] (`crate::limits`); any other error unchanged.
pub fn with_limits(error: CliError, scenario: &Scenario) -> CliError {
    let CliError::Run { error, explanation } = error else {
        return error;
    };
    if !is_breakdown(&error) {
        return CliError::Run { error, explanation };
    }
    let t = scenario.period;
    let file = numerics_file(scenario);
    let quote = match Search::new(&file, Some(QUOTE_SECONDS)).limit_at(t) {
        Ok(l) => format!(
            "at T = {t:.4e} with these laws and numerics a run from rest keeps φ > 0 up to \
             A = {:.4} and a periodic state with φ > 0 exists up to A = {:.4} (both to 1 %; \
             between them use ramp_cycles, `poro limits` maps every period)",
            l.a_max_from_rest, l.a_max_periodic
        ),
        Err(_) => format!(
            "the largest admissible amplitude at T = {t:.4e} was not found within \
             {QUOTE_SECONDS} s: `poro limits --periods {t}` computes it"
        ),
    };
    CliError::Run {
        error,
        explanation: format!("{explanation}; {quote}"),
    }
}
