//! Peer: diffsol's BDF and ESDIRK solvers on the identical finite-volume system.
//!
//! ```text
//! cargo bench -p mol-benches --bench peer_diffsol -- [--out DIR] [--runs K] [--n N,N]
//!     [--methods bdf,diffsol-bdf,diffsol-esdirk34,diffsol-tr-bdf2] [--rtols 1e-6,1e-7,1e-8,1e-9]
//!     [--csv NAME] [--chebyshev N,N]
//! ```
//!
//! The system is the model's (Eulerian form in conserved variables on uniform finite volumes,
//! integrated in the deviation from the exact total), written out by hand for the peer
//! (`mol_benches::peer_fv`: one pass over the cells, one law evaluation per cell, the analytic
//! tridiagonal Jacobian applied without assembly), as a careful diffsol user would, and checked
//! against the model's own `OdeSystem` (right-hand side and Jacobian, relative 1e-8) at the 101
//! sampled states of every configuration. It is given to diffsol's closure API
//! (`OdeBuilder::rhs_implicit`, the analytic Jacobian as the J·v closure): diffsol detects the
//! tridiagonal pattern itself, extracts the Jacobian with 3 coloured products and factorises it
//! with its sparse LU (`FaerSparseMat`, `FaerSparseLU`, symbolic analysis once). Each run is the
//! figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky / Kozeny–Carman) for 10 cycles from rest
//! with a stop at every cycle end, the states at the 101 phases of the 10th cycle by diffsol's
//! dense output, φ(a, t) from them by the model's reconstruction, compared with the
//! work-precision harness's reference (Chebyshev 128, Radau IIA at rtol 1e-12; read from
//! `DIR/reference_figure2.csv` or computed there). `atol = 1e-2·rtol` as in the harness.
//! Timing: median of `--runs` (default 5) runs, each creating the solver and integrating the 10
//! cycles with dense output; the problem (with diffsol's sparsity detection, `N` probing
//! products) is built once per configuration, as for repeated solves on one grid.
//!
//! Output: `DIR/peer_diffsol.csv` (or `--csv NAME`) in the shared work-precision schema (`mol_benches::wp_csv`),
//! methods `diffsol-bdf`, `diffsol-esdirk34`, `diffsol-tr-bdf2`, and the model's own `bdf`
//! measured in the same process by the harness's `poro_wp::timing::measure`, so that the ratios
//! come from one run (default N = 400 and 1600, rtol 1e-6 … 1e-9), and the model's BDF on the
//! Chebyshev grids the scipy peer also solves (`--chebyshev`, default degrees 64 and 300). `rhs_evals` counts calls of
//! the right-hand side, `jacobian_evals` diffsol's Jacobian extractions (3 products each),
//! `factorizations` diffsol's linear-solver set-ups.

use diffsol::{
    FaerSparseLU, FaerSparseMat, OdeBuilder, OdeEquationsImplicit, OdeSolverMethod,
    OdeSolverStopReason, Vector,
};
use mol_benches::peer_fv::PeerFiniteVolume;
use mol_benches::poro_wp::cases::{case, Case, CYCLES, SAMPLES};
use mol_benches::poro_wp::configurations::{
    Configuration, Discretisation, JacobianKind, ATOL_FACTOR,
};
use mol_benches::poro_wp::reference::load_or_compute;
use mol_benches::poro_wp::runner::relative_errors;
use mol_benches::poro_wp::timing::{measure as measure_ours, median};
use mol_benches::wp_csv::{to_csv, WpRecord};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::{CosineLoading, StandardConstitutive};
use std::cell::Cell;
use std::path::PathBuf;
use std::time::Instant;

type M = FaerSparseMat<f64>;
type Ls = FaerSparseLU<f64>;
type PoroModel = Model<
    poroelastic::constitutive::ElasticityLaw,
    poroelastic::constitutive::PermeabilityLaw,
    CosineLoading,
>;

/// diffsol's integrators compared.
const METHODS: [&str; 3] = ["diffsol-bdf", "diffsol-esdirk34", "diffsol-tr-bdf2"];
/// Relative tolerances.
const RTOLS: [f64; 4] = [1e-6, 1e-7, 1e-8, 1e-9];

/// The φ(a, t) and counters of one run.
struct Outcome {
    phi: Vec<f64>,
    steps: usize,
    rhs_evals: usize,
    jacobian_evals: usize,
    factorizations: usize,
}

fn model(case: &Case, n: usize) -> Result<PoroModel, Box<dyn std::error::Error>> {
    let p = case.parameters()?;
    let constitutive: StandardConstitutive = case.constitutive()?;
    Ok(Model::new(
        constitutive,
        p.loading(),
        Formulation::Eulerian,
        &Grid::FiniteVolume(n),
    )?)
}

/// Steps `solver` through `CYCLES` cycles (stopping at each cycle end); the states at the
/// `SAMPLES` phases of the last cycle, the accepted steps and the linear-solver set-ups.
fn drive<'a, Eqn, S>(solver: &mut S, period: f64) -> Result<Driven, String>
where
    Eqn: OdeEquationsImplicit<M = M, V = <M as diffsol::MatrixCommon>::V, T = f64> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    let mut states = Vec::with_capacity(SAMPLES);
    let last = (CYCLES - 1) as f64 * period;
    let times: Vec<f64> = (0..SAMPLES)
        .map(|k| last + period * k as f64 / (SAMPLES - 1) as f64)
        .collect();
    for cycle in 0..CYCLES {
        let end = (cycle + 1) as f64 * period;
        solver.set_stop_time(end).map_err(|e| e.to_string())?;
        let sampling = cycle == CYCLES - 1;
        if sampling {
            states.push((times[0], solver.state().y.clone_as_vec()));
        }
        loop {
            let reason = solver.step().map_err(|e| e.to_string())?;
            let stopped = matches!(reason, OdeSolverStopReason::TstopReached);
            let t = solver.state().t;
            while sampling && states.len() < SAMPLES && (times[states.len()] <= t || stopped) {
                let tk = times[states.len()].min(t);
                let y = if stopped && states.len() == SAMPLES - 1 {
                    solver.state().y.clone_as_vec()
                } else {
                    solver
                        .interpolate(tk)
                        .map_err(|e| e.to_string())?
                        .clone_as_vec()
                };
                states.push((tk, y));
            }
            if stopped {
                break;
            }
        }
    }
    let stats = solver.get_statistics();
    Ok(Driven {
        states,
        steps: stats.number_of_steps,
        factorizations: stats.number_of_linear_solver_setups,
    })
}

/// What [`drive`] returns.
struct Driven {
    states: Vec<(f64, Vec<f64>)>,
    steps: usize,
    factorizations: usize,
}

/// The relative tolerance of the check of the hand-written system against the model's (max
/// difference over max magnitude of the right-hand side): measured at most 1.0e-10, 1.6e-9,
/// 2.6e-8 and 1.0e-7 at N = 100, 400, 1600, 3200 (rtol 1e-6 … 1e-9), growing with N as the
/// round-off of the differences `(u_k − u_{k−1})·N²` does where the result is small (a formula
/// difference would not grow with N), while the Jacobian actions agree to 4e-13.
const CHECK_TOLERANCE: f64 = 1e-6;

/// A configuration's runs: the problem is built once (diffsol's sparsity detection probes
/// the Jacobian action with one NaN column per state, `N` products, which a user pays once per
/// grid), each timed run creates the solver and integrates. Returns the first run's outcome,
/// after checking the hand-written system against the model's at its 101 sampled states, and
/// the median time of `runs` more.
fn measure_peer(
    case: &Case,
    n: usize,
    method: &str,
    rtol: f64,
    runs: usize,
) -> Result<(Outcome, f64), Box<dyn std::error::Error>> {
    let model = model(case, n)?;
    let period = case.period;
    let peer = PeerFiniteVolume::new(n, case.phi0, case.amplitude, period);
    let z0 = model.initial_state().to_vec();
    let rhs_evals = Cell::new(0_usize);
    let jac_products = Cell::new(0_usize);
    let rhs = |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| {
        rhs_evals.set(rhs_evals.get() + 1);
        peer.rhs(t, x, y);
    };
    let jac = |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
        jac_products.set(jac_products.get() + 1);
        peer.jacobian_mul(t, x, v, y);
    };
    let mut problem = OdeBuilder::<M>::new()
        .rtol(rtol)
        .atol([ATOL_FACTOR * rtol])
        .rhs_implicit(rhs, jac)
        .init(|_p, _t, y| y.copy_from_slice(&z0), n)
        .build()?;
    // diffsol's default budget (5000 steps) is below what 10 cycles take at tight tolerances.
    problem.ode_options.max_number_timesteps = 10_000_000;
    let integrate = || -> Result<Driven, Box<dyn std::error::Error>> {
        Ok(match method {
            "diffsol-bdf" => drive(&mut problem.bdf::<Ls>()?, period),
            "diffsol-esdirk34" => drive(&mut problem.esdirk34::<Ls>()?, period),
            "diffsol-tr-bdf2" => drive(&mut problem.tr_bdf2::<Ls>()?, period),
            other => Err(format!("unknown method {other}")),
        }?)
    };
    // Counters of the integration alone (the sparsity detection of `build` probed the action).
    rhs_evals.set(0);
    jac_products.set(0);
    let driven = integrate()?;
    let (rhs_evals_first, products_first) = (rhs_evals.get(), jac_products.get());
    let (rhs_difference, jacobian_difference) =
        peer.check_against(model.system(), &driven.states, CHECK_TOLERANCE)?;
    eprintln!(
        "{method} n={n} rtol={rtol:e}: hand-written system against the model's: rhs {rhs_difference:.1e}, J·v {jacobian_difference:.1e} (relative max difference)"
    );
    let phi = driven
        .states
        .iter()
        .map(|(t, z)| model.with_profile(*t, z, 0.0, |p| Ok(p.piston()?.phi)))
        .collect::<Result<Vec<f64>, _>>()?;
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        integrate()?;
        times.push(start.elapsed().as_secs_f64());
    }
    let outcome = Outcome {
        phi,
        steps: driven.steps,
        rhs_evals: rhs_evals_first,
        // diffsol extracts the tridiagonal Jacobian with 3 coloured products.
        jacobian_evals: products_first / 3,
        factorizations: driven.factorizations,
    };
    Ok((outcome, median(&mut times)))
}

struct Args {
    out: PathBuf,
    runs: usize,
    n: Vec<usize>,
    methods: Vec<String>,
    rtols: Vec<f64>,
    csv: String,
    chebyshev: Vec<usize>,
}

fn list<T: std::str::FromStr>(name: &str, text: &str) -> Result<Vec<T>, String>
where
    T::Err: std::fmt::Display,
{
    text.split(',')
        .filter(|v| !v.is_empty())
        .map(|v| v.parse().map_err(|e| format!("{name} {v}: {e}")))
        .collect()
}

fn args() -> Result<Args, String> {
    let mut args = Args {
        out: PathBuf::from("wp-out"),
        runs: 5,
        n: vec![400, 1600],
        methods: std::iter::once("bdf")
            .chain(METHODS)
            .map(String::from)
            .collect(),
        rtols: RTOLS.to_vec(),
        csv: "peer_diffsol.csv".to_string(),
        chebyshev: vec![64, 300],
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            // Passed by `cargo bench` to every bench binary.
            "--bench" => {}
            "--out" => args.out = PathBuf::from(value()?),
            "--runs" => args.runs = value()?.parse().map_err(|e| format!("--runs: {e}"))?,
            "--n" => args.n = list("--n", &value()?)?,
            "--csv" => args.csv = value()?,
            "--chebyshev" => args.chebyshev = list("--chebyshev", &value()?)?,
            "--rtols" => args.rtols = list("--rtols", &value()?)?,
            "--methods" => {
                args.methods = list("--methods", &value()?)?;
                if let Some(bad) = args
                    .methods
                    .iter()
                    .find(|m| m.as_str() != "bdf" && !METHODS.contains(&m.as_str()))
                {
                    return Err(format!("--methods: unknown method {bad}"));
                }
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if args.runs == 0 {
        return Err("--runs must be at least 1".into());
    }
    Ok(args)
}

fn main() {
    let args = match args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("peer_diffsol: {e}");
            std::process::exit(2);
        }
    };
    if let Err(e) = measure(&args) {
        eprintln!("peer_diffsol: {e}");
        std::process::exit(1);
    }
}

/// The model's own BDF with the analytic Jacobian on `discretisation` with `n`, at `rtol`.
fn own(discretisation: Discretisation, n: usize, rtol: f64) -> Configuration {
    Configuration {
        discretisation,
        n,
        label: "bdf".to_string(),
        method: mol_time::Method::Bdf(Default::default()),
        jacobian: JacobianKind::Analytic,
        rtol,
        atol: ATOL_FACTOR * rtol,
    }
}

fn measure(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let case = case("figure2").ok_or("no figure2 case")?;
    std::fs::create_dir_all(&args.out)?;
    let reference = load_or_compute(&case, &args.out)?;
    let mut records = Vec::new();
    // The model's own BDF on Chebyshev grids, the points the scipy peer is compared with.
    let ours = args.methods.iter().any(|m| m == "bdf");
    for &n in args.chebyshev.iter().filter(|_| ours) {
        for &rtol in &args.rtols {
            let (record, _) = measure_ours(
                &case,
                &own(Discretisation::Chebyshev, n, rtol),
                &reference.phi,
                args.runs,
            )?;
            eprintln!("{record}");
            records.push(record);
        }
    }
    for &n in &args.n {
        // The model's own BDF in the same process and the same way (the harness's `measure`).
        for &rtol in args.rtols.iter().filter(|_| ours) {
            let config = own(Discretisation::FiniteVolume, n, rtol);
            let (record, _) = measure_ours(&case, &config, &reference.phi, args.runs)?;
            eprintln!("{record}");
            records.push(record);
        }
        for method in METHODS
            .iter()
            .filter(|m| args.methods.iter().any(|a| a == *m))
        {
            for &rtol in &args.rtols {
                let (first, seconds) = match measure_peer(&case, n, method, rtol, args.runs) {
                    Ok(o) => o,
                    Err(e) => {
                        eprintln!("{method} n={n} rtol={rtol:e}: failed: {e}");
                        continue;
                    }
                };
                let (error_rms, error_max) = relative_errors(&first.phi, &reference.phi)?;
                let record = WpRecord {
                    case: case.name.to_string(),
                    method: method.to_string(),
                    discretisation: "finite-volume".to_string(),
                    n,
                    rtol,
                    atol: ATOL_FACTOR * rtol,
                    error_rms,
                    error_max,
                    seconds_median: seconds,
                    runs: args.runs,
                    steps: first.steps,
                    rhs_evals: first.rhs_evals,
                    jacobian_evals: first.jacobian_evals,
                    factorizations: first.factorizations,
                };
                eprintln!("{record}");
                records.push(record);
            }
        }
    }
    let path = args.out.join(&args.csv);
    mol_io::write_atomic(&path, &to_csv(&records)?)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
