//! The time course of a protocol, `w(t)`, with its derivative, its corners and when it stops
//! changing:
//!
//! | waveform | w(t) | corners | last change |
//! |---|---|---|---|
//! | `sine` | (1 − cos 2πt/T)/2 (the paper's eq. 2.1 over A) | none | never (periodic) |
//! | `step` | 1 for t > 0 (applied at t = 0⁺) | none | 0 |
//! | `ramp-hold` | t/τ on [0, τ], then 1 (linear ramp, then hold) | τ | τ |
//! | `table` | the monotone cubic through the table's rows ([`super::pchip`]) | every knot | last knot |
//!
//! The sine, step and ramp are scaled by the amplitude; a table holds the values themselves.

use super::pchip::MonotoneCubic;

/// The names of the waveforms, in the order of [`WaveformKind::ALL`].
pub const WAVEFORM_NAMES: [&str; 4] = ["sine", "step", "ramp-hold", "table"];

/// Which waveform, without its data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WaveformKind {
    /// The paper's cosine loading (the default).
    #[default]
    Sine,
    /// A step at t = 0⁺.
    Step,
    /// A linear ramp, then a hold.
    RampHold,
    /// A table read from a file.
    Table,
}

impl WaveformKind {
    /// Every kind, in the order of [`WAVEFORM_NAMES`].
    pub const ALL: [WaveformKind; 4] = [
        WaveformKind::Sine,
        WaveformKind::Step,
        WaveformKind::RampHold,
        WaveformKind::Table,
    ];

    /// Kebab-case name.
    pub fn name(self) -> &'static str {
        WAVEFORM_NAMES[self as usize]
    }

    /// The kind of a name in [`WAVEFORM_NAMES`], in any case.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(name.trim()))
    }
}

impl std::fmt::Display for WaveformKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A waveform with its data; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub enum Waveform {
    /// (1 − cos 2πt/T)/2 of period T.
    Sine {
        /// The period T.
        period: f64,
    },
    /// 1 for t > 0.
    Step,
    /// t/τ, then 1.
    RampHold {
        /// The ramp time τ.
        ramp_time: f64,
    },
    /// A table's monotone cubic.
    Table(MonotoneCubic),
}

impl Waveform {
    /// The kind.
    pub fn kind(&self) -> WaveformKind {
        match self {
            Waveform::Sine { .. } => WaveformKind::Sine,
            Waveform::Step => WaveformKind::Step,
            Waveform::RampHold { .. } => WaveformKind::RampHold,
            Waveform::Table(_) => WaveformKind::Table,
        }
    }

    /// w(t) and w'(t) for t ≥ 0 (a step's value at t = 0 is its value at 0⁺).
    pub fn evaluate(&self, t: f64) -> (f64, f64) {
        match self {
            Waveform::Sine { period } => {
                let omega = 2.0 * std::f64::consts::PI / period;
                (
                    0.5 * (1.0 - (omega * t).cos()),
                    0.5 * omega * (omega * t).sin(),
                )
            }
            Waveform::Step => (1.0, 0.0),
            Waveform::RampHold { ramp_time } => {
                if t < *ramp_time {
                    (t / ramp_time, 1.0 / ramp_time)
                } else {
                    (1.0, 0.0)
                }
            }
            Waveform::Table(table) => table.evaluate(t),
        }
    }

    /// The value the state is in equilibrium with before t = 0 (w(0⁻)): 0 except for a table,
    /// whose value at t = 0 is its start.
    pub fn initial(&self) -> f64 {
        match self {
            Waveform::Table(table) => table.evaluate(0.0).0,
            _ => 0.0,
        }
    }

    /// The smallest and largest value of w over t ≥ 0 (with w(0⁻)).
    pub fn range(&self) -> (f64, f64) {
        match self {
            Waveform::Table(table) => table.range(),
            _ => (0.0, 1.0),
        }
    }

    /// The times in (0, ∞) where w is not smooth or must be sampled (ramp end, table knots),
    /// increasing.
    pub fn corners(&self) -> Vec<f64> {
        match self {
            Waveform::RampHold { ramp_time } => vec![*ramp_time],
            Waveform::Table(table) => table.knots().iter().copied().filter(|&t| t > 0.0).collect(),
            _ => Vec::new(),
        }
    }

    /// Whether w' jumps at the corner `t` (the ramp's end; a table's cubic is C¹).
    pub fn kinked_at(&self, t: f64) -> bool {
        matches!(self, Waveform::RampHold { ramp_time } if *ramp_time == t)
    }

    /// The time after which w is constant (`None` for the periodic sine).
    pub fn last_change(&self) -> Option<f64> {
        match self {
            Waveform::Sine { .. } => None,
            Waveform::Step => Some(0.0),
            Waveform::RampHold { ramp_time } => Some(*ramp_time),
            Waveform::Table(table) => table.knots().last().copied(),
        }
    }

    /// The time over which w changes appreciably (the period, the ramp time, the table's
    /// mean knot interval; for a step the unit relaxation time), which caps the steps while
    /// the waveform changes.
    pub fn time_scale(&self) -> f64 {
        match self {
            Waveform::Sine { period } => *period,
            Waveform::Step => 1.0,
            Waveform::RampHold { ramp_time } => *ramp_time,
            Waveform::Table(table) => {
                let t = table.knots();
                (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_ramp_is_linear_then_held() {
        for kind in WaveformKind::ALL {
            assert_eq!(WaveformKind::parse(&kind.name().to_uppercase()), Some(kind));
        }
        let ramp = Waveform::RampHold { ramp_time: 2.0 };
        assert_eq!(ramp.evaluate(0.5), (0.25, 0.5));
        assert_eq!(ramp.evaluate(3.0), (1.0, 0.0));
        assert_eq!(ramp.corners(), [2.0]);
        assert!(ramp.kinked_at(2.0));
        let sine = Waveform::Sine { period: 4.0 };
        assert!((sine.evaluate(2.0).0 - 1.0).abs() < 1e-15);
        assert_eq!(sine.last_change(), None);
    }
}
