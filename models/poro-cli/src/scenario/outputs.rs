//! Which outputs a run makes: the scenario key `outputs` (`--outputs cycle,plots` on the
//! command line, `outputs = ["cycle", "plots"]` in a scenario file, as `probes`), a set of
//!
//! * `cycle`: `cycle.csv`, the piston over the last cycle (periodic runs);
//! * `profiles`: `profiles.csv`, the fields at t_frac = 0, 0.1, …, 1 of the last cycle
//!   (periodic runs; not asked for, they are not computed:
//!   `poroelastic::simulation::Outputs::profiles`);
//! * `history`: `history.csv` from t = 0 (always made by a history run; in a periodic run it is
//!   the key `history`, a second integration from rest);
//! * `plots`: the run's picture `run.png` and `run.svg` (`crate::plots`).
//!
//! The default is `cycle,profiles,plots` for a periodic run and `history,plots` for a history
//! run; the key `history = true` adds `history`. `cycle` and `profiles` belong to the periodic
//! regime: asked of a history run they are bad input. `summary.json` and (with probes)
//! `probes.csv` are always written.

use super::choice::{parse, Choice};
use super::error::ScenarioError;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::borrow::Cow;

/// One output of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OutputName {
    /// `cycle.csv`.
    Cycle,
    /// `profiles.csv`.
    Profiles,
    /// `history.csv`.
    History,
    /// `run.png` and `run.svg`.
    Plots,
}

impl OutputName {
    /// All four, in the documented order.
    pub const ALL: [OutputName; 4] = [
        OutputName::Cycle,
        OutputName::Profiles,
        OutputName::History,
        OutputName::Plots,
    ];
}

impl Choice for OutputName {
    const KEY: &'static str = "outputs";
    fn all() -> &'static [Self] {
        &OutputName::ALL
    }
    fn name(self) -> &'static str {
        match self {
            OutputName::Cycle => "cycle",
            OutputName::Profiles => "profiles",
            OutputName::History => "history",
            OutputName::Plots => "plots",
        }
    }
}

/// serde `deserialize_with` of an optional list of output names (with `#[serde(default)]`):
/// an array of names, each read as a named choice (any case; an unknown one names `outputs`).
pub fn deserialize_optional_outputs<'de, D>(
    deserializer: D,
) -> Result<Option<Vec<OutputName>>, D::Error>
where
    D: Deserializer<'de>,
{
    let names = Vec::<Cow<'de, str>>::deserialize(deserializer)?;
    names
        .iter()
        .map(|n| parse::<OutputName>(n))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
        .map_err(serde::de::Error::custom)
}

/// The outputs of a validated scenario (serialised in `summary.json` as the list of names in
/// the documented order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputSet {
    /// `cycle.csv`.
    pub cycle: bool,
    /// `profiles.csv` (and the profiles computed).
    pub profiles: bool,
    /// `history.csv`.
    pub history: bool,
    /// `run.png`, `run.svg`.
    pub plots: bool,
}

impl Default for OutputSet {
    /// The default of a periodic run: `cycle,profiles,plots`.
    fn default() -> Self {
        OutputSet::of(&[OutputName::Cycle, OutputName::Profiles, OutputName::Plots])
    }
}

impl OutputSet {
    /// The set of `names` (repetitions are harmless).
    pub fn of(names: &[OutputName]) -> OutputSet {
        let has = |n: OutputName| names.contains(&n);
        OutputSet {
            cycle: has(OutputName::Cycle),
            profiles: has(OutputName::Profiles),
            history: has(OutputName::History),
            plots: has(OutputName::Plots),
        }
    }

    /// Whether `name` is in the set.
    pub fn contains(self, name: OutputName) -> bool {
        match name {
            OutputName::Cycle => self.cycle,
            OutputName::Profiles => self.profiles,
            OutputName::History => self.history,
            OutputName::Plots => self.plots,
        }
    }

    /// The names in the set, in the documented order.
    pub fn names(self) -> Vec<&'static str> {
        OutputName::ALL
            .into_iter()
            .filter(|&n| self.contains(n))
            .map(Choice::name)
            .collect()
    }

    /// The outputs of a run: `given` (or the default of a periodic or history run), with
    /// `history` added by the key `history = true` and always in a history run (module
    /// documentation).
    pub fn resolve(
        given: Option<&[OutputName]>,
        history_key: bool,
        periodic: bool,
    ) -> Result<OutputSet, ScenarioError> {
        let mut set = match given {
            Some(names) => OutputSet::of(names),
            None if periodic => OutputSet::default(),
            None => OutputSet::of(&[OutputName::History, OutputName::Plots]),
        };
        if !periodic {
            if let Some(name) = [OutputName::Cycle, OutputName::Profiles]
                .into_iter()
                .find(|&n| set.contains(n))
            {
                return Err(ScenarioError::out_of_range(
                    "outputs",
                    name.name(),
                    "history, plots for a history run (a non-periodic protocol has no last \
                     cycle: cycle and profiles belong to a periodic run)",
                ));
            }
        }
        set.history |= history_key || !periodic;
        Ok(set)
    }
}

impl Serialize for OutputSet {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.names().serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_history_and_bad_names() {
        let periodic = OutputSet::resolve(None, false, true).unwrap();
        assert_eq!(periodic.names(), ["cycle", "profiles", "plots"]);
        let history = OutputSet::resolve(None, false, false).unwrap();
        assert_eq!(history.names(), ["history", "plots"]);
        let with_key = OutputSet::resolve(Some(&[OutputName::Cycle]), true, true).unwrap();
        assert_eq!(with_key.names(), ["cycle", "history"]);
        let plots_only = OutputSet::resolve(Some(&[OutputName::Plots]), false, false).unwrap();
        assert_eq!(plots_only.names(), ["history", "plots"]);
        let message = OutputSet::resolve(Some(&[OutputName::Profiles]), false, false)
            .unwrap_err()
            .to_string();
        assert!(
            message.starts_with("parameter `outputs` = profiles is out of range"),
            "{message}"
        );
        let message = parse::<OutputName>("pictures").unwrap_err().to_string();
        assert_eq!(
            message,
            "parameter `outputs` = pictures is out of range: allowed one of cycle, profiles, \
             history, plots"
        );
    }
}
