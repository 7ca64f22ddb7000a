//! `poro stress --long`: the long-run check of `docs/stability.md`. The figure-2 laws (Hencky,
//! Kozeny–Carman, φ0 = 0.75) at T = π, A = 0.2 on the default numerics, integrated from rest
//! for a fixed number of cycles (default 10,000), after a run of a tenth as many in the same
//! process. Measured:
//!
//! - the mass identity on the last cycle, relative to φ0 − A (required ≤ 1e-10);
//! - drift: the largest cycle-to-cycle RMS difference once the periodic tolerance is first
//!   met (it must stay at the tolerance), and the RMS difference of φ(a, t) between the last
//!   cycle of the short and of the long run (equal phases of a periodic state);
//! - memory: the peak resident set (`VmHWM` of /proc/self/status) after the short and after
//!   the long run. The runner keeps two cycles of samples and one number per cycle, so the
//!   peak must not grow with the cycle count beyond those numbers (8 bytes a cycle).
//!
//! Writes `DIR/long.csv` (one row, the numbers above) atomically and prints them.

use crate::console::Console;
use crate::error::CliError;
use crate::output::csv_document;
use crate::plan::Plan;
use crate::scenario::{PiNumber, ScenarioFile};
use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use poroelastic::simulation::{run, Outputs, RunResult};
use std::path::Path;

/// Default cycles of the long run.
pub const CYCLES: usize = 10_000;
/// Header of `long.csv`.
pub const HEADER: &str = "cycles_short,cycles_long,mass_rel,periodic_tol,first_periodic_cycle,\
max_rms_after,drift_rms,vmhwm_short_kb,vmhwm_long_kb,wall_seconds";

/// Peak resident set size in kB (Linux; `None` elsewhere).
pub fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn long_run(cycles: usize) -> Result<(RunResult, f64), CliError> {
    let scenario = ScenarioFile {
        phi0: Some(0.75),
        amplitude: Some(0.2),
        period: Some(PiNumber::Number(std::f64::consts::PI)),
        ..ScenarioFile::default()
    }
    .resolve()?;
    let plan = Plan::new(&scenario)?;
    let constitutive = plan.constitutive;
    let mut s = plan.settings;
    s.max_seconds = None;
    s.stop = CycleStop::Fixed(cycles);
    s.options.max_steps = usize::MAX;
    s.outputs = Outputs {
        profiles: false,
        ..Outputs::default()
    };
    let loading = s.parameters.loading();
    let result = run(constitutive, loading, &s).map_err(|error| CliError::Run {
        explanation: error.to_string(),
        error,
    })?;
    Ok((result, scenario.periodic_tol))
}

/// Runs the long check; `cycles` ≥ 10.
pub fn execute(out: &Path, cycles: usize, console: &dyn Console) -> Result<(), CliError> {
    if cycles < 10 {
        return Err(CliError::out_of_range("long-cycles", cycles, "[10, inf)"));
    }
    let start = std::time::Instant::now();
    let (short, _) = long_run(cycles / 10)?;
    let rss_short = peak_rss_kb().unwrap_or(0);
    let (long, tol) = long_run(cycles)?;
    let rss_long = peak_rss_kb().unwrap_or(0);
    let mass_rel = long.mass_error / (0.75 - 0.2);
    // history[k] compares cycle k + 2 with cycle k + 1.
    let first = long.history.iter().position(|&d| d < tol);
    let max_after = first
        .map(|k| long.history[k..].iter().copied().fold(0.0, f64::max))
        .unwrap_or(f64::NAN);
    let phi = |r: &RunResult| -> Vec<f64> { r.samples.iter().map(|s| s.piston.phi).collect() };
    let (a, b) = (phi(&short), phi(&long));
    let drift = rms_relative(&a, &b)?;
    let wall = start.elapsed().as_secs_f64();
    let first_cycle = first.map(|k| k + 2).unwrap_or(0);
    let text = csv_document(
        HEADER,
        [vec![
            short.cycles.to_string(),
            long.cycles.to_string(),
            format!("{mass_rel:e}"),
            format!("{tol:e}"),
            first_cycle.to_string(),
            format!("{max_after:e}"),
            format!("{drift:e}"),
            rss_short.to_string(),
            rss_long.to_string(),
            format!("{wall:.1}"),
        ]],
    )?;
    mol_io::create_dir(out)?;
    mol_io::write_atomic(&out.join("long.csv"), text.as_bytes())?;
    say!(
        console,
        "long run: {} cycles at T = π, A = 0.2: mass identity {mass_rel:.2e} relative; periodic \
         (RMS < {tol:e}) from cycle {}; largest RMS after that {max_after:.2e}; drift of φ(a, t) \
         between cycle {} and {} {drift:.2e}; peak RSS {rss_short} kB after {} cycles, \
         {rss_long} kB after {}; {wall:.1} s",
        long.cycles,
        first_cycle,
        short.cycles,
        long.cycles,
        short.cycles,
        long.cycles
    );
    Ok(())
}
