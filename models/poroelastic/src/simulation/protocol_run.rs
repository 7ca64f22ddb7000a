//! A run of a non-periodic loading protocol (`crate::protocol`: a step, a ramp and hold, a
//! table, or a sine for a given time), from the static pre-load at t = 0 to `t_end` or to
//! equilibrium, sampled as a history.
//!
//! The system is the model of [`super::model`] (under stress control the Lagrangian form with
//! a Dirichlet piston, or the Eulerian creep system with the piston a global unknown). The integration stops exactly at every corner of the waveform (the
//! ramp's end, each table knot), so no change of the loading is stepped over, and restarts
//! the integrator where ȧ jumps (the ramp's end), which would otherwise spoil its history.
//! While the waveform changes, steps are capped at a tenth of its time scale; after its last
//! change they are not.
//!
//! **Equilibrium.** After the waveform's last change the layer relaxes to the uniform static
//! state of the final value, `u_∞` (`crate::protocol::statics`; J or φ by the formulation).
//! The run is at equilibrium at the first accepted step, after the last change, at which
//! every nodal value satisfies
//!
//! ```text
//!     |u_k − u_∞| ≤ rtol |u_∞| + atol,
//! ```
//!
//! the integrator's own tolerances: the departure from the exact end state is then below what
//! the integration resolves. Without `t_end` the run ends there (a first integration finds
//! it, a second samples `[0, t_eq]` evenly); a run that has not reached it by
//! [`EQUILIBRIUM_HORIZON`] past the last change fails with [`PoroError::NoEquilibrium`].
//!
//! A layered material ([`run_layered_protocol`], `super::layers`) ends in each layer's own
//! uniform `J_i`, with the settlement `a(∞) = 1 − Σ h_i J_i`, and its mass identity is
//! `∫ φ dx = φ̄0 − a(t)`.
//!
//! **Samples.** `samples` rows evenly spaced on `[0, t_end]` (first at 0, last at `t_end`),
//! merged with every corner of the waveform in `(0, t_end)`, each by dense output. The mass
//! identity `∫ φ dx = φ0 − a(t)` is measured on every sample (to round-off under displacement
//! control; under Lagrangian stress control, where `a` is measured as `1 − ∫ J dX`, it holds
//! by definition, and the check that matters is the equilibrium settlement; in the Eulerian
//! creep system `a` is a global unknown, and the identity is a real check, `super::creep`).

use super::drainage::Drainage;
use super::formulation::Formulation;
use super::grid::Grid;
use super::layers::Layered;
use super::model::{check_probes, Model, Sample};
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::protocol::{Control, Protocol, StaticBranch};
use crate::PoroError;
use mol_space::Discretisation;
use mol_time::{Method, Options, Stats, Stepper, WallClock};
use std::time::Instant;

/// Time past the waveform's last change within which a run until equilibrium must reach it
/// (the slowest mode decays like e^{−π² D t/4} with D ≥ 1e-3 on any admissible state of the
/// built-in laws, so far less is needed).
pub const EQUILIBRIUM_HORIZON: f64 = 1e5;

/// What defines a protocol run besides the laws and the protocol.
#[derive(Debug, Clone)]
pub struct ProtocolSettings {
    /// The formulation (Lagrangian or Eulerian under stress control).
    pub formulation: Formulation,
    /// Which ends drain.
    pub drainage: Drainage,
    /// The grid.
    pub grid: Grid,
    /// The integrator.
    pub method: Method,
    /// Integrator tolerances (also those of the equilibrium criterion).
    pub options: Options,
    /// End time; `None`: until equilibrium (module documentation).
    pub t_end: Option<f64>,
    /// Evenly spaced samples on `[0, t_end]` (≥ 2), besides the corners.
    pub samples: usize,
    /// Lagrangian coordinates of extra time series.
    pub probes: Vec<f64>,
    /// Wall-clock budget in seconds (`None`: none).
    pub max_seconds: Option<f64>,
}

/// The outcome of a protocol run.
#[derive(Debug, Clone)]
pub struct ProtocolResult {
    /// The samples, in increasing time from t = 0.
    pub samples: Vec<Sample>,
    /// The end time (given, or the time equilibrium was reached).
    pub t_end: f64,
    /// Whether the run ended at equilibrium (always when `t_end` was not given).
    pub at_equilibrium: bool,
    /// max_k |u_k − u_∞| / (rtol |u_∞| + atol) at `t_end` (≤ 1 at equilibrium; NaN for a sine,
    /// which has no end state).
    pub departure: f64,
    /// The exact static settlement a(∞) of the final value (NaN for a sine).
    pub final_settlement: f64,
    /// Integrator statistics, summed over restarts.
    pub stats: Stats,
    /// Wall-clock time.
    pub wall_seconds: f64,
    /// max |∫ φ dx − (φ0 − a)| over the samples.
    pub mass_error: f64,
}

/// Runs `protocol` on the layer of `constitutive` (module documentation).
pub fn run_protocol<E, K>(
    constitutive: Constitutive<E, K>,
    protocol: Protocol,
    settings: &ProtocolSettings,
) -> Result<ProtocolResult, PoroError>
where
    E: Elasticity,
    K: Permeability,
{
    let start = Instant::now();
    check_settings(settings)?;
    let phi0 = constitutive.relaxed_porosity();
    let end_state = end_state(&constitutive, &protocol, settings.formulation);
    let model = Model::drained(
        constitutive,
        protocol.clone(),
        settings.formulation,
        settings.drainage,
        &settings.grid,
    )?;
    let end_state = end_state.map(|(value, settlement)| EndState {
        values: vec![value; model.system().discretisation().len()],
        settlement,
    });
    finish(&model, &protocol, settings, end_state, phi0, start)
}

/// Runs `protocol` on the layered material `layers` (Lagrangian form on finite volumes;
/// module documentation).
pub fn run_layered_protocol<E, K>(
    layers: Layered<E, K>,
    protocol: Protocol,
    settings: &ProtocolSettings,
) -> Result<ProtocolResult, PoroError>
where
    E: Elasticity + Clone,
    K: Permeability + Clone,
{
    let start = Instant::now();
    check_settings(settings)?;
    if settings.formulation != Formulation::Lagrangian {
        return Err(PoroError::LayeredSetting {
            name: "formulation",
            value: settings.formulation.name().into(),
            allowed: "lagrangian (the layers are fixed in X; in x they move with the solid)",
        });
    }
    // The final load and settlement.
    let last = protocol.final_value().map(|last| match protocol.control() {
        Control::Displacement => (layers.load_of_settlement(last), last),
        Control::Stress => (last, layers.settlement(last)),
    });
    let phi0 = layers.mean_porosity();
    let model = Model::layered(
        layers.clone(),
        protocol.clone(),
        settings.drainage,
        &settings.grid,
    )?;
    let nodes = model.system().discretisation().nodes();
    let end_state = last.map(|(s, settlement)| EndState {
        values: nodes
            .iter()
            .map(|&x| layers.volume_ratio(layers.index(x), s))
            .collect(),
        settlement,
    });
    finish(&model, &protocol, settings, end_state, phi0, start)
}

/// Checks the settings every protocol run needs.
fn check_settings(settings: &ProtocolSettings) -> Result<(), PoroError> {
    check_probes(&settings.probes)?;
    if settings.samples < 2 {
        return Err(PoroError::InvalidSetting {
            name: "samples",
            value: settings.samples as f64,
            allowed: ">= 2 (the start and the end)",
        });
    }
    if let Some(t) = settings.t_end {
        if !(t > 0.0 && t.is_finite()) {
            return Err(PoroError::InvalidSetting {
                name: "t_end",
                value: t,
                allowed: "(0, inf)",
            });
        }
    }
    Ok(())
}

/// Integrates `model` through `protocol` and samples it; `phi0` is the (mean) relaxed
/// porosity, the reference of Δφ.
fn finish<E: Elasticity, K: Permeability>(
    model: &Model<E, K, Protocol>,
    protocol: &Protocol,
    settings: &ProtocolSettings,
    end_state: Option<EndState>,
    phi0: f64,
    start: Instant,
) -> Result<ProtocolResult, PoroError> {
    if settings.t_end.is_none() && end_state.is_none() {
        return Err(PoroError::InvalidSetting {
            name: "t_end",
            value: f64::NAN,
            allowed: "given for a sine waveform, which has no equilibrium to run to",
        });
    }
    let budget = settings
        .max_seconds
        .map(|seconds| WallClock { start, seconds });
    let final_settlement = end_state.as_ref().map_or(f64::NAN, |e| e.settlement);
    let march = March {
        model,
        protocol,
        settings,
        budget,
        end_state,
    };
    let (t_end, at_equilibrium) = match settings.t_end {
        Some(t) => (t, false),
        None => (march.run(None, &[])?.t, true),
    };
    let times = sample_times(t_end, settings.samples, &protocol.waveform().corners());
    let outcome = march.run(Some(t_end), &times)?;
    let samples = outcome
        .states
        .iter()
        .map(|(t, z)| model.sample(*t, z, phi0, &settings.probes))
        .collect::<Result<Vec<_>, _>>()?;
    let mass_error = samples
        .iter()
        .map(|s| s.mass_defect.abs())
        .fold(0.0, f64::max);
    check_truncated_mass(protocol, settings, &samples, phi0)?;
    Ok(ProtocolResult {
        samples,
        t_end,
        at_equilibrium: at_equilibrium || outcome.departure <= 1.0,
        departure: outcome.departure,
        final_settlement,
        stats: outcome.stats,
        wall_seconds: start.elapsed().as_secs_f64(),
        mass_error,
    })
}

/// The accuracy target of the mass identity where the discretisation conserves mass only to
/// its truncation error: relative to the smallest fluid content min_t (φ0 − a), the accuracy
/// target of the defaults (`docs/model-defaults.md`).
pub const TRUNCATED_MASS_TARGET: f64 = 1e-5;

/// The Eulerian creep system on Chebyshev points conserves mass only to its truncation error
/// (its Dirichlet node replaces a balance row, `docs/theory.md` §3.3): a run whose mass defect
/// after t = 0 exceeds [`TRUNCATED_MASS_TARGET`] is under-resolved, and is refused rather than
/// returned. (At t = 0⁺ of a load step the profile is discontinuous at the drained end, and
/// its nodal quadrature departs by the end node's share, an artefact of the sample, not of the
/// run.) Every other system conserves mass to round-off.
fn check_truncated_mass(
    protocol: &Protocol,
    settings: &ProtocolSettings,
    samples: &[Sample],
    phi0: f64,
) -> Result<(), PoroError> {
    let Grid::Chebyshev(n) = settings.grid else {
        return Ok(());
    };
    if protocol.control() != Control::Stress || settings.formulation != Formulation::Eulerian {
        return Ok(());
    }
    let fluid = samples
        .iter()
        .map(|s| phi0 - s.a)
        .fold(f64::INFINITY, f64::min);
    let defect = samples
        .iter()
        .filter(|s| s.t > 0.0)
        .map(|s| s.mass_defect.abs())
        .fold(0.0, f64::max)
        / fluid;
    if defect <= TRUNCATED_MASS_TARGET {
        return Ok(());
    }
    Err(PoroError::TruncatedMass {
        defect,
        target: TRUNCATED_MASS_TARGET,
        n,
    })
}

/// The exact static end state of a protocol: the unknown at each node (uniform, or uniform
/// in each layer) and the settlement.
#[derive(Debug, Clone)]
struct EndState {
    values: Vec<f64>,
    settlement: f64,
}

/// The uniform end value of the unknown and the settlement of a homogeneous material.
fn end_state<E: Elasticity, K: Permeability>(
    constitutive: &Constitutive<E, K>,
    protocol: &Protocol,
    formulation: Formulation,
) -> Option<(f64, f64)> {
    let last = protocol.final_value()?;
    let phi0 = constitutive.relaxed_porosity();
    let a = match protocol.control() {
        Control::Displacement => last,
        Control::Stress => {
            let law = constitutive.elasticity();
            1.0 - StaticBranch::of(law).volume_ratio(law, last)
        }
    };
    let value = match formulation {
        Formulation::Lagrangian => 1.0 - a,
        Formulation::Eulerian => (phi0 - a) / (1.0 - a),
        Formulation::Linearised => phi0 - (1.0 - phi0) * a,
    };
    Some((value, a))
}

/// `samples` evenly spaced times on `[0, t_end]` (the last exactly `t_end`, which the
/// integration reaches: `t_end · k/(samples − 1)` can round above it) merged with the corners
/// inside it (a corner within `1e-12 t_end` of a sample is that sample).
fn sample_times(t_end: f64, samples: usize, corners: &[f64]) -> Vec<f64> {
    let close = 1e-12 * t_end;
    let mut times: Vec<f64> = (0..samples - 1)
        .map(|k| t_end * k as f64 / (samples - 1) as f64)
        .chain(std::iter::once(t_end))
        .chain(corners.iter().copied().filter(|&c| c < t_end - close))
        .collect();
    times.sort_by(f64::total_cmp);
    times.dedup_by(|x, y| (*x - *y).abs() <= close);
    times
}

/// One integration of a protocol.
struct March<'a, E, K> {
    model: &'a Model<E, K, Protocol>,
    protocol: &'a Protocol,
    settings: &'a ProtocolSettings,
    budget: Option<WallClock>,
    end_state: Option<EndState>,
}

struct Outcome {
    /// The end time reached.
    t: f64,
    /// The states at the requested times.
    states: Vec<(f64, Vec<f64>)>,
    /// The departure from the end state at `t`, relative to the tolerance.
    departure: f64,
    stats: Stats,
}

impl<E: Elasticity, K: Permeability> March<'_, E, K> {
    /// Integrates to `t_end` (`None`: to equilibrium), recording the states at `times`.
    fn run(&self, t_end: Option<f64>, times: &[f64]) -> Result<Outcome, PoroError> {
        let waveform = self.protocol.waveform();
        let change = waveform.last_change().unwrap_or(f64::INFINITY);
        let horizon = t_end.unwrap_or(change + EQUILIBRIUM_HORIZON);
        let mut stops: Vec<f64> = waveform
            .corners()
            .into_iter()
            .chain(std::iter::once(change))
            .filter(|&c| c > 0.0 && c < horizon)
            .collect();
        stops.push(horizon);
        stops.sort_by(f64::total_cmp);
        stops.dedup();
        let sys = self.model.system();
        let mut base = self.settings.options.clone();
        base.wall_clock = self.budget.or(base.wall_clock);
        let capped = self.model.options(&base);
        let options_at = |t: f64| if t < change { &capped } else { &base };
        let z0 = self.model.initial_state();
        let mut stepper = self.settings.method.build(sys, 0.0, z0, options_at(0.0))?;
        let mut stats = Stats::default();
        let mut states = Vec::with_capacity(times.len());
        let mut pending = times.iter().copied().peekable();
        let mut buffer = vec![0.0; z0.len()];
        while pending.peek() == Some(&0.0) {
            states.push((0.0, z0.to_vec()));
            pending.next();
        }
        let mut departure = self.departure(0.0, z0);
        for &stop in &stops {
            while stepper.t() < stop {
                stepper.step(sys, stop)?;
                let t = stepper.t();
                while let Some(&ts) = pending.peek() {
                    if ts > t {
                        break;
                    }
                    stepper.interpolate(ts, &mut buffer)?;
                    states.push((ts, buffer.clone()));
                    pending.next();
                }
                if t >= change {
                    departure = self.departure(t, stepper.y());
                    if t_end.is_none() && departure <= 1.0 {
                        add(&mut stats, stepper.stats());
                        return Ok(Outcome {
                            t,
                            states,
                            departure,
                            stats,
                        });
                    }
                }
            }
            // A corner: restart where ȧ jumps, and uncap the steps after the last change.
            if stop < horizon && (waveform.kinked_at(stop) || stop == change) {
                add(&mut stats, stepper.stats());
                let y = stepper.y().to_vec();
                stepper = self
                    .settings
                    .method
                    .build(sys, stop, &y, options_at(stop))?;
            }
        }
        add(&mut stats, stepper.stats());
        if t_end.is_none() {
            return Err(PoroError::NoEquilibrium {
                t: stepper.t(),
                departure,
            });
        }
        Ok(Outcome {
            t: stepper.t(),
            states,
            departure,
            stats,
        })
    }

    /// max_k |u_k − u_∞| / (rtol |u_∞| + atol) of the integrated state `z` at `t` (NaN
    /// without an end state).
    fn departure(&self, t: f64, z: &[f64]) -> f64 {
        let Some(end) = &self.end_state else {
            return f64::NAN;
        };
        let u = self.model.system().field(t, z);
        let options = &self.settings.options;
        u.iter()
            .zip(&end.values)
            .enumerate()
            .map(|(k, (v, end))| (v - end).abs() / (options.rtol * end.abs() + options.atol.get(k)))
            .fold(0.0, f64::max)
    }
}

/// Adds the counters of `more` to `total`.
fn add(total: &mut Stats, more: &Stats) {
    total.accepted_steps += more.accepted_steps;
    total.rejected_steps += more.rejected_steps;
    total.rhs_evals += more.rhs_evals;
    total.jacobian_rhs_evals += more.jacobian_rhs_evals;
    total.jacobian_evals += more.jacobian_evals;
    total.lu_factorisations += more.lu_factorisations;
    total.newton_iterations += more.newton_iterations;
    total.newton_failures += more.newton_failures;
    total.refusals += more.refusals;
}
