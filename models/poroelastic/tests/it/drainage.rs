//! Drainage through the piston, the base or both (`simulation::Drainage`, `docs/theory.md`
//! §3.2) against exact results: Terzaghi's consolidation (the base-drained layer on the same
//! curve as the piston-drained one, the doubly drained one on it at 4t), the mirror symmetry
//! X → 1 − X between `piston` and `wall`, the exact static settlement for every drainage, the
//! fluid that leaves through the base, and the Eulerian form against the Lagrangian one.

use crate::consolidation::{laws, static_volume_ratio, terzaghi};
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::protocol::{Protocol, Waveform};
use poroelastic::simulation::{
    run, run_protocol, Drainage, Formulation, Grid, PeriodicMethod, ProtocolResult,
    ProtocolSettings, RunSettings,
};
use poroelastic::{Parameters, StandardConstitutive};

fn settings(
    formulation: Formulation,
    drainage: Drainage,
    grid: Grid,
    t_end: f64,
    samples: usize,
) -> ProtocolSettings {
    ProtocolSettings {
        formulation,
        drainage,
        grid,
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(1e-10, 1e-12),
        t_end: Some(t_end),
        samples,
        probes: vec![0.25, 0.75],
        max_seconds: None,
    }
}

fn stress_run(
    constitutive: StandardConstitutive,
    waveform: Waveform,
    load: f64,
    s: &ProtocolSettings,
) -> ProtocolResult {
    let protocol = Protocol::stress(waveform, load, 0.0, constitutive.elasticity()).unwrap();
    run_protocol(constitutive, protocol, s).unwrap()
}

/// Linear creep under a small load step S = 1e-4 (linear elasticity, constant permeability,
/// D_L = 1/J³ = 1 + O(3S)): U = a(t)/a(∞) is Terzaghi's U_T(t) for `piston` and for `wall`
/// (the mirror image, drainage length 1), and U_T(4t) for `both` (drainage length 1/2), each
/// within the 1.5 S of the nonlinearity (docs/theory.md §3.1) plus the grid's O(1/N²), in both
/// formulations (Eulerian: the piston a global unknown, docs/theory.md §3.3).
/// Measured on t ≥ 0.02 (`both`: t ≥ 0.005): max |U − U_T| = 6.1e-5 (`piston`, `wall`),
/// 5.8e-5 (`both`), Lagrangian and Eulerian alike; a(t) of `wall` equals that of `piston` to
/// 1.4e-15 (Lagrangian, round-off; Eulerian 1.4e-13, the integration error); the two
/// formulations agree to 1.2e-12 (`piston`, `wall`) and 2.3e-12 (`both`), 2e-8 of a(∞); the
/// Eulerian mass identity holds to 3.1e-15.
#[test]
fn small_load_step_consolidates_like_terzaghi_for_every_drainage() {
    let load = 1e-4;
    let final_settlement = 1.0 - 1.0 / (1.0 + load);
    let mut by_formulation = Vec::new();
    for formulation in [Formulation::Lagrangian, Formulation::Eulerian] {
        let mut histories = Vec::new();
        for (drainage, scale, t_end) in [
            (Drainage::Piston, 1.0, 1.0),
            (Drainage::Wall, 1.0, 1.0),
            (Drainage::Both, 4.0, 0.25),
        ] {
            let mut s = settings(formulation, drainage, Grid::FiniteVolume(200), t_end, 51);
            s.options = Options::with_tolerances(1e-11, 1e-13);
            let r = stress_run(laws("linear", "constant", 0.5), Waveform::Step, load, &s);
            assert!(
                (r.final_settlement - final_settlement).abs() < 1e-15,
                "{drainage}"
            );
            let mut worst: f64 = 0.0;
            for sample in r.samples.iter().filter(|x| scale * x.t >= 0.02) {
                let u = sample.a / final_settlement;
                worst = worst.max((u - terzaghi(scale * sample.t)).abs());
            }
            eprintln!(
                "{formulation} {drainage}: max |U − U_Terzaghi| = {worst:e}, mass {:e}",
                r.mass_error
            );
            assert!(
                worst < 1.5 * load + 2e-5,
                "{formulation} {drainage}: {worst:e}"
            );
            assert!(
                r.mass_error < 1e-14,
                "{formulation} {drainage}: {:e}",
                r.mass_error
            );
            histories.push(r.samples.iter().map(|x| x.a).collect::<Vec<_>>());
        }
        let mirror = histories[0]
            .iter()
            .zip(&histories[1])
            .map(|(p, w)| (p - w).abs())
            .fold(0.0, f64::max);
        eprintln!("{formulation}: max |a_piston − a_wall| = {mirror:e}");
        // Lagrangian: a = 1 − Σ w_k J_k, the round-off of a sum of 200 terms near 1. Eulerian:
        // the two drainages are different discrete problems (advection by q = ȧ in `wall`),
        // equal to the integration error of a ≈ 1e-4 at rtol 1e-11.
        let bound = match formulation {
            Formulation::Lagrangian => 1e-14,
            _ => 1e-12,
        };
        assert!(mirror <= bound, "{formulation}: {mirror:e}");
        by_formulation.push(histories);
    }
    let (lagrangian, eulerian) = (&by_formulation[0], &by_formulation[1]);
    for (drainage, (l, e)) in Drainage::ALL.iter().zip(lagrangian.iter().zip(eulerian)) {
        let gap = l
            .iter()
            .zip(e)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        eprintln!("{drainage}: max |a_Eulerian − a_Lagrangian| = {gap:e}");
        // The same O(1/N²) finite volumes in x and in X: they differ at O(a/N²) ≈ 2.5e-9,
        // far less in practice.
        assert!(gap < 1e-11, "{drainage}: {gap:e}");
    }
}

/// The Lagrangian problem has no explicit X, so a layer drained through the base is the
/// mirror image X → 1 − X of one drained through the piston, also nonlinearly (Hencky,
/// Kozeny–Carman) and under either control: a(t) and the porosity at X = 0.25 ↔ 0.75 and at
/// the two ends agree to the integration error (measured 4.9e-14 under a load ramp, 1.4e-11
/// under a displacement ramp, at rtol 1e-10). The linearised form (x = X, flux ends
/// (1 − φ0)(q − ȧ) and (1 − φ0)q) mirrors the same way (measured 4.2e-11).
#[test]
fn wall_drainage_mirrors_piston_drainage_under_both_controls() {
    let phi0 = 0.75;
    let ramp = Waveform::RampHold { ramp_time: 0.5 };
    let stress = |d| {
        let s = settings(Formulation::Lagrangian, d, Grid::FiniteVolume(64), 2.0, 21);
        stress_run(laws("hencky", "kozeny-carman", phi0), ramp.clone(), 0.2, &s)
    };
    let displacement = |formulation, d| {
        let s = settings(formulation, d, Grid::FiniteVolume(64), 2.0, 21);
        let protocol = Protocol::displacement(ramp.clone(), 0.1, 0.0, phi0).unwrap();
        run_protocol(laws("hencky", "kozeny-carman", phi0), protocol, &s).unwrap()
    };
    let lagrangian = |d| displacement(Formulation::Lagrangian, d);
    let linearised = |d| displacement(Formulation::Linearised, d);
    for (control, piston, wall) in [
        ("stress", stress(Drainage::Piston), stress(Drainage::Wall)),
        (
            "displacement",
            lagrangian(Drainage::Piston),
            lagrangian(Drainage::Wall),
        ),
        (
            "displacement, linearised",
            linearised(Drainage::Piston),
            linearised(Drainage::Wall),
        ),
    ] {
        let mut worst: f64 = 0.0;
        for (p, w) in piston.samples.iter().zip(&wall.samples) {
            assert_eq!(p.t, w.t);
            worst = worst
                .max((p.a - w.a).abs())
                .max((p.probes[0].phi - w.probes[1].phi).abs())
                .max((p.probes[1].phi - w.probes[0].phi).abs())
                .max((p.piston.phi - w.wall.phi).abs());
        }
        eprintln!("{control}: max mirror difference = {worst:e}");
        assert!(worst < 1e-10, "{control}: {worst:e}");
    }
}

/// Whichever end drains, the layer under a load step S settles to the uniform σ'(J) = −S,
/// a(∞) = 1 − J (Hencky, Kozeny–Carman, φ0 = 0.75, S = 0.2), and the pore pressure vanishes,
/// in both formulations. At t = 40 the slowest mode has decayed by e^{−40 π² D/4}, D ≥ 0.3
/// on the path, far below round-off, so a(40) is the static state: measured
/// |a(40) − a(∞)| = 2.2e-16 for every drainage (Lagrangian, a = 1 − ∫ J dX) and 7.5e-15,
/// 2.2e-15, 4.3e-14 (Eulerian `piston`, `wall`, `both`: a the integrated global, exact up to
/// the mass defect, 2.7e-15, 7.8e-16, 1.3e-14).
#[test]
fn every_drainage_settles_to_the_exact_static_settlement() {
    let (phi0, load) = (0.75, 0.2);
    let constitutive = laws("hencky", "kozeny-carman", phi0);
    let exact = 1.0 - static_volume_ratio(constitutive.elasticity(), phi0, load);
    for formulation in [Formulation::Lagrangian, Formulation::Eulerian] {
        for drainage in Drainage::ALL {
            let s = settings(formulation, drainage, Grid::FiniteVolume(48), 40.0, 11);
            let r = stress_run(constitutive, Waveform::Step, load, &s);
            let last = r.samples.last().unwrap();
            eprintln!(
                "{formulation} {drainage}: a(40) − a(∞) = {:e}, mass {:e}",
                last.a - exact,
                r.mass_error
            );
            assert!((r.final_settlement - exact).abs() < 1e-12, "{drainage}");
            // Lagrangian: a = 1 − Σ w_k J_k of the uniform J. Eulerian: with the uniform φ_S,
            // (1 − a) φ_S = ∫ φ dx = φ0 − a + δ (δ the mass defect) gives
            // a = (φ0 − φ_S + δ)/(1 − φ_S), so the settlement error is δ/(1 − φ_S), 1 − φ_S ≈ 0.31.
            let bound = match formulation {
                Formulation::Lagrangian => 1e-14,
                _ => r.mass_error / 0.3 + 1e-15,
            };
            assert!(
                (last.a - exact).abs() < bound,
                "{formulation} {drainage}: {}",
                last.a
            );
            assert!(
                r.mass_error < 1e-13,
                "{formulation} {drainage}: {:e}",
                r.mass_error
            );
            for fields in [last.piston, last.middle, last.wall] {
                assert!(fields.p.abs() < 1e-9, "{drainage}: p = {}", fields.p);
            }
            // The drained ends carry the load in the effective stress on every sample.
            for sample in &r.samples[1..] {
                let drained = match drainage {
                    Drainage::Wall => sample.wall,
                    _ => sample.piston,
                };
                assert!(
                    (drained.sigma + load).abs() < 1e-12,
                    "{formulation} {drainage}"
                );
            }
        }
    }
}

/// The fluid volume identity for every drainage: ∫ φ dx = φ0 − a(t) (the layer's volume less
/// the solid's), and the fluid that left, a(t), splits into Q_base(t) = ∫₀ᵗ q dt through the
/// base (q = q_f(1, t), the total flux) and a − Q_base through the piston; so Q_base = 0
/// (`piston`), a (`wall`) and a/2 (`both`, by symmetry). Under one cycle of a smooth load
/// (sine, S = 0.1, T = 2, Hencky, Kozeny–Carman; a ramp's √t flux would make the time
/// quadrature the error) q is measured at the Dirichlet base and integrated by the
/// trapezoidal rule over 801 samples. Measured: max |Q_base − expected| = 0 (`piston`),
/// 1.3e-7 (`wall`), 1.1e-7 (`both`), falling 4.0× with 1601 samples: the quadrature's O(dt²)
/// error, not the model's.
#[test]
fn fluid_through_the_base_accounts_for_the_settlement() {
    let phi0 = 0.5;
    for (formulation, drainage) in [Formulation::Lagrangian, Formulation::Eulerian]
        .into_iter()
        .flat_map(|f| Drainage::ALL.map(|d| (f, d)))
    {
        let s = settings(formulation, drainage, Grid::FiniteVolume(100), 2.0, 801);
        let r = stress_run(
            laws("hencky", "kozeny-carman", phi0),
            Waveform::Sine { period: 2.0 },
            0.1,
            &s,
        );
        assert!(
            r.mass_error < 1e-13,
            "{formulation} {drainage}: {:e}",
            r.mass_error
        );
        let share = match drainage {
            Drainage::Piston => 0.0,
            Drainage::Wall => 1.0,
            Drainage::Both => 0.5,
        };
        let mut q_base = 0.0;
        let (mut worst, mut a_max): (f64, f64) = (0.0, 0.0);
        for pair in r.samples.windows(2) {
            let (x, y) = (&pair[0], &pair[1]);
            q_base += 0.5 * (y.t - x.t) * (x.wall.q_f + y.wall.q_f);
            worst = worst.max((q_base - share * y.a).abs());
            a_max = a_max.max(y.a);
        }
        eprintln!(
            "{formulation} {drainage}: max |Q_base − expected| = {worst:e} (max a = {a_max})"
        );
        assert!(worst < 2e-7, "{formulation} {drainage}: {worst:e}");
    }
}

/// The Eulerian form (advective flux −(1 − φ) q, q = ȧ or ȧ/2) against the Lagrangian one
/// under a displacement ramp-hold (A = 0.1 over τ = 0.5, Hencky, Kozeny–Carman, φ0 = 0.75):
/// the porosity at the piston, X = 0.5 and the base, and the fluid flux through the base,
/// agree on Chebyshev grids of degree 32 (measured 5.3e-11 for `wall`, 1.0e-11 for `both`, at
/// rtol 1e-10); for `both` the base pressure vanishes, which the Eulerian form does not impose
/// (it checks q = ȧ/2).
#[test]
fn eulerian_drainage_agrees_with_lagrangian() {
    let phi0 = 0.75;
    for drainage in [Drainage::Wall, Drainage::Both] {
        let run = |formulation| {
            let s = settings(formulation, drainage, Grid::Chebyshev(32), 1.5, 16);
            let protocol =
                Protocol::displacement(Waveform::RampHold { ramp_time: 0.5 }, 0.1, 0.0, phi0)
                    .unwrap();
            run_protocol(laws("hencky", "kozeny-carman", phi0), protocol, &s).unwrap()
        };
        let (e, l) = (run(Formulation::Eulerian), run(Formulation::Lagrangian));
        let mut worst: f64 = 0.0;
        for (x, y) in e.samples.iter().zip(&l.samples) {
            worst = worst
                .max((x.piston.phi - y.piston.phi).abs())
                .max((x.middle.phi - y.middle.phi).abs())
                .max((x.wall.phi - y.wall.phi).abs())
                .max((x.wall.q_f - y.wall.q_f).abs());
            if drainage == Drainage::Both {
                worst = worst.max(x.wall.p.abs()).max(y.wall.p.abs());
            }
        }
        eprintln!("{drainage}: max |Eulerian − Lagrangian| = {worst:e}");
        assert!(worst < 1e-9, "{drainage}: {worst:e}");
        assert!(e.mass_error < 1e-13 && l.mass_error < 1e-13, "{drainage}");
    }
}

/// In the periodic regime the piston's work against the total stress equals the Darcy
/// dissipation ∮∫ (q − v_s)²/k dx dt for every drainage (figure-2 case, Chebyshev 48, rtol
/// 1e-9, Eulerian and Lagrangian), as for the paper's drainage
/// (`simulation_identities::piston_work_equals_dissipation_chebyshev`, bound 1e-6), and the
/// base-drained layer, the mirror image of the piston-drained one, does the same work.
/// Measured: |W − Φ|/Φ ≤ 1.1e-10; W(wall) = W(piston) = 0.0771304 to 2.1e-11 relative,
/// W(both) = 0.0217889 (E and L agree to 1e-10).
#[test]
fn piston_work_equals_dissipation_for_every_drainage() {
    let p = Parameters::figure2();
    for formulation in [Formulation::Eulerian, Formulation::Lagrangian] {
        let mut work = Vec::new();
        for drainage in Drainage::ALL {
            let mut s = RunSettings::recommended(p);
            s.formulation = formulation;
            s.drainage = drainage;
            s.grid = Grid::Chebyshev(48);
            s.options = Options::with_tolerances(1e-9, 1e-11);
            s.stop = CycleStop::Periodic {
                tolerance: 1e-9,
                max_cycles: 2000,
            };
            s.periodic = PeriodicMethod::Transient;
            s.outputs.profiles = false;
            let c = laws("hencky", "kozeny-carman", p.phi0());
            let r = run(c, p.loading(), &s).unwrap();
            let e = r.energy;
            let mismatch = (e.work_per_cycle - e.dissipation_per_cycle) / e.dissipation_per_cycle;
            eprintln!(
                "{formulation} {drainage}: W = {:e}, (W − Φ)/Φ = {mismatch:e}, mass {:e}",
                e.work_per_cycle, r.mass_error
            );
            assert!(r.converged && e.dissipation_per_cycle > 0.0);
            assert!(
                mismatch.abs() < 1e-6,
                "{formulation} {drainage}: {mismatch:e}"
            );
            work.push(e.work_per_cycle);
        }
        let mirror = (work[1] - work[0]).abs() / work[0];
        eprintln!("{formulation}: |W_wall − W_piston|/W = {mirror:e}");
        assert!(mirror < 1e-8, "{formulation}: {mirror:e}");
    }
}
