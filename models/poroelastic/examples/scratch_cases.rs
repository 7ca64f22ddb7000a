use poroelastic::simulation::*;
use poroelastic::*;
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args[1].as_str();
    let cases: Vec<(f64, f64)> = args[2..]
        .iter()
        .map(|s| {
            let v: Vec<f64> = s.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect();
    for (a, tpi) in cases {
        let t = tpi * std::f64::consts::PI;
        let p = Parameters::new(0.75, a, t).unwrap();
        let c = StandardConstitutive::from_names("hencky", "kozeny-carman", 0.75).unwrap();
        let mut s = RunSettings::recommended(p);
        s.outputs.profiles = false;
        let start = Instant::now();
        match mode {
            "rest" | "ramp" => {
                let n: usize = if mode == "ramp" {
                    std::env::var("RAMP").unwrap().parse().unwrap()
                } else {
                    0
                };
                if let Ok(m) = std::env::var("PER") {
                    s.periodic = if m == "shoot" {
                        PeriodicMethod::Shooting
                    } else {
                        PeriodicMethod::Transient
                    };
                }
                let l = Ramped::over_cycles(p.loading(), n);
                match run(c, l, &s) {
                    Ok(r) => {
                        let pm = r.samples.iter().map(|x| x.piston.phi).fold(1.0, f64::min);
                        println!(
                            "{mode} A={a} T={tpi}pi ok cycles={} conv={} phimin={pm:.4} {:.2}s",
                            r.cycles,
                            r.converged,
                            start.elapsed().as_secs_f64()
                        );
                    }
                    Err(e) => println!(
                        "{mode} A={a} T={tpi}pi FAIL {:.2}s {}",
                        start.elapsed().as_secs_f64(),
                        e
                    ),
                }
            }
            _ => {
                let first: f64 = std::env::var("FIRST")
                    .map(|x| x.parse().unwrap())
                    .unwrap_or(a / 4.0);
                let cs = ContinuationSettings::starting_at(first);
                match continue_in_amplitude(c, &s, a, &cs) {
                    Ok(k) => {
                        for st in &k.steps {
                            eprintln!("  step A={:.5} phimin={:?}", st.amplitude, st.phi_min);
                        }
                        let pm = k
                            .result
                            .samples
                            .iter()
                            .map(|x| x.piston.phi)
                            .fold(1.0, f64::min);
                        println!("cont A={a} T={tpi}pi reached={} target={} failed_above={:?} phimin={pm:.4} integrations={} steps={} {:.2}s", k.reached, k.reached_target(), k.failed_above, k.period_integrations, k.steps.len(), start.elapsed().as_secs_f64());
                    }
                    Err(e) => println!("cont A={a} T={tpi}pi ERR {e}"),
                }
            }
        }
    }
}
