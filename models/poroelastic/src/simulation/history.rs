//! Runs under any load history a(t), periodic or not (e.g. [`RampHold`](crate::RampHold): a
//! smooth ramp to a = A, then a hold during which the layer relaxes to the uniform state
//! φ = (φ0 − A)/(1 − A)), measured at requested times.
//!
//! The same system as the cycle runner ([`super::model`]); the state is sampled by dense
//! output at the requested times (steps are not forced onto them). Δφ is measured from φ0,
//! since a non-periodic history has no cycle mean.

use super::formulation::Formulation;
use super::grid::Grid;
use super::model::{check_probes, Model, Sample};
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_time::{Method, Options, OutputSpec, Stats};
use std::time::Instant;

/// What defines a history run besides the laws and the loading.
#[derive(Debug, Clone)]
pub struct HistorySettings {
    /// The formulation.
    pub formulation: Formulation,
    /// The grid.
    pub grid: Grid,
    /// The integrator.
    pub method: Method,
    /// Integrator tolerances.
    pub options: Options,
    /// Output times, increasing, in (0, ∞); the run ends at the last.
    pub times: Vec<f64>,
    /// Lagrangian coordinates of extra time series.
    pub probes: Vec<f64>,
}

/// The outcome of a history run.
#[derive(Debug, Clone)]
pub struct HistoryResult {
    /// Measurements at each requested time.
    pub samples: Vec<Sample>,
    /// Integrator statistics.
    pub stats: Stats,
    /// Wall-clock time.
    pub wall_seconds: f64,
    /// max |∫ φ dx − exact| over the samples.
    pub mass_error: f64,
}

/// Runs the model under `loading` to the last of `settings.times`.
pub fn run_history<E, K, L>(
    constitutive: Constitutive<E, K>,
    loading: L,
    settings: &HistorySettings,
) -> Result<HistoryResult, PoroError>
where
    E: Elasticity,
    K: Permeability,
    L: Loading + Clone,
{
    let start = Instant::now();
    check_probes(&settings.probes)?;
    let t_end = match settings.times.last() {
        Some(&t) if t > 0.0 && t.is_finite() => t,
        other => {
            return Err(PoroError::InvalidSetting {
                name: "last output time",
                value: other.copied().unwrap_or(f64::NAN),
                allowed: "finite and > 0",
            })
        }
    };
    let phi0 = constitutive.relaxed_porosity();
    let model = Model::new(constitutive, loading, settings.formulation, &settings.grid)?;
    let sys = model.system();
    let options = model.options(&settings.options);
    let mut stepper = settings
        .method
        .build(sys, 0.0, model.initial_state(), &options)?;
    let solution = mol_time::solve(
        &mut stepper,
        sys,
        t_end,
        &OutputSpec::at(settings.times.clone()),
    )?;
    let samples = solution
        .t
        .iter()
        .zip(&solution.y)
        .map(|(&t, z)| model.sample(t, z, phi0, &settings.probes))
        .collect::<Result<Vec<_>, _>>()?;
    let mass_error = samples
        .iter()
        .map(|s| s.mass_defect.abs())
        .fold(0.0, f64::max);
    Ok(HistoryResult {
        samples,
        stats: solution.stats,
        wall_seconds: start.elapsed().as_secs_f64(),
        mass_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{RampHold, StandardConstitutive};

    #[test]
    fn ramp_and_hold_relaxes_to_the_uniform_compressed_state() {
        // Ramp to A = 0.1 over τ = 1, hold to t = 3: after the ramp the transient decays like
        // e^{−π² D t} with D ≈ 0.8–1 on this range, so by t = 3 it is below e^{−15} ≈ 3e-7 of
        // the ramp's ~1e-3 departure from uniformity, i.e. ~1e-10; the state is then uniform,
        // φ = (φ0 − A)/(1 − A), exactly the quasi-static value.
        let (phi0, amplitude) = (0.5, 0.1);
        let laws = StandardConstitutive::from_names("hencky", "kozeny-carman", phi0).unwrap();
        let loading = RampHold::new(amplitude, 1.0).unwrap();
        let settings = HistorySettings {
            formulation: Formulation::Eulerian,
            grid: Grid::Chebyshev(24),
            method: Method::from_name("bdf").unwrap(),
            options: Options::with_tolerances(1e-9, 1e-11),
            times: vec![0.5, 1.0, 3.0],
            probes: vec![0.5],
        };
        let result = run_history(laws, loading, &settings).unwrap();
        let last = &result.samples[2];
        let uniform = (phi0 - amplitude) / (1.0 - amplitude);
        for p in [
            last.piston.phi,
            last.middle.phi,
            last.wall.phi,
            last.probes[0].phi,
        ] {
            assert!((p - uniform).abs() < 1e-8, "{p} vs {uniform}");
        }
        // During the ramp the piston is compressed more than the wall.
        let early = &result.samples[0];
        assert!(early.piston.phi < early.wall.phi);
        assert!(result.mass_error < 1e-13);
        // A ten times faster ramp closes the pores at the piston (φ(a) reaches 0.03 by t = 0.045,
        // on every grid and integrator): the run ends in a typed error that names the refusal.
        let fast = RampHold::new(amplitude, 0.1).unwrap();
        let laws = StandardConstitutive::from_names("hencky", "kozeny-carman", phi0).unwrap();
        match run_history(laws, fast, &settings) {
            Err(PoroError::Integration(mol_time::SolverError::StepSizeTooSmall {
                t,
                last_refusal: Some(refusal),
                ..
            })) => {
                assert!((0.04..0.05).contains(&t), "t = {t}");
                assert!(refusal.reason.contains("porosity"), "{refusal}");
            }
            Err(PoroError::Integration(mol_time::SolverError::PersistentRefusal { t, .. })) => {
                assert!((0.04..0.05).contains(&t), "t = {t}");
            }
            other => panic!("expected pore closure, got {other:?}"),
        }
        // A periodic run refuses this loading.
        assert!(matches!(
            super::super::run::run(
                StandardConstitutive::from_names("hencky", "kozeny-carman", phi0).unwrap(),
                loading,
                &super::super::settings::RunSettings {
                    parameters: crate::Parameters::new(phi0, amplitude, 1.0).unwrap(),
                    formulation: Formulation::Eulerian,
                    drainage: super::super::drainage::Drainage::Piston,
                    grid: Grid::Chebyshev(8),
                    method: Method::from_name("bdf").unwrap(),
                    options: Options::default(),
                    stop: mol_time::cycles::CycleStop::Fixed(1),
                    samples: 11,
                    outputs: Default::default(),
                    periodic: Default::default(),
                    max_seconds: None,
                }
            ),
            Err(PoroError::NotPeriodic)
        ));
    }
}
