//! Peer: diffsol's BDF and ESDIRK solvers on the identical finite-volume system.
//!
//! ```text
//! cargo bench -p mol-benches --bench peer_diffsol -- [--out DIR] [--runs K] [--n N,N]
//!     [--methods bdf,diffsol-bdf,diffsol-esdirk34,diffsol-tr-bdf2] [--rtols 1e-6,1e-7,1e-8,1e-9]
//!     [--csv NAME] [--chebyshev N,N]
//! ```
//!
//! The system is the model's own (`poroelastic::simulation::model::Model`: Eulerian form in
//! conserved variables on uniform finite volumes, integrated in the deviation from the exact
//! total), wrapped in diffsol's closure API (`OdeBuilder::rhs_implicit`): the right-hand side is
//! `OdeSystem::rhs`, and the Jacobian action `J(x)·v` multiplies the model's analytic band
//! Jacobian (`OdeSystem::jacobian`, assembled once per state and cached, so diffsol's coloured
//! extraction of the tridiagonal matrix, 3 products, costs one assembly). diffsol detects the
//! tridiagonal pattern itself and factorises with its sparse LU (`FaerSparseMat`,
//! `FaerSparseLU`). Each run is the figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky /
//! Kozeny–Carman) for 10 cycles from rest with a stop at every cycle end, φ(a, t) at the 101
//! phases of the 10th cycle by diffsol's dense output, compared with the work-precision
//! harness's reference (Chebyshev 128, Radau IIA at rtol 1e-12; read from `DIR/reference_figure2.csv`
//! or computed there). `atol = 1e-2·rtol` as in the harness. Timing: median of `--runs`
//! (default 5) complete runs, each building model and problem from scratch.
//!
//! Output: `DIR/peer_diffsol.csv` (or `--csv NAME`) in the shared work-precision schema (`mol_benches::wp_csv`),
//! methods `diffsol-bdf`, `diffsol-esdirk34`, `diffsol-tr-bdf2`, and the model's own `bdf`
//! measured in the same process by the harness's `poro_wp::timing::measure`, so that the ratios
//! come from one run (default N = 400 and 1600, rtol 1e-6 … 1e-9), and the model's BDF on the
//! Chebyshev grids the scipy peer also solves (`--chebyshev`, default degrees 64 and 300). `rhs_evals` counts calls of
//! the right-hand side, `jacobian_evals` analytic assemblies, `factorizations` diffsol's
//! linear-solver set-ups.

use diffsol::{
    FaerSparseLU, FaerSparseMat, OdeBuilder, OdeEquationsImplicit, OdeSolverMethod,
    OdeSolverStopReason, Vector,
};
use mol_benches::poro_wp::cases::{case, Case, CYCLES, SAMPLES};
use mol_benches::poro_wp::configurations::{
    Configuration, Discretisation, JacobianKind, ATOL_FACTOR,
};
use mol_benches::poro_wp::reference::load_or_compute;
use mol_benches::poro_wp::runner::relative_errors;
use mol_benches::poro_wp::timing::{measure as measure_ours, median};
use mol_benches::wp_csv::{to_csv, WpRecord};
use mol_core::{Matrix, OdeSystem};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::{CosineLoading, StandardConstitutive};
use std::cell::{Cell, RefCell};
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

/// The Jacobian of the last state asked for, and the counters.
struct Shared {
    jac: RefCell<(f64, Vec<f64>, Matrix)>,
    rhs_evals: Cell<usize>,
    assemblies: Cell<usize>,
}

/// The counters and φ(a, t) of one run.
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

fn run_once(
    case: &Case,
    n: usize,
    method: &str,
    rtol: f64,
) -> Result<Outcome, Box<dyn std::error::Error>> {
    let model = model(case, n)?;
    let period = case.period;
    let sys = model.system();
    let z0 = model.initial_state().to_vec();
    let shared = Shared {
        jac: RefCell::new((
            f64::NAN,
            vec![f64::NAN; n],
            Matrix::zeros(n, &sys.jacobian_structure()),
        )),
        rhs_evals: Cell::new(0),
        assemblies: Cell::new(0),
    };
    let rhs = |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| {
        shared.rhs_evals.set(shared.rhs_evals.get() + 1);
        // A refused state becomes NaN, which fails diffsol's Newton iteration: the step shrinks.
        if sys.rhs(t, x, y).is_err() {
            y.iter_mut().for_each(|v| *v = f64::NAN);
        }
    };
    let jac = |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
        let mut cache = shared.jac.borrow_mut();
        let (ct, cx, m) = &mut *cache;
        if *ct != t || cx.as_slice() != x {
            shared.assemblies.set(shared.assemblies.get() + 1);
            m.set_zero();
            if let Some(Ok(())) = sys.jacobian(t, x, m) {
                *ct = t;
                cx.copy_from_slice(x);
            } else {
                *ct = f64::NAN;
                y.iter_mut().for_each(|v| *v = f64::NAN);
                return;
            }
        }
        m.mul_vec(v, y);
    };
    let mut problem = OdeBuilder::<M>::new()
        .rtol(rtol)
        .atol([ATOL_FACTOR * rtol])
        .rhs_implicit(rhs, jac)
        .init(|_p, _t, y| y.copy_from_slice(&z0), n)
        .build()?;
    // diffsol's default budget (5000 steps) is below what 10 cycles take at tight tolerances.
    problem.ode_options.max_number_timesteps = 10_000_000;
    // The sparsity detection of `build` probes the Jacobian action; only the integration counts.
    shared.rhs_evals.set(0);
    shared.assemblies.set(0);
    let driven = match method {
        "diffsol-bdf" => drive(&mut problem.bdf::<Ls>()?, period),
        "diffsol-esdirk34" => drive(&mut problem.esdirk34::<Ls>()?, period),
        "diffsol-tr-bdf2" => drive(&mut problem.tr_bdf2::<Ls>()?, period),
        other => Err(format!("unknown method {other}")),
    }?;
    let phi = driven
        .states
        .iter()
        .map(|(t, z)| model.with_profile(*t, z, 0.0, |p| Ok(p.piston()?.phi)))
        .collect::<Result<Vec<f64>, _>>()?;
    Ok(Outcome {
        phi,
        steps: driven.steps,
        rhs_evals: shared.rhs_evals.get(),
        jacobian_evals: shared.assemblies.get(),
        factorizations: driven.factorizations,
    })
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
                let first = match run_once(&case, n, method, rtol) {
                    Ok(o) => o,
                    Err(e) => {
                        eprintln!("{method} n={n} rtol={rtol:e}: failed: {e}");
                        continue;
                    }
                };
                let (error_rms, error_max) = relative_errors(&first.phi, &reference.phi)?;
                let mut times = Vec::with_capacity(args.runs);
                for _ in 0..args.runs {
                    let start = Instant::now();
                    run_once(&case, n, method, rtol)?;
                    times.push(start.elapsed().as_secs_f64());
                }
                let record = WpRecord {
                    case: case.name.to_string(),
                    method: method.to_string(),
                    discretisation: "finite-volume".to_string(),
                    n,
                    rtol,
                    atol: ATOL_FACTOR * rtol,
                    error_rms,
                    error_max,
                    seconds_median: median(&mut times),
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
