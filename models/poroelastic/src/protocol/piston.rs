//! A loading protocol: what the piston prescribes (its position, or the load on it), the
//! waveform, its amplitude and a static pre-load (the offset).
//!
//! The prescribed value is `P(t) = offset + A w(t)` (a table: `offset + w(t)`, its values
//! unscaled), with `w` of [`super::waveform`]. The layer is in equilibrium with `P(0⁻)` at
//! t = 0, in the exact static state of [`super::statics`].
//!
//! * **Displacement control**: `a(t) = P(t)`, ȧ = `A w'(t)`. The position must be continuous
//!   at t = 0 (a jump needs an infinite flux: a `step`, or a table whose value at t = 0 is not
//!   0, is refused) and `max a < φ0` (the pores stay open at equilibrium).
//! * **Stress control**: the load `S(t) = P(t)` (compression positive, scaled by M). With the
//!   drained piston the pore pressure vanishes there, so `σ'(J(0, t)) = −S(t)`: a Dirichlet
//!   condition on `J` in the Lagrangian formulation, and `a(t) = 1 − ∫₀¹ J dX` is an outcome
//!   (`docs/theory.md`). Every value `S` takes must be carried by the law at equilibrium
//!   ([`StaticBranch`]). The loading's [`Loading::position`] is then the pre-load's static
//!   settlement, constant: the model measures the moving piston from its state.

use super::statics::{displaced_volume_ratio, StaticBranch};
use super::waveform::Waveform;
use crate::constitutive::Elasticity;
use crate::loading::Loading;
use crate::PoroError;

/// The names of the controls, in the order of [`Control::ALL`].
pub const CONTROL_NAMES: [&str; 2] = ["displacement", "stress"];

/// What the piston prescribes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Control {
    /// The piston position a(t) (the paper's; the default).
    #[default]
    Displacement,
    /// The load S(t) on the piston.
    Stress,
}

impl Control {
    /// Every control, in the order of [`CONTROL_NAMES`].
    pub const ALL: [Control; 2] = [Control::Displacement, Control::Stress];

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        CONTROL_NAMES[self as usize]
    }

    /// The control of a name in [`CONTROL_NAMES`], in any case.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(name.trim()))
    }
}

impl std::fmt::Display for Control {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A validated loading protocol; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct Protocol {
    control: Control,
    waveform: Waveform,
    scale: f64,
    offset: f64,
    /// Under stress control: the pre-load's settlement and the largest static settlement.
    settlements: (f64, f64),
}

impl Protocol {
    /// Displacement control: `a(t) = offset + amplitude w(t)` for a layer of relaxed porosity
    /// `phi0` (module documentation).
    pub fn displacement(
        waveform: Waveform,
        amplitude: f64,
        offset: f64,
        phi0: f64,
    ) -> Result<Self, PoroError> {
        let scale = scale_of(&waveform, amplitude)?;
        let offset = finite("offset", offset)?;
        let jump = match &waveform {
            Waveform::Step => Some(amplitude),
            Waveform::Table(_) if waveform.initial() != 0.0 => Some(waveform.initial()),
            _ => None,
        };
        if let Some(jump) = jump {
            return Err(PoroError::DisplacementJump {
                waveform: waveform.kind().name(),
                jump,
            });
        }
        let (lo, hi) = waveform.range();
        let peak = (offset + scale * lo).max(offset + scale * hi);
        if !(peak < phi0) {
            return Err(PoroError::invalid(
                "offset + amplitude (the largest piston position)",
                peak,
                format!("(-inf, φ0 = {phi0}): a ≥ φ0 closes the pores"),
            ));
        }
        if !(displaced_volume_ratio(offset) > 0.0) {
            return Err(PoroError::invalid("offset", offset, "(-inf, φ0)"));
        }
        Ok(Self {
            control: Control::Displacement,
            waveform,
            scale,
            offset,
            settlements: (offset, peak),
        })
    }

    /// Stress control: `S(t) = offset + amplitude w(t)`, each value admissible for the
    /// elasticity law `law` ([`StaticBranch::check`]).
    pub fn stress(
        waveform: Waveform,
        amplitude: f64,
        offset: f64,
        law: &impl Elasticity,
    ) -> Result<Self, PoroError> {
        let scale = scale_of(&waveform, amplitude)?;
        let offset = finite("offset", offset)?;
        let branch = StaticBranch::of(law);
        branch.check(law, "offset", offset, offset)?;
        let (lo, hi) = waveform.range();
        let name = match waveform {
            Waveform::Table(_) => "table",
            _ => "amplitude",
        };
        let value = |w: f64| if name == "table" { w } else { amplitude };
        for w in [waveform.initial(), lo, hi] {
            branch.check(law, name, value(w), offset + scale * w)?;
        }
        let settlement = |s: f64| 1.0 - branch.volume_ratio(law, s);
        let loads = [offset + scale * lo, offset + scale * hi];
        Ok(Self {
            control: Control::Stress,
            settlements: (
                settlement(offset + scale * waveform.initial()),
                loads.into_iter().map(settlement).fold(f64::MIN, f64::max),
            ),
            waveform,
            scale,
            offset,
        })
    }

    /// The control.
    pub fn control(&self) -> Control {
        self.control
    }

    /// The waveform.
    pub fn waveform(&self) -> &Waveform {
        &self.waveform
    }

    /// The static pre-load (a position or a load).
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// The factor of w: the amplitude, or 1 for a table.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The prescribed value P(t) = offset + scale·w(t) and its rate.
    pub fn prescribed(&self, t: f64) -> (f64, f64) {
        let (w, rate) = self.waveform.evaluate(t);
        (self.offset + self.scale * w, self.scale * rate)
    }

    /// The value the layer is in equilibrium with at t = 0, P(0⁻).
    pub fn initial_value(&self) -> f64 {
        self.offset + self.scale * self.waveform.initial()
    }

    /// The value held after the waveform's last change (`None` for the periodic sine).
    pub fn final_value(&self) -> Option<f64> {
        self.waveform
            .last_change()
            .map(|t| self.offset + self.scale * self.waveform.evaluate(t).0)
    }
}

fn finite(name: &'static str, value: f64) -> Result<f64, PoroError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(PoroError::invalid(name, value, "a finite number"))
    }
}

/// The amplitude (finite, non-zero) for a shape, 1 for a table; a period or ramp time must
/// be positive and finite.
fn scale_of(waveform: &Waveform, amplitude: f64) -> Result<f64, PoroError> {
    let time = match waveform {
        Waveform::Table(_) => return Ok(1.0),
        Waveform::Sine { period } => Some(("T (loading period)", *period)),
        Waveform::RampHold { ramp_time } => Some(("τ (ramp time)", *ramp_time)),
        Waveform::Step => None,
    };
    if let Some((name, value)) = time {
        if !(value > 0.0 && value.is_finite()) {
            return Err(PoroError::invalid(name, value, "(0, ∞)"));
        }
    }
    if amplitude.is_finite() && amplitude != 0.0 {
        Ok(amplitude)
    } else {
        Err(PoroError::invalid(
            "amplitude",
            amplitude,
            "finite and non-zero",
        ))
    }
}

impl Loading for Protocol {
    fn position(&self, t: f64) -> f64 {
        match self.control {
            Control::Displacement => self.prescribed(t).0,
            Control::Stress => self.settlements.0,
        }
    }
    fn velocity(&self, t: f64) -> f64 {
        match self.control {
            Control::Displacement => self.prescribed(t).1,
            Control::Stress => 0.0,
        }
    }
    fn period(&self) -> Option<f64> {
        match (&self.waveform, self.control) {
            (Waveform::Sine { period }, Control::Displacement) => Some(*period),
            _ => None,
        }
    }
    fn max_position(&self) -> f64 {
        self.settlements.1
    }
    fn time_scale(&self) -> f64 {
        self.waveform.time_scale()
    }
    fn load(&self, t: f64) -> Option<f64> {
        match self.control {
            Control::Displacement => None,
            Control::Stress => Some(self.prescribed(t).0),
        }
    }
    fn preload(&self) -> Option<f64> {
        match self.control {
            Control::Displacement => None,
            Control::Stress => Some(self.initial_value()),
        }
    }
}
