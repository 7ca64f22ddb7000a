//! Integration tests of this crate, one binary (one link) with a module per topic.

mod alloc_step_loop;
mod common;
mod consolidation;
mod constitutive;
mod continuation;
mod creep;
mod diagnosis;
mod dimensional;
mod drainage;
mod fresnel;
mod holmes_mow;
mod layers;
mod linear_solutions;
mod loading_parameters;
mod prop_constitutive;
mod protocols;
mod quadrature;
mod quasi_static;
mod shooting_brute_force;
mod shooting_linear;
mod simulation_defaults;
mod simulation_early_time;
mod simulation_formulations;
mod simulation_identities;
mod simulation_linear;
mod simulation_quasi_static;
