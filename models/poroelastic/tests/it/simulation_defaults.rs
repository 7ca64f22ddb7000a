//! The default numerics of `poro run` (Chebyshev degree 48, BDF, rtol 1e-8, atol 1e-10,
//! periodic tolerance 1e-8) meet the requirement of docs/model-defaults.md, φ(a, t) within 1e-6 relative of the
//! converged solution, on the figure-2 case and on a fast-loading case (the full table is in
//! docs/model-defaults.md).

use crate::common::{piston_porosity, run_case, Numerics, PI};
use mol_core::metrics::rms_relative;

/// The CLI defaults (models/poro-cli/src/scenario.rs).
fn defaults() -> Numerics {
    Numerics::chebyshev(48, 1e-8, 1e-10, 1).until_periodic(1e-8)
}

/// The converged reference of docs/model-defaults.md: degree 128, rtol 1e-11, atol 1e-13, periodic to 1e-11.
fn converged() -> Numerics {
    Numerics::chebyshev(128, 1e-11, 1e-13, 1).until_periodic(1e-11)
}

/// RMS relative difference of φ(a, t) over the last cycle (101 samples).
fn default_error(phi0: f64, amplitude: f64, period: f64) -> f64 {
    let d = run_case(phi0, amplitude, period, defaults());
    let r = run_case(phi0, amplitude, period, converged());
    assert!(d.converged && r.converged);
    rms_relative(&piston_porosity(&d), &piston_porosity(&r)).unwrap()
}

/// Figure 2 (φ0 = 0.75, A = 0.2, T = 0.3π): measured 1.6e-10 (release build, the table);
/// the difference is the BDF error at rtol 1e-8 on a spatially converged solution. Bound:
/// the 1e-6 of docs/model-defaults.md.
#[test]
fn defaults_meet_1e_6_on_figure_2() {
    let e = default_error(0.75, 0.2, 0.3 * PI);
    eprintln!("figure 2: default vs converged {e:e}");
    assert!(e < 1e-6, "{e:e}");
}

/// Fast loading (φ0 = 0.75, A = 0.1, T = 0.03π, figure 5's first column): measured 9.9e-9,
/// dominated by the distance to the periodic state left by the periodic tolerance, ≈
/// δ/(1 − r) with r = e^{−π²DT} the per-cycle decay of the slowest mode. Bound 1e-6.
#[test]
fn defaults_meet_1e_6_on_fast_loading() {
    let e = default_error(0.75, 0.1, 0.03 * PI);
    eprintln!("T = 0.03π: default vs converged {e:e}");
    assert!(e < 1e-6, "{e:e}");
}

/// The one measured failure of the defaults, φ0 = 0.75, A = 0.02, T = 0.001π (default 7.6e-6
/// in the periodic regime, docs/model-defaults.md), is spatial, and the rule N ≥ 3.5/√T
/// (degree 64 here) fixes it. Checked on cycle 20 from rest with the same number of cycles in
/// every run, so that only the spatial and time errors are compared (the periodic regime takes
/// ~300 cycles here; the layer is already fully developed after a few cycles). Reference:
/// degree 128, rtol 1e-11. Measured: degree 48 1.1e-5, degree 64 6.6e-7 (the rest is the
/// rtol-1e-8 time error in this steep layer); bound the 1e-6 of docs/model-defaults.md.
#[test]
fn degree_rule_fixes_the_fastest_loading_case() {
    let (phi0, amplitude, period) = (0.75, 0.02, 0.001 * PI);
    let reference = piston_porosity(&run_case(
        phi0,
        amplitude,
        period,
        Numerics::chebyshev(128, 1e-11, 1e-13, 20),
    ));
    let error = |n: usize| {
        let r = run_case(
            phi0,
            amplitude,
            period,
            Numerics::chebyshev(n, 1e-8, 1e-10, 20),
        );
        rms_relative(&piston_porosity(&r), &reference).unwrap()
    };
    let (e48, e64) = (error(48), error(64));
    let rule = (3.5 / period.sqrt()).ceil();
    eprintln!("T = 0.001π, cycle 20: degree 48 {e48:e}, degree 64 {e64:e}; rule N ≥ {rule}");
    assert!(rule <= 64.0);
    assert!(e48 > 1e-6, "degree 48: {e48:e}");
    assert!(e64 < 1e-6, "degree 64: {e64:e}");
}
