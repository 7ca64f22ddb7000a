//! Tests of the BDF integrator: difference-array algebra, convergence orders in fixed-step
//! mode, accuracy and work on the Test Set problems, dense output, and the error variants.

mod adaptive;
mod differences;
mod failures;
mod order;
mod structure;

use crate::bdf::{Bdf, BdfOptions};
use crate::{SolverError, Stepper};
use mol_core::OdeSystem;

/// Steps `stepper` until it reaches `t_end`.
fn run_to<S: OdeSystem + ?Sized>(
    stepper: &mut Bdf,
    sys: &S,
    t_end: f64,
) -> Result<(), SolverError> {
    while stepper.t() < t_end {
        stepper.step(sys, t_end)?;
    }
    Ok(())
}

/// Default options, BDF (`ndf = false`) or NDF (`ndf = true`).
fn bdf_options(ndf: bool) -> BdfOptions {
    BdfOptions {
        ndf,
        ..BdfOptions::default()
    }
}
