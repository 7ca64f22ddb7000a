//! Finite volumes with faces on material interfaces (`FiniteVolume::with_interfaces`): heat
//! conduction through two layers of conductivity `k1` on `[0, s)` and `k2` on `(s, 1]`,
//! `u(0) = 0`, `u(1) = 1`. The steady state is piecewise linear with the flux of resistances
//! in series, `F = −1/(s/k1 + (1 − s)/k2)` everywhere; the two-point flux of the potential on
//! the interface face is exact for it, so the discrete steady residual vanishes to round-off
//! and the integration from `u = 0` ends on it.

use crate::common::{max_diff, radau};
use mol_core::{OdeSystem, StateRefused};
use mol_space::{
    check_jacobian, BoundaryKind, ConservationLaw, Dual, FiniteVolume, Grid, MethodOfLines,
    Potential, Side,
};

const S: f64 = 0.37;
const K1: f64 = 4.0;
const K2: f64 = 0.5;

/// Two layers; `nonlinear`: `ψ = u + u²/2`, `K = k(x)(1 + u)` (so `D = k (1 + u)²`).
struct TwoLayers {
    nonlinear: bool,
}

fn conductivity(x: f64) -> f64 {
    if x < S {
        K1
    } else {
        K2
    }
}

impl ConservationLaw for TwoLayers {
    fn diffusivity(&self, x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        let k = conductivity(x);
        Ok(if self.nonlinear {
            Dual::new(k * (1.0 + u) * (1.0 + u), 2.0 * k * (1.0 + u))
        } else {
            Dual::constant(k)
        })
    }

    fn potential(&self, x: f64, _t: f64, u: f64) -> Result<Option<Potential>, StateRefused> {
        let k = conductivity(x);
        Ok(Some(if self.nonlinear {
            Potential {
                potential: Dual::new(u + 0.5 * u * u, 1.0 + u),
                mobility: Dual::new(k * (1.0 + u), k),
            }
        } else {
            Potential {
                potential: Dual::new(u, 1.0),
                mobility: Dual::constant(k),
            }
        }))
    }

    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Dirichlet
    }

    fn boundary_value(&self, side: Side, _t: f64) -> f64 {
        match side {
            Side::Left => 0.0,
            Side::Right => 1.0,
        }
    }
}

/// The steady flux `F` and profile of the linear case.
fn steady_flux() -> f64 {
    -1.0 / (S / K1 + (1.0 - S) / K2)
}

fn steady(x: f64) -> f64 {
    let q = -steady_flux();
    if x < S {
        q * x / K1
    } else {
        q * S / K1 + q * (x - S) / K2
    }
}

fn layered(cells: usize) -> FiniteVolume {
    let grid = Grid::uniform(cells).unwrap().with_faces_at(&[S]).unwrap();
    FiniteVolume::new(grid).with_interfaces(&[S]).unwrap()
}

#[test]
fn the_two_layer_steady_state_is_exact_on_the_interface_grid() {
    let sys = MethodOfLines::new(TwoLayers { nonlinear: false }, layered(20));
    let y = sys.initial_state(0.0, steady).unwrap();
    let mut f = vec![0.0; sys.dim()];
    sys.rhs(0.0, &y, &mut f).unwrap();
    let residual = f.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
    eprintln!("two-layer steady residual {residual:e}");
    assert!(residual < 1e-12, "steady residual {residual:e}");
    let probes = sys.probes(0.0, &y).unwrap();
    for side in Side::BOTH {
        let flux = probes.flux(side, 0);
        eprintln!("{side:?} flux error {:e}", (flux - steady_flux()).abs());
        assert!(
            (flux - steady_flux()).abs() < 1e-12,
            "{side:?}: {flux} vs {}",
            steady_flux()
        );
    }
    // The ordinary (arithmetic-mean) face on the same grid is not exact at the interface.
    let plain = FiniteVolume::new(Grid::uniform(20).unwrap().with_faces_at(&[S]).unwrap());
    let sys = MethodOfLines::new(TwoLayers { nonlinear: false }, plain);
    let y = sys.initial_state(0.0, steady).unwrap();
    sys.rhs(0.0, &y, &mut f).unwrap();
    let residual = f.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
    eprintln!("arithmetic-mean interface face: residual {residual:e}");
    assert!(residual > 1.0, "arithmetic face residual {residual:e}");
}

#[test]
fn the_transient_ends_on_the_exact_steady_profile() {
    let sys = MethodOfLines::new(TwoLayers { nonlinear: false }, layered(16));
    let y0 = sys.initial_state(0.0, |_| 0.0).unwrap();
    // The slowest mode decays faster than e^{−0.5 t}: by t = 80 the state is the discrete
    // steady state, which is the exact profile to round-off.
    let sol = radau(&sys, &y0, &[80.0], 1e-10);
    let u = sys.field(80.0, &sol.y[sol.y.len() - 1]);
    let exact: Vec<f64> = sys.positions(80.0).iter().map(|&x| steady(x)).collect();
    let error = max_diff(&u, &exact);
    eprintln!("two-layer transient to steady: max error {error:e}");
    assert!(error < 1e-12, "steady error {error:e}");
}

#[test]
fn the_interface_face_jacobian_is_exact() {
    let sys = MethodOfLines::new(TwoLayers { nonlinear: true }, layered(12));
    let y = sys
        .initial_state(0.0, |x| 0.3 + x * x + 0.2 * (7.0 * x).sin())
        .unwrap();
    let report = check_jacobian(&sys, 0.0, &y).unwrap().unwrap();
    assert!(report.relative_error < 1e-6, "{report:?}");
}
