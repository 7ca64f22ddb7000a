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
use crate::wp_csv::{write_csv, WpRecord};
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

/// The front file for the measured `points` (any cases, in the order of first appearance).
pub fn render(points: &[WpRecord]) -> Result<Vec<u8>, csv::Error> {
    let mut names: Vec<&str> = Vec::new();
    for p in points {
        if !names.contains(&p.case.as_str()) {
            names.push(&p.case);
        }
    }
    let mut rows = Vec::new();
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
            rows.push([
                p.case.clone(),
                format!("{:e}", c.phi0),
                format!("{:e}", c.amplitude),
                format!("{:e}", c.period),
                p.method.clone(),
                p.discretisation.clone(),
                p.n.to_string(),
                format!("{:e}", p.rtol),
                format!("{:e}", p.atol),
                format!("{:e}", p.error_rms),
                format!("{:e}", p.error_max),
                format!("{:e}", p.seconds_median),
            ]);
        }
    }
    write_csv(FRONT_HEADER, rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wp_csv::parse_csv;

    #[test]
    fn the_committed_front_is_the_front_of_the_committed_measurements() {
        let points = parse_csv(include_str!("../../results/poro-wp/work_precision.csv")).unwrap();
        let front = String::from_utf8(render(&points).unwrap()).unwrap();
        assert_eq!(front, include_str!("../../results/poro-wp/front_cli.csv"));
    }
}
