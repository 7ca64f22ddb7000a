//! `poro figure` (being built).

use crate::CliError;
use clap::Args;

/// `poro figure` options.
#[derive(Debug, Args)]
pub struct FigureArgs {}

/// Runs `poro figure`.
pub fn execute(_args: &FigureArgs) -> Result<(), CliError> {
    Err(CliError::Input("poro figure is not built yet".into()))
}
