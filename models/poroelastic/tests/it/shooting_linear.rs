//! The linearised model solved by shooting against the analytical periodic part of the
//! linear-poroelastic series (`LinearPoroelastic::periodic_porosity`, the closed-form periodic
//! solution ψ_p = A/2 − (A/2) Re[κ cosh(κ(1 − x))/sinh κ · e^{iωt}]).
//!
//! The linearised formulation is exactly the problem the series solves, so the only errors are
//! (i) the distance of the shooting's cycle from the periodic state, `≲ δ/(1 − e^{−π²T})` with
//! `δ` its final cycle-to-cycle difference (the slowest mode decays by `e^{−π²T}` per cycle),
//! and (ii) the discretisation and integration errors: Chebyshev degree 64 resolves the
//! boundary layer of width `√(T/π) ≥ 0.03` spectrally and rtol 1e-10 gives ~10·rtol (measured
//! 1.4e-12 … 2.0e-11 for the transient in `simulation_linear.rs`). Asserted: RMS relative error
//! of φ(0, t) over the cycle `< 2δ/(1 − e^{−π²T}) + 1e-8`.

use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::analytic::LinearPoroelastic;
use poroelastic::simulation::{
    run, Drainage, Formulation, Grid, Outputs, PeriodicMethod, RunSettings,
};
use poroelastic::{Parameters, StandardConstitutive};
use std::f64::consts::PI;

const PHI0: f64 = 0.75;

#[test]
fn linearised_shooting_matches_the_periodic_lpe_solution() {
    for period in [0.001 * PI, 0.01 * PI, 0.1 * PI, PI] {
        let amplitude = 0.2;
        let parameters = Parameters::new(PHI0, amplitude, period).unwrap();
        let constitutive =
            StandardConstitutive::from_names("hencky", "kozeny-carman", PHI0).unwrap();
        let settings = RunSettings {
            parameters,
            formulation: Formulation::Linearised,
            drainage: Drainage::Piston,
            grid: Grid::Chebyshev(64),
            method: Method::from_name("bdf").unwrap(),
            options: Options::with_tolerances(1e-10, 1e-12),
            stop: CycleStop::Periodic {
                tolerance: 1e-10,
                max_cycles: 1000,
            },
            samples: 41,
            outputs: Outputs {
                profiles: false,
                ..Outputs::default()
            },
            periodic: PeriodicMethod::Shooting,
            max_seconds: None,
        };
        let r = run(constitutive, parameters.loading(), &settings).unwrap();
        assert!(r.converged);
        let lpe = LinearPoroelastic::new(parameters);
        let sum: f64 = r
            .samples
            .iter()
            .map(|s| {
                let exact = lpe.periodic_porosity(0.0, s.t).unwrap();
                ((s.piston.phi - exact) / exact).powi(2)
            })
            .sum();
        let error = (sum / r.samples.len() as f64).sqrt();
        let bound = 2.0 * r.periodic_rms / (1.0 - (-PI * PI * period).exp()) + 1e-8;
        eprintln!(
            "T = {period:.5}: error {error:.2e} (bound {bound:.2e}), {:?}",
            r.periodic
        );
        assert!(error < bound, "T = {period}: {error:e} >= {bound:e}");
        assert!(r.mass_error < 1e-13);
    }
}
