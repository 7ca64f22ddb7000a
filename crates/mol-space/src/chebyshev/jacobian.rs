//! The dense collocation Jacobian `∂r/∂u`, from the pointwise derivatives of the fluxes and the
//! source and the differentiation matrix.
//!
//! Every quantity at node `m` depends on `u_m` and `(u_ξ)_m = Σ_l D_ml u_l` only, so with the
//! `M × M` partials `P^X_m = ∂X_m/∂u_m` and `Q^X_m = ∂X_m/∂(u_ξ)_m` of `X ∈ {G̃, F̃, S, G, F}`
//! (forward-mode dual numbers, one seed per field and argument; `D` and `A` do not depend on
//! `u_ξ`, so they are evaluated once per field seed of `u` and reused as constants for the seeds
//! of `u_ξ`) the chain rule gives, block
//! `(a, b)` of fields,
//!
//! ```text
//!     ∂r_{i,a}/∂u_{l,b} = −D_il P^G̃_{l,ab} − Σ_m D_im Q^G̃_{m,ab} D_ml + h (P^S_{i,ab} δ_il + Q^S_{i,ab} D_il)
//!                         − (k h / x_i)(P^F̃_{i,ab} δ_il + Q^F̃_{i,ab} D_il)
//! ```
//!
//! (at the axis the last term is `k Σ_m D_0m (P^F̃_{m,ab} δ_ml + Q^F̃_{m,ab} D_ml)`): one dense
//! product `D · diag(Q) D` per block (faer's `matmul`, `2N³` flops). Algebraic boundary rows are
//! the derivatives of their own formulas, from `P^G`, `P^F` and the rows of `D`.

use super::operator::{NodeCoefficients, NodeValues};
use super::Chebyshev;
use crate::frame::Frame;
use crate::scalar::seeded;
use crate::scratch::with_scratch;
use crate::{Condition, Discretisation, PdeSystem, Side};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use mol_core::{Matrix, StateRefused};
use nalgebra::SVector;
use num_dual::Dual64;
use std::cell::RefCell;

/// The outputs whose partials are taken, in storage order.
const OUTPUTS: usize = 5;
const G: usize = 0;
const F: usize = 1;
const G_SUB: usize = 2;
const F_SUB: usize = 3;
const S: usize = 4;

/// The intermediate arrays of one Jacobian (reused; see [`crate::scratch`]).
#[derive(Debug)]
struct Buffers {
    /// `u_ξ` of each field, node by node.
    grad: Vec<f64>,
    /// `P` then `Q` for each node: `2 · OUTPUTS` matrices of `M²` (column-major) per node.
    partials: Vec<f64>,
    /// `diag(q) D`.
    scaled: Mat<f64>,
    /// One `(a, b)` block.
    block: Mat<f64>,
}

impl Default for Buffers {
    fn default() -> Self {
        Self {
            grad: Vec::new(),
            partials: Vec::new(),
            scaled: Mat::new(),
            block: Mat::new(),
        }
    }
}

thread_local! {
    static BUFFERS: RefCell<Buffers> = RefCell::new(Buffers::default());
}

/// Where the partial `∂X_a/∂(arg)_b` of node `k` is stored (`arg` 0: `u`, 1: `u_ξ`).
fn slot<const M: usize>(k: usize, arg: usize, output: usize, a: usize, b: usize) -> usize {
    ((k * 2 + arg) * OUTPUTS + output) * M * M + b * M + a
}

/// The partials `∂X_a/∂(arg)_b`, `a = 0 … M − 1`, of node `k` from values seeded in `(arg)_b`.
fn store<const M: usize>(
    partials: &mut [f64],
    k: usize,
    arg: usize,
    b: usize,
    v: &NodeValues<Dual64, M>,
) {
    for (output, x) in [v.g, v.f, v.g_sub, v.f_sub, v.s].iter().enumerate() {
        for a in 0..M {
            partials[slot::<M>(k, arg, output, a, b)] = x[a].eps;
        }
    }
}

/// `∂r/∂u` into `jac`; see the module documentation.
pub(crate) fn assemble<Sys: PdeSystem<M>, const M: usize>(
    cheb: &Chebyshev,
    sys: &Sys,
    t: f64,
    u: &[f64],
    z: &[f64],
    jac: &mut Matrix,
) -> Result<(), StateRefused> {
    let z_dual: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
    let frame = Frame::<Dual64, Sys, M>::new(sys, t, &z_dual)?;
    with_scratch(&BUFFERS, |buffers| {
        assemble_in(cheb, &frame, u, jac, buffers)
    })
}

fn assemble_in<Sys: PdeSystem<M>, const M: usize>(
    cheb: &Chebyshev,
    frame: &Frame<'_, Dual64, Sys, M>,
    u: &[f64],
    jac: &mut Matrix,
    buffers: &mut Buffers,
) -> Result<(), StateRefused> {
    let n = cheb.len();
    let Buffers {
        grad,
        partials,
        scaled,
        block,
    } = buffers;
    grad.resize(n * M, 0.0);
    cheb.differentiate_fields::<f64, M>(u, grad);
    partials.resize(n * 2 * OUTPUTS * M * M, 0.0);
    for k in 0..n {
        let real = |a: usize, seed: Option<usize>, values: &[f64]| {
            seeded(values[k * M + a], f64::from(seed == Some(a)))
        };
        let grad_k = SVector::<Dual64, M>::from_fn(|a, _| real(a, None, grad));
        let mut at_u = None;
        for b in 0..M {
            // Seeded in u_b: the coefficients carry their u-derivatives.
            let uk = SVector::<Dual64, M>::from_fn(|a, _| real(a, Some(b), u));
            let coefficients = cheb.node_coefficients(frame, k, &uk)?;
            let values = cheb.node_values_with(frame, k, &uk, &grad_k, &coefficients)?;
            store(partials, k, 0, b, &values);
            at_u.get_or_insert(coefficients);
        }
        // Seeded in (u_ξ)_b: D and A do not depend on u_ξ, so their values are reused.
        let Some(coefficients) = at_u else { continue };
        let constant = NodeCoefficients {
            d: coefficients.d.map(|v| Dual64::from(v.re)),
            a: coefficients.a.map(|v| Dual64::from(v.re)),
        };
        let uk = SVector::<Dual64, M>::from_fn(|a, _| real(a, None, u));
        for b in 0..M {
            let gk = SVector::<Dual64, M>::from_fn(|a, _| real(a, Some(b), grad));
            let values = cheb.node_values_with(frame, k, &uk, &gk, &constant)?;
            store(partials, k, 1, b, &values);
        }
    }
    let p = |k: usize, arg: usize, output: usize, a: usize, b: usize| {
        partials[slot::<M>(k, arg, output, a, b)]
    };
    if scaled.nrows() != n || scaled.ncols() != n {
        *scaled = Mat::zeros(n, n);
        *block = Mat::zeros(n, n);
    }
    let d1 = &cheb.d1;
    let h = frame.h.re;
    let kg = f64::from(frame.geometry.exponent());
    let axis = cheb.is_axis(frame, 0);
    // One field in dense storage of its own size: the block is the Jacobian and is swapped in
    // whole; otherwise the blocks are scattered into storage cleared first.
    let whole = M == 1 && matches!(jac, Matrix::Dense(m) if m.nrows() == n && m.ncols() == n);
    if !whole {
        jac.set_zero();
    }
    for a in 0..M {
        for b in 0..M {
            // block = −D diag(Q^G̃) D − D diag(P^G̃).
            for l in 0..n {
                for (m, (o, &d)) in scaled
                    .col_as_slice_mut(l)
                    .iter_mut()
                    .zip(d1.col_as_slice(l))
                    .enumerate()
                {
                    *o = p(m, 1, G_SUB, a, b) * d;
                }
            }
            matmul(
                block.as_mut(),
                Accum::Replace,
                d1.as_ref(),
                scaled.as_ref(),
                -1.0,
                Par::Seq,
            );
            for l in 0..n {
                let c = p(l, 0, G_SUB, a, b);
                if c != 0.0 {
                    for (o, &d) in block.col_as_slice_mut(l).iter_mut().zip(d1.col_as_slice(l)) {
                        *o -= d * c;
                    }
                }
            }
            for i in 0..n {
                // Source: h (P^S δ + Q^S D).
                let (ps, qs) = (p(i, 0, S, a, b), p(i, 1, S, a, b));
                if ps != 0.0 || qs != 0.0 {
                    for l in 0..n {
                        block[(i, l)] += h * (f64::from(i == l) * ps + qs * d1[(i, l)]);
                    }
                }
                if kg == 0.0 {
                    continue;
                }
                if axis && i == 0 {
                    // k Σ_m D_0m (P^F̃_m δ_ml + Q^F̃_m D_ml).
                    for l in 0..n {
                        let mut s = d1[(0, l)] * p(l, 0, F_SUB, a, b);
                        for m in 0..n {
                            s += d1[(0, m)] * p(m, 1, F_SUB, a, b) * d1[(m, l)];
                        }
                        block[(0, l)] -= kg * s;
                    }
                } else {
                    let c = kg * h / frame.domain.x(cheb.nodes[i]).re;
                    let (pf, qf) = (p(i, 0, F_SUB, a, b), p(i, 1, F_SUB, a, b));
                    for l in 0..n {
                        block[(i, l)] -= c * (f64::from(i == l) * pf + qf * d1[(i, l)]);
                    }
                }
            }
            match jac {
                Matrix::Dense(m) if whole => std::mem::swap(m, block),
                _ => {
                    for i in 0..n {
                        for l in 0..n {
                            // Inside the dense storage by construction.
                            let _ = jac.set(i * M + a, l * M + b, block[(i, l)]);
                        }
                    }
                }
            }
        }
    }
    // Algebraic boundary rows.
    let row_of = |k: usize, output: usize, a: usize, c: usize, l: usize| {
        f64::from(k == l) * p(k, 0, output, a, c) + p(k, 1, output, a, c) * d1[(k, l)]
    };
    for side in Side::BOTH {
        let bn = cheb.boundary_index(side);
        for a in 0..M {
            let condition = frame.condition(side, a);
            if !cheb.is_algebraic(condition) {
                continue;
            }
            let row = bn * M + a;
            for l in 0..n {
                for c in 0..M {
                    let v = match (condition, side) {
                        (Condition::Dirichlet, _) => f64::from(l == bn && c == a),
                        (Condition::Periodic, Side::Left) => {
                            if c != a {
                                0.0
                            } else {
                                f64::from(l == 0) - f64::from(l == cheb.degree)
                            }
                        }
                        (Condition::Periodic, Side::Right) => {
                            row_of(0, G, a, c, l) - row_of(cheb.degree, G, a, c, l)
                        }
                        (Condition::Flux | Condition::Symmetry, _) => row_of(bn, G, a, c, l),
                        (Condition::Robin { alpha, beta }, _) => {
                            alpha * f64::from(l == bn && c == a) + beta * row_of(bn, F, a, c, l)
                        }
                    };
                    let _ = jac.set(row, l * M + c, v);
                }
            }
        }
    }
    Ok(())
}
