//! The subcommands of `poro` that define a single scenario or a conversion: `run`, `analytic`,
//! `units` and `figure`. `sweep` and `stress` have modules of their own (`crate::sweep`,
//! `crate::stress`). Each has its clap arguments and an `execute` that reports to a
//! `crate::console::Console`.

pub mod analytic;
pub mod figure;
pub mod run;
pub mod units;
