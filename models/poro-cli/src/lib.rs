//! # poro_cli: the library behind the `poro` command line
//!
//! Everything `poro` does, as functions the binary (`src/main.rs`, which only parses the
//! command line and dispatches) and other front ends (bindings) call alike. No function here
//! prints: lines and progress go to a [`console::Console`]. Failures are a [`CliError`] whose
//! [`exit_code`](CliError::exit_code) is the binary's: 2 bad input, 3 numerical failure,
//! 1 I/O, 4 outputs locked by another process (`docs/cli.md`).
//!
//! The data flow of a run goes one way:
//!
//! 1. **parse**: a scenario file ([`scenario::ScenarioFile::read`]) and command-line options
//!    ([`scenario::ScenarioArgs`]), options overriding the file;
//! 2. **scenario**: the defaults filled in and every value validated ([`scenario::Scenario`]);
//! 3. **plan**: the model's settings, grid, tolerances and periodic method
//!    ([`plan::Plan`]);
//! 4. **run, verify, refine**: [`run::run`] runs the plan and refines a default
//!    finite-volume grid once when the a posteriori check asks for it ([`refine`]);
//!    a `--target-error` run is refined until its a posteriori estimate meets the target
//!    ([`error_estimate`]);
//! 5. **write**: [`output`] writes `summary.json` and the outputs asked for (`cycle.csv`,
//!    `profiles.csv`, the picture `run.png`/`run.svg` drawn by [`plots`]; `probes.csv`).
//!
//! A non-periodic loading protocol (a step, a ramp and hold, a table; stress control) is run
//! from its static pre-load by [`protocol_run`] and written by [`history_output`]
//! (`history.csv`).
//!
//! ```no_run
//! use poro_cli::{plan::Plan, run::run, scenario::ScenarioFile};
//!
//! let scenario = ScenarioFile::from_toml("inline", "amplitude = 0.1\nperiod = \"pi\"")?
//!     .resolve()?;
//! let result = run(&scenario, &Plan::new(&scenario)?)?;
//! println!("{} cycles, work per cycle {}", result.model.cycles,
//!     result.model.energy.work_per_cycle);
//! poro_cli::output::write_run(std::path::Path::new("out"), &result)?;
//! # Ok::<(), poro_cli::CliError>(())
//! ```
//!
//! The admissible-amplitude map ([`limits`]), sweeps ([`sweep`]) and the stability map
//! ([`stress`]) run many scenarios through the same
//! plan and run; [`commands`] holds the other subcommands.

#[macro_use]
pub mod console;
pub mod commands;
pub mod error;
pub mod error_estimate;
pub mod history_output;
pub mod layered;
pub mod limits;
pub mod outcome;
pub mod output;
pub mod plan;
pub mod plots;
pub mod protocol_run;
pub mod quantity;
pub mod refine;
pub mod request;
pub mod run;
pub mod scenario;
pub mod si_columns;
pub mod stress;
pub mod sweep;
pub mod target_error;

pub use error::CliError;
