//! The cases of a sweep: the Cartesian product of the grid axes, each merged over `[base]`,
//! resolved and validated like a scenario file, numbered by their place in the product.
//!
//! With axes k = 0 … m−1 of lengths n_k (in the order of `crate::scenario::keys::grid_keys`), case id
//! i = Σ_k j_k · Π_{l>k} n_l takes value j_k of axis k: the first axis varies slowest and the
//! last fastest (row-major order), so the ids 0 … Π n_k − 1 do not depend on the layout of the
//! file. A sweep without a grid has the single case 0.

use super::csv::parameter_fields;
use super::error::SweepError;
use super::spec::SweepSpec;
use crate::error::CliError;
use crate::plan::Plan;
use crate::scenario::{Scenario, ScenarioFile};

/// Most cases a sweep may have (a larger grid is almost surely a typo).
pub const MAX_CASES: usize = 1_000_000;

/// One case of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Place in the Cartesian product.
    pub id: usize,
    /// The validated scenario.
    pub scenario: Scenario,
}

/// The `key = value` pairs of case `id`, e.g. `amplitude = 0.1, period = "0.3pi"`.
fn label(spec: &SweepSpec, digits: &[usize]) -> String {
    spec.axes
        .iter()
        .zip(digits)
        .map(|((key, values), &j)| format!("{key} = {}", values[j]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The axis indices j_k of case `id` (mixed radix, last axis fastest).
fn digits(spec: &SweepSpec, mut id: usize) -> Vec<usize> {
    let mut digits = vec![0; spec.axes.len()];
    for (k, (_, values)) in spec.axes.iter().enumerate().rev() {
        digits[k] = id % values.len();
        id /= values.len();
    }
    digits
}

/// The number of cases of the sweep (at most [`MAX_CASES`]).
pub fn count(path: &str, spec: &SweepSpec) -> Result<usize, CliError> {
    Ok(spec
        .axes
        .iter()
        .try_fold(1usize, |p, (_, v)| p.checked_mul(v.len()))
        .filter(|&t| t <= MAX_CASES)
        .ok_or_else(|| SweepError::TooManyCases {
            path: path.to_string(),
            max: MAX_CASES,
        })?)
}

/// Case `id` (below [`count`]) of the sweep, validated: an invalid case is reported with its
/// grid values and the scenario's message naming the parameter.
pub fn case(path: &str, spec: &SweepSpec, id: usize) -> Result<Case, CliError> {
    let digits = digits(spec, id);
    let mut table = spec.base.clone();
    for ((key, values), &j) in spec.axes.iter().zip(&digits) {
        table.insert((*key).to_string(), values[j].clone());
    }
    let invalid = |reason: String| SweepError::InvalidCase {
        path: path.to_string(),
        id,
        label: label(spec, &digits),
        reason,
    };
    let scenario = table
        .try_into::<ScenarioFile>()
        .map_err(|e| invalid(e.message().to_string()))?
        .resolve()
        .map_err(|e| invalid(e.to_string()))?;
    // The model's own checks (e.g. the constitutive laws at this φ0) before anything runs.
    Plan::new(&scenario).map_err(|e| invalid(e.to_string()))?;
    Ok(Case { id, scenario })
}

/// Every case of the sweep, validated; the first invalid case (in id order) is reported.
pub fn enumerate(path: &str, spec: &SweepSpec) -> Result<Vec<Case>, CliError> {
    (0..count(path, spec)?)
        .map(|id| case(path, spec, id))
        .collect()
}

/// 64-bit FNV-1a hash (Fowler–Noll–Vo) of `bytes`: h ← (h ⊕ b) · 0x100000001b3 from the offset
/// basis 0xcbf29ce484222325. Detects a changed sweep, not tampering.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The identity of a sweep: the hash of every case's id and full-precision parameters, so two
/// files that define the same cases in the same order are the same sweep, and any change of a
/// case (or of the order) is a different one.
pub fn sweep_hash(cases: &[Case]) -> String {
    let mut text = String::new();
    for case in cases {
        text.push_str(&case.id.to_string());
        for field in parameter_fields(&case.scenario) {
            text.push(',');
            text.push_str(&field);
        }
        text.push('\n');
    }
    format!("{:016x}", fnv1a(text.as_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::spec::parse;

    #[test]
    fn ids_run_row_major_with_the_last_axis_fastest() {
        let spec = parse(
            "s.toml",
            "[grid]\nphi0 = [0.5, 0.6]\namplitude = [0.01, 0.02, 0.03]\n",
        )
        .unwrap();
        let cases = enumerate("s.toml", &spec).unwrap();
        let pairs: Vec<_> = cases
            .iter()
            .map(|c| (c.id, c.scenario.phi0, c.scenario.amplitude))
            .collect();
        assert_eq!(
            pairs,
            [
                (0, 0.5, 0.01),
                (1, 0.5, 0.02),
                (2, 0.5, 0.03),
                (3, 0.6, 0.01),
                (4, 0.6, 0.02),
                (5, 0.6, 0.03)
            ]
        );
    }

    #[test]
    fn an_invalid_case_names_its_values_and_parameter() {
        let spec = parse(
            "s.toml",
            "[base]\nphi0 = 0.5\n[grid]\namplitude = [0.1, 0.6]\n",
        )
        .unwrap();
        let message = enumerate("s.toml", &spec).unwrap_err().to_string();
        assert!(message.contains("case 1 (amplitude = 0.6)"), "{message}");
        assert!(message.contains("`amplitude`"), "{message}");
        let spec = parse("s.toml", "[grid]\nperiod = [\"0.1pi\", \"fast\"]\n").unwrap();
        let message = enumerate("s.toml", &spec).unwrap_err().to_string();
        assert!(
            message.contains("`period`") && message.contains("fast"),
            "{message}"
        );
    }

    #[test]
    fn the_hash_sees_every_parameter_and_ignores_layout() {
        let hash = |text: &str| sweep_hash(&enumerate("s", &parse("s", text).unwrap()).unwrap());
        let a = hash("[grid]\namplitude = [0.01, 0.02]\n");
        // Same cases written differently: same sweep.
        assert_eq!(
            a,
            hash("# comment\n[grid]\namplitude = [1e-2, 0.02]\n[base]\n")
        );
        assert_ne!(a, hash("[grid]\namplitude = [0.02, 0.01]\n"));
        assert_ne!(
            a,
            hash("[base]\nrtol = 1e-7\n[grid]\namplitude = [0.01, 0.02]\n")
        );
        // FNV-1a reference values (the offset basis for the empty input, and "a").
        assert_eq!(fnv1a(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a(b"a"), 0xaf63dc4c8601ec8c);
    }
}
