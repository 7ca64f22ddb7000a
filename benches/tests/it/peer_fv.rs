//! The diffsol peer's hand-written finite-volume system (`mol_benches::peer_fv`) is the
//! model's: the right-hand side and the Jacobian action agree with the model's `OdeSystem` at
//! loaded states to round-off, and the Jacobian action agrees with central differences of the
//! hand-written right-hand side.

use approx::assert_relative_eq;
use mol_benches::peer_fv::PeerFiniteVolume;
use mol_benches::poro_wp::cases::case;
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};

/// States of the figure-2 system on `n` cells: the rest state and smooth deviations of zero
/// total (the model's deviation variable keeps Σ z = 0) at four phases of the cycle.
fn states(n: usize, z0: &[f64], period: f64) -> Vec<(f64, Vec<f64>)> {
    (0..4)
        .map(|k| {
            let t = period * (0.1 + 0.2 * k as f64);
            let z = z0
                .iter()
                .enumerate()
                .map(|(i, z)| {
                    let x = (i as f64 + 0.5) / n as f64;
                    z + 0.01 * (k as f64 + 1.0) * (std::f64::consts::PI * x).cos()
                })
                .collect();
            (t, z)
        })
        .collect()
}

#[test]
fn the_hand_written_system_is_the_models_to_round_off() {
    let case = case("figure2").unwrap();
    let n = 64;
    let p = case.parameters().unwrap();
    let model = Model::new(
        case.constitutive().unwrap(),
        p.loading(),
        Formulation::Eulerian,
        &Grid::FiniteVolume(n),
    )
    .unwrap();
    let peer = PeerFiniteVolume::new(n, case.phi0, case.amplitude, case.period);
    let states = states(n, model.initial_state(), case.period);
    // Round-off of the differences (u_k − u_{k−1})·N² with N = 64: ~N² ε ≈ 1e-12.
    let (rhs, jacobian) = peer.check_against(model.system(), &states, 1e-11).unwrap();
    assert!(rhs <= 1e-11 && jacobian <= 1e-11, "{rhs:e} {jacobian:e}");
}

#[test]
fn the_jacobian_action_is_the_derivative_of_the_right_hand_side() {
    let case = case("figure2").unwrap();
    let n = 32;
    let peer = PeerFiniteVolume::new(n, case.phi0, case.amplitude, case.period);
    let z0 = vec![0.0; n];
    let (t, z) = states(n, &z0, case.period).swap_remove(2);
    let v: Vec<f64> = (0..n).map(|i| ((i * 7) % 5) as f64 - 2.0).collect();
    let mut jv = vec![0.0; n];
    peer.jacobian_mul(t, &z, &v, &mut jv);
    // Central differences, step 1e-6: truncation O(1e-12 |f'''|), round-off O(ε |f| / 1e-6).
    let step = 1e-6;
    let shifted = |sign: f64| {
        let x: Vec<f64> = z.iter().zip(&v).map(|(z, v)| z + sign * step * v).collect();
        let mut out = vec![0.0; n];
        peer.rhs(t, &x, &mut out);
        out
    };
    let (plus, minus) = (shifted(1.0), shifted(-1.0));
    let scale = jv.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for i in 0..n {
        let fd = (plus[i] - minus[i]) / (2.0 * step);
        assert_relative_eq!(jv[i], fd, epsilon = 1e-6 * scale);
    }
}
