//! Every registered method, for the tests that must hold for all of them: each family of
//! [`METHOD_NAMES`] with its default options, and every SDIRK tableau of
//! [`all_tableaus`], so that a new method or tableau is tested the moment it is registered.

use mol_time::sdirk::{all_tableaus, SdirkOptions};
use mol_time::{Method, METHOD_NAMES};

/// `(label, method)` for every family and every SDIRK tableau.
pub fn all_methods() -> Vec<(String, Method)> {
    let mut methods: Vec<(String, Method)> = METHOD_NAMES
        .iter()
        .filter(|name| **name != "sdirk")
        .filter_map(|name| Method::from_name(name).ok().map(|m| (name.to_string(), m)))
        .collect();
    for tableau in all_tableaus() {
        let label = format!("sdirk {}", tableau.name());
        methods.push((label, Method::Sdirk(SdirkOptions::with_tableau(tableau))));
    }
    methods
}
