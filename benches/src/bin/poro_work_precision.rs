//! `poro-work-precision`: the work-precision study of the poroelastic model.
//!
//! ```text
//! cargo run --release -p mol-benches --bin poro-work-precision -- [--quick] --out DIR
//!     [--cases figure2,fast,slow] [--write-front FILE] [--paper] [--scaling] [--no-grid]
//!     [--peers PEERS_DIR]
//! ```
//!
//! Writes `DIR/work_precision.csv` (schema `mol_benches::wp_csv`), `DIR/reference_<case>.csv`
//! (cached references), `DIR/front_<case>.csv`, and with `--paper` the paper-like set-up's
//! point (Chebyshev N = 300, BDF with a finite-difference dense Jacobian, rtol 1e-8) in
//! `DIR/paper.csv`; `--write-front FILE` writes the Pareto fronts of the configurations `poro
//! run` can express, for `poro run --target-error` (models/poro-cli/data/front.csv);
//! `--scaling` the scaling study (`DIR/scaling.csv`). Without `--quick` the full grid of the
//! issue, sampled by the rules of `mol_benches::poro_wp::configurations`. `--no-grid` measures
//! nothing but redraws from the CSVs already in DIR. Every run ends by drawing the figures
//! (`DIR/wp_<case>.{png,svg,csv}`, `DIR/wp_scaling.*`) and writing the Markdown tables of
//! `docs/benchmarks.md` to `DIR/report.md`. `--peers PEERS_DIR` adds the peer solvers' points
//! (`PEERS_DIR/peer_*.csv`, `mol_benches::poro_wp::peers`) to the figures and tables; with
//! `--no-grid` that replots the saved results with the peers without measuring anything.
//!
//! It is a binary of the benches crate rather than a `poro bench` subcommand: the harness
//! needs the bench-only pieces (the method list with every SDIRK tableau, the finite-difference
//! wrapper, the CSV schema shared with the peer solvers) and runs for minutes to hours, which
//! does not belong in the user's binary; `poro run --target-error` uses its output as data.

use mol_benches::poro_wp::cases::{case, Case, CASES};
use mol_benches::poro_wp::configurations::Plan;
use mol_benches::poro_wp::{
    front_file, grid, paper, pareto, peers, plot, reference, report, scaling,
};
use mol_benches::wp_csv::{parse_csv, to_csv, WpRecord};
use std::path::Path;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

struct Args {
    quick: bool,
    out: PathBuf,
    cases: Vec<Case>,
    write_front: Option<PathBuf>,
    paper: bool,
    scaling: bool,
    grid: bool,
    peers: Option<PathBuf>,
}

fn parse() -> Result<Args, String> {
    let mut args = Args {
        quick: false,
        out: PathBuf::from("wp-out"),
        cases: CASES.to_vec(),
        write_front: None,
        paper: false,
        scaling: false,
        grid: true,
        peers: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        match a.as_str() {
            "--quick" => args.quick = true,
            "--out" => args.out = PathBuf::from(value("--out")?),
            "--write-front" => args.write_front = Some(PathBuf::from(value("--write-front")?)),
            "--paper" => args.paper = true,
            "--scaling" => args.scaling = true,
            "--no-grid" => args.grid = false,
            "--peers" => args.peers = Some(PathBuf::from(value("--peers")?)),
            "--cases" => {
                args.cases = value("--cases")?
                    .split(',')
                    .map(|n| case(n).ok_or(format!("unknown case `{n}` (figure2, fast, slow)")))
                    .collect::<Result<_, _>>()?
            }
            other => return Err(format!("unknown option `{other}`")),
        }
    }
    Ok(args)
}

fn run(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::create_dir_all(&args.out)?;
    let plan = if args.quick {
        Plan::quick()
    } else {
        Plan::full()
    };
    let start = Instant::now();
    let peer_points = match &args.peers {
        Some(dir) => peers::read_dir(dir)?,
        None => peers::PeerPoints::default(),
    };
    // Without measuring (`--no-grid`), the points of an earlier run in DIR are redrawn.
    let mut all: Vec<WpRecord> = if args.grid {
        Vec::new()
    } else {
        read_points(&args.out.join("work_precision.csv"))?
    };
    let mut paper_points: Vec<WpRecord> = if args.paper {
        Vec::new()
    } else {
        read_points(&args.out.join("paper.csv"))?
    };
    for c in &args.cases {
        let r = reference::load_or_compute(c, &args.out)?;
        eprintln!(
            "{}: reference ({:.1} s); cross-check rms {:.2e} max {:.2e}",
            c.name, r.seconds, r.cross_rms, r.cross_max
        );
        if args.grid {
            let points = grid::walk(c, &plan, &r.phi, |p| match p {
                Ok(p) => eprintln!(
                    "  {} {} n={} {} rtol={:e}: rms {:.2e} max {:.2e} {:.4} s, {} steps",
                    p.case,
                    p.discretisation,
                    p.n,
                    p.method,
                    p.rtol,
                    p.error_rms,
                    p.error_max,
                    p.seconds_median,
                    p.steps
                ),
                Err(e) => eprintln!("  failed: {e}"),
            });
            let front = pareto::front(&points);
            mol_io::write_atomic(
                &args.out.join(format!("front_{}.csv", c.name)),
                &to_csv(&front)?,
            )?;
            all.extend(points);
            mol_io::write_atomic(&args.out.join("work_precision.csv"), &to_csv(&all)?)?;
        }
        if args.paper && c.name == "figure2" {
            let points = paper::measure_points(c, &r.phi)?;
            for p in &points {
                eprintln!(
                    "  paper-like {} n={} rtol={:e}: rms {:.2e} {:.3} s",
                    p.method, p.n, p.rtol, p.error_rms, p.seconds_median
                );
            }
            mol_io::write_atomic(&args.out.join("paper.csv"), &to_csv(&points)?)?;
            paper_points.extend(points);
        }
        eprintln!("{}: done at {:.0} s", c.name, start.elapsed().as_secs_f64());
    }
    if let Some(path) = &args.write_front {
        mol_io::write_atomic(path, &front_file::render(&all)?)?;
    }
    let scaling_path = args.out.join("scaling.csv");
    let rows = if args.scaling {
        let rows = scaling::measure(args.quick, |line| eprintln!("  {line}"))?;
        mol_io::write_atomic(&scaling_path, &scaling::to_csv(&rows)?)?;
        rows
    } else {
        std::fs::read_to_string(&scaling_path)
            .ok()
            .and_then(|t| scaling::parse_csv(&t))
            .unwrap_or_default()
    };
    let mut md = String::new();
    for c in &args.cases {
        if all.iter().any(|p| p.case == c.name) {
            poro_figures::write_figure(
                &plot::case_figure(c.name, &all, &paper_points, &peer_points),
                &args.out,
            )?;
            md.push_str(&report::case_tables(
                c.name,
                &all,
                &paper_points,
                &peer_points,
            ));
        }
    }
    if !rows.is_empty() {
        poro_figures::write_figure(&plot::scaling_figure(&rows), &args.out)?;
    }
    mol_io::write_atomic(&args.out.join("report.md"), md.as_bytes())?;
    eprintln!("total {:.0} s", start.elapsed().as_secs_f64());
    Ok(())
}

/// The points of a CSV written earlier (none if the file is missing).
fn read_points(path: &Path) -> Result<Vec<WpRecord>, Box<dyn std::error::Error>> {
    match std::fs::read_to_string(path) {
        Ok(text) => Ok(parse_csv(&text)?),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
        Err(e) => Err(e.into()),
    }
}

fn main() -> ExitCode {
    let args = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("poro-work-precision: {e}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("poro-work-precision: {e}");
            ExitCode::from(1)
        }
    }
}
