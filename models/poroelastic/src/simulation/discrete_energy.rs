//! The finite-volume scheme's own energy balance, exact for the semi-discrete system
//! (`docs/theory.md` §3.5).
//!
//! The cells `i = 1 … N` have ξ-widths `Δξ_i`, faces `ξ_f` (`f = 0 … N`, `ξ_0 = 0` at the
//! piston) and values `u_i` (J in the Lagrangian form, φ otherwise). The scheme is
//! `d(μ u_i)/dt = r_i = −(G_{i} − G_{i−1})/Δξ_i` with `μ = h = 1 − a` (Eulerian, conserved state)
//! or 1, so its face fluxes are the telescoped cell balances from the prescribed piston flux,
//!
//! ```text
//!     G_0 = prescribed,   G_i = G_{i−1} − Δξ_i r_i:
//! ```
//!
//! the fluxes the residual computed (face mean of the diffusivity and all), recovered exactly.
//! With the total stress σ (the effective stress at a drained end, from the same boundary value
//! the piston work uses) the piston's power is `P = −σ ȧ`, and summation by parts gives, for a
//! stored energy `E_h` of the cell values, `dE_h/dt = P − D_h` exactly, with
//!
//! * **Lagrangian**, `E_h = Σ Δξ_i W(J_i)`, `W' = σ'`, `s_i = σ'(J_i)` (linearised:
//!   `E_h = Σ Δξ_i (φ_i − φ0)²/(2(1 − φ0)²)`, `s_i = (φ_i − φ0)/(1 − φ0)²`, `σ/(1 − φ0)` for σ):
//!
//!   ```text
//!       D_h = G_0 (σ − s_1) + Σ_{f=1}^{N−1} G_f (s_f − s_{f+1}) + G_N (s_N − σ),
//!   ```
//!
//!   each interior term `G_f (s_L − s_R) = G_f² Δ_f / K_f ≥ 0`, `K_f = D_f (J_R − J_L)/(s_R − s_L)`
//!   the face mobility (the face diffusivity over the secant slope of σ'), and a boundary term
//!   only at a drained end (a sealed end has `G = 0`);
//! * **Eulerian**, `E_h = Σ ΔX_i W(J_i)` over the cells' solid, `ΔX_i = h Δξ_i (1 − φ_i)/(1 − φ0)`,
//!   `J_i = (1 − φ0)/(1 − φ_i)`: with the solid flux through the moving face
//!   `S_f = −G_f − v_f` (`v_f = ȧ(1 − ξ_f)`, zero at both ends) and `Π = (W − J σ')/(1 − φ0)`,
//!
//!   ```text
//!       D_h = (σ'_1 − σ) ȧ + Σ_{f=1}^{N−1} [v_f (σ'_{f+1} − σ'_f) − S_f (Π_{f+1} − Π_f)],
//!   ```
//!
//!   where `Π_{f+1} − Π_f` needs only `∫ σ' dJ` over `[J_f, J_{f+1}]` (4-point Gauss–Legendre,
//!   error `O(ΔJ⁹)`). Its interior term is `v_{s,f}(σ'_R − σ'_L)` with the face solid velocity
//!   `v_{s,f} = v_f + S_f/(1 − φ)*_f`, `(1 − φ)*_f = −(σ'_R − σ'_L)/(Π_R − Π_L)` the secant mean:
//!   the scheme's arithmetic face value in `G_f = F_f − v_f φ_f` differs from it at second
//!   order, so the term is not positive face by face, only in sum.
//!
//! Over a cycle of the periodic regime `E_h` returns, so `∮ P dt = ∮ D_h dt` up to the
//! periodicity of the state and the time integration, whatever the grid.

use super::formulation::{Formulation, PoroLaw};
use crate::constitutive::{Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_space::{BoundaryKind, ConservationLaw, Side};

/// 4-point Gauss–Legendre rule on `[−1, 1]` (Abramowitz & Stegun 25.4.29).
const GAUSS4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// The scheme's state at one time, as the energy identity needs it.
#[derive(Debug, Clone, Copy)]
pub struct CellBalance<'a> {
    /// The faces `ξ_0 = 0 < ξ_1 < … < ξ_N = 1`.
    pub faces: &'a [f64],
    /// The cell values `u_i` (J, or φ).
    pub values: &'a [f64],
    /// The cell balances `r_i = d(μ u_i)/dt` of the scheme.
    pub rates: &'a [f64],
}

/// The scheme's dissipation rate `D_h` at time `t` (module documentation), with the total
/// stress `total_stress` that the piston works against; `None` where the identity is not
/// built: a Dirichlet end (stress control) or a layered material.
pub fn discrete_dissipation_rate<E, K, L>(
    law: &PoroLaw<E, K, L>,
    t: f64,
    cells: &CellBalance<'_>,
    total_stress: f64,
) -> Result<Option<f64>, PoroError>
where
    E: Elasticity,
    K: Permeability,
    L: Loading,
{
    let flux_ends = Side::BOTH
        .iter()
        .all(|&side| law.boundary_kind(side) == BoundaryKind::Flux);
    if !flux_ends || law.layers().is_some() {
        return Ok(None);
    }
    let fluxes = face_fluxes(law.boundary_value(Side::Left, t), cells);
    let a_dot = law.loading().velocity(t);
    let power = -total_stress * a_dot;
    let rate = match law.formulation() {
        Formulation::Eulerian => eulerian_energy_rate(law, a_dot, cells, &fluxes)?,
        Formulation::Lagrangian => {
            let elasticity = law.constitutive().elasticity();
            let s = cells
                .values
                .iter()
                .map(|&j| Ok(elasticity.response_j(j)?.value))
                .collect::<Result<Vec<f64>, PoroError>>()?;
            fixed_energy_rate(&s, &fluxes)
        }
        Formulation::Linearised => {
            let solid = 1.0 - law.phi0();
            let s: Vec<f64> = cells
                .values
                .iter()
                .map(|phi| (phi - law.phi0()) / (solid * solid))
                .collect();
            fixed_energy_rate(&s, &fluxes)
        }
    };
    Ok(Some(power - rate))
}

/// `G_0 … G_N`: `G_0` prescribed, then the telescoped cell balances.
fn face_fluxes(left: f64, cells: &CellBalance<'_>) -> Vec<f64> {
    let mut fluxes = Vec::with_capacity(cells.rates.len() + 1);
    fluxes.push(left);
    let mut g = left;
    for (i, r) in cells.rates.iter().enumerate() {
        g -= (cells.faces[i + 1] - cells.faces[i]) * r;
        fluxes.push(g);
    }
    fluxes
}

/// `dE_h/dt = s_1 G_0 − s_N G_N + Σ_f G_f (s_{f+1} − s_f)` on a fixed domain.
fn fixed_energy_rate(s: &[f64], fluxes: &[f64]) -> f64 {
    let n = s.len();
    let interior: f64 = (1..n).map(|f| fluxes[f] * (s[f] - s[f - 1])).sum();
    s[0] * fluxes[0] - s[n - 1] * fluxes[n] + interior
}

/// `dE_h/dt = Σ_f S_f (Π_{f+1} − Π_f) − ȧ Σ_i σ'_i Δξ_i` of the Eulerian cells.
fn eulerian_energy_rate<E, K, L>(
    law: &PoroLaw<E, K, L>,
    a_dot: f64,
    cells: &CellBalance<'_>,
    fluxes: &[f64],
) -> Result<f64, PoroError>
where
    E: Elasticity,
    K: Permeability,
    L: Loading,
{
    let elasticity = law.constitutive().elasticity();
    let solid0 = 1.0 - law.phi0();
    let j: Vec<f64> = cells
        .values
        .iter()
        .map(|phi| solid0 / (1.0 - phi))
        .collect();
    let sigma = j
        .iter()
        .map(|&jk| Ok(elasticity.response_j(jk)?.value))
        .collect::<Result<Vec<f64>, PoroError>>()?;
    let f = cells.faces;
    let mut rate: f64 = -a_dot
        * sigma
            .iter()
            .enumerate()
            .map(|(i, s)| s * (f[i + 1] - f[i]))
            .sum::<f64>();
    for face in 1..j.len() {
        let (l, r) = (face - 1, face);
        let (centre, half) = (0.5 * (j[l] + j[r]), 0.5 * (j[r] - j[l]));
        let mut work = 0.0;
        for (z, w) in GAUSS4 {
            work += w * elasticity.response_j(centre + half * z)?.value;
        }
        let d_pi = (work * half - (j[r] * sigma[r] - j[l] * sigma[l])) / solid0;
        let solid_flux = -fluxes[face] - a_dot * (1.0 - f[face]);
        rate += solid_flux * d_pi;
    }
    Ok(rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The face form of `dE_h/dt` is the cell form `Σ Δξ_i s_i r_i` summed by parts, and the
    /// telescoped fluxes return the balances they came from, for any data: here a clustered
    /// set of faces, arbitrary `s` and balances.
    #[test]
    fn face_sum_is_the_cell_sum_by_parts() {
        let faces: Vec<f64> = (0..=7).map(|k| (k as f64 / 7.0).powf(1.7)).collect();
        let s: Vec<f64> = (0..7).map(|i| (1.3 * i as f64).sin() + 0.2).collect();
        let rates: Vec<f64> = (0..7).map(|i| (0.7 * i as f64).cos() - 0.4).collect();
        let values = vec![1.0; 7];
        let cells = CellBalance {
            faces: &faces,
            values: &values,
            rates: &rates,
        };
        let fluxes = face_fluxes(-0.3, &cells);
        let cell_sum: f64 = (0..7)
            .map(|i| (faces[i + 1] - faces[i]) * s[i] * rates[i])
            .sum();
        assert!((fixed_energy_rate(&s, &fluxes) - cell_sum).abs() < 1e-15);
        for i in 0..7 {
            let balance = -(fluxes[i + 1] - fluxes[i]) / (faces[i + 1] - faces[i]);
            assert!((balance - rates[i]).abs() < 1e-13, "{i}");
        }
    }
}
