//! The one-phase Stefan problem `u_t = u_xx` on `0 < x < s(t)`, `u(0) = 1`, `u(s) = 0`,
//! `ṡ = −β u_x(s)`, β = 1: the front is a global unknown of the system, its velocity an
//! algebraic one, and the domain moves with it. Started from Neumann's similarity solution at
//! t = 0.1 and run to t = 1; prints the front `s(1)` and its error against `2λ√t`
//! (`mol_space::problems::Stefan`), and checks the error against the one the resolution is
//! measured to have (finite volumes `0.023/N²`, Chebyshev at rounding level from degree 16).
//!
//! `cargo run --release -p mol-examples --example stefan -- --json`
//! `cargo run --release -p mol-examples --example stefan -- --discretisation finite-volume --n 200`

use clap::{Parser, ValueEnum};
use mol_space::problems::Stefan;
use mol_space::{AnyDiscretisation, Chebyshev, Discretisation, FiniteVolume, MethodOfLines};
use mol_time::{solve, Method, Options, OutputSpec};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Choice {
    Chebyshev,
    FiniteVolume,
}

/// The one-phase Stefan problem from t = 0.1 to t = 1.
#[derive(Debug, Parser)]
struct Args {
    /// The spatial discretisation.
    #[arg(long, value_enum, default_value = "chebyshev")]
    discretisation: Choice,
    /// Chebyshev degree or number of cells (default 16 or 200).
    #[arg(long)]
    n: Option<usize>,
    /// The integrator: bdf, radau5 or sdirk.
    #[arg(long, default_value = "radau5")]
    method: String,
    /// Relative and absolute tolerance.
    #[arg(long, default_value_t = 1e-10)]
    tol: f64,
    /// Print one JSON object instead of a line of text.
    #[arg(long)]
    json: bool,
}

const T0: f64 = 0.1;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let disc: AnyDiscretisation = match args.discretisation {
        Choice::Chebyshev => Chebyshev::new(args.n.unwrap_or(16))?.into(),
        Choice::FiniteVolume => FiniteVolume::uniform(args.n.unwrap_or(200))?.into(),
    };
    let (name, n) = (disc.name(), disc.len());
    let problem = Stefan { beta: 1.0 };
    let sys = MethodOfLines::new(problem, disc);
    let z0 = [problem.front(T0), problem.front_velocity(T0)];
    let y0 = sys.initial_state_with(T0, |x| problem.exact(x, T0), &z0)?;
    let options = Options::with_tolerances(args.tol, args.tol);
    let mut stepper = Method::from_name(&args.method)?.build(&sys, T0, &y0, &options)?;
    let sol = solve(&mut stepper, &sys, 1.0, &OutputSpec::at(vec![1.0]))?;
    let front = sys.globals(&sol.y[0])[0];
    let exact = problem.front(1.0);
    let error = (front - exact).abs();
    let nf = n as f64;
    let expected = if name == "chebyshev" {
        1e-9
    } else {
        0.035 / (nf * nf)
    } + 100.0 * args.tol;
    if args.json {
        let object = serde_json::json!({
            "s(1)": front, "exact": exact, "error": error, "expected_error": expected,
            "lambda": problem.lambda(), "discretisation": name, "n": n, "method": args.method,
            "steps": sol.stats.accepted_steps,
        });
        println!("{object}");
    } else {
        println!(
            "{name} ({n} nodes), {}: s(1) = {front:.12} (exact {exact:.12}), error {error:.2e} (expected ≤ {expected:.1e})",
            args.method
        );
    }
    if error > expected {
        return Err(format!("error {error:e} exceeds the expected {expected:e}").into());
    }
    Ok(())
}
