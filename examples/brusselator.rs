//! The Brusselator with diffusion (Hairer & Wanner II, §IV.1, eq. (1.6)), a two-field
//! reaction–diffusion system, to t = 10 on either discretisation and with any integrator, each
//! one value: prints u and v at x = 0.25 and 0.5 and checks them against the converged
//! reference values of `mol_space::problems::Brusselator::REFERENCE`, within the error the
//! chosen resolution is measured to have.
//!
//! `cargo run --release -p mol-examples --example brusselator -- --json`
//! `cargo run --release -p mol-examples --example brusselator -- --discretisation finite-volume --n 500`

use clap::{Parser, ValueEnum};
use mol_space::problems::Brusselator;
use mol_space::{AnyDiscretisation, Chebyshev, Discretisation, FiniteVolume, MethodOfLines};
use mol_time::{solve, Method, Options, OutputSpec};
use std::time::Instant;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Choice {
    Chebyshev,
    FiniteVolume,
}

/// The Brusselator to t = 10.
#[derive(Debug, Parser)]
struct Args {
    /// The spatial discretisation.
    #[arg(long, value_enum, default_value = "chebyshev")]
    discretisation: Choice,
    /// Chebyshev degree or number of cells (default 48 or 500).
    #[arg(long)]
    n: Option<usize>,
    /// The integrator: bdf, radau5 or sdirk.
    #[arg(long, default_value = "radau5")]
    method: String,
    /// Relative and absolute tolerance.
    #[arg(long, default_value_t = 1e-10)]
    tol: f64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let disc: AnyDiscretisation = match args.discretisation {
        Choice::Chebyshev => Chebyshev::new(args.n.unwrap_or(48))?.into(),
        Choice::FiniteVolume => FiniteVolume::uniform(args.n.unwrap_or(500))?.into(),
    };
    let n = disc.len();
    let sys = MethodOfLines::new(Brusselator::default(), disc);
    let y0 = sys.initial_state(0.0, Brusselator::initial)?;
    let method = Method::from_name(&args.method)?;
    let options = Options::with_tolerances(args.tol, args.tol);
    let start = Instant::now();
    let mut stepper = method.build(&sys, 0.0, &y0, &options)?;
    let sol = solve(&mut stepper, &sys, 10.0, &OutputSpec::at(vec![10.0]))?;
    let seconds = start.elapsed().as_secs_f64();
    let y = &sol.y[0];
    let disc = sys.discretisation();
    let at = |field: usize, x: f64| disc.interpolate(&sys.field_values(10.0, y, field), x);
    let values = [at(0, 0.25), at(0, 0.5), at(1, 0.25), at(1, 0.5)];
    let error = values
        .iter()
        .zip(Brusselator::REFERENCE)
        .map(|(v, r)| (v - r).abs())
        .fold(0.0, f64::max);
    let expected = Brusselator::expected_error(disc.name(), n, args.tol);
    if args.json {
        let object = serde_json::json!({
            "u(0.25)": values[0], "u(0.5)": values[1], "v(0.25)": values[2], "v(0.5)": values[3],
            "discretisation": disc.name(), "n": n, "method": args.method, "tol": args.tol,
            "error": error, "expected_error": expected, "steps": sol.stats.accepted_steps,
            "rhs_evals": sol.stats.rhs_evals, "jacobian_evals": sol.stats.jacobian_evals,
            "seconds": seconds,
        });
        println!("{object}");
    } else {
        println!(
            "{} ({n} nodes), {} at tol {:e}:",
            disc.name(),
            args.method,
            args.tol
        );
        for (name, v) in ["u(0.25)", "u(0.5)", "v(0.25)", "v(0.5)"]
            .iter()
            .zip(values)
        {
            println!("  {name:8} = {v:.12}");
        }
        println!(
            "  max deviation from the reference {error:.2e} (expected ≤ {expected:.1e}); {} steps, {:.3} s",
            sol.stats.accepted_steps, seconds
        );
    }
    if error > expected {
        return Err(format!("deviation {error:e} exceeds the expected {expected:e}").into());
    }
    Ok(())
}
