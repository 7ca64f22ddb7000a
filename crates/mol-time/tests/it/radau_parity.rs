//! Parity with Hairer & Wanner's RADAU5 on the example that ships with it (driver
//! `dr1_radau5.f`): van der Pol with ε = 1e-6, y(0) = (2, −0.66), t ∈ [0, 2],
//! rtol = atol = 1e-4, h₀ = 1e-6, analytic Jacobian, default parameters. RADAU5 reports
//!
//! ```text
//!     y(2) = (1.706163410178079, −0.8927971289301175)
//!     fcn = 2248  jac = 162  step = 280  accpt = 242  rejct = 8  dec = 253  sol = 668
//! ```
//!
//! (the values the russell_ode test suite checks its port against radau5.f with). RADAU5 always
//! applies its tolerance transformation, so the comparison enables `radau5_tolerances`.

use mol_problems::VanDerPol;
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{Options, Stepper};

#[test]
fn counters_match_radau5_on_its_van_der_pol_example() {
    let problem = VanDerPol::new(1e-6);
    let (rtol, atol) = (1e-4, 1e-4);
    let options = Options {
        initial_step: Some(1e-6),
        ..Options::with_tolerances(rtol, atol)
    };
    let radau = RadauOptions {
        radau5_tolerances: true,
        ..RadauOptions::default()
    };
    let mut solver = Radau5::new(&problem, 0.0, &[2.0, -0.66], &options, radau).unwrap();
    while solver.t() < 2.0 {
        solver.step(&problem, 2.0).unwrap();
    }
    let s = *solver.stats();
    println!("y = {:?}; {s}", solver.y());
    // Same algorithm, same constants: the step sequence follows RADAU5's closely. It is not
    // bit-identical (the end-of-interval logic and RADAU5's UROUND = 1e-16 differ, and the
    // differences propagate through the two relaxation jumps), so the counters are compared
    // within 5 %. Measured: 238 accepted, 8 rejected, 161 Jacobians, 248 decompositions,
    // 660 Newton iterations, 2219 f evaluations.
    let close =
        |ours: usize, radau5: usize| (ours as f64 - radau5 as f64).abs() <= 0.05 * radau5 as f64;
    assert!(close(s.accepted_steps, 242), "{s}");
    assert!(s.rejected_steps.abs_diff(8) <= 2, "{s}");
    assert!(close(s.jacobian_evals, 162), "{s}");
    // One RADAU5 decomposition (`dec`) is one real plus one complex LU here.
    assert!(close(s.lu_factorisations / 2, 253), "{s}");
    // RADAU5's `sol` counts the Newton iterations' linear solves, one per iteration.
    assert!(close(s.newton_iterations, 668), "{s}");
    assert!(close(s.rhs_evals, 2248), "{s}");
    // The two solutions agree within the requested tolerance (measured: 0.05 in the units of
    // atol + rtol|y|); both are ≈ 5e-6 away from the exact value 1.7061677321704.
    let reference = [1.706_163_410_178_079, -0.892_797_128_930_117_5];
    let scaled = mol_problems::scaled_error(solver.y(), &reference, rtol, atol);
    assert!(scaled < 1.0, "scaled difference {scaled}");
}
