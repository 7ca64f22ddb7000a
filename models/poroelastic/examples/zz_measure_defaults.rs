//! Throwaway: default numerics against a converged run (deleted after measuring).
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::simulation::{run, Formulation, Grid, Outputs, RunResult, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};
use std::f64::consts::PI;

fn go(p: Parameters, n: usize, rtol: f64, atol: f64, ptol: f64) -> Result<RunResult, String> {
    let c = StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0())
        .map_err(|e| e.to_string())?;
    let s = RunSettings {
        parameters: p,
        formulation: Formulation::Eulerian,
        grid: Grid::Chebyshev(n),
        method: Method::from_name("bdf").map_err(|e| e.to_string())?,
        options: Options::with_tolerances(rtol, atol),
        stop: CycleStop::Periodic {
            tolerance: ptol,
            max_cycles: 200_000,
        },
        samples: 101,
        outputs: Outputs {
            profiles: false,
            ..Outputs::default()
        },
    };
    run(c, p.loading(), &s).map_err(|e| e.to_string())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (dn, dr, da, dp) = (
        env("DN", 48.0) as usize,
        env("DR", 1e-8),
        env("DA", 1e-10),
        env("DP", 1e-8),
    );
    let (rn, rr, ra, rp) = (
        env("RN", 128.0) as usize,
        env("RR", 1e-11),
        env("RA", 1e-13),
        env("RP", 1e-11),
    );
    let phis: Vec<f64> = args[1].split(',').map(|v| v.parse().unwrap()).collect();
    let amps: Vec<f64> = args[2].split(',').map(|v| v.parse().unwrap()).collect();
    let ts: Vec<f64> = args[3].split(',').map(|v| v.parse().unwrap()).collect();
    for &tp in &ts {
        for &phi0 in &phis {
            for &a in &amps {
                if a >= phi0 {
                    continue;
                }
                let p = Parameters::new(phi0, a, tp * PI).unwrap();
                let d = go(p, dn, dr, da, dp);
                let r = go(p, rn, rr, ra, rp);
                match (d, r) {
                    (Ok(d), Ok(r)) => {
                        let (mut s2, mut mx) = (0.0, 0.0f64);
                        for (x, y) in d.samples.iter().zip(&r.samples) {
                            let e = (x.piston.phi - y.piston.phi) / y.piston.phi;
                            s2 += e * e;
                            mx = mx.max(e.abs());
                        }
                        let rms = (s2 / d.samples.len() as f64).sqrt();
                        println!("{phi0}\t{a}\t{tp}\t{rms:.2e}\t{mx:.2e}\tcyc {} {}\tpr {:.1e} {:.1e}\twall {:.2} {:.2}\tsteps {}",
                            d.cycles, r.cycles, d.periodic_rms, r.periodic_rms, d.wall_seconds, r.wall_seconds, d.stats.accepted_steps);
                    }
                    (d, r) => println!("{phi0}\t{a}\t{tp}\tERR {:?} {:?}", d.err(), r.err()),
                }
            }
        }
    }
}
