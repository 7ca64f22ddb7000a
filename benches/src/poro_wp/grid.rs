//! The walk over the sampled grid of a [`Plan`] for one case (see
//! [`super::configurations`] for the stopping rules), reporting each point as it is measured.

use super::cases::Case;
use super::configurations::{tolerances, Configuration, JacobianKind, Plan, FLOOR_GAIN};
use super::timing::measure;
use crate::wp_csv::WpRecord;

/// Measures the plan's configurations on `case` against `reference`; `report` sees every
/// point (and every failure, as text) as it comes.
pub fn walk(
    case: &Case,
    plan: &Plan,
    reference: &[f64],
    mut report: impl FnMut(Result<&WpRecord, String>),
) -> Vec<WpRecord> {
    let mut out = Vec::new();
    for (disc, ns) in &plan.grids {
        for &n in ns {
            for (label, method) in plan.methods() {
                let mut previous: Option<f64> = None;
                let mut stalls = 0;
                for (rtol, atol) in tolerances(&plan.rtol_exponents) {
                    let config = Configuration {
                        discretisation: *disc,
                        n,
                        label: label.clone(),
                        method: method.clone(),
                        jacobian: JacobianKind::Analytic,
                        rtol,
                        atol,
                    };
                    match measure(case, &config, reference, plan.runs) {
                        Ok((record, first)) => {
                            report(Ok(&record));
                            let error = record.error_rms;
                            out.push(record);
                            if first > plan.time_cap {
                                break;
                            }
                            if let Some(p) = previous {
                                stalls = if error * FLOOR_GAIN > p {
                                    stalls + 1
                                } else {
                                    0
                                };
                            }
                            if stalls >= 2 {
                                break;
                            }
                            previous = Some(error);
                        }
                        Err(e) => {
                            report(Err(format!(
                                "{} {} n={n} {label} rtol={rtol:e}: {e}",
                                case.name,
                                disc.name()
                            )));
                            break;
                        }
                    }
                }
            }
        }
    }
    out
}
