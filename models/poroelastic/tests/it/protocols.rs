//! Loading protocols (`poroelastic::protocol`, `simulation::protocol_run`) against exact
//! results: Terzaghi's consolidation under a small load step, the exact static settlement
//! after a load step for every built-in law, the statics of a displacement offset, the mass
//! identity of displacement protocols, and a displacement run's piston stress fed back as a
//! stress table.

use crate::consolidation::{laws, static_volume_ratio, terzaghi};
use mol_time::{Method, Options};
use poroelastic::protocol::{parse_table, Control, Protocol, Waveform};
use poroelastic::simulation::{run_protocol, Drainage, Formulation, Grid, ProtocolSettings};
use poroelastic::PoroError;

fn settings(formulation: Formulation, grid: Grid, rtol: f64, atol: f64) -> ProtocolSettings {
    ProtocolSettings {
        formulation,
        drainage: Drainage::Piston,
        grid,
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(rtol, atol),
        t_end: None,
        samples: 11,
        probes: Vec::new(),
        max_seconds: None,
    }
}

/// Linear creep: with linear elasticity and constant permeability D_L(J) = 1/J³, which is 1
/// up to 3S for a load S, so a(t)/a(∞) is Terzaghi's U(t) up to O(S): the time scale changes
/// by at most 3S, which moves U by at most 3S·max(t U') < 1.5 S = 1.5e-4 at S = 1e-4. The
/// integration error in U is about rtol/S = 1e-7, the finite-volume error O(1/N²) with
/// N = 200; the Eulerian form (the piston a global unknown) also on Chebyshev points of
/// degree 24. Measured: max |U − U_T| = 6.09e-5 (finite volumes, both forms), 6.18e-5
/// (Chebyshev) over t = 0.02 … 1.
#[test]
fn small_load_step_consolidates_like_terzaghi() {
    let load = 1e-4;
    for (formulation, grid) in [
        (Formulation::Lagrangian, Grid::FiniteVolume(200)),
        (Formulation::Eulerian, Grid::FiniteVolume(200)),
        (Formulation::Eulerian, Grid::Chebyshev(24)),
    ] {
        let constitutive = laws("linear", "constant", 0.5);
        let protocol =
            Protocol::stress(Waveform::Step, load, 0.0, constitutive.elasticity()).unwrap();
        let mut s = settings(formulation, grid, 1e-11, 1e-13);
        s.t_end = Some(1.0);
        s.samples = 51;
        let r = run_protocol(constitutive, protocol, &s).unwrap();
        // a(∞) = 1 − J with 1 − 1/J = −S.
        let final_settlement = 1.0 - 1.0 / (1.0 + load);
        // 1 − J with J ≈ 1 is exact to one unit of round-off of 1 (measured 1.1e-16).
        assert!((r.final_settlement - final_settlement).abs() <= f64::EPSILON);
        let mut worst: f64 = 0.0;
        for sample in r.samples.iter().filter(|s| s.t >= 0.02) {
            let u = sample.a / final_settlement;
            worst = worst.max((u - terzaghi(sample.t)).abs());
        }
        eprintln!(
            "{formulation} {grid:?}: max |U − U_Terzaghi| = {worst:e}, mass {:e}",
            r.mass_error
        );
        assert!(
            worst < 1.5 * load + 2e-5,
            "{formulation} {grid:?}: {worst:e}"
        );
    }
    // The series itself: U(0.2) ≈ 0.504 (Terzaghi's classical table: T_v = 0.197 at U = 50%).
    assert!((terzaghi(0.197) - 0.5).abs() < 2e-3);
}

/// After a load step S the layer settles to the uniform state σ'(J) = −S, a(∞) = 1 − J, for
/// every built-in law, in both formulations (the Eulerian on both discretisations). The run
/// ends at the equilibrium criterion (|u_k − u_∞| ≤ rtol u_∞ + atol at every node, u = J or
/// φ), so the settlement is within that of the exact one: in the Eulerian form, where
/// a = (φ0 − φ + δ)/(1 − φ) for a uniform φ with mass defect δ, within
/// (rtol φ_∞ + atol + δ)/(1 − φ_∞)².
#[test]
fn load_step_settles_to_the_exact_static_settlement_for_every_law() {
    let (phi0, load) = (0.75, 0.2);
    for elasticity in ["linear", "hencky", "neo-hookean", "log-neo-hookean"] {
        for (formulation, grid) in [
            (Formulation::Lagrangian, Grid::FiniteVolume(48)),
            (Formulation::Eulerian, Grid::FiniteVolume(48)),
            (Formulation::Eulerian, Grid::Chebyshev(24)),
        ] {
            let constitutive = laws(elasticity, "kozeny-carman", phi0);
            let law = *constitutive.elasticity();
            let protocol = Protocol::stress(Waveform::Step, load, 0.0, &law).unwrap();
            let s = settings(formulation, grid, 1e-9, 1e-11);
            let r = run_protocol(constitutive, protocol, &s).unwrap();
            let exact = 1.0 - static_volume_ratio(&law, phi0, load);
            let last = r.samples.last().unwrap();
            assert!(r.at_equilibrium && r.departure <= 1.0);
            assert!((r.final_settlement - exact).abs() < 1e-12, "{elasticity}");
            let bound = match formulation {
                Formulation::Lagrangian => 1e-9 * (1.0 - exact) + 1e-11,
                _ => {
                    let phi = 1.0 - (1.0 - phi0) / (1.0 - exact);
                    (1e-9 * phi + 1e-11 + r.mass_error) / (1.0 - phi).powi(2)
                }
            };
            assert!(
                (last.a - exact).abs() <= bound,
                "{elasticity} {formulation} {grid:?}: a = {} vs {exact} (t = {})",
                last.a,
                r.t_end
            );
            // The piston carries the load: σ'(a, t) = −S on every sample after t = 0.
            for sample in &r.samples {
                assert!((sample.piston.sigma + load).abs() < 1e-12, "{elasticity}");
            }
            assert!(r.samples.len() >= 11);
            eprintln!(
                "{elasticity} {formulation} {grid:?}: a(∞) = {exact}, |a − a(∞)| = {:e} \
                 (bound {bound:e}), equilibrium at t = {}, mass {:e}",
                (last.a - exact).abs(),
                r.t_end,
                r.mass_error
            );
        }
    }
}

/// A displacement ramp-hold from a static offset o: the layer starts uniform at
/// φ = (φ0 − o)/(1 − o) and ends uniform at φ = (φ0 − o − A)/(1 − o − A); the mass identity
/// holds to round-off on every sample, in both formulations; the ramp's end is a sample.
#[test]
fn displacement_offset_and_ramp_hold_follow_the_statics() {
    let (phi0, offset, amplitude, tau) = (0.5, 0.1, 0.05, 0.5);
    for formulation in [Formulation::Eulerian, Formulation::Lagrangian] {
        let protocol = Protocol::displacement(
            Waveform::RampHold { ramp_time: tau },
            amplitude,
            offset,
            phi0,
        )
        .unwrap();
        let s = settings(formulation, Grid::Chebyshev(24), 1e-9, 1e-11);
        let r = run_protocol(laws("hencky", "kozeny-carman", phi0), protocol, &s).unwrap();
        let first = &r.samples[0];
        let start = (phi0 - offset) / (1.0 - offset);
        for p in [first.piston.phi, first.middle.phi, first.wall.phi] {
            assert!((p - start).abs() < 1e-14, "{formulation}: {p} vs {start}");
        }
        assert!(r.samples.iter().any(|s| s.t == tau), "{formulation}");
        let a_end = offset + amplitude;
        let end = (phi0 - a_end) / (1.0 - a_end);
        let last = r.samples.last().unwrap();
        assert_eq!(last.a, a_end);
        for p in [last.piston.phi, last.wall.phi] {
            // Equilibrium criterion: |u − u_∞| ≤ rtol |u_∞| + atol on the nodes.
            assert!((p - end).abs() < 2e-9, "{formulation}: {p} vs {end}");
        }
        assert!(r.mass_error < 1e-13, "{formulation}: {:e}", r.mass_error);
        assert!((r.final_settlement - a_end).abs() < 1e-15);
    }
}

/// A table loading under displacement control: every knot is a sample, the piston follows
/// the table exactly at the knots, and the mass identity holds to round-off.
#[test]
fn table_loading_samples_every_knot_and_conserves_mass() {
    let phi0 = 0.5;
    let table = parse_table("ramp.csv", "t,value\n0,0\n0.2,0.02\n0.5,0.05\n0.9,0.04\n").unwrap();
    let protocol = Protocol::displacement(Waveform::Table(table), 1.0, 0.0, phi0).unwrap();
    let mut s = settings(Formulation::Eulerian, Grid::Chebyshev(24), 1e-9, 1e-11);
    s.t_end = Some(1.5);
    let r = run_protocol(laws("hencky", "kozeny-carman", phi0), protocol, &s).unwrap();
    for (t, a) in [(0.2, 0.02), (0.5, 0.05), (0.9, 0.04)] {
        let sample = r.samples.iter().find(|s| s.t == t).unwrap();
        assert_eq!(sample.a, a);
    }
    // 11 even samples on [0, 1.5] (0.9 is one of them) and the knots 0.2 and 0.5.
    assert_eq!(r.samples.len(), 11 + 2);
    assert!(r.mass_error < 1e-13, "{:e}", r.mass_error);
    assert!(!r.at_equilibrium || r.departure <= 1.0);
}

/// A displacement ramp-hold's piston stress history, fed back as a stress table, reproduces
/// its piston position. Both are Lagrangian on the same grid, with integration errors near
/// rtol = 1e-10; what remains is the table's interpolation error, which is first order in the
/// spacing h of its rows: σ'(a, t) behaves like √(t − t_c) after the ramp starts and ends
/// (t_c = 0, τ), where the monotone cubic is exact only to O(√h) on the first interval.
/// Measured: max |a_stress − a_displacement| = 1.74e-4, 8.83e-5, 4.46e-5 with 201, 401 and
/// 801 rows (A = 0.05), halving with h.
#[test]
fn piston_stress_fed_back_as_a_load_table_reproduces_the_displacement() {
    let errors: Vec<f64> = [201, 401, 801].map(round_trip_error).to_vec();
    for pair in errors.windows(2) {
        let rate = (pair[0] / pair[1]).log2();
        assert!((0.9..1.1).contains(&rate), "{errors:?}: rate {rate}");
    }
    assert!(errors[2] < 1e-3 * 0.05, "{errors:?}");
}

/// max |a_stress − a_displacement| over the samples of the round trip with `rows` rows.
fn round_trip_error(rows: usize) -> f64 {
    let (phi0, amplitude, tau) = (0.5, 0.05, 0.5);
    let constitutive = laws("hencky", "kozeny-carman", phi0);
    let displacement =
        Protocol::displacement(Waveform::RampHold { ramp_time: tau }, amplitude, 0.0, phi0)
            .unwrap();
    let mut s = settings(
        Formulation::Lagrangian,
        Grid::FiniteVolume(100),
        1e-10,
        1e-12,
    );
    s.t_end = Some(2.0);
    s.samples = rows;
    let forward = run_protocol(constitutive, displacement, &s).unwrap();
    let text: String = std::iter::once("t,value\n".to_string())
        .chain(
            forward
                .samples
                .iter()
                .map(|x| format!("{},{}\n", x.t, -x.piston.sigma)),
        )
        .collect();
    let table = parse_table("stress.csv", &text).unwrap();
    let stress =
        Protocol::stress(Waveform::Table(table), 1.0, 0.0, constitutive.elasticity()).unwrap();
    let back = run_protocol(constitutive, stress, &s).unwrap();
    forward
        .samples
        .iter()
        .zip(&back.samples)
        .map(|(f, b)| {
            assert_eq!(f.t, b.t);
            (f.a - b.a).abs()
        })
        .fold(0.0, f64::max)
}

/// The reverse: a stress ramp-hold's piston position, fed back as a displacement table,
/// reproduces its piston stress; again the table's interpolation error, first order in the
/// spacing of its rows (a(t) − a(t_c) behaves like √(t − t_c) after the ramp's corners).
/// Measured: max |σ'_back − σ'_forward| = 1.18e-4, 5.79e-5, 2.84e-5 with 201, 401 and 801 rows
/// (S = 0.05), halving with h.
#[test]
fn piston_position_fed_back_as_a_displacement_table_reproduces_the_load() {
    let errors: Vec<f64> = [201, 401, 801].map(reverse_round_trip_error).to_vec();
    for pair in errors.windows(2) {
        let rate = (pair[0] / pair[1]).log2();
        assert!((0.9..1.1).contains(&rate), "{errors:?}: rate {rate}");
    }
    assert!(errors[2] < 1e-3 * 0.05, "{errors:?}");
}

/// max |σ'_back − σ'_forward| at the piston over the samples of the reverse round trip with
/// `rows` rows.
fn reverse_round_trip_error(rows: usize) -> f64 {
    let (phi0, load, tau) = (0.5, 0.05, 0.5);
    let constitutive = laws("hencky", "kozeny-carman", phi0);
    let stress = Protocol::stress(
        Waveform::RampHold { ramp_time: tau },
        load,
        0.0,
        constitutive.elasticity(),
    )
    .unwrap();
    let mut s = settings(
        Formulation::Lagrangian,
        Grid::FiniteVolume(100),
        1e-10,
        1e-12,
    );
    s.t_end = Some(2.0);
    s.samples = rows;
    let forward = run_protocol(constitutive, stress, &s).unwrap();
    let text: String = std::iter::once("t,value\n".to_string())
        .chain(forward.samples.iter().map(|x| format!("{},{}\n", x.t, x.a)))
        .collect();
    let table = parse_table("position.csv", &text).unwrap();
    let displacement = Protocol::displacement(Waveform::Table(table), 1.0, 0.0, phi0).unwrap();
    let back = run_protocol(constitutive, displacement, &s).unwrap();
    forward
        .samples
        .iter()
        .zip(&back.samples)
        .map(|(f, b)| {
            assert_eq!(f.t, b.t);
            (f.piston.sigma - b.piston.sigma).abs()
        })
        .fold(0.0, f64::max)
}

/// What cannot be run is refused with the parameter named.
#[test]
fn refusals_name_the_parameter() {
    let phi0 = 0.5;
    let constitutive = laws("hencky", "kozeny-carman", phi0);
    assert!(matches!(
        Protocol::displacement(Waveform::Step, 0.1, 0.0, phi0),
        Err(PoroError::DisplacementJump {
            waveform: "step",
            ..
        })
    ));
    // Hencky carries at most S = −2 ln 2 ≈ 1.386 in compression at φ0 = 0.5 and 1/e in tension.
    for (load, reason) in [(1.5, "closes the pores"), (-0.4, "stretches")] {
        match Protocol::stress(Waveform::Step, load, 0.0, constitutive.elasticity()) {
            Err(
                e @ PoroError::LoadOutOfRange {
                    name: "amplitude", ..
                },
            ) => {
                assert!(e.to_string().contains(reason), "{e}")
            }
            other => panic!("{load}: {other:?}"),
        }
    }
    let stress = Protocol::stress(Waveform::Step, 0.1, 0.0, constitutive.elasticity()).unwrap();
    let s = settings(Formulation::Linearised, Grid::Chebyshev(8), 1e-6, 1e-8);
    assert!(matches!(
        run_protocol(constitutive, stress, &s),
        Err(PoroError::StressControlFormulation {
            formulation: "linearised"
        })
    ));
    assert_eq!(Control::parse("Stress"), Some(Control::Stress));
}
