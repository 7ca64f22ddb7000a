//! Integration tests of this crate, one binary (one link) with a module per topic.

mod autodiff;
mod boundary_kinds;
mod brusselator;
mod chebyshev;
mod common;
mod conservation;
mod cross_diffusion;
mod exact_solutions;
mod integrators;
mod layers;
mod operators;
mod radial;
mod stefan;
