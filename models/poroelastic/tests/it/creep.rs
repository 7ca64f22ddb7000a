//! Stress control in the Eulerian formulation (`simulation::creep`, docs/theory.md §3.3)
//! against the Lagrangian form, its mass identity `∫ φ dx = φ0 − a(t)` for every stress
//! protocol and drainage on both discretisations, and its analytic Jacobian.

use crate::consolidation::laws;
use mol_time::{Method, Options, Stepper};
use poroelastic::protocol::{parse_table, Protocol, Waveform};
use poroelastic::simulation::{
    run_protocol, Drainage, Formulation, Grid, ProtocolResult, ProtocolSettings,
};

const PHI0: f64 = 0.75;
const LOAD: f64 = 0.2;

fn waveforms() -> [(&'static str, Waveform); 4] {
    let table = parse_table("load.csv", "t,value\n0,0\n0.3,0.5\n0.6,1\n1,0.8\n").unwrap();
    [
        ("step", Waveform::Step),
        ("ramp-hold", Waveform::RampHold { ramp_time: 0.5 }),
        ("table", Waveform::Table(table)),
        ("sine", Waveform::Sine { period: 1.0 }),
    ]
}

fn run(formulation: Formulation, drainage: Drainage, grid: Grid, w: Waveform) -> ProtocolResult {
    let constitutive = laws("hencky", "kozeny-carman", PHI0);
    let protocol = Protocol::stress(w, LOAD, 0.0, constitutive.elasticity()).unwrap();
    let s = ProtocolSettings {
        formulation,
        drainage,
        grid,
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(1e-10, 1e-12),
        t_end: Some(1.5),
        samples: 31,
        probes: Vec::new(),
        max_seconds: None,
    };
    run_protocol(constitutive, protocol, &s).unwrap()
}

/// The mass identity of the creep system (Hencky, Kozeny–Carman, φ0 = 0.75, S = 0.2, to
/// t = 1.5). On finite volumes in conserved variables `Σ V_i φ̄_i + a` is a linear invariant
/// (the probes are the discrete boundary fluxes), so it holds to round-off for every
/// waveform and drainage: measured ≤ 1.6e-14. On Chebyshev points the Dirichlet node's
/// balance row is replaced by φ = φ_S, so the defect is that row's residual times the node's
/// weight, a truncation error, here below round-off from the first step on (measured
/// ≤ 9e-14); only the sample at t = 0⁺ of a load step departs: its profile is discontinuous (the Dirichlet node already at φ_S, the rest at the
/// pre-load porosity), and the nodal quadrature gives it the end node's share
/// `w_b (1 − a₀)(φ_S − φ_pre)` (w_b = 1/(2(n² − 1)) the Clenshaw–Curtis end weight on [0, 1],
/// n even), once per drained end: measured to 3e-16 of that.
#[test]
fn eulerian_creep_conserves_mass_for_every_protocol_and_drainage() {
    let n = 24;
    for (name, w) in waveforms() {
        for drainage in Drainage::ALL {
            let fv = run(
                Formulation::Eulerian,
                drainage,
                Grid::FiniteVolume(64),
                w.clone(),
            );
            let cheb = run(
                Formulation::Eulerian,
                drainage,
                Grid::Chebyshev(n),
                w.clone(),
            );
            let later = |r: &ProtocolResult| {
                r.samples
                    .iter()
                    .filter(|s| s.t > 0.0)
                    .map(|s| s.mass_defect.abs())
                    .fold(0.0, f64::max)
            };
            let ends = if drainage == Drainage::Both { 2.0 } else { 1.0 };
            let jump = if name == "step" {
                let constitutive = laws("hencky", "kozeny-carman", PHI0);
                let j = poroelastic::protocol::StaticBranch::of(constitutive.elasticity())
                    .volume_ratio(constitutive.elasticity(), LOAD);
                let phi_s = 1.0 - (1.0 - PHI0) / j;
                ends * (phi_s - PHI0) / (2.0 * (n * n - 1) as f64)
            } else {
                0.0
            };
            let start = cheb.samples[0].mass_defect;
            eprintln!(
                "{name} {drainage}: mass defect FV {:e}, Chebyshev {:e} after t = 0, \
                 {start:e} at t = 0 (jump {jump:e})",
                fv.mass_error,
                later(&cheb)
            );
            assert!(
                fv.mass_error < 1e-13,
                "{name} {drainage}: {:e}",
                fv.mass_error
            );
            assert!(
                later(&cheb) < 1e-13,
                "{name} {drainage}: {:e}",
                later(&cheb)
            );
            assert!(
                (start - jump).abs() < 1e-15,
                "{name} {drainage}: {start:e} vs {jump:e}"
            );
        }
    }
}

/// The Eulerian creep system against the Lagrangian form for every stress protocol and
/// drainage: the piston position, the porosity at the piston, the middle and the base, on
/// the same finite-volume grid (64 cells; the two are different O(1/N²) discretisations, in
/// x and in X) and on Chebyshev points of degree 24. Measured: max difference ≤ 6.0e-6 on
/// finite volumes and ≤ 4.1e-10 on Chebyshev points for the continuous waveforms (ramp-hold,
/// table, sine); after the load step, whose initial layer at the drained end neither grid
/// resolves, 2.4e-5 and 2.7e-4.
#[test]
fn eulerian_creep_agrees_with_lagrangian_for_every_protocol_and_drainage() {
    for (name, w) in waveforms() {
        for drainage in Drainage::ALL {
            for grid in [Grid::FiniteVolume(64), Grid::Chebyshev(24)] {
                let e = run(Formulation::Eulerian, drainage, grid, w.clone());
                let l = run(Formulation::Lagrangian, drainage, grid, w.clone());
                let mut worst: f64 = 0.0;
                for (x, y) in e.samples.iter().zip(&l.samples) {
                    assert_eq!(x.t, y.t);
                    worst = worst
                        .max((x.a - y.a).abs())
                        .max((x.piston.phi - y.piston.phi).abs())
                        .max((x.middle.phi - y.middle.phi).abs())
                        .max((x.wall.phi - y.wall.phi).abs());
                }
                eprintln!("{name} {drainage} {grid:?}: max |Eulerian − Lagrangian| = {worst:e}");
                let bound = match (name, grid) {
                    ("step", Grid::FiniteVolume(_)) => 5e-5,
                    ("step", _) => 5e-4,
                    (_, Grid::FiniteVolume(_)) => 1e-5,
                    _ => 1e-9,
                };
                assert!(worst < bound, "{name} {drainage} {grid:?}: {worst:e}");
            }
        }
    }
}

/// The analytic Jacobian of the creep system (automatic differentiation through the field,
/// the probes and the three globals, `mol_space::MethodOfLines`) against central differences,
/// on a state 0.05 after a load step (steep at the drained ends), for every drainage and both
/// discretisations: worst entry within 1e-6 of its row's scale (measured ≤ 1.9e-10, the
/// central differences' own error).
#[test]
fn the_creep_jacobian_matches_finite_differences() {
    use poroelastic::simulation::model::Model;
    use poroelastic::simulation::system::System;
    for drainage in Drainage::ALL {
        for grid in [Grid::FiniteVolume(32), Grid::Chebyshev(16)] {
            let constitutive = laws("hencky", "kozeny-carman", PHI0);
            let protocol =
                Protocol::stress(Waveform::Step, LOAD, 0.0, constitutive.elasticity()).unwrap();
            let model = Model::drained(
                constitutive,
                protocol,
                Formulation::Eulerian,
                drainage,
                &grid,
            )
            .unwrap();
            let sys = model.system();
            assert!(matches!(sys, System::Creep(_)));
            let options = model.options(&Options::with_tolerances(1e-8, 1e-10));
            let mut stepper = Method::from_name("bdf")
                .unwrap()
                .build(sys, 0.0, model.initial_state(), &options)
                .unwrap();
            while stepper.t() < 0.05 {
                stepper.step(sys, 0.05).unwrap();
            }
            let check = mol_space::check_jacobian(sys, stepper.t(), stepper.y())
                .unwrap()
                .unwrap();
            eprintln!(
                "{drainage} {grid:?}: Jacobian error {:e} (row {}, column {})",
                check.relative_error, check.row, check.column
            );
            assert!(
                check.relative_error < 1e-6,
                "{drainage} {grid:?}: {check:?}"
            );
        }
    }
}
