//! Numbers the paper states in its text, read from the figures at Quality::Quick (beside the
//! claim tests): the largest local strain ∝ A/√T (§3.2, appendix B) and the Stokes-layer
//! amplitude ∝ T^{−1/2} (§3.4), both the cycle range of Δφ at the piston; "the maxima of Δφ
//! and σ' grow as T decreases" (figure 6).

use approx::abs_diff_eq;
use mol_core::metrics::log_log_slope;
use poro_figures::figures::build;
use poro_figures::model::Quality;
use poroelastic::analytic::LinearPoroelastic;
use poroelastic::Parameters;
use std::f64::consts::PI;

/// Cycle range of the periodic linear-poroelastic porosity at the piston (400 samples).
fn linear_piston_range(amplitude: f64, period: f64) -> f64 {
    let lpe = LinearPoroelastic::new(Parameters::new(0.75, amplitude, period).unwrap());
    let phi: Vec<f64> = (0..400)
        .map(|k| {
            lpe.periodic_porosity(0.0, period * k as f64 / 400.0)
                .unwrap()
        })
        .collect();
    let (lo, hi) = phi
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    hi - lo
}

#[test]
fn the_largest_local_strain_scales_like_a_over_root_t() {
    let figure = build("localisation-t", Quality::Quick).unwrap();
    let measured = figure
        .measurement("piston_dphi_range_slope_A=0.001")
        .unwrap();
    // Linear poroelasticity over the same periods (those of Quality::Quick with T ≤ 0.1π):
    // the piston range is A√(π/T) times a constant plus an O(A) term of the wall's
    // reflection and the mean strain, so the fitted slope lies between −1/2 (T → 0) and 0.
    let periods = [0.01 * PI, 0.03 * PI, 0.1 * PI];
    let ranges: Vec<f64> = periods
        .iter()
        .map(|&t| linear_piston_range(0.001, t))
        .collect();
    let linear = log_log_slope(&periods, &ranges).unwrap();
    println!("piston Δφ range ∝ T^s: measured s = {measured:.4} (A = 0.001), linear {linear:.4}");
    // At A = 0.001 the nonlinear terms are O(strain) = O(A√(π/T)) ≤ 0.01 relative, so the
    // slopes agree to 0.01; both are within 0.1 of the small-T limit −1/2.
    assert!(
        abs_diff_eq!(measured, linear, epsilon = 0.01),
        "{measured} against {linear}"
    );
    assert!(abs_diff_eq!(measured, -0.5, epsilon = 0.1), "{measured}");
    // A = 0.1: the same power within 0.15 (the strain reaches 0.1√(π/0.01π) = 1 at the
    // shortest period, so the nonlinear laws bend the slope).
    let large = figure.measurement("piston_dphi_range_slope_A=0.1").unwrap();
    println!("piston Δφ range ∝ T^s at A = 0.1: s = {large:.4}");
    assert!(abs_diff_eq!(large, -0.5, epsilon = 0.15), "{large}");
}

#[test]
fn the_piston_maxima_of_dphi_and_sigma_grow_as_t_decreases() {
    let figure = build("localisation-t", Quality::Quick).unwrap();
    for a in ["0.1", "0.001"] {
        let dphi = figure
            .measurement(&format!("piston_dphi_max_ratio_A={a}"))
            .unwrap();
        let sigma = figure
            .measurement(&format!("piston_sigma_max_ratio_A={a}"))
            .unwrap();
        println!("A = {a}: shortest over longest T, max Δφ/Δφ^M {dphi:.3}, max |σ'|/A {sigma:.3}");
        // Slow loading deforms the layer uniformly (Δφ/Δφ^M, |σ'|/A of order 1); fast loading
        // concentrates the same piston motion in a layer of width √(T/π) ≈ 0.1 at T = 0.01π,
        // so both maxima grow by a factor of several.
        assert!(dphi > 2.0, "Δφ maximum at A = {a}: {dphi}");
        assert!(sigma > 2.0, "σ' maximum at A = {a}: {sigma}");
    }
}

#[test]
fn the_cycles_to_the_periodic_regime_grow_like_one_over_t() {
    let figure = build("logar-lpe", Quality::Quick).unwrap();
    // From rest the transient decays like e^{−π² t} (appendix C), so the cycles to the
    // periodic tolerance are n ≈ c + K/(π²T): K = ln(ε0/δ) for the transient's initial
    // relative size ε0, c the first cycles before the slowest mode dominates. Release runs
    // at A = 0.02 (40, 16, 10, 6 cycles at T = 0.01π, 0.03π, 0.05π, 0.1π; 170 at 0.002π)
    // give K ≈ 11, c ≈ 4: the log–log slope is −1/(1 + cπ²T/K), −1 as T → 0 and, over the
    // quick fast range T = 0.01π–0.03π (π²T ≤ 0.93), between −1 and −1/(1 + 0.34) = −0.75.
    for a in ["0.02", "0.05"] {
        let slope = figure
            .measurement(&format!("cycles_slope_fast_A={a}"))
            .unwrap();
        println!("cycles from rest ∝ T^s at A = {a}: s = {slope:.3}");
        assert!((-1.0..=-0.75).contains(&slope), "A = {a}: {slope}");
    }
}

#[test]
fn raw_values_of_figure_8_grow_faster_than_the_amplitude() {
    let figure = build("different-a", Quality::Quick).unwrap();
    for field in ["dphi", "qf", "sigma"] {
        let ratio = figure
            .measurement(&format!("raw_range_ratio_{field}"))
            .unwrap();
        println!("figure 8, A = 0.2 over A = 0.01: raw {field} range × {ratio:.1}");
        // The normalised values are O(1) for every A (claim 5) and their ranges grow with A
        // (the asymmetry and the larger normalised minima of §4.2), so the raw ranges grow at
        // least like A: by more than the amplitude ratio 20.
        assert!(ratio > 20.0, "{field}: {ratio}");
    }
}

#[test]
fn the_default_resolution_stays_within_the_accuracy_target_of_the_papers_n_300() {
    // At Quality::Quick the reference of figure 15 is the paper's N = 300, so `rms_N=48_…`
    // is the deviation of the default degree (max(48, ⌈3.5/√T⌉) = 48 for T ≥ 0.0017π) from
    // it, over the first two cycles from rest. docs/model-defaults.md measures the default
    // within 1e-6 of a converged solution; N = 300 is converged to ~1e-10 (figure 15), so the
    // deviation is below 1e-6 too.
    let figure = build("convergence-nx", Quality::Quick).unwrap();
    for case in ["A=0.02_T=0.1π", "A=0.02_T=1π", "A=0.2_T=0.1π"] {
        let d = figure.measurement(&format!("rms_N=48_{case}")).unwrap();
        println!("default degree 48 against N = 300 at {case}: {d:.2e}");
        assert!(d < 1e-6, "{case}: {d}");
    }
}

/// Crossover of the power laws fitted to `(T, value)` over T/π ∈ [1, 10] and (0, 0.05].
fn crossover(points: &[(f64, f64)]) -> f64 {
    let line = |lo: f64, hi: f64| {
        let (x, y): (Vec<f64>, Vec<f64>) = points
            .iter()
            .filter(|(t, _)| (lo..=hi).contains(&(t / PI)))
            .map(|&(t, v)| (t.log10(), v.log10()))
            .unzip();
        let s = mol_core::metrics::least_squares_slope(&x, &y).unwrap();
        let n = x.len() as f64;
        (s, y.iter().sum::<f64>() / n - s * x.iter().sum::<f64>() / n)
    };
    let ((s1, c1), (s2, c2)) = (line(1.0, 10.0), line(0.0, 0.05));
    10f64.powf((c2 - c1) / (s1 - s2))
}

#[test]
fn the_slow_fast_threshold_of_figure_4_is_that_of_linear_theory() {
    use poroelastic::analytic::QuasiStatic;
    let figure = build("logar-qs", Quality::Quick).unwrap();
    let measured = figure.measurement("crossover_T_A=0.02").unwrap();
    // Linear poroelasticity against the quasi-static solution at the same A and the quick
    // periods, fitted the same way. The full model's difference to qs is the linear one up to
    // a relative O(ε), ε = A√(π/T) ≤ 0.2 at T = 0.01π (claim 2); a relative change δ of the
    // fast values moves the crossover by 10^(δ/(ln 10 · Δs)) with the slope difference
    // Δs ≈ 0.45, i.e. up to a factor 1.25 for δ = ε/2 (the mean over the fast range): within
    // a factor 1.3 of the linear crossover, and between the two fitted ranges.
    let linear: Vec<(f64, f64)> = [0.01, 0.03, 1.0, 3.0, 10.0]
        .iter()
        .map(|&tp| {
            let t = tp * PI;
            let params = Parameters::new(0.75, 0.02, t).unwrap();
            let lpe = LinearPoroelastic::new(params);
            let qs = QuasiStatic::from_parameters(params);
            let (a, b): (Vec<f64>, Vec<f64>) = (0..100)
                .map(|k| {
                    let s = t * k as f64 / 100.0;
                    (
                        lpe.periodic_porosity(0.0, s).unwrap(),
                        qs.uniform_porosity(s).unwrap(),
                    )
                })
                .unzip();
            (t, mol_core::metrics::rms_relative(&a, &b).unwrap())
        })
        .collect();
    let reference = crossover(&linear);
    println!(
        "slow/fast crossover of the difference to qs at A = 0.02: T = {measured:.3} \
         ({:.3}π); linear theory {reference:.3} ({:.3}π)",
        measured / PI,
        reference / PI
    );
    assert!(
        (measured / reference).ln().abs() < 1.3f64.ln(),
        "{measured} against {reference}"
    );
    assert!(
        (0.05 * PI..PI).contains(&measured),
        "{measured} outside the gap between the ranges"
    );
}
