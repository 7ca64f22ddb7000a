//! Work-precision of every integrator on the Brusselator (`mol_benches::brusselator`), and the
//! export of the identical semi-discrete systems for the scipy peer (`benches/peers/`).
//!
//! ```text
//! cargo run --release -p mol-benches --bin brusselator-work-precision -- --out DIR [--runs K]
//! ```
//!
//! For each setting (finite volumes N = 500, Chebyshev N = 48):
//!
//! * `DIR/brusselator_<setting>.json`: the grid (finite volumes: faces and centres; Chebyshev:
//!   points and the first differentiation matrix `D` on [0, 1], row-major, the very matrix
//!   the Rust operator multiplies), α, the initial state (fields node by node), the reference
//!   values `u(0.25), u(0.5), v(0.25), v(0.5)` of *this* semi-discrete system at t = 10
//!   (Radau5 at rtol = atol = 1e-12; BDF at 1e-12 agrees to the printed difference) and check
//!   states (the solution at t = 1, 5, 9 with a relative noise of 1e-3 on the differential
//!   components) with `f(t, y)`, so that
//!   the numpy implementation can be checked entry by entry before it is timed;
//! * `DIR/brusselator_mol.csv` (the work-precision schema of `mol_benches::wp_csv`, case
//!   `brusselator`): every integrator at rtol = atol = 1e-4 … 1e-10, the errors the maximum
//!   and RMS relative deviation of the four values from the semi-discrete reference, the time
//!   the median of K runs (default 5).

use clap::Parser;
use mol_benches::brusselator::{run, system, Setting, T_END};
use mol_benches::methods;
use mol_benches::wp_csv::{to_csv, WpRecord};
use mol_core::OdeSystem;
use mol_space::{AnyDiscretisation, Discretisation};
use mol_time::{Method, Options, OutputSpec};
use std::path::PathBuf;
use std::time::Instant;

/// Work-precision of the Brusselator and the export for the scipy peer.
#[derive(Debug, Parser)]
struct Args {
    /// Output directory.
    #[arg(long, default_value = "wp-out")]
    out: PathBuf,
    /// Timed runs per configuration (the median is reported).
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Tolerances (rtol = atol), comma-separated.
    #[arg(long, default_value = "1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10")]
    tols: String,
}

/// A deterministic pseudo-random number in [−1, 1) (a 64-bit LCG, Knuth's constants).
fn noise(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// The values at t = 10 of `setting` integrated by `name` at `tol`.
fn values_at(
    setting: Setting,
    name: &str,
    tol: f64,
) -> Result<[f64; 4], Box<dyn std::error::Error>> {
    Ok(run(setting, &Method::from_name(name)?, tol)?.values)
}

fn relative(values: &[f64; 4], reference: &[f64; 4]) -> (f64, f64) {
    let rel: Vec<f64> = values
        .iter()
        .zip(reference)
        .map(|(v, r)| ((v - r) / r).abs())
        .collect();
    let max = rel.iter().copied().fold(0.0, f64::max);
    let rms = (rel.iter().map(|e| e * e).sum::<f64>() / 4.0).sqrt();
    (max, rms)
}

fn export(
    setting: Setting,
    reference: &[f64; 4],
) -> Result<serde_json::Value, Box<dyn std::error::Error>> {
    let (sys, y0) = system(setting);
    let mut grid = serde_json::Map::new();
    match sys.discretisation() {
        AnyDiscretisation::FiniteVolume(fv) => {
            grid.insert("faces".into(), fv.grid().faces().into());
            grid.insert("centres".into(), fv.grid().centres().into());
        }
        AnyDiscretisation::Chebyshev(c) => {
            let d = c.d1();
            let rows: Vec<Vec<f64>> = (0..d.nrows())
                .map(|i| (0..d.ncols()).map(|j| d[(i, j)]).collect())
                .collect();
            grid.insert("points".into(), c.points().into());
            grid.insert("d1".into(), rows.into());
        }
    }
    let options = Options::with_tolerances(1e-8, 1e-8);
    let mut checks = Vec::new();
    let mut seed = 2024u64;
    for t in [1.0, 5.0, 9.0] {
        let mut stepper = Method::from_name("radau5")?.build(&sys, 0.0, &y0, &options)?;
        let sol = mol_time::solve(&mut stepper, &sys, t, &OutputSpec::at(vec![t]))?;
        let mut y = sol.y[0].clone();
        // Noise on the differential components only: the algebraic ones (Chebyshev's
        // Dirichlet nodes) stay consistent, as the peer eliminates them.
        let algebraic = sys.mass().algebraic_rows();
        for (i, v) in y.iter_mut().enumerate() {
            if !algebraic.contains(&i) {
                *v *= 1.0 + 1e-3 * noise(&mut seed);
            }
        }
        let mut f = vec![0.0; y.len()];
        sys.rhs(t, &y, &mut f)?;
        checks.push(serde_json::json!({ "t": t, "y": y, "f": f }));
    }
    Ok(serde_json::json!({
        "setting": setting.label(),
        "discretisation": sys.discretisation().name(),
        "n": sys.discretisation().len(),
        "resolution": setting.resolution(),
        "alpha": sys.law().alpha,
        "t_end": T_END,
        "grid": grid,
        "y0": y0,
        "reference": reference,
        "checks": checks,
    }))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    let tols: Vec<f64> = args
        .tols
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()?;
    std::fs::create_dir_all(&args.out)?;
    let mut records = Vec::new();
    for setting in Setting::ALL {
        let reference = values_at(setting, "radau5", 1e-12)?;
        let check = values_at(setting, "bdf", 1e-12)?;
        eprintln!(
            "# {}: semi-discrete reference {reference:?}; BDF at 1e-12 differs by {:.1e}",
            setting.label(),
            relative(&check, &reference).0
        );
        let json = export(setting, &reference)?;
        let path = args
            .out
            .join(format!("brusselator_{}.json", setting.label()));
        mol_io::write_atomic(&path, format!("{json}\n").as_bytes())?;
        eprintln!("wrote {}", path.display());
        let (sys, _) = system(setting);
        for (label, method) in methods() {
            for &tol in &tols {
                let mut seconds = Vec::with_capacity(args.runs);
                let mut first = None;
                for _ in 0..args.runs {
                    let start = Instant::now();
                    let outcome = run(setting, &method, tol);
                    seconds.push(start.elapsed().as_secs_f64());
                    first.get_or_insert(outcome);
                }
                let outcome = match first {
                    Some(Ok(o)) => o,
                    Some(Err(e)) => {
                        eprintln!("# {} {label} tol {tol:e}: failed: {e}", setting.label());
                        continue;
                    }
                    None => continue,
                };
                seconds.sort_by(f64::total_cmp);
                let (error_max, error_rms) = relative(&outcome.values, &reference);
                let s = outcome.stats;
                let record = WpRecord {
                    case: "brusselator".into(),
                    method: label.clone(),
                    discretisation: sys.discretisation().name().into(),
                    n: setting.resolution(),
                    rtol: tol,
                    atol: tol,
                    error_rms,
                    error_max,
                    seconds_median: seconds[seconds.len() / 2],
                    runs: args.runs,
                    steps: s.accepted_steps,
                    rhs_evals: s.rhs_evals + s.jacobian_rhs_evals,
                    jacobian_evals: s.jacobian_evals,
                    factorizations: s.lu_factorisations,
                };
                eprintln!("{record}");
                records.push(record);
            }
        }
    }
    let path = args.out.join("brusselator_mol.csv");
    mol_io::write_atomic(&path, &to_csv(&records)?)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
