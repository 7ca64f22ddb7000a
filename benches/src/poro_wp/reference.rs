//! The reference φ(a, t) of a case: Chebyshev degree [`REFERENCE_N`] (spatially converged to
//! ~1e-14 for these cases; `docs/model-defaults.md`), Radau IIA at rtol [`REFERENCE_RTOL`],
//! atol `1e-2·rtol`, Eulerian formulation — or BDF at the same tolerances where Radau5 fails
//! (the slow case T = 10π: Newton fails 21 times in a row at h ≈ 1e-6 near the cycle ends at
//! rtol 1e-11…1e-12 and N = 64…128; recorded in the cache); cross-checked by a second computation that shares
//! neither the formulation, nor the resolution, nor the integrator: the Lagrangian formulation
//! on Chebyshev degree [`CROSS_CHECK_N`] with BDF at the same tolerances. The RMS and max relative
//! difference between the two bounds the reference's own error (as long as it is far below the
//! errors measured against it).
//!
//! The reference is cached in `DIR/reference_<case>.csv` (`phase,phi_piston`, then a comment
//! line with the cross-check) and recomputed only when missing.

use super::cases::{Case, SAMPLES};
use super::configurations::{Configuration, Discretisation, JacobianKind, ATOL_FACTOR};
use super::runner::{relative_errors, run_with, RunError};
use crate::wp_csv::write_csv;
use mol_time::Method;
use poroelastic::simulation::Formulation;
use std::path::Path;
use std::time::Instant;

/// Chebyshev degree of the reference.
pub const REFERENCE_N: usize = 128;
/// Chebyshev degree of the cross-check.
pub const CROSS_CHECK_N: usize = 96;
/// Relative tolerance of the reference and of the cross-check.
pub const REFERENCE_RTOL: f64 = 1e-12;

/// A case's reference.
#[derive(Debug, Clone)]
pub struct Reference {
    /// The reference's integrator (`radau5`, or `bdf` where Radau5 failed).
    pub integrator: &'static str,
    /// φ(a, t) at the samples of the last cycle.
    pub phi: Vec<f64>,
    /// RMS relative difference of the cross-check.
    pub cross_rms: f64,
    /// Maximum relative difference of the cross-check.
    pub cross_max: f64,
    /// Seconds to compute the reference (0 when read from the cache).
    pub seconds: f64,
}

fn config(n: usize, label: &str, method: Method) -> Configuration {
    Configuration {
        discretisation: Discretisation::Chebyshev,
        n,
        label: label.to_string(),
        method,
        jacobian: JacobianKind::Analytic,
        rtol: REFERENCE_RTOL,
        atol: ATOL_FACTOR * REFERENCE_RTOL,
    }
}

/// A reference computation that failed, with which one it was.
#[derive(Debug, thiserror::Error)]
#[error("{which} of case {case}: {source}")]
pub struct ReferenceError {
    /// `reference` or `cross-check`.
    pub which: &'static str,
    /// The case.
    pub case: &'static str,
    /// The failure.
    pub source: RunError,
}

/// Computes the reference of `case` and its cross-check.
pub fn compute(case: &Case) -> Result<Reference, ReferenceError> {
    let start = Instant::now();
    let fail = |which| {
        move |source| ReferenceError {
            which,
            case: case.name,
            source,
        }
    };
    let (integrator, main) = match run_with(
        case,
        &config(REFERENCE_N, "radau5", Method::Radau5(Default::default())),
        Formulation::Eulerian,
    ) {
        Ok(main) => ("radau5", main),
        Err(_) => (
            "bdf",
            run_with(
                case,
                &config(REFERENCE_N, "bdf", Method::Bdf(Default::default())),
                Formulation::Eulerian,
            )
            .map_err(fail("reference (Eulerian, Chebyshev 128, Radau5 and BDF)"))?,
        ),
    };
    let cross = run_with(
        case,
        &config(CROSS_CHECK_N, "bdf", Method::Bdf(Default::default())),
        Formulation::Lagrangian,
    )
    .map_err(fail("cross-check (Lagrangian, Chebyshev 96, BDF)"))?;
    let (cross_rms, cross_max) = relative_errors(&cross.piston_phi, &main.piston_phi)
        .map_err(|e| fail("cross-check (Lagrangian, Chebyshev 96, BDF)")(e.into()))?;
    Ok(Reference {
        integrator,
        phi: main.piston_phi,
        cross_rms,
        cross_max,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The cached reference of `case` in `dir`, or a new one (then cached).
pub fn load_or_compute(case: &Case, dir: &Path) -> Result<Reference, Box<dyn std::error::Error>> {
    let path = dir.join(format!("reference_{}.csv", case.name));
    if let Ok(text) = std::fs::read_to_string(&path) {
        if let Some(r) = parse(&text) {
            return Ok(r);
        }
    }
    let r = compute(case)?;
    let rows = r.phi.iter().enumerate().map(|(k, phi)| {
        [
            format!("{:e}", k as f64 / (SAMPLES - 1) as f64),
            format!("{phi:e}"),
        ]
    });
    let mut text = write_csv("phase,phi_piston", rows)?;
    text.extend_from_slice(
        format!(
            "# cross-check rms {:e} max {:e} seconds {:e} integrator {}\n",
            r.cross_rms, r.cross_max, r.seconds, r.integrator
        )
        .as_bytes(),
    );
    mol_io::write_atomic(&path, &text)?;
    Ok(r)
}

fn parse(text: &str) -> Option<Reference> {
    let mut cross = None;
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("# cross-check ") {
            let w: Vec<&str> = rest.split_whitespace().collect();
            let integrator = match *w.get(7)? {
                "radau5" => "radau5",
                "bdf" => "bdf",
                _ => return None,
            };
            cross = Some((w.get(1)?.parse().ok()?, w.get(3)?.parse().ok()?, integrator));
        }
    }
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let phi = reader
        .records()
        .map(|record| record.ok()?.get(1)?.parse().ok())
        .collect::<Option<Vec<f64>>>()?;
    let (cross_rms, cross_max, integrator) = cross?;
    (phi.len() == SAMPLES).then_some(Reference {
        integrator,
        phi,
        cross_rms,
        cross_max,
        seconds: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cached_reference_is_read_with_its_cross_check() {
        let r = parse(include_str!("../../results/poro-wp/reference_fast.csv")).unwrap();
        assert_eq!(r.phi.len(), SAMPLES);
        assert_eq!(r.phi[0], 8.042376119670939e-1);
        assert_eq!(r.phi[SAMPLES - 1], 8.042396861969128e-1);
        assert_eq!(r.cross_rms, 1.8272421500362405e-13);
        assert_eq!(r.cross_max, 5.201172714991152e-13);
        assert_eq!(r.integrator, "radau5");
    }
}
