//! The finite-volume energy balance (`simulation::discrete_energy`, `docs/theory.md` §3.5):
//! the piston work W = −∮ σ ȧ dt equals the scheme's own dissipation ∮ D_h dt on any grid,
//! because dE_h/dt = −σ ȧ − D_h holds exactly for the semi-discrete system; the continuous
//! dissipation Φ = ∮∫ w²/k dx dt of the reconstructed fields differs from W by the
//! discretisation error, at second order. Figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π,
//! Hencky, Kozeny–Carman), BDF.

use mol_time::cycles::CycleStop;
use mol_time::Options;
use poroelastic::simulation::{
    run, Drainage, Energy, Formulation, Grid, PeriodicMethod, RunSettings,
};
use poroelastic::{Parameters, StandardConstitutive};

/// The energy of the periodic regime of the figure-2 case on `grid`, integrated at `rtol`
/// (atol `rtol/100`) until the cycle-to-cycle difference is below `rtol`.
fn energy(formulation: Formulation, drainage: Drainage, grid: Grid, rtol: f64) -> Energy {
    let p = Parameters::figure2();
    let mut s = RunSettings::recommended(p);
    s.formulation = formulation;
    s.drainage = drainage;
    s.grid = grid;
    s.options = Options::with_tolerances(rtol, rtol * 1e-2);
    s.stop = CycleStop::Periodic {
        tolerance: rtol,
        max_cycles: 200,
    };
    s.periodic = PeriodicMethod::Transient;
    s.outputs.profiles = false;
    let c = StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0()).unwrap();
    let r = run(c, p.loading(), &s).unwrap();
    assert!(r.converged, "{formulation} {drainage} {grid:?}");
    r.energy
}

/// |W − ∮D_h|/W: what is left is the periodicity of the state and the time integration of
/// the samples (both integrands are smooth and periodic, so the trapezoidal rule on 100
/// samples is exact to rounding). Measured at rtol 1e-10: Eulerian 5.1e-12, 1.7e-11, 7.5e-12
/// and Lagrangian 1.7e-11, 1.7e-11, 1.0e-11 on 20, 50 uniform and 50 clustered (β = 3)
/// cells, while (W − Φ)/W = 2.3e-2, 4.2e-3, 1.0e-3 (Eulerian). At the default rtol 1e-8 the
/// time integration limits it to 2.4e-10 … 7.6e-10. The linearised form, integrated less
/// accurately by the same tolerance, closes to 1.6e-10 … 2.0e-10 at rtol 1e-10 (bound 1e-9).
#[test]
fn piston_work_equals_the_discrete_dissipation_on_coarse_and_clustered_grids() {
    let grids = [
        Grid::FiniteVolume(20),
        Grid::FiniteVolume(50),
        Grid::FiniteVolumeClustered(50, 3.0),
    ];
    for formulation in Formulation::ALL {
        let bound = match formulation {
            Formulation::Linearised => 1e-9,
            _ => 1e-10,
        };
        for grid in grids {
            let e = energy(formulation, Drainage::Piston, grid, 1e-10);
            let discrete = (e.work_per_cycle - e.discrete_dissipation_per_cycle) / e.work_per_cycle;
            let continuous = (e.work_per_cycle - e.dissipation_per_cycle) / e.work_per_cycle;
            eprintln!(
                "{formulation} {grid:?}: W = {:.10e}, (W − D_h)/W = {discrete:.2e}, \
                 (W − Φ)/W = {continuous:.2e}",
                e.work_per_cycle
            );
            assert!(
                discrete.abs() <= bound,
                "{formulation} {grid:?}: {discrete:e}"
            );
            // The continuous balance misses by its discretisation error on these grids.
            assert!(
                continuous.abs() > 1e-4,
                "{formulation} {grid:?}: {continuous:e}"
            );
        }
    }
}

/// Every drainage: the boundary terms of D_h sit at the drained ends (`wall`: the base,
/// `both`: both, with the total stress of the piston). Measured on 30 cells at rtol 1e-10:
/// |W − ∮D_h|/W = 8.1e-12, 1.8e-11 (Eulerian), 1.5e-11, 5.0e-12 (Lagrangian) for `wall` and `both`, Eulerian and Lagrangian.
#[test]
fn piston_work_equals_the_discrete_dissipation_for_every_drainage() {
    for formulation in [Formulation::Eulerian, Formulation::Lagrangian] {
        for drainage in [Drainage::Wall, Drainage::Both] {
            let e = energy(formulation, drainage, Grid::FiniteVolume(30), 1e-10);
            let discrete = (e.work_per_cycle - e.discrete_dissipation_per_cycle) / e.work_per_cycle;
            eprintln!("{formulation} {drainage}: (W − D_h)/W = {discrete:.2e}");
            assert!(
                discrete.abs() <= 1e-10,
                "{formulation} {drainage}: {discrete:e}"
            );
        }
    }
}

/// The continuous dissipation's discretisation error Φ_N − Φ_ref against Chebyshev degree 48
/// (where W = Φ to 1e-11) on N = 40, 80, 160 uniform cells: second order. Measured ratios of
/// successive errors: Eulerian 3.76, 3.87 (errors −4.91e-4, −1.31e-4, −3.37e-5); Lagrangian
/// 3.86, 3.93. Asserted in [3.4, 4.6]
/// (order 2 ± 0.2).
#[test]
fn continuous_dissipation_converges_at_second_order() {
    for formulation in [Formulation::Eulerian, Formulation::Lagrangian] {
        let reference =
            energy(formulation, Drainage::Piston, Grid::Chebyshev(48), 1e-10).dissipation_per_cycle;
        let errors: Vec<f64> = [40, 80, 160]
            .iter()
            .map(|&n| {
                energy(formulation, Drainage::Piston, Grid::FiniteVolume(n), 1e-10)
                    .dissipation_per_cycle
                    - reference
            })
            .collect();
        let ratios = [errors[0] / errors[1], errors[1] / errors[2]];
        eprintln!("{formulation}: Φ_N − Φ_ref = {errors:?}, ratios {ratios:?}");
        for ratio in ratios {
            assert!((3.4..=4.6).contains(&ratio), "{formulation}: {errors:?}");
        }
    }
}
