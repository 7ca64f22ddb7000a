//! Time-dependent PDEs with exact solutions, each on both discretisations (integrated with
//! Radau5 from mol-time), and the two discretisations compared with each other.
//!
//! Tolerances: the time integration runs at rtol = atol = 1e-10; the measured global time
//! error is 1e-11 – 5e-11, so Chebyshev (spatially converged) errors are bounded by 1e-9.
//! Finite-volume errors are checked through their second-order behaviour (the error ratio
//! between n and 2n cells), and the two discretisations must agree to within the FV error.

use crate::common::{
    max_diff, radau, Barenblatt, Burgers, CompressedLayer, Heat, HeatFlux, MovingHeat, Stokes,
};
use mol_space::{
    AnyDiscretisation, BoundaryKind, Chebyshev, ChebyshevBoundary, ConservationLaw, Discretisation,
    FaceMean, FiniteVolume, MethodOfLines, Side, StateForm,
};

/// Runs `law` on `disc` from `u(x, 0) = exact(x, 0)`; returns the max error at each output time
/// and the final field at the nodes.
fn run<L, F>(
    law: L,
    disc: AnyDiscretisation,
    exact: F,
    times: &[f64],
    tol: f64,
) -> (Vec<f64>, Vec<f64>)
where
    L: ConservationLaw,
    F: Fn(f64, f64) -> f64,
{
    let sys = MethodOfLines::new(law, disc);
    let y0 = sys.initial_state(0.0, |x| exact(x, 0.0)).unwrap();
    let sol = radau(&sys, &y0, times, tol);
    let mut errors = Vec::new();
    let mut last = Vec::new();
    for (t, y) in sol.t.iter().zip(&sol.y) {
        let u = sys.field(*t, y);
        let ex: Vec<f64> = sys.positions(*t).iter().map(|&x| exact(x, *t)).collect();
        errors.push(max_diff(&u, &ex));
        last = u;
    }
    (errors, last)
}

fn worst(e: &[f64]) -> f64 {
    e.iter().copied().fold(0.0, f64::max)
}

/// FV on `cells`, Chebyshev of degree `degree`: returns (FV errors at n and 2n, Chebyshev error,
/// Chebyshev − FV difference at the FV centres at the final time).
fn compare<L, F>(
    make: impl Fn() -> L,
    exact: F,
    cells: usize,
    degree: usize,
    times: &[f64],
) -> (f64, f64, f64, f64)
where
    L: ConservationLaw,
    F: Fn(f64, f64) -> f64 + Copy,
{
    let tol = 1e-10;
    let (fv1, u_fv) = run(
        make(),
        FiniteVolume::uniform(cells).unwrap().into(),
        exact,
        times,
        tol,
    );
    let (fv2, _) = run(
        make(),
        FiniteVolume::uniform(2 * cells).unwrap().into(),
        exact,
        times,
        tol,
    );
    let cheb = Chebyshev::new(degree).unwrap();
    let (ch, u_ch) = run(make(), cheb.clone().into(), exact, times, tol);
    let fv = FiniteVolume::uniform(cells).unwrap();
    let at_centres: Vec<f64> = fv
        .nodes()
        .iter()
        .map(|&x| cheb.interpolate(&u_ch, x))
        .collect();
    (
        worst(&fv1),
        worst(&fv2),
        worst(&ch),
        max_diff(&at_centres, &u_fv),
    )
}

/// The shared assertions: FV second order (error ratio 4 ± 0.6 between n and 2n, i.e. order
/// 1.8–2.2 over a time-dependent run), Chebyshev below `cheb_bound`, and the two agreeing to
/// within the FV error (≤ 1.5 × the FV error, the Chebyshev error being negligible).
fn check(name: &str, (fv1, fv2, ch, diff): (f64, f64, f64, f64), cheb_bound: f64) {
    let ratio = fv1 / fv2;
    println!("{name}: FV {fv1:.3e} -> {fv2:.3e} (ratio {ratio:.2}), Chebyshev {ch:.3e}, |Cheb − FV| {diff:.3e}");
    assert!((3.4..=4.6).contains(&ratio), "{name}: ratio {ratio}");
    assert!(ch <= cheb_bound, "{name}: Chebyshev {ch}");
    assert!(
        diff <= 1.5 * fv1,
        "{name}: difference {diff} vs FV error {fv1}"
    );
}

#[test]
fn heat_equation_matches_its_fourier_series() {
    // u(x, 0) = x(1 − x), zero Dirichlet data. FV error ≈ Δ²|u_xx|/… ≈ 1e-6 at 100 cells.
    // Chebyshev N = 24 resolves e^{−π²t} sin(πx) + … below the time error (measured 5e-11).
    let r = compare(|| Heat, Heat::exact, 100, 24, &[0.02, 0.05, 0.1]);
    check("heat", r, 1e-9);
}

#[test]
fn stokes_second_problem_matches_the_periodic_solution() {
    // ν = 1, ω = 50: k = 5, boundary layer e^{−5x}; one period 2π/ω. Left: oscillating
    // Dirichlet value; right: the exact flux.
    let make = || Stokes {
        nu: 1.0,
        omega: 50.0,
        right: BoundaryKind::Flux,
    };
    let s = make();
    let exact = move |x: f64, t: f64| s.exact(x, t);
    let period = 2.0 * std::f64::consts::PI / 50.0;
    let times: Vec<f64> = (1..=4).map(|k| k as f64 * period / 4.0).collect();
    let r = compare(make, exact, 100, 32, &times);
    check("stokes", r, 1e-9);
}

#[test]
fn burgers_front_matches_cole_hopf() {
    // ν = 0.05, front u = 1 → 0 of width 2ν/α = 0.2 moving at c = 0.5 from x0 = 0.3 to 0.6.
    // Cell Péclet number |u| Δ / ν ≤ 0.2 at 100 cells (central advection is fine).
    // Chebyshev N = 48: tanh has poles at distance πν/α ≈ 0.31 from the real axis; measured
    // error 2.5e-11, at the time-integration level.
    let make = || Burgers {
        nu: 0.05,
        alpha: 0.5,
        c: 0.5,
        x0: 0.3,
    };
    let b = make();
    let exact = move |x: f64, t: f64| b.exact(x, t);
    let times = [0.2, 0.4, 0.6];
    let r = compare(make, exact, 100, 48, &times);
    check("burgers", r, 1e-9);
    // The same on grids clustered towards the right end (β = 1.5, cells 5.6× finer there):
    // still second order, measured ratio 4.0.
    let errors: Vec<f64> = [100, 200]
        .iter()
        .map(|&n| {
            let fv = FiniteVolume::clustered(n, Side::Right, 1.5).unwrap();
            worst(&run(make(), fv.into(), exact, &times, 1e-10).0)
        })
        .collect();
    let ratio = errors[0] / errors[1];
    println!(
        "burgers clustered: FV {:.3e} -> {:.3e} (ratio {ratio:.2})",
        errors[0], errors[1]
    );
    assert!((3.4..=4.6).contains(&ratio), "clustered ratio {ratio}");
}

#[test]
fn uniformly_compressed_layer_stays_uniform() {
    // The exact solution u0 (1 − a(0))/(1 − a(t)) is spatially uniform, so the spatial
    // discretisation is exact and only the time integration error (≲ 1e-8 at tol 1e-10)
    // remains (measured ≤ 2e-11 in primitive form, ≤ 1.2e-14 in conserved form, where h u is
    // constant), for both discretisations and both state forms. Moving piston a(t) = 0.2 sin²(πt).
    let u0 = 0.5;
    let times = [0.25, 0.5, 1.0, 1.5];
    let discs: Vec<AnyDiscretisation> = vec![
        FiniteVolume::uniform(40).unwrap().into(),
        FiniteVolume::clustered(40, Side::Left, 2.0).unwrap().into(),
        Chebyshev::new(16).unwrap().into(),
        Chebyshev::new(16)
            .unwrap()
            .with_boundary(ChebyshevBoundary::Algebraic)
            .into(),
    ];
    for disc in discs {
        for form in [StateForm::Primitive, StateForm::Conserved] {
            let law = CompressedLayer {
                amplitude: 0.2,
                period: 1.0,
            };
            let name = disc.name();
            let sys = MethodOfLines::new(law, disc.clone()).with_state_form(form);
            let y0 = sys.initial_state(0.0, |_| u0).unwrap();
            let sol = radau(&sys, &y0, &times, 1e-10);
            let mut err = 0.0f64;
            for (t, y) in sol.t.iter().zip(&sol.y) {
                let exact = u0 / sys.law().domain(*t).width();
                err = err.max(
                    sys.field(*t, y)
                        .iter()
                        .map(|v| (v - exact).abs())
                        .fold(0.0, f64::max),
                );
            }
            println!("compressed layer, {name} {form:?}: {err:.2e}");
            assert!(err <= 1e-9, "{name} {form:?}: {err}");
        }
    }
}

#[test]
fn heat_with_flux_conditions_on_chebyshev_both_ways() {
    // u = e^{−π²t} cos(πx) + x²/2 + t, G(0) = 0, G(1) = −1. Both boundary treatments reach the
    // time-integration level at N = 24 (measured 1.5e-11 and 1.0e-11); FV second order.
    let times = [0.1, 0.3];
    for mode in [ChebyshevBoundary::Substituted, ChebyshevBoundary::Algebraic] {
        let (e, _) = run(
            HeatFlux,
            Chebyshev::new(24).unwrap().with_boundary(mode).into(),
            HeatFlux::exact,
            &times,
            1e-10,
        );
        println!("heat/flux Chebyshev {mode:?}: {:.2e}", worst(&e));
        assert!(worst(&e) <= 1e-9, "{mode:?}");
    }
    let r = compare(|| HeatFlux, HeatFlux::exact, 100, 24, &times);
    check("heat/flux", r, 1e-9);
}

#[test]
fn heat_on_a_moving_domain_matches_the_exact_solution() {
    // Both ends move (a = 0.1 sin 2t, b = 1 + 0.3t), a flux condition through the moving left
    // end and a Dirichlet right end; the map's advective term and h(t) are exercised with a
    // non-uniform solution. Same checks as the fixed-domain problems, in both state forms.
    let times = [0.1, 0.2, 0.4];
    for form in [StateForm::Primitive, StateForm::Conserved] {
        let errors: Vec<f64> = [
            AnyDiscretisation::from(FiniteVolume::uniform(50).unwrap()),
            FiniteVolume::uniform(100).unwrap().into(),
            Chebyshev::new(24).unwrap().into(),
        ]
        .into_iter()
        .map(|disc| {
            let sys = MethodOfLines::new(MovingHeat, disc).with_state_form(form);
            let y0 = sys
                .initial_state(0.0, |x| MovingHeat::exact(x, 0.0))
                .unwrap();
            let sol = radau(&sys, &y0, &times, 1e-10);
            sol.t
                .iter()
                .zip(&sol.y)
                .map(|(t, y)| {
                    let ex: Vec<f64> = sys
                        .positions(*t)
                        .iter()
                        .map(|&x| MovingHeat::exact(x, *t))
                        .collect();
                    max_diff(&sys.field(*t, y), &ex)
                })
                .fold(0.0, f64::max)
        })
        .collect();
        let ratio = errors[0] / errors[1];
        println!(
            "moving heat {form:?}: FV {:.3e} -> {:.3e} (ratio {ratio:.2}), Chebyshev {:.3e}",
            errors[0], errors[1], errors[2]
        );
        assert!((3.4..=4.6).contains(&ratio), "{form:?}: ratio {ratio}");
        assert!(errors[2] <= 1e-9, "{form:?}: Chebyshev {}", errors[2]);
    }
}

#[test]
fn porous_medium_equation_matches_barenblatt() {
    // u_t = (u²)_xx on [−1, 1], Barenblatt profile with C = 0.02 from τ = 0.1 to τ = 1.1 (front
    // from x = 0.23 to 0.51, never reaching the walls). The solution is only Lipschitz at the
    // front, so the FV L1 error converges at a rate between 1 and 2: measured 5.0e-5, 1.8e-5,
    // 4.1e-6, 1.9e-6 over 50 … 400 cells (factor 26); bound: a factor 10. The cell total is
    // conserved to round-off (1e-12 relative). The harmonic face mean *freezes the front*
    // (D = 0 in the empty neighbour makes the face diffusivity zero): its L1 error stays at
    // 0.9e-2 – 1.0e-2 under refinement, which this test pins as a documented pitfall. Chebyshev N = 64,
    // on a non-smooth solution, reaches 1.1e-4 in max norm (bound 3e-4).
    let law = || Barenblatt { c: 0.02, t0: 0.1 };
    let b = law();
    let fv_errors = |mean: FaceMean| -> Vec<f64> {
        [50usize, 100, 200, 400]
            .iter()
            .map(|&n| {
                let fv = FiniteVolume::uniform(n).unwrap().with_face_mean(mean);
                let sys = MethodOfLines::new(law(), fv);
                let y0 = sys.initial_state(0.0, |x| b.exact(x, 0.0)).unwrap();
                let sol = radau(&sys, &y0, &[1.0], 1e-8);
                let y = &sol.y[0];
                let m0 = sys.total(0.0, &y0);
                assert!((sys.total(1.0, y) - m0).abs() <= 1e-12 * m0);
                let h = 2.0 / n as f64;
                sys.positions(1.0)
                    .iter()
                    .zip(y)
                    .map(|(&x, v)| h * (v - b.exact(x, 1.0)).abs())
                    .sum()
            })
            .collect()
    };
    let arithmetic = fv_errors(FaceMean::Arithmetic);
    let harmonic = fv_errors(FaceMean::Harmonic);
    println!("Barenblatt FV L1, arithmetic {arithmetic:?}, harmonic {harmonic:?}");
    assert!(arithmetic[3] <= arithmetic[0] / 10.0, "{arithmetic:?}");
    assert!(harmonic.iter().all(|&e| e > 5e-3), "{harmonic:?}");
    assert!(harmonic[3] >= harmonic[0] / 2.0, "{harmonic:?}");
    let sys = MethodOfLines::new(law(), Chebyshev::new(64).unwrap());
    let y0 = sys.initial_state(0.0, |x| b.exact(x, 0.0)).unwrap();
    let sol = radau(&sys, &y0, &[1.0], 1e-8);
    let ex: Vec<f64> = sys
        .positions(1.0)
        .iter()
        .map(|&x| b.exact(x, 1.0))
        .collect();
    let e = max_diff(&sol.y[0], &ex);
    println!("Barenblatt Chebyshev N = 64: {e:.2e}");
    assert!(e <= 3e-4, "{e}");
}
