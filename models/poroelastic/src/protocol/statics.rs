//! Statics of the layer: the uniform equilibrium states a protocol starts from (its offset)
//! and ends in, computed exactly, not by integration (`docs/theory.md`, "Loading protocols").
//!
//! At equilibrium the fluid is at rest and the pore pressure vanishes (it is 0 at the drained
//! piston and uniform), so σ' equals the total stress σ, which is uniform; the state is
//! uniform. Under displacement control the piston position a fixes it by the solid volume:
//! `J = 1 − a`, `φ = (φ0 − a)/(1 − a)`. Under stress control the load S (compression
//! positive, scaled by M) fixes `σ'(J) = −S`, and the settlement is `a = 1 − ∫₀¹ J dX = 1 − J`.
//!
//! The load is invertible on the branch of the law where `σ'_J > 0` (where the diffusivity is
//! positive): `J ∈ (1 − φ0, J*)`, with `J*` the first `J > 1` where `σ'_J` vanishes (Hencky:
//! `J* = e`, σ' = 1/e) or [`MAX_VOLUME_RATIO`] if there is none. So the admissible loads are
//! `−σ'(J*) < S < −σ'(1 − φ0)`: a larger compression closes the pores (φ → 0), a larger
//! tension stretches past the law's limit. Within it, `σ'(J) = −S` is solved by Newton's
//! method safeguarded by bisection, to round-off.

use crate::constitutive::Elasticity;
use crate::PoroError;

/// The largest volume ratio considered (a stretch of the layer to 1000 times its length).
pub const MAX_VOLUME_RATIO: f64 = 1e3;

/// The loads an elasticity law can carry at equilibrium and their inversion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticBranch {
    /// 1 − φ0: the pores close.
    pub j_min: f64,
    /// J*: the end of the invertible branch in tension.
    pub j_max: f64,
    /// −σ'(J*): the largest tension, a negative load.
    pub load_min: f64,
    /// −σ'(1 − φ0): the compression that closes the pores.
    pub load_max: f64,
}

impl StaticBranch {
    /// The branch of `law` (module documentation).
    pub fn of(law: &impl Elasticity) -> Self {
        let j_min = 1.0 - law.relaxed_porosity();
        // Double J from 1 until σ'_J ≤ 0 or the cap, then bisect on the sign of σ'_J.
        let mut lo = 1.0;
        let mut hi = 2.0;
        while hi < MAX_VOLUME_RATIO && law.evaluate_j(hi).first > 0.0 {
            lo = hi;
            hi *= 2.0;
        }
        let j_max = if law.evaluate_j(hi.min(MAX_VOLUME_RATIO)).first > 0.0 {
            MAX_VOLUME_RATIO
        } else {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if law.evaluate_j(mid).first > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        };
        Self {
            j_min,
            j_max,
            load_min: -law.evaluate_j(j_max).value,
            load_max: -law.evaluate_j(j_min).value,
        }
    }

    /// Whether the load `s` is admissible (strictly inside the range).
    pub fn admits(&self, s: f64) -> bool {
        s > self.load_min && s < self.load_max
    }

    /// The admissibility of the load `s` set by the parameter `name` = `value`.
    pub fn check(
        &self,
        law: &impl Elasticity,
        name: &'static str,
        value: f64,
        s: f64,
    ) -> Result<f64, PoroError> {
        if self.admits(s) {
            return Ok(s);
        }
        Err(PoroError::LoadOutOfRange {
            name,
            value,
            load: s,
            law: law.name().into(),
            min: self.load_min,
            max: self.load_max,
            reason: if s >= self.load_max {
                "a compression this large closes the pores"
            } else {
                "a tension this large stretches past the law's limit"
            },
        })
    }

    /// The volume ratio with σ'(J) = −s, for an admissible load (clamped to the branch
    /// otherwise).
    pub fn volume_ratio(&self, law: &impl Elasticity, s: f64) -> f64 {
        let target = -s;
        let (mut lo, mut hi) = (self.j_min, self.j_max);
        if s >= self.load_max {
            return lo;
        }
        if s <= self.load_min {
            return hi;
        }
        let mut j = 1.0_f64.clamp(lo, hi);
        for _ in 0..200 {
            let r = law.evaluate_j(j);
            let residual = r.value - target;
            if residual == 0.0 {
                return j;
            }
            if residual > 0.0 {
                hi = j;
            } else {
                lo = j;
            }
            let newton = j - residual / r.first;
            let next = if newton > lo && newton < hi && r.first > 0.0 {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - j).abs() <= 4.0 * f64::EPSILON * j {
                return next;
            }
            j = next;
        }
        j
    }
}

/// The uniform volume ratio of the static pre-load `offset` under displacement control:
/// `J = 1 − offset`.
pub fn displaced_volume_ratio(offset: f64) -> f64 {
    1.0 - offset
}

/// The uniform porosity of the static pre-load `offset` under displacement control:
/// `φ = (φ0 − offset)/(1 − offset)`.
pub fn displaced_porosity(phi0: f64, offset: f64) -> f64 {
    (phi0 - offset) / (1.0 - offset)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constitutive::{Hencky, LinearElastic, NeoHookean};

    #[test]
    fn hencky_branch_ends_at_e_and_the_inverse_is_exact() {
        let law = Hencky::new(0.5).unwrap();
        let b = StaticBranch::of(&law);
        assert!((b.j_max - std::f64::consts::E).abs() < 1e-12, "{}", b.j_max);
        assert!((b.load_min + (-1.0f64).exp()).abs() < 1e-15);
        // σ'(1 − φ0) = ln(0.5)/0.5.
        assert!((b.load_max - 2.0 * 2f64.ln()).abs() < 1e-15);
        for s in [-0.3, -0.01, 0.0, 0.2, 1.3] {
            let j = b.volume_ratio(&law, s);
            assert!((law.evaluate_j(j).value + s).abs() < 1e-15, "{s}");
        }
    }

    #[test]
    fn linear_and_neo_hookean_branches() {
        let law = LinearElastic::new(0.75).unwrap();
        let b = StaticBranch::of(&law);
        assert_eq!(b.j_max, MAX_VOLUME_RATIO);
        // S = 0.1: 1 − 1/J = −0.1, J = 1/1.1.
        assert!((b.volume_ratio(&law, 0.1) - 1.0 / 1.1).abs() < 1e-15);
        assert!((b.load_max - 3.0).abs() < 1e-12);
        let neo = NeoHookean::new(0.75).unwrap();
        let b = StaticBranch::of(&neo);
        let j = b.volume_ratio(&neo, -2.0);
        assert!((neo.evaluate_j(j).value - 2.0).abs() < 1e-13);
        assert!(b.check(&neo, "amplitude", 5.0, 5.0).is_err());
    }
}
