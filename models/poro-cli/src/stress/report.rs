//! `stress.csv` and the printed summary of a map.

use super::case::{Class, Outcome};
use super::design::{amplitude_pairs, PERIODS_OVER_PI};
use std::fmt::Write;

/// Header of `stress.csv`.
pub const HEADER: &str = "id,phi0,amplitude,period_over_pi,elasticity,permeability,\
discretisation,integrator,outcome,n,correction,cycles,regime,periodic_rms,mass_rel,phi_min,\
phi_max,agreement,wall_seconds,message,check_n";

fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}

/// The CSV text, one row per case in design order.
pub fn csv(outcomes: &[Outcome]) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    for o in outcomes {
        let c = &o.case;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{:e},{:e},{},{},{:e},{:.3},{},{}",
            c.id,
            c.phi0,
            c.amplitude,
            c.period_over_pi,
            c.elasticity,
            c.permeability,
            c.discretisation,
            c.integrator,
            o.class.name(),
            o.n,
            quoted(&o.correction),
            o.cycles,
            o.regime,
            o.periodic_rms,
            o.mass_rel,
            o.phi_min,
            o.phi_max,
            o.agreement,
            o.wall_seconds,
            quoted(&o.message),
            o.check_n
        );
    }
    out
}

fn letter(class: Class) -> char {
    match class {
        Class::Pass => 'P',
        Class::Corrected => 'C',
        Class::Error => 'E',
        Class::Unverified => 'U',
        Class::Defect => 'D',
    }
}

/// The counts per outcome, and a text heat map: rows (φ0, A), columns T/π, each cell the
/// outcomes of the cases there (P pass, C corrected, E error, U unverified, D defect, · none).
pub fn summary(outcomes: &[Outcome]) -> String {
    let mut out = String::new();
    let classes = [
        Class::Pass,
        Class::Corrected,
        Class::Error,
        Class::Unverified,
        Class::Defect,
    ];
    let _ = writeln!(out, "| outcome | cases | wall time (s) |");
    let _ = writeln!(out, "|---|---|---|");
    for class in classes {
        let of: Vec<_> = outcomes.iter().filter(|o| o.class == class).collect();
        let wall = of.iter().fold(0.0, |sum, o| sum + o.wall_seconds);
        let _ = writeln!(out, "| {} | {} | {wall:.1} |", class.name(), of.len());
    }
    let _ = writeln!(out, "| total | {} | |", outcomes.len());
    let _ = writeln!(out);
    let _ = write!(out, "| φ0 | A |");
    for t in PERIODS_OVER_PI {
        let _ = write!(out, " {t}π |");
    }
    let _ = writeln!(out);
    let _ = writeln!(out, "|---|---|{}", "---|".repeat(PERIODS_OVER_PI.len()));
    for (phi0, a) in amplitude_pairs() {
        let here: Vec<_> = outcomes
            .iter()
            .filter(|o| o.case.phi0 == phi0 && o.case.amplitude == a)
            .collect();
        if here.is_empty() {
            continue;
        }
        let _ = write!(out, "| {phi0} | {a} |");
        for t in PERIODS_OVER_PI {
            let cell: String = here
                .iter()
                .filter(|o| o.case.period_over_pi == t)
                .map(|o| letter(o.class))
                .collect();
            let _ = write!(
                out,
                " {} |",
                if cell.is_empty() { "·".into() } else { cell }
            );
        }
        let _ = writeln!(out);
    }
    out
}
