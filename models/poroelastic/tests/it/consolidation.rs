//! Helpers shared by the protocol and drainage tests: the built-in laws by name, Terzaghi's
//! degree of consolidation, and the static volume ratio under a load found independently of
//! the protocol module's inversion.

use poroelastic::{Elasticity, StandardConstitutive};

/// The built-in constitutive pair of these names at relaxed porosity `phi0`.
pub fn laws(elasticity: &str, permeability: &str, phi0: f64) -> StandardConstitutive {
    StandardConstitutive::from_names(elasticity, permeability, phi0).unwrap()
}

/// Terzaghi's degree of consolidation of a layer drained at one end only (drainage length
/// 1, unit consolidation coefficient): U(t) = 1 − Σ_m (2/M²) e^{−M² t}, M = (2m + 1)π/2
/// (Terzaghi 1943, *Theoretical Soil Mechanics*, §XIII).
pub fn terzaghi(t: f64) -> f64 {
    let mut sum = 0.0;
    for m in 0..200 {
        let big_m = (2 * m + 1) as f64 * std::f64::consts::FRAC_PI_2;
        sum += 2.0 / (big_m * big_m) * (-big_m * big_m * t).exp();
    }
    1.0 - sum
}

/// The volume ratio J with σ'(J) = −s, by bisection on the law's stress (independent of the
/// protocol module's inversion).
pub fn static_volume_ratio(law: &impl Elasticity, phi0: f64, s: f64) -> f64 {
    let (mut lo, mut hi) = (1.0 - phi0 + 1e-12, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let phi = 1.0 - (1.0 - phi0) / mid;
        if law.stress(phi).unwrap() > -s {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}
