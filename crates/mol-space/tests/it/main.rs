//! Integration tests of this crate, one binary (one link) with a module per topic.

mod chebyshev;
mod common;
mod conservation;
mod exact_solutions;
mod integrators;
mod operators;
