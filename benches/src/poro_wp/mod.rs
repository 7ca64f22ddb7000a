//! # Work-precision of the poroelastic model
//!
//! The harness behind `poro-work-precision` (`src/bin/poro_work_precision.rs`;
//! `docs/benchmarks.md` §6): three loading cases ([`cases`]), a sampled grid of
//! discretisations, resolutions, integrators and tolerances ([`configurations`], walked by
//! [`grid`]), each run 10 cycles from rest ([`runner`]), its error against a high-accuracy
//! reference with a cross-check ([`mod@reference`]), its median time of ≥ 5 in-process runs
//! ([`timing`]), the Pareto fronts ([`pareto`]), the paper's set-up measured like for like
//! ([`paper`]), the scaling study ([`scaling`]), the peers' saved points ([`peers`]), the
//! figures ([`plot`]), the Markdown tables
//! ([`report`]) and the data file of `poro run --target-error` ([`front_file`]). The output CSV
//! follows [`crate::wp_csv`].

pub mod cases;
pub mod configurations;
pub mod front_file;
pub mod grid;
pub mod paper;
pub mod pareto;
pub mod peers;
pub mod plot;
pub mod reference;
pub mod report;
pub mod runner;
pub mod scaling;
pub mod timing;
