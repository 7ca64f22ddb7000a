//! The generated systems under both integrators and both Jacobian sources: the same solution,
//! and the declared structure used by the time layer (a coloured finite-difference Jacobian of
//! a finite-volume system costs 3 evaluations of f, not n).

use crate::common::{max_diff, Burgers};
use mol_core::OdeSystem;
use mol_space::{
    AnyDiscretisation, Chebyshev, Discretisation, FiniteVolume, JacobianSource, MethodOfLines,
};
use mol_time::bdf::{Bdf, BdfOptions};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{solve, Options, OutputSpec, Solution, Stepper};

fn burgers() -> Burgers {
    Burgers {
        nu: 0.05,
        alpha: 0.5,
        c: 0.5,
        x0: 0.3,
    }
}

fn integrate<S: OdeSystem, St: Stepper>(sys: &S, mut stepper: St) -> Solution {
    solve(&mut stepper, sys, 0.6, &OutputSpec::at(vec![0.6])).unwrap()
}

#[test]
fn integrators_and_jacobian_sources_agree() {
    // Burgers front to t = 0.6 at tol 1e-9. Every (integrator, Jacobian source) pair must give
    // the same final field to within the integration error: measured 8e-16 between the two
    // Jacobian sources under Radau5 and 1.5e-9 between Radau5 and BDF; bound 1e-8 (ten times
    // the tolerance), far below the spatial FV error of 5e-5 that these runs share.
    let b = burgers();
    let discs: Vec<AnyDiscretisation> = vec![
        FiniteVolume::uniform(100).unwrap().into(),
        Chebyshev::new(40).unwrap().into(),
    ];
    for disc in discs {
        let n = disc.len();
        let name = disc.name();
        let mut finals = Vec::new();
        for source in [JacobianSource::Analytic, JacobianSource::FiniteDifference] {
            let sys = MethodOfLines::new(burgers(), disc.clone()).with_jacobian(source);
            let y0 = sys.initial_state(0.0, |x| b.exact(x, 0.0)).unwrap();
            let options = Options::with_tolerances(1e-9, 1e-9);
            let radau = Radau5::new(&sys, 0.0, &y0, &options, RadauOptions::default()).unwrap();
            let bdf = Bdf::new(&sys, 0.0, &y0, &options, BdfOptions::default()).unwrap();
            for sol in [integrate(&sys, radau), integrate(&sys, bdf)] {
                let s = sol.stats;
                if source == JacobianSource::FiniteDifference {
                    // Coloured differences: 3 colours for the tridiagonal FV Jacobian, n for
                    // the dense Chebyshev one. (Radau5 counts exactly 3; BDF's counters give
                    // 3.67, so allow one extra evaluation per Jacobian; uncoloured would be
                    // n = 100.)
                    let per = s.jacobian_rhs_evals as f64 / s.jacobian_evals as f64;
                    let colours = if name == "finite-volume" {
                        3.0
                    } else {
                        n as f64
                    };
                    println!("{name}: {per:.2} evaluations of f per Jacobian");
                    assert!(
                        per <= colours + 1.0,
                        "{name}: {per} evaluations per Jacobian"
                    );
                } else {
                    assert_eq!(
                        s.jacobian_rhs_evals, 0,
                        "{name}: analytic Jacobian not used"
                    );
                }
                finals.push(sys.field(0.6, &sol.y[0]));
            }
        }
        for f in &finals[1..] {
            let d = max_diff(f, &finals[0]);
            println!("{name}: difference to Radau5/analytic {d:.2e}");
            assert!(d <= 1e-8, "{name}: {d}");
        }
    }
}
