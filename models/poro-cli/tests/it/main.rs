//! Integration tests of this crate, one binary (one link) with a module per topic.

mod cli;
mod defects;
mod drainage_cli;
mod error_messages;
mod faults;
mod figure_cli;
mod layers_cli;
mod limits;
mod outputs_cli;
mod prop_scenario;
mod protocol_cli;
mod shooting_summary;
mod si_and_laws;
mod stress_subset;
mod sweep_cases;
mod sweep_common;
mod sweep_resume;
mod sweep_shard;
mod sweep_slurm;
mod target_error;
mod warnings_cli;
