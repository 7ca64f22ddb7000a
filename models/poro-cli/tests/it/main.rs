//! Integration tests of this crate, one binary (one link) with a module per topic.

mod sweep_common;
mod cli;
mod error_messages;
mod figure_cli;
mod shooting_summary;
mod stress_subset;
mod sweep_cases;
mod sweep_resume;
mod sweep_shard;
mod target_error;
