//! The data file of `poro run --target-error` (`models/poro-cli/data/front.csv`): per case,
//! the Pareto front (by RMS relative error of φ(a, t)) of the configurations that `poro run`
//! can express — integrators `bdf`, `radau5` and `sdirk` (its default tableau), discretisations
//! `chebyshev` and uniform `finite-volume` — with the case's φ0, A, T so that the CLI can pick
//! the nearest case:
//!
//! ```text
//! case,phi0,amplitude,period,integrator,discretisation,n,rtol,atol,error_rms,error_max,seconds_median
//! ```

use super::cases::case;
use super::pareto::front;
use crate::wp_csv::WpRecord;
use mol_time::sdirk::SdirkOptions;

/// Header of the front file.
pub const FRONT_HEADER: &str =
    "case,phi0,amplitude,period,integrator,discretisation,n,rtol,atol,error_rms,error_max,seconds_median";

/// The `poro run` integrator name of a harness label, if it has one.
fn cli_integrator(label: &str) -> Option<&'static str> {
    let sdirk_default = format!("sdirk:{}", SdirkOptions::default().tableau.name());
    match label {
        "bdf" => Some("bdf"),
        "radau5" => Some("radau5"),
        l if l == sdirk_default => Some("sdirk"),
        _ => None,
    }
}

/// The front file's text for the measured `points` (any cases, in the order of first
/// appearance).
pub fn render(points: &[WpRecord]) -> String {
    let mut out = format!("{FRONT_HEADER}\n");
    let mut names: Vec<&str> = Vec::new();
    for p in points {
        if !names.contains(&p.case.as_str()) {
            names.push(&p.case);
        }
    }
    for name in names {
        let Some(c) = case(name) else { continue };
        let expressible: Vec<WpRecord> = points
            .iter()
            .filter(|p| p.case == name)
            .filter(|p| p.discretisation == "chebyshev" || p.discretisation == "finite-volume")
            .filter_map(|p| {
                cli_integrator(&p.method).map(|m| WpRecord {
                    method: m.to_string(),
                    ..p.clone()
                })
            })
            .collect();
        for p in front(&expressible) {
            out.push_str(&format!(
                "{},{:e},{:e},{:e},{},{},{},{:e},{:e},{:e},{:e},{:e}\n",
                p.case,
                c.phi0,
                c.amplitude,
                c.period,
                p.method,
                p.discretisation,
                p.n,
                p.rtol,
                p.atol,
                p.error_rms,
                p.error_max,
                p.seconds_median
            ));
        }
    }
    out
}
