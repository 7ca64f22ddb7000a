//! The named choices of a scenario (formulation, drainage, discretisation, integrator, periodic method;
//! the laws, which also take parameters, are read by `super::laws`) read the same way from a scenario file (serde) and from the
//! command line (clap): [`parse`] accepts a name in any case (`Hencky` is `hencky`) and refuses
//! any other word with the scenario key and the allowed names
//! ([`ScenarioError::UnknownName`]), so a misspelt name (`discretisation = "chebychev"`) is bad
//! input, never a silent default.

use super::error::ScenarioError;
use mol_time::Method;
use poroelastic::simulation::{Drainage, Formulation, PeriodicMethod};
use serde::{Deserialize, Deserializer};
use std::borrow::Cow;

/// A choice among named values.
pub trait Choice: Copy + Sized + 'static {
    /// The scenario key (and command-line option) that takes it.
    const KEY: &'static str;
    /// Every value, in the documented order.
    fn all() -> &'static [Self];
    /// The kebab-case name of a value.
    fn name(self) -> &'static str;

    /// Every name, in the order of [`all`](Self::all).
    fn names() -> Vec<&'static str> {
        Self::all().iter().map(|c| c.name()).collect()
    }
}

/// The value named `text` (any case, surrounding blanks ignored).
pub fn parse<T: Choice>(text: &str) -> Result<T, ScenarioError> {
    T::all()
        .iter()
        .copied()
        .find(|c| c.name().eq_ignore_ascii_case(text.trim()))
        .ok_or_else(|| ScenarioError::UnknownName {
            name: T::KEY,
            value: text.to_string(),
            allowed: T::names(),
        })
}

/// serde `deserialize_with` of an optional choice (with `#[serde(default)]`).
pub fn deserialize_optional<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Choice,
{
    let text = Cow::<'de, str>::deserialize(deserializer)?;
    parse(&text).map(Some).map_err(serde::de::Error::custom)
}

/// serde `serialize_with` of a choice: its name.
pub fn serialize<S: serde::Serializer, T: Choice>(value: &T, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(value.name())
}

impl Choice for Formulation {
    const KEY: &'static str = "formulation";
    fn all() -> &'static [Self] {
        &Formulation::ALL
    }
    fn name(self) -> &'static str {
        Formulation::name(self)
    }
}

impl Choice for Drainage {
    const KEY: &'static str = "drainage";
    fn all() -> &'static [Self] {
        &Drainage::ALL
    }
    fn name(self) -> &'static str {
        Drainage::name(self)
    }
}

impl Choice for PeriodicMethod {
    const KEY: &'static str = "periodic";
    fn all() -> &'static [Self] {
        &PeriodicMethod::ALL
    }
    fn name(self) -> &'static str {
        PeriodicMethod::name(&self)
    }
}

/// The spatial discretisation of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Discretisation {
    /// `chebyshev`: Chebyshev collocation; `n` is the degree.
    Chebyshev,
    /// `finite-volume`: finite volumes; `n` is the number of cells.
    FiniteVolume,
}

impl Discretisation {
    /// Both, in the documented order.
    pub const ALL: [Discretisation; 2] = [Discretisation::Chebyshev, Discretisation::FiniteVolume];

    /// The smallest resolution accepted: degree 4, or 8 cells.
    pub fn min_n(self) -> usize {
        match self {
            Discretisation::Chebyshev => 4,
            Discretisation::FiniteVolume => 8,
        }
    }
}

impl Choice for Discretisation {
    const KEY: &'static str = "discretisation";
    fn all() -> &'static [Self] {
        &Discretisation::ALL
    }
    fn name(self) -> &'static str {
        match self {
            Discretisation::Chebyshev => "chebyshev",
            Discretisation::FiniteVolume => "finite-volume",
        }
    }
}

/// The time integrator of a scenario (each with its default options).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// `bdf`: variable-order BDF.
    Bdf,
    /// `radau5`: Radau IIA of order 5.
    Radau5,
    /// `sdirk`: singly diagonally implicit Runge–Kutta.
    Sdirk,
}

impl Integrator {
    /// All three, in the documented order.
    pub const ALL: [Integrator; 3] = [Integrator::Bdf, Integrator::Radau5, Integrator::Sdirk];

    /// The integrator with its default options.
    pub fn method(self) -> Method {
        match self {
            Integrator::Bdf => Method::Bdf(Default::default()),
            Integrator::Radau5 => Method::Radau5(Default::default()),
            Integrator::Sdirk => Method::Sdirk(Default::default()),
        }
    }
}

impl Choice for Integrator {
    const KEY: &'static str = "integrator";
    fn all() -> &'static [Self] {
        &Integrator::ALL
    }
    fn name(self) -> &'static str {
        match self {
            Integrator::Bdf => "bdf",
            Integrator::Radau5 => "radau5",
            Integrator::Sdirk => "sdirk",
        }
    }
}

/// `Display` as the name, for the choices defined here.
macro_rules! display_as_name {
    ($($t:ty),+) => {$(
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(Choice::name(*self))
            }
        }
    )+};
}
display_as_name!(Discretisation, Integrator);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_read_in_any_case_and_unknown_ones_list_the_allowed() {
        assert_eq!(
            parse::<Discretisation>(" FINITE-volume ").unwrap(),
            Discretisation::FiniteVolume
        );
        assert_eq!(
            parse::<PeriodicMethod>("Auto").unwrap(),
            PeriodicMethod::Auto
        );
        let message = parse::<Discretisation>("chebychev")
            .unwrap_err()
            .to_string();
        assert_eq!(
            message,
            "parameter `discretisation` = chebychev is out of range: allowed one of chebyshev, \
             finite-volume"
        );
        // Every name of every choice reads back as its value.
        fn round_trip<T: Choice + PartialEq + std::fmt::Debug>() {
            for &c in T::all() {
                assert_eq!(parse::<T>(c.name()).unwrap(), c);
            }
        }
        round_trip::<Formulation>();
        round_trip::<Drainage>();
        round_trip::<PeriodicMethod>();
        round_trip::<Discretisation>();
        round_trip::<Integrator>();
    }
}
