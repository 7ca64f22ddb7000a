//! The loading-protocol keys of a scenario (`control`, `waveform`, `ramp_time`, `table`,
//! `offset`, `t_end`, `history`), validated together: which keys go with which waveform, and
//! the ranges that do not depend on the constitutive laws (the model checks the load against
//! the elasticity law when the plan is made, `crate::protocol_run`).
//!
//! A scenario is *periodic* (run to the periodic regime, `cycle.csv`) when it is the paper's
//! sine under displacement control with no `t_end` and no offset; every other scenario is a
//! history run from t = 0 (`history.csv`; `poroelastic::simulation::protocol_run`).

use super::choice::Choice;
use super::error::ScenarioError;
use poroelastic::simulation::Formulation;
use poroelastic::{Control, WaveformKind};
use serde::Serialize;

impl Choice for Control {
    const KEY: &'static str = "control";
    fn all() -> &'static [Self] {
        &Control::ALL
    }
    fn name(self) -> &'static str {
        Control::name(self)
    }
}

impl Choice for WaveformKind {
    const KEY: &'static str = "waveform";
    fn all() -> &'static [Self] {
        &WaveformKind::ALL
    }
    fn name(self) -> &'static str {
        WaveformKind::name(self)
    }
}

/// The validated protocol of a scenario (serialised in `summary.json` under `parameters`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProtocolChoice {
    /// `displacement` (default) or `stress`.
    #[serde(serialize_with = "super::choice::serialize")]
    pub control: Control,
    /// `sine` (default), `step`, `ramp-hold` or `table`.
    #[serde(serialize_with = "super::choice::serialize")]
    pub waveform: WaveformKind,
    /// The ramp time τ of a `ramp-hold`.
    pub ramp_time: Option<f64>,
    /// The table file of a `table` waveform.
    pub table: Option<String>,
    /// The static pre-load: a position (displacement control) or a load (stress control).
    pub offset: f64,
    /// End time of a history run (`None`: until equilibrium, or the periodic regime).
    pub t_end: Option<f64>,
    /// Whether a periodic run also writes `history.csv`.
    pub history: bool,
}

impl Default for ProtocolChoice {
    /// The paper's: a displacement-controlled sine from rest.
    fn default() -> Self {
        Self {
            control: Control::Displacement,
            waveform: WaveformKind::Sine,
            ramp_time: None,
            table: None,
            offset: 0.0,
            t_end: None,
            history: false,
        }
    }
}

impl ProtocolChoice {
    /// Whether the scenario runs to the periodic regime (module documentation).
    pub fn is_periodic(&self) -> bool {
        self.control == Control::Displacement
            && self.waveform == WaveformKind::Sine
            && self.t_end.is_none()
            && self.offset == 0.0
    }
}

/// The keys of a protocol as given (all optional).
#[derive(Debug, Clone, Default)]
pub struct ProtocolKeys {
    /// `control`.
    pub control: Option<Control>,
    /// `waveform`.
    pub waveform: Option<WaveformKind>,
    /// `ramp_time`.
    pub ramp_time: Option<f64>,
    /// `table`.
    pub table: Option<String>,
    /// `offset`.
    pub offset: Option<f64>,
    /// `t_end`.
    pub t_end: Option<f64>,
    /// `history`.
    pub history: Option<bool>,
}

fn out_of_range(name: &'static str, value: impl ToString, allowed: impl ToString) -> ScenarioError {
    ScenarioError::out_of_range(name, value, allowed)
}

/// The formulation of a protocol: the one given, or Lagrangian under stress control by
/// default (the Eulerian form, with the piston position a global unknown, on request); the
/// linearised form, on a fixed domain, has no piston position to solve for.
pub fn formulation(
    control: Control,
    given: Option<Formulation>,
    default: Formulation,
) -> Result<Formulation, ScenarioError> {
    match (control, given) {
        (Control::Stress, Some(Formulation::Linearised)) => Err(out_of_range(
            "formulation",
            Formulation::Linearised.name(),
            "lagrangian or eulerian under control = stress (the linearised domain is fixed, \
             so the piston position cannot follow the load)",
        )),
        (Control::Stress, None) => Ok(Formulation::Lagrangian),
        (_, given) => Ok(given.unwrap_or(default)),
    }
}

/// Validates the protocol keys for a layer of relaxed porosity `phi0` loaded with
/// `amplitude` (module documentation).
pub fn resolve(
    keys: ProtocolKeys,
    phi0: f64,
    amplitude: f64,
) -> Result<ProtocolChoice, ScenarioError> {
    let control = keys.control.unwrap_or_default();
    let waveform = keys.waveform.unwrap_or_default();
    let positive = |name: &'static str, value: f64| {
        if value > 0.0 && value.is_finite() {
            Ok(value)
        } else {
            Err(out_of_range(name, value, "(0, inf)"))
        }
    };
    let ramp_time = match (waveform, keys.ramp_time) {
        (WaveformKind::RampHold, Some(tau)) => Some(positive("ramp_time", tau)?),
        (WaveformKind::RampHold, None) => {
            return Err(out_of_range(
                "ramp_time",
                "missing",
                "(0, inf): waveform = ramp-hold needs its ramp time",
            ))
        }
        (_, Some(tau)) => {
            return Err(out_of_range(
                "ramp_time",
                tau,
                format!("only with waveform = ramp-hold (waveform is {waveform})"),
            ))
        }
        (_, None) => None,
    };
    let table = match (waveform, keys.table) {
        (WaveformKind::Table, Some(path)) if !path.trim().is_empty() => Some(path),
        (WaveformKind::Table, other) => {
            return Err(out_of_range(
                "table",
                other.unwrap_or_else(|| "missing".into()),
                "a CSV file of rows t,value: waveform = table needs it",
            ))
        }
        (_, Some(path)) => {
            return Err(out_of_range(
                "table",
                path,
                format!("only with waveform = table (waveform is {waveform})"),
            ))
        }
        (_, None) => None,
    };
    let offset = keys.offset.unwrap_or(0.0);
    if !offset.is_finite() {
        return Err(out_of_range("offset", offset, "a finite number"));
    }
    if control == Control::Displacement {
        if waveform == WaveformKind::Step {
            return Err(out_of_range(
                "waveform",
                "step",
                "sine, ramp-hold or table under control = displacement: a step of the piston \
                 position needs an infinite fluid flux through the piston (use control = \
                 stress for a load step, or a ramp-hold with a short ramp_time)",
            ));
        }
        let peak = offset
            + if waveform == WaveformKind::Table {
                0.0
            } else {
                amplitude
            };
        if !(peak < phi0) {
            return Err(out_of_range(
                "offset",
                offset,
                format!(
                    "offset + amplitude < phi0 = {phi0} under control = displacement (a piston \
                     position of {peak} closes the pores)"
                ),
            ));
        }
    }
    let t_end = keys.t_end.map(|t| positive("t_end", t)).transpose()?;
    let choice = ProtocolChoice {
        control,
        waveform,
        ramp_time,
        table,
        offset,
        t_end,
        history: keys.history.unwrap_or(false),
    };
    if waveform == WaveformKind::Sine && t_end.is_none() && !choice.is_periodic() {
        return Err(out_of_range(
            "t_end",
            "missing",
            "(0, inf): a sine with an offset or under stress control is run as a history, for \
             a given time",
        ));
    }
    Ok(choice)
}
