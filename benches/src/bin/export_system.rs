//! Exports the figure-2 semi-discrete system for the scipy peer (`benches/peers/`).
//!
//! ```text
//! cargo run --release -p mol-benches --bin export_system -- --out DIR --grid finite-volume:1600 --grid chebyshev:300
//! ```
//!
//! For each grid, `DIR/system_<discretisation>_<n>.json`: the case (φ0, A, T), the grid (finite
//! volumes: faces, centres, volumes; Chebyshev: points, quadrature weights and the first
//! differentiation matrix `D` on [0, 1], row-major — the very matrices the Rust operator
//! multiplies), the initial state `z0` of the integrated system (Eulerian form in conserved
//! variables `hφ`, shifted by the exact total), and check points: at a few times and states
//! (the BDF solution at rtol 1e-6 at t = k T/8, perturbed by a deterministic pseudo-random
//! relative noise of 1e-3) the right-hand side `f(t, z)` of `OdeSystem::rhs` and the piston
//! porosity φ(a, t) of the model's post-processing, so that the numpy implementation can be
//! checked entry by entry before it is timed.

use mol_core::OdeSystem;
use mol_space::AnyDiscretisation;
use mol_time::{Method, Options, Stepper};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::{Parameters, StandardConstitutive};
use std::fmt::Write as _;
use std::path::PathBuf;

fn list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:e}")).collect();
    format!("[{}]", items.join(","))
}

fn parse_grid(text: &str) -> Result<Grid, String> {
    let (kind, n) = text
        .split_once(':')
        .ok_or(format!("--grid {text}: expected KIND:N"))?;
    let n: usize = n.parse().map_err(|e| format!("--grid {text}: {e}"))?;
    match kind {
        "finite-volume" => Ok(Grid::FiniteVolume(n)),
        "chebyshev" => Ok(Grid::Chebyshev(n)),
        _ => Err(format!("--grid {text}: KIND is finite-volume or chebyshev")),
    }
}

/// A deterministic pseudo-random number in [−1, 1) (a 64-bit LCG, Knuth's constants).
fn noise(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

fn export(grid: &Grid) -> Result<(String, String), Box<dyn std::error::Error>> {
    let p = Parameters::figure2();
    let constitutive = StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0())?;
    let model = Model::new(constitutive, p.loading(), Formulation::Eulerian, grid)?;
    let sys = model.system();
    let mut json = String::from("{");
    write!(
        json,
        "\"phi0\":{:e},\"amplitude\":{:e},\"period\":{:e},",
        p.phi0(),
        p.amplitude(),
        p.period()
    )?;
    let name = match sys.discretisation() {
        AnyDiscretisation::FiniteVolume(fv) => {
            let g = fv.grid();
            write!(
                json,
                "\"discretisation\":\"finite-volume\",\"n\":{},\"faces\":{},\"centres\":{},\"volumes\":{},",
                g.cells(),
                list(g.faces()),
                list(g.centres()),
                list(g.volumes())
            )?;
            format!("finite-volume_{}", g.cells())
        }
        AnyDiscretisation::Chebyshev(c) => {
            let d = c.d1();
            let rows: Vec<String> = (0..d.nrows())
                .map(|i| list(&(0..d.ncols()).map(|j| d[(i, j)]).collect::<Vec<f64>>()))
                .collect();
            write!(
                json,
                "\"discretisation\":\"chebyshev\",\"n\":{},\"points\":{},\"weights\":{},\"d1\":[{}],",
                c.degree(),
                list(c.points()),
                list(c.quadrature_weights()),
                rows.join(",")
            )?;
            format!("chebyshev_{}", c.degree())
        }
    };
    write!(json, "\"z0\":{},\"checks\":[", list(model.initial_state()))?;
    let options = model.options(&Options::with_tolerances(1e-6, 1e-8));
    let mut stepper = Method::from_name("bdf")?.build(sys, 0.0, model.initial_state(), &options)?;
    let mut seed = 12345u64;
    let mut checks = Vec::new();
    for k in 1..=8 {
        let t = k as f64 * p.period() / 8.0;
        while stepper.t() < t {
            stepper.step(sys, t)?;
        }
        let mut z = stepper.y().to_vec();
        // Relative noise on the deviation z (of size ~the field's variation).
        let scale = z.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-3);
        z.iter_mut()
            .for_each(|v| *v += 1e-3 * scale * noise(&mut seed));
        let mut f = vec![0.0; z.len()];
        sys.rhs(t, &z, &mut f)?;
        let phi = model.with_profile(t, &z, 0.0, |pr| Ok(pr.piston()?.phi))?;
        checks.push(format!(
            "{{\"t\":{t:e},\"z\":{},\"f\":{},\"phi_piston\":{phi:e}}}",
            list(&z),
            list(&f)
        ));
    }
    json.push_str(&checks.join(","));
    json.push_str("]}\n");
    Ok((name, json))
}

fn main() {
    let mut out = PathBuf::from("wp-out");
    let mut grids = Vec::new();
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let value = it.next();
        let parsed = match (a.as_str(), value) {
            ("--out", Some(v)) => {
                out = PathBuf::from(v);
                Ok(())
            }
            ("--grid", Some(v)) => parse_grid(&v).map(|g| grids.push(g)),
            (other, _) => Err(format!("unknown or incomplete argument {other}")),
        };
        if let Err(e) = parsed {
            eprintln!("export_system: {e}");
            std::process::exit(2);
        }
    }
    if grids.is_empty() {
        grids = vec![Grid::FiniteVolume(1600), Grid::Chebyshev(300)];
    }
    let result = (|| -> Result<(), Box<dyn std::error::Error>> {
        std::fs::create_dir_all(&out)?;
        for grid in &grids {
            let (name, json) = export(grid)?;
            let path = out.join(format!("system_{name}.json"));
            mol_io::write_atomic(&path, json.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        Ok(())
    })();
    if let Err(e) = result {
        eprintln!("export_system: {e}");
        std::process::exit(1);
    }
}
