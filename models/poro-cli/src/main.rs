//! `poro`: the command line of the poroelastic model (`docs/cli.md`). This file only parses the
//! command line and dispatches to the library `poro_cli`.
//!
//! Exit codes: 0 success; 2 bad input (nothing written); 3 numerical failure (the typed error is
//! printed; files of earlier runs stay complete); 1 an I/O error while writing the outputs (the
//! path and the reason; files of earlier runs stay complete); 4 another `poro` process holds
//! the lock of the outputs (a sweep's journal). Warnings of a completed run are printed on
//! standard error after `warning: `.

use clap::{Parser, Subcommand};
use poro_cli::commands::{analytic, figure, run, units};
use poro_cli::console::{Console, Terminal};
use poro_cli::{limits, stress, sweep};
use std::process::ExitCode;

/// Periodic loading of a soft porous layer (large-deformation poroelasticity).
///
/// Without a subcommand, runs the paper's figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky,
/// Kozeny–Carman) to the periodic regime and writes its outputs to ./poro-out/.
#[derive(Debug, Parser)]
#[command(name = "poro", version)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Run a scenario to the periodic regime (or a fixed number of cycles).
    Run(run::RunArgs),
    /// Write an analytical solution (lpe, et, vf, qs) in the columns of a run.
    Analytic(analytic::AnalyticArgs),
    /// Print the poroelastic time T_pe and the dimensionless A and T of SI inputs.
    Units(units::UnitsArgs),
    /// Recompute a figure of the paper (or Table 1), or all of them: PNG, SVG and CSV.
    Figure(figure::FigureArgs),
    /// Run a parameter sweep (a grid of scenarios) in parallel: one CSV row per case.
    Sweep(sweep::SweepArgs),
    /// Run the stability map over the parameter space.
    Stress(stress::StressArgs),
    /// The largest amplitude at each period for which a run from rest, and the periodic
    /// state, keep the pores open: limits.csv and limits.png.
    Limits(limits::LimitsArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let console = Terminal;
    let result = match cli.command {
        None => run::execute(&run::RunArgs::default(), &console),
        Some(Command::Run(args)) => run::execute(&args, &console),
        Some(Command::Analytic(args)) => analytic::execute(&args, &console),
        Some(Command::Units(args)) => units::execute(&args, &console),
        Some(Command::Figure(args)) => figure::execute(&args, &console),
        Some(Command::Sweep(args)) => sweep::execute(&args, &console),
        Some(Command::Stress(args)) => stress::execute(&args, &console),
        Some(Command::Limits(args)) => limits::execute(&args, &console),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            console.complain(&format!("poro: {e}"));
            ExitCode::from(e.exit_code())
        }
    }
}
