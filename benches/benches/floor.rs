//! The per-step floor of the poroelastic model: the irreducible work of one implicit step.
//!
//! ```text
//! cargo bench -p mol-benches --bench floor              # criterion micro-benches
//! cargo bench -p mol-benches --bench floor -- --report  # full runs against the floor
//! ```
//!
//! **Kernels** (criterion, group `floor/<discretisation>-<N>`), on the figure-2 system
//! (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky / Kozeny–Carman, Eulerian form, the model's
//! `poroelastic::simulation::model::Model`) at a representative state (the BDF solution at
//! t = T/4, where the piston moves fastest): `rhs` (`OdeSystem::rhs`), `jacobian`
//! (`OdeSystem::jacobian`, analytic: tridiagonal for finite volumes, `−D diag(G_u) −
//! D diag(G_{u_ξ}) D` for Chebyshev), `factor` (`mol_linalg::IterationMatrix::factor` of
//! `E = c·I − J`: band LU resp. dense LU) and `solve` (`solve_in_place`), for finite volumes
//! N ∈ {100, 400, 1600} and Chebyshev N ∈ {32, 64, 300}.
//!
//! **Report** (`--report`): the full run of `poroelastic::simulation::run` (BDF, rtol 1e-8,
//! atol 1e-10, 10 cycles from rest, 101 piston samples of the last cycle, no profiles) per
//! configuration, median of 5; its time per accepted step against the floor
//!
//! ```text
//!     floor/step = (f·t_rhs + J·t_jac + LU·t_factor + newton·t_solve) / steps,
//! ```
//!
//! with the run's own counters (`f` all evaluations of the right-hand side, `J` Jacobians, `LU`
//! factorisations, `newton` Newton iterations, one solve each) and kernel times measured in the
//! same process (median of 7 batches of ≥ 20 ms each). The ratio time/floor is the overhead of
//! everything else: the integrator's bookkeeping (predictor, error norm, step-size selection,
//! dense output at the samples), the cycle driver and the post-processing.

use criterion::{BenchmarkId, Criterion};
use mol_core::{Matrix, OdeSystem};
use mol_linalg::IterationMatrix;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options, Stats, Stepper};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunSettings};
use poroelastic::{CosineLoading, Parameters, StandardConstitutive};
use std::hint::black_box;
use std::time::Instant;

type PoroModel = Model<
    poroelastic::constitutive::ElasticityLaw,
    poroelastic::constitutive::PermeabilityLaw,
    CosineLoading,
>;

/// The discretisations and resolutions of the floor.
const GRIDS: [Grid; 6] = [
    Grid::FiniteVolume(100),
    Grid::FiniteVolume(400),
    Grid::FiniteVolume(1600),
    Grid::Chebyshev(32),
    Grid::Chebyshev(64),
    Grid::Chebyshev(300),
];

/// `c = 1/(h β)` of the factorised matrix: a typical BDF step of 1e-3 at rtol 1e-8 (the cost of
/// the factorisation does not depend on it).
const C: f64 = 1e3;

fn label(grid: &Grid) -> String {
    match grid {
        Grid::FiniteVolume(n) => format!("finite-volume-{n}"),
        Grid::FiniteVolumeClustered(n, _) => format!("finite-volume-clustered-{n}"),
        Grid::Chebyshev(n) => format!("chebyshev-{n}"),
    }
}

fn model(grid: &Grid) -> PoroModel {
    let p = Parameters::figure2();
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0()).expect("laws");
    Model::new(constitutive, p.loading(), Formulation::Eulerian, grid).expect("model")
}

/// The model, a representative time and state (BDF at rtol 1e-6 to t = T/4).
fn state(grid: &Grid) -> (PoroModel, f64, Vec<f64>) {
    let model = model(grid);
    let t = 0.25 * Parameters::figure2().period();
    let options = model.options(&Options::with_tolerances(1e-6, 1e-8));
    let sys = model.system();
    let mut stepper = Method::from_name("bdf")
        .expect("bdf")
        .build(sys, 0.0, model.initial_state(), &options)
        .expect("stepper");
    while stepper.t() < t {
        stepper.step(sys, t).expect("step");
    }
    let y = stepper.y().to_vec();
    (model, t, y)
}

/// The four kernels on one system, each a closure run repeatedly.
struct Kernels {
    model: PoroModel,
    t: f64,
    y: Vec<f64>,
    f: Vec<f64>,
    jac: Matrix,
    lu: IterationMatrix<f64>,
    b: Vec<f64>,
}

impl Kernels {
    fn new(grid: &Grid) -> Self {
        let (model, t, y) = state(grid);
        let sys = model.system();
        let n = sys.dim();
        let mut jac = Matrix::zeros(n, &sys.jacobian_structure());
        sys.jacobian(t, &y, &mut jac)
            .expect("analytic Jacobian")
            .expect("state accepted");
        let mut lu = IterationMatrix::new(n, &sys.jacobian_structure());
        lu.factor(C, sys.mass(), &jac).expect("factor");
        Self {
            model,
            t,
            y,
            f: vec![0.0; n],
            jac,
            lu,
            b: vec![1.0; n],
        }
    }

    fn rhs(&mut self) {
        let sys = self.model.system();
        sys.rhs(self.t, black_box(&self.y), &mut self.f)
            .expect("rhs");
    }

    fn jacobian(&mut self) {
        let sys = self.model.system();
        self.jac.set_zero();
        let _ = sys.jacobian(self.t, black_box(&self.y), &mut self.jac);
    }

    fn factor(&mut self) {
        let sys = self.model.system();
        self.lu
            .factor(C, sys.mass(), black_box(&self.jac))
            .expect("factor");
    }

    fn solve(&mut self) {
        self.lu
            .solve_in_place(black_box(&mut self.b))
            .expect("solve");
        // Keep the right-hand side O(1) so that repeated solves stay in normal numbers.
        let scale = 1.0 / self.b.iter().fold(1e-300f64, |m, v| m.max(v.abs()));
        self.b.iter_mut().for_each(|v| *v *= scale);
    }
}

fn kernels(c: &mut Criterion) {
    for grid in GRIDS {
        let mut group = c.benchmark_group(format!("floor/{}", label(&grid)));
        let mut k = Kernels::new(&grid);
        group.bench_function(BenchmarkId::from_parameter("rhs"), |b| b.iter(|| k.rhs()));
        group.bench_function(BenchmarkId::from_parameter("jacobian"), |b| {
            b.iter(|| k.jacobian())
        });
        group.bench_function(BenchmarkId::from_parameter("factor"), |b| {
            b.iter(|| k.factor())
        });
        group.bench_function(BenchmarkId::from_parameter("solve"), |b| {
            b.iter(|| k.solve())
        });
        group.finish();
    }
}

/// Median seconds per call of `op` over 7 batches of at least 20 ms.
fn time_per_call(mut op: impl FnMut()) -> f64 {
    let mut reps = 1usize;
    loop {
        let start = Instant::now();
        for _ in 0..reps {
            op();
        }
        if start.elapsed().as_secs_f64() >= 0.02 {
            break;
        }
        reps *= 2;
    }
    let mut batches: Vec<f64> = (0..7)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..reps {
                op();
            }
            start.elapsed().as_secs_f64() / reps as f64
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    batches[3]
}

/// One full run (BDF, rtol 1e-8, 10 cycles): seconds and counters.
fn full_run(grid: &Grid) -> (f64, Stats) {
    let p = Parameters::figure2();
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0()).expect("laws");
    let settings = RunSettings {
        parameters: p,
        formulation: Formulation::Eulerian,
        drainage: Drainage::Piston,
        grid: *grid,
        method: Method::from_name("bdf").expect("bdf"),
        options: Options::with_tolerances(1e-8, 1e-10),
        stop: CycleStop::Fixed(10),
        samples: 101,
        outputs: Outputs {
            profiles: false,
            profile_points: 2,
            probes: Vec::new(),
        },
        periodic: Default::default(),
        max_seconds: None,
    };
    let start = Instant::now();
    let result = run(constitutive, p.loading(), &settings).expect("run");
    (start.elapsed().as_secs_f64(), result.stats)
}

fn report() {
    println!("| discretisation | N | steps | f/step | J/step | LU/step | Newton/step | t_rhs [µs] | t_jac [µs] | t_factor [µs] | t_solve [µs] | floor/step [µs] | run/step [µs] | run/floor |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for grid in GRIDS {
        let mut k = Kernels::new(&grid);
        let t_rhs = time_per_call(|| k.rhs());
        let t_jac = time_per_call(|| k.jacobian());
        let t_factor = time_per_call(|| k.factor());
        let t_solve = time_per_call(|| k.solve());
        let mut times = Vec::new();
        let mut stats = Stats::default();
        for _ in 0..5 {
            let (seconds, s) = full_run(&grid);
            times.push(seconds);
            stats = s;
        }
        times.sort_by(f64::total_cmp);
        let seconds = times[2];
        let steps = stats.accepted_steps as f64;
        let per = |count: usize| count as f64 / steps;
        let floor = per(stats.total_rhs_evals()) * t_rhs
            + per(stats.jacobian_evals) * t_jac
            + per(stats.lu_factorisations) * t_factor
            + per(stats.newton_iterations) * t_solve;
        let run_step = seconds / steps;
        let (name, n) = match grid {
            Grid::FiniteVolume(n) | Grid::FiniteVolumeClustered(n, _) => ("finite-volume", n),
            Grid::Chebyshev(n) => ("chebyshev", n),
        };
        println!(
            "| {name} | {n} | {} | {:.2} | {:.3} | {:.3} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
            stats.accepted_steps,
            per(stats.total_rhs_evals()),
            per(stats.jacobian_evals),
            per(stats.lu_factorisations),
            per(stats.newton_iterations),
            t_rhs * 1e6,
            t_jac * 1e6,
            t_factor * 1e6,
            t_solve * 1e6,
            floor * 1e6,
            run_step * 1e6,
            run_step / floor,
        );
    }
}

fn main() {
    if std::env::args().any(|a| a == "--report") {
        report();
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    kernels(&mut c);
    c.final_summary();
}
