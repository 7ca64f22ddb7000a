//! Integration tests of this crate, one binary (one link) with a module per topic.

mod cycles;
mod dense_output;
mod driver_rules;
mod jacobian_reuse;
mod method_names;
mod periodic_shooting;
mod radau_adaptive;
mod radau_convergence;
mod radau_errors;
mod radau_parity;
mod sdirk_convergence;
mod sdirk_errors;
mod sdirk_stiff;
mod wall_clock;
