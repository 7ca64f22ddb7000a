//! Integration tests of `IterationMatrix`: residuals of every storage over both scalars,
//! agreement between storages, and the failure modes.

mod bordered;
mod common;
mod failures;
mod residuals;
