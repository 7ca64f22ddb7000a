//! The drained ends of a layered material under displacement control
//! (`simulation::layers`, `docs/theory.md` §3.4): the end layer's own laws and factors at a
//! drained end, checked against exact results.
//!
//! * **Time scale.** Near a drained end the layer of factors `m`, `κ` obeys
//!   `∂J/∂t = ∂(mκ D_L(J) J_X)/∂X` with the end flux ȧ(t); in `t' = mκ t` this is the
//!   homogeneous material under the waveform of period `mκ T`. While the boundary layer stays
//!   inside the end layer (the rest translates rigidly at J = 1), the discrete layered state
//!   there is the homogeneous one at `t' = mκ t`, and its effective stress is `m` times the
//!   homogeneous one.
//! * **Convergence.** The drained end's porosity converges under refinement.
//! * **Quasi-static limit.** A slow sine keeps the stress nearly uniform, so the end porosity
//!   follows the statics of the end layer, `m_end σ'_end(J) = −S(a(t))`, with
//!   `Σ h_i J_i(S) = 1 − a(t)`, and departs from it at first order in 1/T.
//! * **Both ends drained.** q = ȧ/2 needs a stack symmetric under X → 1 − X; such a stack has
//!   p = 0 at both ends, an asymmetric one is refused under displacement control.

use crate::consolidation::{laws, static_volume_ratio};
use mol_time::{Method, Options};
use poroelastic::protocol::{Protocol, Waveform};
use poroelastic::simulation::{
    run_layered_protocol, run_protocol, Drainage, Formulation, Grid, Layer, Layered,
    ProtocolResult, ProtocolSettings,
};
use poroelastic::{PoroError, StandardConstitutive};
use std::f64::consts::PI;

const PHI0: f64 = 0.25;

/// A layer of `material()`: (thickness, modulus factor, permeability factor).
type Spec = (f64, f64, f64);

fn material() -> StandardConstitutive {
    laws("log-neo-hookean", "kozeny-carman", PHI0)
}

/// Layers of `material()`.
fn stack(layers: &[Spec]) -> Layered<poroelastic::ElasticityLaw, poroelastic::PermeabilityLaw> {
    Layered::new(
        layers
            .iter()
            .map(|&(thickness, modulus, permeability)| Layer {
                thickness,
                constitutive: material(),
                modulus,
                permeability,
            })
            .collect(),
    )
    .unwrap()
}

fn settings(cells: usize, drainage: Drainage, t_end: f64, samples: usize) -> ProtocolSettings {
    ProtocolSettings {
        formulation: Formulation::Lagrangian,
        drainage,
        grid: Grid::FiniteVolume(cells),
        method: Method::from_name("sdirk").unwrap(),
        options: Options::with_tolerances(1e-9, 1e-11),
        t_end: Some(t_end),
        samples,
        probes: Vec::new(),
        max_seconds: None,
    }
}

fn sine(period: f64, amplitude: f64) -> Protocol {
    Protocol::displacement(Waveform::Sine { period }, amplitude, 0.0, PHI0).unwrap()
}

/// The centres of the three cells nearest the drained end of `drainage` on `cells` cells.
fn end_cells(cells: usize, drainage: Drainage) -> Vec<f64> {
    let h = 1.0 / cells as f64;
    let distances = [0.5 * h, 1.5 * h, 2.5 * h];
    match drainage {
        Drainage::Wall => distances.iter().map(|d| 1.0 - d).collect(),
        _ => distances.to_vec(),
    }
}

/// The fast `wall` sine of `docs/theory.md` §3.4 on a coarse grid (amplitude 0.001, period
/// 1e-4 π, the drained end's layer stiffer ×3 and tighter ×0.3): at t = 0.4 T, in the three
/// cells next to the drained end, the layered porosity equals that of the homogeneous
/// material at the period 0.9 T (phase 0.4) and the effective stress three times it, to the
/// integration tolerance (measured: 2.7e-12 in φ); the settlement is the same function of the phase. With
/// `wall` the end layer is the last, with `piston` the first. A wrong layer's factors at the
/// drained end, in its flux or its laws, would change the time scale (φ by 1e-2 at this
/// loading) or the stress (by a factor 3).
#[test]
fn the_drained_end_layer_is_the_homogeneous_material_on_its_own_time_scale() {
    let (cells, period, amplitude) = (100, 1e-4 * PI, 1e-3);
    let (m, kappa) = (3.0, 0.3);
    for drainage in [Drainage::Wall, Drainage::Piston] {
        let layers = match drainage {
            Drainage::Wall => stack(&[(0.5, 1.0, 1.0), (0.5, m, kappa)]),
            _ => stack(&[(0.5, m, kappa), (0.5, 1.0, 1.0)]),
        };
        let mut s = settings(cells, drainage, 2.0 * period, 101);
        s.probes = end_cells(cells, drainage);
        let layered = run_layered_protocol(layers, sine(period, amplitude), &s).unwrap();
        let scaled = m * kappa * period;
        s.t_end = Some(2.0 * scaled);
        let homogeneous = run_protocol(material(), sine(scaled, amplitude), &s).unwrap();
        let (l, h) = (&layered.samples[20], &homogeneous.samples[20]);
        assert!(
            (l.a - h.a).abs() < 1e-15,
            "{drainage:?}: a {} vs {}",
            l.a,
            h.a
        );
        for (pl, ph) in l.probes.iter().zip(&h.probes) {
            eprintln!(
                "{drainage:?} X = {}: φ {} vs {} ({:.1e}), σ' {} vs 3 × {}",
                pl.lagrangian,
                pl.phi,
                ph.phi,
                (pl.phi - ph.phi).abs(),
                pl.sigma,
                ph.sigma
            );
            assert!(
                (pl.phi - ph.phi).abs() < 1e-7,
                "{drainage:?}: {pl:?} {ph:?}"
            );
            assert!(
                (pl.sigma - m * ph.sigma).abs() < 1e-7 * pl.sigma.abs(),
                "{drainage:?}: {pl:?} {ph:?}"
            );
        }
        // The boundary layer compresses the end cell by far more than the tolerance.
        assert!(l.probes[0].phi < PHI0 - 0.05, "{:?}", l.probes[0]);
    }
}

/// The porosity at the drained end at t = 0.4 T on `cells` cells.
fn end_porosity(layers: &[Spec], drainage: Drainage, cells: usize, period: f64) -> f64 {
    let s = settings(cells, drainage, 2.0 * period, 101);
    let r: ProtocolResult = run_layered_protocol(stack(layers), sine(period, 1e-3), &s).unwrap();
    let sample = &r.samples[20];
    match drainage {
        Drainage::Piston => sample.piston.phi,
        _ => sample.wall.phi,
    }
}

/// The drained end's porosity converges under refinement, for `wall` (two layers, the end
/// one ×3 stiffer and ×0.3 tighter) and `both` (a mirror-symmetric stack with such outer
/// layers): at a period 1e-2 π, where the boundary layer (width ~0.1) is resolved, the
/// successive differences on 100 … 800 cells fall in ratios ≥ 1.8 (measured 2.66, 3.40 for
/// `wall`, 2.82, 3.46 for `both`: second order setting in).
#[test]
fn the_layered_drained_end_porosity_converges() {
    let period = 1e-2 * PI;
    let cases: [(Drainage, &[Spec]); 2] = [
        (Drainage::Wall, &[(0.5, 1.0, 1.0), (0.5, 3.0, 0.3)]),
        (
            Drainage::Both,
            &[(0.25, 3.0, 0.3), (0.5, 1.0, 1.0), (0.25, 3.0, 0.3)],
        ),
    ];
    for (drainage, layers) in cases {
        let phi: Vec<f64> = [100, 200, 400, 800]
            .into_iter()
            .map(|n| end_porosity(layers, drainage, n, period))
            .collect();
        let d: Vec<f64> = phi.windows(2).map(|w| w[1] - w[0]).collect();
        let ratios: Vec<f64> = d.windows(2).map(|w| w[0] / w[1]).collect();
        eprintln!("{drainage:?}: φ_end {phi:?}, differences {d:?}, ratios {ratios:?}");
        assert!(ratios.iter().all(|&r| r >= 1.8), "{drainage:?}: {ratios:?}");
    }
}

/// The static load `S` with `Σ h_i J_i(S) = 1 − a` and each layer's `J_i(S)` (`m_i σ'(J_i) =
/// −S`), by the test's own bisections.
fn statics(layers: &[Spec], a: f64) -> (f64, Vec<f64>) {
    let law = material();
    let volume_ratios = |s: f64| -> Vec<f64> {
        layers
            .iter()
            .map(|&(_, m, _)| static_volume_ratio(law.elasticity(), PHI0, s / m))
            .collect()
    };
    let (mut lo, mut hi) = (0.0, 10.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let solid: f64 = layers
            .iter()
            .zip(volume_ratios(mid))
            .map(|(&(h, _, _), j)| h * j)
            .sum();
        if solid > 1.0 - a {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let s = 0.5 * (lo + hi);
    (s, volume_ratios(s))
}

/// A slow sine (amplitude 0.05, period T) on two layers, the drained base's ×3 stiffer and
/// ×0.3 tighter: at t = T/4 the stress is nearly uniform, so the drained base's porosity is
/// its own layer's static one, `3 σ'(J) = −S(a)`, the sealed piston's the first layer's, and
/// the base's effective stress is −S. The departures are first order in 1/T: from
/// T = 100 π to 400 π they fall by a ratio in (3.5, 4.5) (measured 4.00 for each of the base's
/// φ, the piston's φ and the base's σ'), and the extrapolation to 1/T = 0 removing that
/// first-order term, `v(400π) + (v(400π) − v(100π))/3`, is the statics to 1e-4 of the static
/// compression φ0 − φ or of S (measured 5e-6, 9e-7, 5e-6). The static porosities of the two
/// layers differ by 0.02, so either law at the wrong end fails.
#[test]
fn a_slow_sine_holds_the_drained_end_in_its_own_layers_statics() {
    let layers = [(0.5, 1.0, 1.0), (0.5, 3.0, 0.3)];
    let amplitude = 0.05;
    // (φ(1), φ(0), σ'(1)) at t = T/4 and their static values, the same a(T/4) for every T.
    let run = |period: f64| {
        let s = settings(40, Drainage::Wall, period, 5);
        let r = run_layered_protocol(stack(&layers), sine(period, amplitude), &s).unwrap();
        let sample = &r.samples[1];
        assert!((sample.t - 0.25 * period).abs() < 1e-12 * period);
        let (load, j) = statics(&layers, sample.a);
        let phi: Vec<f64> = j.iter().map(|j| 1.0 - (1.0 - PHI0) / j).collect();
        assert!(phi[0] - phi[1] < -0.015, "{phi:?}");
        (
            [sample.wall.phi, sample.piston.phi, sample.wall.sigma],
            [phi[1], phi[0], -load],
            [PHI0 - phi[1], PHI0 - phi[0], load],
        )
    };
    let (slow, exact, scale) = run(100.0 * PI);
    let (slower, _, _) = run(400.0 * PI);
    for k in 0..3 {
        let ratio = (slow[k] - exact[k]) / (slower[k] - exact[k]);
        let extrapolated = slower[k] + (slower[k] - slow[k]) / 3.0;
        let error = (extrapolated - exact[k]).abs() / scale[k];
        eprintln!(
            "quantity {k}: T = 100π {}, 400π {}, static {}: departure ratio {ratio:.3}, \
             extrapolated error {error:.1e} of {}",
            slow[k], slower[k], exact[k], scale[k]
        );
        assert!((3.5..4.5).contains(&ratio), "{k}: {ratio}");
        assert!(error < 1e-4, "{k}: {error:e}");
    }
}

/// Both ends drained: a stack symmetric under X → 1 − X splits the outflow equally, and
/// then p = 0 at both drained ends (the base's pressure, measured against the piston's
/// effective stress, vanishes to round-off on every sample of the fast sine of the first
/// test, measured 7e-16, and the two ends have the same porosity); an asymmetric stack is refused under displacement control
/// by name (its split is unknown: with q = ȧ/2 the drained base of the two-layer stack of the
/// other tests had p = −0.024 against σ = −0.071 at t = 0.4 T of a sine of amplitude 0.05 and
/// period π, before the refusal), and accepted under stress control, where each drained end is
/// its own layer's Dirichlet end.
#[test]
fn both_ends_drain_a_symmetric_stack_and_refuse_an_asymmetric_one() {
    let period = 1e-4 * PI;
    let symmetric = [(0.25, 3.0, 0.3), (0.5, 1.0, 1.0), (0.25, 3.0, 0.3)];
    assert!(stack(&symmetric).mirror_symmetric());
    let s = settings(100, Drainage::Both, 2.0 * period, 101);
    let r = run_layered_protocol(stack(&symmetric), sine(period, 1e-3), &s).unwrap();
    let worst = r
        .samples
        .iter()
        .map(|x| x.wall.p.abs().max((x.wall.phi - x.piston.phi).abs()))
        .fold(0.0, f64::max);
    let scale = r
        .samples
        .iter()
        .map(|x| x.wall.sigma.abs())
        .fold(0.0, f64::max);
    eprintln!(
        "symmetric stack, both drained: max |p(1)|, |φ(1) − φ(0)| = {worst:.1e}, max |σ'| {scale}"
    );
    assert!(scale > 0.1 && worst < 1e-12, "{worst:e} {scale}");

    let asymmetric = [(0.5, 1.0, 1.0), (0.5, 3.0, 0.3)];
    assert!(!stack(&asymmetric).mirror_symmetric());
    assert!(stack(&[(0.3, 2.0, 1.0), (0.7, 2.0, 1.0)]).mirror_symmetric());
    assert!(!stack(&[(0.3, 2.0, 1.0), (0.4, 1.0, 1.0), (0.3, 2.0, 0.5)]).mirror_symmetric());
    assert!(!stack(&[
        (0.3, 2.0, 1.0),
        (0.4, 1.0, 1.0),
        (0.2, 2.0, 1.0),
        (0.1, 1.0, 1.0)
    ])
    .mirror_symmetric());
    match run_layered_protocol(stack(&asymmetric), sine(period, 1e-3), &s) {
        Err(e @ PoroError::LayeredSetting { .. }) => {
            let text = e.to_string();
            assert!(text.contains("drainage = both"), "{text}");
            assert!(text.contains("symmetric under X -> 1 - X"), "{text}");
        }
        other => panic!("{other:?}"),
    }
    let layers = stack(&asymmetric);
    let step = Protocol::stress(Waveform::Step, 0.1, 0.0, layers.elasticity(0)).unwrap();
    let mut s = settings(40, Drainage::Both, 0.01, 3);
    s.method = Method::from_name("bdf").unwrap();
    let r = run_layered_protocol(layers, step, &s).unwrap();
    let last = r.samples.last().unwrap();
    assert!((last.piston.sigma + 0.1).abs() < 1e-12 && (last.wall.sigma + 0.1).abs() < 1e-12);
}
