//! Dense output of every method: inside the last step it interpolates, outside it and into a
//! slice of the wrong length it is a typed error (never a panic, never a partly filled slice).

use mol_problems::{LinearDecay, ReferenceProblem};
use mol_time::{Method, Options, SolverError, Stepper};

#[test]
fn a_wrongly_sized_output_slice_is_a_typed_error() {
    let p = LinearDecay;
    let options = Options::with_tolerances(1e-8, 1e-10);
    for method in Method::registered() {
        let label = method.to_string();
        let mut stepper = method.build(&p, 0.0, &p.initial_state(), &options).unwrap();
        // Before the first step (the dense output is the initial state) and after one.
        for stepped in [false, true] {
            if stepped {
                stepper.step(&p, 1.0).unwrap();
            }
            let t = 0.5 * (stepper.t_previous() + stepper.t());
            for len in [0, 1, 3] {
                let mut out = vec![f64::NAN; len];
                assert_eq!(
                    stepper.interpolate(t, &mut out),
                    Err(SolverError::DenseOutputLength {
                        expected: 2,
                        found: len
                    }),
                    "{label}, after a step: {stepped}"
                );
                assert!(out.iter().all(|v| v.is_nan()), "{label}: slice written");
            }
            let mut out = [0.0; 2];
            stepper.interpolate(t, &mut out).unwrap();
        }
    }
}
