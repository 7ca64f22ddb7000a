//! Layered materials (`simulation::layers`, `run_layered_protocol`) against exact results: the
//! static settlement after a load step, `a(∞) = 1 − Σ h_i J_i` with `m_i σ'_i(J_i) = −S` in
//! each layer (inverted here by bisection, independently of the model), for every built-in
//! law and for layers of different laws; the mass identity `∫ φ dx = φ̄0 − a` and the statics
//! of a displacement ramp-hold; every drainage; second-order convergence through the
//! interfaces and the exact Jacobian; identical layers equal the homogeneous material; and the
//! settings a layered material refuses.

use crate::consolidation::{laws, static_volume_ratio};
use mol_time::{Method, Options};
use poroelastic::protocol::{Control, Protocol, Waveform};
use poroelastic::simulation::model::System;
use poroelastic::simulation::{
    run_layered_protocol, run_protocol, Drainage, Formulation, Grid, Layer, Layered,
    ProtocolSettings,
};
use poroelastic::{PoroError, StandardConstitutive};

fn settings(grid: Grid) -> ProtocolSettings {
    ProtocolSettings {
        formulation: Formulation::Lagrangian,
        drainage: Drainage::Piston,
        grid,
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(1e-9, 1e-11),
        t_end: None,
        samples: 11,
        probes: Vec::new(),
        max_seconds: None,
    }
}

/// Thickness, φ0, modulus and permeability factors of the three zones of a cartilage-like
/// tissue (soft, open and permeable at the surface; stiff and tight deep down).
const ZONES: [(f64, f64, f64, f64); 3] = [
    (0.2, 0.85, 0.4, 3.0),
    (0.5, 0.8, 1.0, 1.0),
    (0.3, 0.7, 2.5, 0.3),
];

fn zones(
    elasticity: [&str; 3],
    permeability: &str,
) -> Layered<poroelastic::ElasticityLaw, poroelastic::PermeabilityLaw> {
    let layers = ZONES
        .iter()
        .zip(elasticity)
        .map(
            |(&(thickness, phi0, modulus, permeability_factor), e)| Layer {
                thickness,
                constitutive: laws(e, permeability, phi0),
                modulus,
                permeability: permeability_factor,
            },
        )
        .collect();
    Layered::new(layers).unwrap()
}

/// The exact settlement of `ZONES` under the load `s`.
fn exact_settlement(elasticity: [&str; 3], permeability: &str, s: f64) -> f64 {
    let solid: f64 = ZONES
        .iter()
        .zip(elasticity)
        .map(|(&(h, phi0, m, _), e)| {
            let c = laws(e, permeability, phi0);
            h * static_volume_ratio(c.elasticity(), phi0, s / m)
        })
        .sum();
    1.0 - solid
}

/// After a load step the layered tissue settles to `1 − Σ h_i J_i(−S)`: the run ends at the
/// equilibrium criterion |J_k − J_∞,k| ≤ rtol J_∞,k + atol at every node, so the measured
/// settlement is within rtol (1 − a∞) + atol of the exact one. The piston carries the load.
#[test]
fn a_layered_load_step_settles_to_the_exact_static_settlement_for_every_law() {
    let load = 0.2;
    let cases = [
        ["linear"; 3],
        ["hencky"; 3],
        ["neo-hookean"; 3],
        ["log-neo-hookean"; 3],
        ["holmes-mow"; 3],
        ["hencky", "neo-hookean", "linear"],
    ];
    for elasticity in cases {
        let layers = zones(elasticity, "kozeny-carman");
        let protocol = Protocol::stress(Waveform::Step, load, 0.0, layers.elasticity(0)).unwrap();
        let r = run_layered_protocol(layers, protocol, &settings(Grid::FiniteVolume(60))).unwrap();
        let exact = exact_settlement(elasticity, "kozeny-carman", load);
        let last = r.samples.last().unwrap();
        assert!(r.at_equilibrium && r.departure <= 1.0, "{elasticity:?}");
        assert!(
            (r.final_settlement - exact).abs() < 1e-12,
            "{elasticity:?}: {} vs {exact}",
            r.final_settlement
        );
        let bound = 1e-9 * (1.0 - exact) + 1e-11;
        assert!(
            (last.a - exact).abs() <= bound,
            "{elasticity:?}: a = {} vs {exact}",
            last.a
        );
        for sample in &r.samples {
            assert!((sample.piston.sigma + load).abs() < 1e-12, "{elasticity:?}");
        }
        // The cells tile the layers, so ∫ φ dx = φ̄0 − a holds to round-off.
        assert!(r.mass_error < 1e-14, "{elasticity:?}: {:e}", r.mass_error);
        eprintln!(
            "{elasticity:?}: a(∞) = {exact}, error {:.1e}, equilibrium at t = {}",
            (last.a - exact).abs(),
            r.t_end
        );
    }
}

/// A displacement ramp-hold to a = 0.1 on the layered tissue: the mass identity holds to
/// round-off on every sample, and the end state is the static one, the uniform stress S with
/// Σ h_i J_i(S) = 0.9, so φ jumps at the interfaces and σ' does not. With Holmes–Mow layers,
/// whose stress diverges as the pores close (no finite largest load), the end state's load is
/// found as for the others.
#[test]
fn a_layered_displacement_ramp_conserves_mass_and_ends_in_the_statics() {
    for elasticity in [
        ["hencky", "neo-hookean", "linear"],
        ["holmes-mow"; 3],
        ["holmes-mow", "hencky", "linear"],
    ] {
        displacement_ramp_ends_in_the_statics(elasticity);
    }
}

fn displacement_ramp_ends_in_the_statics(elasticity: [&str; 3]) {
    let layers = zones(elasticity, "kozeny-carman");
    let (a_end, tau) = (0.1, 0.05);
    let protocol = Protocol::displacement(
        Waveform::RampHold { ramp_time: tau },
        a_end,
        0.0,
        layers.mean_porosity(),
    )
    .unwrap();
    let mut s = settings(Grid::FiniteVolume(60));
    s.probes = vec![0.1, 0.45, 0.85];
    let r = run_layered_protocol(layers.clone(), protocol, &s).unwrap();
    assert!(
        r.at_equilibrium,
        "{elasticity:?}: departure {}",
        r.departure
    );
    assert!(r.mass_error < 1e-13, "mass error {:e}", r.mass_error);
    assert_eq!(r.final_settlement, a_end);
    // The load of the end state, from the test's own bisection on the settlement.
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if exact_settlement(elasticity, "kozeny-carman", mid) < a_end {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let stress = 0.5 * (lo + hi);
    let last = r.samples.last().unwrap();
    for (i, (probe, &(_, phi0, m, _))) in last.probes.iter().zip(&ZONES).enumerate() {
        let e = elasticity[i];
        let j = static_volume_ratio(
            laws(e, "kozeny-carman", phi0).elasticity(),
            phi0,
            stress / m,
        );
        let phi = 1.0 - (1.0 - phi0) / j;
        assert!(
            (probe.phi - phi).abs() < 1e-8,
            "{e}: φ {} vs {phi}",
            probe.phi
        );
        assert!(
            (probe.sigma + stress).abs() < 1e-8,
            "{e}: σ' {} vs {}",
            probe.sigma,
            -stress
        );
    }
}

/// Three layers of one material are that material: the interface faces are ordinary faces
/// between equal materials, and on a grid that already has faces at the layers' ends the run
/// is the homogeneous one, to round-off.
#[test]
fn identical_layers_equal_the_homogeneous_material() {
    let (phi0, load) = (0.75, 0.2);
    let material = laws("neo-hookean", "kozeny-carman", phi0);
    let layers = Layered::new(
        [0.25, 0.5, 0.25]
            .into_iter()
            .map(|thickness| Layer {
                thickness,
                constitutive: material,
                modulus: 1.0,
                permeability: 1.0,
            })
            .collect(),
    )
    .unwrap();
    assert!(layers.interfaces().is_empty());
    let protocol = Protocol::stress(Waveform::Step, load, 0.0, material.elasticity()).unwrap();
    let mut s = settings(Grid::FiniteVolume(40));
    s.t_end = Some(0.5);
    s.samples = 21;
    let layered = run_layered_protocol(layers, protocol.clone(), &s).unwrap();
    let homogeneous = run_protocol(material, protocol, &s).unwrap();
    let worst = layered
        .samples
        .iter()
        .zip(&homogeneous.samples)
        .map(|(l, h)| (l.a - h.a).abs().max((l.middle.phi - h.middle.phi).abs()))
        .fold(0.0, f64::max);
    eprintln!("identical layers vs homogeneous: {worst:e}");
    assert!(worst <= 1e-15, "{worst:e}");
    assert_eq!(layered.samples.len(), homogeneous.samples.len());
}

#[test]
fn layered_settings_are_refused_by_name() {
    let material: StandardConstitutive = laws("hencky", "kozeny-carman", 0.8);
    let layer = |thickness| Layer {
        thickness,
        constitutive: material,
        modulus: 1.0,
        permeability: 2.0,
    };
    match Layered::new(vec![layer(0.3), layer(0.5)]) {
        Err(e @ PoroError::LayerThicknesses { .. }) => {
            let text = e.to_string();
            assert!(text.contains("layer.thickness = [0.3, 0.5]"), "{text}");
            assert!(text.contains("sum to 0.8"), "{text}");
        }
        other => panic!("{other:?}"),
    }
    let layers = Layered::new(vec![layer(0.3), layer(0.7)]).unwrap();
    let protocol = Protocol::stress(Waveform::Step, 0.1, 0.0, material.elasticity()).unwrap();
    assert_eq!(protocol.control(), Control::Stress);
    let refused = |grid, formulation| {
        let mut s = settings(grid);
        s.formulation = formulation;
        run_layered_protocol(layers.clone(), protocol.clone(), &s)
            .unwrap_err()
            .to_string()
    };
    let text = refused(Grid::Chebyshev(24), Formulation::Lagrangian);
    assert!(
        text.contains("discretisation = chebyshev") && text.contains("finite-volume"),
        "{text}"
    );
    let text = refused(Grid::FiniteVolume(40), Formulation::Eulerian);
    assert!(
        text.contains("formulation = eulerian") && text.contains("lagrangian"),
        "{text}"
    );
}

/// The transient converges at second order through the interfaces: the settlement of the
/// three-zone tissue (mixed laws) at t = 0.3 of a load step, on 40, 80, 160 and 320 cells
/// (the zone ends are faces of every grid), differs between successive grids by a ratio near
/// 4 (measured 4.08, 4.11), so the two-point interface faces keep the scheme's order. (At
/// t = 0.05 the start of the step, where the piston's J jumps, still dominates: the
/// differences then change sign.)
#[test]
fn the_layered_transient_converges_at_second_order() {
    let elasticity = ["hencky", "neo-hookean", "linear"];
    let settlement = |cells: usize| {
        let layers = zones(elasticity, "kozeny-carman");
        let protocol = Protocol::stress(Waveform::Step, 0.2, 0.0, layers.elasticity(0)).unwrap();
        let mut s = settings(Grid::FiniteVolume(cells));
        s.options = Options::with_tolerances(1e-11, 1e-13);
        s.t_end = Some(0.3);
        s.samples = 2;
        let r = run_layered_protocol(layers, protocol, &s).unwrap();
        r.samples.last().unwrap().a
    };
    let a: Vec<f64> = [40, 80, 160, 320].into_iter().map(settlement).collect();
    let d: Vec<f64> = a.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let ratios: Vec<f64> = d.windows(2).map(|w| w[0] / w[1]).collect();
    eprintln!("a(0.3) = {a:?}, differences {d:?}, ratios {ratios:?}");
    assert!(ratios.iter().all(|r| (3.0..5.0).contains(r)), "{ratios:?}");
}

/// The analytic Jacobian of the layered system, with its two-point interface faces, against
/// finite differences (`mol_space::check_jacobian`) at a state that varies within every zone.
#[test]
fn the_layered_jacobian_is_exact() {
    let layers = zones(["hencky", "neo-hookean", "linear"], "kozeny-carman");
    let protocol = Protocol::stress(Waveform::Step, 0.2, 0.0, layers.elasticity(0)).unwrap();
    let model = poroelastic::simulation::model::Model::layered(
        layers,
        protocol,
        Drainage::Piston,
        &Grid::FiniteVolume(30),
    )
    .unwrap();
    let System::Prescribed(shifted) = model.system() else {
        panic!("a layered model is a conservation law with its exact total");
    };
    let sys = shifted.inner();
    let y0 = shifted.unshift(0.0, model.initial_state());
    let y: Vec<f64> = y0
        .iter()
        .zip(sys.positions(0.0))
        .map(|(j, x)| j * (1.0 - 0.05 * (9.0 * x).sin()))
        .collect();
    let report = mol_space::check_jacobian(sys, 0.1, &y).unwrap().unwrap();
    eprintln!("layered Jacobian: {report:?}");
    assert!(report.relative_error < 1e-6, "{report:?}");
}

/// The static settlement does not depend on which ends drain: under `wall` and `both` the
/// drained base has its own (deep) zone's J_S, and the tissue settles to the same
/// 1 − Σ h_i J_i(−S).
#[test]
fn every_drainage_settles_a_layered_tissue_to_the_same_statics() {
    let elasticity = ["hencky", "neo-hookean", "linear"];
    let exact = exact_settlement(elasticity, "kozeny-carman", 0.2);
    for drainage in [Drainage::Piston, Drainage::Wall, Drainage::Both] {
        let layers = zones(elasticity, "kozeny-carman");
        let protocol = Protocol::stress(Waveform::Step, 0.2, 0.0, layers.elasticity(0)).unwrap();
        let mut s = settings(Grid::FiniteVolume(60));
        s.drainage = drainage;
        let r = run_layered_protocol(layers, protocol, &s).unwrap();
        let a = r.samples.last().unwrap().a;
        assert!(r.at_equilibrium, "{drainage:?}");
        assert!(
            (a - exact).abs() <= 1e-9 * (1.0 - exact) + 1e-11,
            "{drainage:?}: {a} vs {exact}"
        );
        assert!(r.mass_error < 1e-14, "{drainage:?}: {:e}", r.mass_error);
    }
}
