//! The files of a history run (a non-periodic protocol, `crate::protocol_run`; names and
//! columns are documented in `docs/cli.md` and are a contract):
//!
//! * `history.csv`: `t,a,phi_piston,sigma_piston,qf_piston,qf_mid`, one row per sample from
//!   t = 0 (at least `samples` rows evenly spaced, plus every corner of the waveform);
//! * `probes.csv` (only with probes): `t,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p`;
//! * `run.png`, `run.svg` (output `plots`): the run's picture (`crate::plots`);
//! * `summary.json`: the parameters (the protocol's keys among them), the protocol as run
//!   (control, waveform, offset, end time, whether it ended at equilibrium, the exact static
//!   settlement), grid, stats, mass_error, warnings (`poroelastic::diagnosis::warnings`).
//!
//! A `cycle.csv` or `profiles.csv` of an earlier periodic run in the same directory is
//! removed (it would not belong to this run), and so is a picture of an earlier run when
//! `plots` is not asked for. The files are written as one set (`crate::output::FileSet`).

use crate::error::CliError;
use crate::output::{numbers_document, point_row, FileSet, PROBES_HEADER};
use crate::plots;
use crate::protocol_run::ProtocolRun;
use crate::refine::describe;
use poroelastic::simulation::model::Sample;
use serde_json::json;
use std::io;
use std::path::Path;

/// Header of `history.csv`.
pub const HISTORY_HEADER: &str = "t,a,phi_piston,sigma_piston,qf_piston,qf_mid";

/// The rows of `history.csv` ([`HISTORY_HEADER`]).
pub fn history_rows(samples: &[Sample]) -> impl Iterator<Item = [f64; 6]> + '_ {
    samples.iter().map(|s| {
        [
            s.t,
            s.a,
            s.piston.phi,
            s.piston.sigma,
            s.piston.q_f,
            s.middle.q_f,
        ]
    })
}

/// The rows of `probes.csv` of a history run ([`PROBES_HEADER`]): every probe at every sample.
pub fn probe_rows(samples: &[Sample]) -> impl Iterator<Item = [f64; 11]> + '_ {
    samples
        .iter()
        .flat_map(|s| s.probes.iter().map(move |p| point_row(s.t, p)))
}

/// `history.csv` of `samples`.
pub fn history_csv(samples: &[Sample]) -> io::Result<String> {
    numbers_document(HISTORY_HEADER, history_rows(samples))
}

fn finite_or_null(x: f64) -> serde_json::Value {
    if x.is_finite() {
        json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// `summary.json` of a history run.
pub fn protocol_summary(run: &ProtocolRun) -> serde_json::Value {
    let r = &run.result;
    let s = &r.stats;
    let p = &run.scenario.protocol;
    json!({
        "parameters": run.scenario,
        "protocol": {
            "control": p.control.name(),
            "waveform": p.waveform.name(),
            "offset": p.offset,
            "ramp_time": p.ramp_time,
            "table": p.table,
            "t_end": r.t_end,
            "t_end_given": p.t_end.is_some(),
            "at_equilibrium": r.at_equilibrium,
            "equilibrium_departure": finite_or_null(r.departure),
            "final_settlement": finite_or_null(r.final_settlement),
            "rows": r.samples.len(),
        },
        "grid": {
            "description": describe(&run.grid),
            "n": run.grid.resolution(),
        },
        "stats": {
            "steps": s.accepted_steps,
            "rejected_steps": s.rejected_steps,
            "rhs_evals": s.total_rhs_evals(),
            "jacobian_evals": s.jacobian_evals,
            "lu_factorisations": s.lu_factorisations,
            "newton_iterations": s.newton_iterations,
            "wall_seconds": r.wall_seconds,
        },
        "mass_error": r.mass_error,
        "warnings": run.warnings(),
    })
}

/// Writes the files of a history run into `dir` (created if needed) as one [`FileSet`]
/// (`history.csv`, the picture `run.png` and `run.svg` with the output `plots`, drawn in memory
/// before anything is written by `crate::plots`, `probes.csv` with probes, and `summary.json`
/// last).
pub fn write_protocol_run(dir: &Path, run: &ProtocolRun) -> Result<(), CliError> {
    let picture = run
        .scenario
        .outputs
        .plots
        .then(|| plots::draw(&plots::history_figure(run)))
        .transpose()?;
    let summary = serde_json::to_string_pretty(&protocol_summary(run)).map_err(io::Error::other)?;
    let mut set = FileSet::default();
    plots::put_picture(&mut set, picture);
    set.put(
        "history.csv",
        Some(history_csv(&run.result.samples)?.into_bytes()),
    );
    let probes = (!run.scenario.probes.is_empty())
        .then(|| numbers_document(PROBES_HEADER, probe_rows(&run.result.samples)))
        .transpose()?;
    set.put("probes.csv", probes.map(String::into_bytes));
    set.put("cycle.csv", None);
    set.put("profiles.csv", None);
    set.put("summary.json", Some(summary.into_bytes()));
    set.write(dir)
}
