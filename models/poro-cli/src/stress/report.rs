//! `stress.csv` and the printed summary of a map.

use super::case::{Class, Outcome};
use super::covering;
use super::design::{amplitude_pairs, PERIODS_OVER_PI};
use crate::output::csv_document;
use crate::scenario::{Discretisation, Integrator};
use poroelastic::simulation::Drainage;
use std::fmt::Write;
use std::io;

/// Header of `stress.csv`.
pub const HEADER: &str = "id,phi0,amplitude,period_over_pi,elasticity,permeability,\
discretisation,integrator,outcome,n,correction,cycles,regime,periodic_rms,mass_rel,phi_min,\
phi_max,agreement,wall_seconds,message,check_n,control,waveform,drainage,offset,formulation,\
exact_check,exact_error,warnings,material,confirmation";

/// The CSV text, one row per case in design order (written by the `csv` crate: text fields
/// are quoted where they hold a comma or a quote).
pub fn csv(outcomes: &[Outcome]) -> io::Result<String> {
    csv_document(
        HEADER,
        outcomes.iter().map(|o| {
            let c = &o.case;
            vec![
                c.id.to_string(),
                c.phi0.to_string(),
                c.amplitude.to_string(),
                c.period_over_pi.to_string(),
                c.elasticity.to_string(),
                c.permeability.to_string(),
                c.discretisation.to_string(),
                c.integrator.to_string(),
                o.class.name().to_string(),
                o.n.to_string(),
                o.correction.clone(),
                o.cycles.to_string(),
                o.regime.to_string(),
                format!("{:e}", o.periodic_rms),
                format!("{:e}", o.mass_rel),
                o.phi_min.to_string(),
                o.phi_max.to_string(),
                format!("{:e}", o.agreement),
                format!("{:.3}", o.wall_seconds),
                o.message.clone(),
                o.check_n.to_string(),
                c.control.to_string(),
                c.waveform.to_string(),
                c.drainage.to_string(),
                c.offset.to_string(),
                c.formulation.map_or(String::new(), |f| f.to_string()),
                o.exact_check.to_string(),
                format!("{:e}", o.exact_error),
                o.warnings.to_string(),
                if c.layered { "layered" } else { "homogeneous" }.to_string(),
                o.confirmation.clone(),
            ]
        }),
    )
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

/// The outcomes of the cases of one cell of a table: their letters in case order (P pass,
/// C corrected, E error, U unverified, D defect), or, for more than [`LETTERS`] cases, the count
/// of each letter (`P12 E3`); `·` for none.
fn cell<'a>(outcomes: impl Iterator<Item = &'a Outcome>) -> String {
    let letters: Vec<char> = outcomes.map(|o| letter(o.class)).collect();
    if letters.is_empty() {
        return "·".into();
    }
    if letters.len() <= LETTERS {
        return letters.into_iter().collect();
    }
    "PCEUD"
        .chars()
        .filter_map(|l| {
            let n = letters.iter().filter(|&&x| x == l).count();
            (n > 0).then(|| format!("{l}{n}"))
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Cases a cell lists by letter before it counts them.
const LETTERS: usize = 8;

/// The counts per outcome, a text heat map (rows (φ0, A), columns T/π, each cell the outcomes
/// of the cases there: P pass, C corrected, E error, U unverified, D defect, · none) and the
/// same by protocol (rows control, waveform and whether pre-loaded; columns the drainage).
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
    let warned = outcomes.iter().filter(|o| o.warnings > 0).count();
    let _ = writeln!(
        out,
        "\nruns with warnings (a porosity outside (0, 1), a linearised run beyond the \
         small-strain bound): {warned}"
    );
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
            let cell = cell(here.iter().copied().filter(|o| o.case.period_over_pi == t));
            let _ = write!(out, " {cell} |");
        }
        let _ = writeln!(out);
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "| control | waveform | offset | piston | wall | both |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    let mut protocols: Vec<_> = outcomes
        .iter()
        .map(|o| (o.case.control, o.case.waveform, o.case.offset > 0.0))
        .collect();
    protocols.dedup();
    protocols.sort_by_key(|&(c, w, l)| (c as u8, w as u8, l));
    protocols.dedup();
    for (control, waveform, loaded) in protocols {
        let _ = write!(
            out,
            "| {control} | {waveform} | {} |",
            if loaded { "o" } else { "0" }
        );
        for drainage in Drainage::ALL {
            let cell = cell(outcomes.iter().filter(|o| {
                let c = &o.case;
                (c.control, c.waveform, c.offset > 0.0, c.drainage)
                    == (control, waveform, loaded, drainage)
            }));
            let _ = write!(out, " {cell} |");
        }
        let _ = writeln!(out);
    }
    let _ = writeln!(out);
    let _ = writeln!(out, "| axis | value | outcomes |");
    let _ = writeln!(out, "|---|---|---|");
    for axis in BY_VALUE {
        for (v, name) in value_names(axis).iter().enumerate() {
            let here = outcomes
                .iter()
                .filter(|o| covering::value(&o.case, axis) == Some(v));
            let _ = writeln!(
                out,
                "| {} | {name} | {} |",
                covering::AXIS_NAMES[axis],
                cell(here)
            );
        }
    }
    out
}

/// The axes that the summary breaks the outcomes down by, value by value (the others are the
/// rows and columns of its first two tables).
const BY_VALUE: [usize; 7] = [
    covering::ELASTICITY,
    covering::PERMEABILITY,
    covering::LAYERED,
    covering::DISCRETISATION,
    covering::INTEGRATOR,
    covering::FORMULATION,
    covering::DRAINAGE,
];

/// The names of the values of `axis` (an axis that the summary or the picture breaks the
/// outcomes down by), in the order of [`covering::value`].
pub fn value_names(axis: usize) -> Vec<String> {
    match axis {
        covering::ELASTICITY => covering::ELASTICITY_SPECS.map(String::from).to_vec(),
        covering::PERMEABILITY => covering::PERMEABILITY_SPECS.map(String::from).to_vec(),
        covering::LAYERED => vec!["homogeneous".into(), "layered".into()],
        covering::DISCRETISATION => Discretisation::ALL.map(|d| d.to_string()).to_vec(),
        covering::INTEGRATOR => Integrator::ALL.map(|i| i.to_string()).to_vec(),
        covering::FORMULATION => vec!["eulerian".into(), "lagrangian".into()],
        covering::DRAINAGE => Drainage::ALL.map(|d| d.to_string()).to_vec(),
        covering::PROTOCOL => covering::PROTOCOLS
            .map(|(c, w)| format!("{c} {w}"))
            .to_vec(),
        _ => Vec::new(),
    }
}
