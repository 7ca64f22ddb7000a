//! Figure 2 of the paper (`example`): the response of a high-porosity layer (φ0 = 0.75) to
//! large (A = 0.2), moderately fast (T = 0.3π) loading over one periodic cycle.
//!
//! Panels (paper's caption): profiles of u_s/A, Δφ/Δφ^M, v_s/v_s*, v_f/v_f* against X at
//! phases 0, 0.1, …, 1 (dark → light); σ'/A against t at X = 0, 0.1, …, 1 (dark → light);
//! the phase portrait σ'(a, t)/A against a/A from rest to 20T, last cycle dotted black;
//! loading solid, unloading dashed ([`crate::common`]).
//!
//! Measurements (claim 1 of docs/figures.md, paper §4 ¶3):
//! - `piston_stress_lead`: phase of max a (½) minus the phase of max |σ'(a, t)|, in units of T
//!   (the paper: "about 0.15T");
//! - `wall_stress_lag`: phase of max |σ'(1, t)| minus ½ ("a similar amount");
//! - `piston_stress_lead_harmonic`, `wall_stress_lag_harmonic`: the same phase differences
//!   between the fundamental harmonics of −σ' and a (a definition insensitive to the shape of
//!   the non-sinusoidal stress);
//! - `loading_compression_fraction`, `unloading_tension_fraction`: the fraction of the loading
//!   half with σ'(a, t) < 0 and of the unloading half with σ'(a, t) > 0 ("compression during
//!   most of loading", "mild tension during much of unloading");
//! - `loop_area`: the area enclosed by the periodic σ'(a) – a loop, −∮ σ' da / A² (the piston
//!   work per cycle in the loop's normalised units), and `loop_fill`: that area over the area of
//!   the loop's bounding box (0 for a single curve, 1 for a rectangle);
//! - `dphi_piston_asymmetry`, `vf_piston_asymmetry`: |min| / max over the cycle of Δφ(a, t)
//!   and v_f(a, t) (the paper: minima "much larger in magnitude than their maximum values").

use crate::common::{
    asymmetry, displacement, extreme_phase, fluid_velocity, from_rest, harmonic_max_phase,
    loop_area, periodic, phase_difference, phases, porosity_change, portrait_panel,
    probe_positions, profile_panel, solid_velocity, stress, time_series_panel, Case,
    PORTRAIT_CYCLES,
};
use crate::model::{Figure, Measurement, Quality};
use crate::FigureError;

const NAME: &str = "example";

/// The case of figure 2.
pub fn case() -> Case {
    Case::paper(0.75, 0.2, 0.3)
}

/// Computes `example`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let case = case();
    let scales = case.scales(NAME)?;
    let probes = probe_positions();
    let (result, history) = rayon::join(
        || periodic(&case, quality, &probes, NAME),
        || from_rest(&case, quality, PORTRAIT_CYCLES, NAME),
    );
    let (result, history) = (result?, history?);
    let panels = vec![
        profile_panel("(a) u_s/A", "u_s/A", &result, &case, &scales, displacement),
        profile_panel(
            "(b) Δφ/Δφ^M",
            "Δφ/Δφ^M",
            &result,
            &case,
            &scales,
            porosity_change,
        ),
        profile_panel(
            "(c) v_s/v_s^*",
            "v_s/v_s^*",
            &result,
            &case,
            &scales,
            solid_velocity,
        ),
        profile_panel(
            "(d) v_f/v_f^*",
            "v_f/v_f^*",
            &result,
            &case,
            &scales,
            fluid_velocity,
        ),
        time_series_panel(
            "(e) σ'/A at X = 0 … 1",
            "σ'/A",
            &result,
            &case,
            &scales,
            &probes,
            stress,
        ),
        portrait_panel("(f) σ'(a, t) from rest to 20T", &history, &case),
    ];
    Ok(Figure {
        name: NAME,
        title: format!("Figure 2: {}", case.label()).replacen("φ0", "φ_0", 1),
        columns: 2,
        panels,
        table: None,
        measurements: measurements(&result, &case),
    })
}

fn measurements(result: &poroelastic::simulation::RunResult, case: &Case) -> Vec<Measurement> {
    let s = &result.samples;
    let piston: Vec<f64> = s.iter().map(|s| s.piston.sigma).collect();
    let wall: Vec<f64> = s.iter().map(|s| s.wall.sigma).collect();
    let abs = |v: &[f64]| v.iter().map(|x| x.abs()).collect::<Vec<_>>();
    let a: Vec<f64> = s.iter().map(|s| s.a).collect();
    let a_max = extreme_phase(&a, true);
    let lead = phase_difference(a_max, extreme_phase(&abs(&piston), true));
    let lag = phase_difference(extreme_phase(&abs(&wall), true), a_max);
    // The same by the fundamental harmonic: σ' is compressive (negative) when a is large, so
    // the phase of −σ' is compared with that of a.
    let neg = |v: &[f64]| v.iter().map(|x| -x).collect::<Vec<_>>();
    let a_h = harmonic_max_phase(&a);
    let lead_h = phase_difference(a_h, harmonic_max_phase(&neg(&piston)));
    let lag_h = phase_difference(harmonic_max_phase(&neg(&wall)), a_h);
    let phase = phases(result, case.period);
    // Interior samples of each half (the ends, where ȧ = 0, belong to neither).
    let fraction = |loading: bool, compressive: bool| {
        let inside: Vec<f64> = phase
            .iter()
            .zip(&piston)
            .filter(|(&p, _)| {
                if loading {
                    p > 0.0 && p < 0.5
                } else {
                    p > 0.5 && p < 1.0
                }
            })
            .map(|(_, &v)| v)
            .collect();
        let n = inside
            .iter()
            .filter(|&&v| if compressive { v < 0.0 } else { v > 0.0 })
            .count();
        n as f64 / inside.len().max(1) as f64
    };
    let amp2 = case.amplitude * case.amplitude;
    let loop_area = loop_area(result, case.amplitude);
    let span = |v: &[f64]| {
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let bbox = span(&a) * span(&piston) / amp2;
    let m = |name: &str, value: f64, description: &str| Measurement {
        name: name.into(),
        value,
        description: description.into(),
    };
    vec![
        m(
            "piston_stress_lead",
            lead,
            "phase of max a minus phase of max |σ'(a,t)|, fraction of T (paper: about 0.15)",
        ),
        m(
            "wall_stress_lag",
            lag,
            "phase of max |σ'(1,t)| minus phase of max a, fraction of T (paper: similar to the lead)",
        ),
        m(
            "piston_stress_lead_harmonic",
            lead_h,
            "the lead of the fundamental harmonic of −σ'(a,t) over that of a, fraction of T",
        ),
        m(
            "wall_stress_lag_harmonic",
            lag_h,
            "the lag of the fundamental harmonic of −σ'(1,t) behind that of a, fraction of T",
        ),
        m(
            "loading_compression_fraction",
            fraction(true, true),
            "fraction of the loading half with σ'(a,t) < 0",
        ),
        m(
            "unloading_tension_fraction",
            fraction(false, false),
            "fraction of the unloading half with σ'(a,t) > 0",
        ),
        m(
            "loop_area",
            loop_area,
            "area of the periodic σ'(a)–a loop, −∮σ' da / A²",
        ),
        m(
            "loop_fill",
            loop_area / bbox,
            "loop area over the area of its bounding box",
        ),
        m(
            "dphi_piston_asymmetry",
            asymmetry(s.iter().map(|s| s.piston.dphi)),
            "|min| / max of Δφ(a,t) over the cycle",
        ),
        m(
            "vf_piston_asymmetry",
            asymmetry(s.iter().map(|s| s.piston.v_f)),
            "|min| / max of v_f(a,t) over the cycle",
        ),
        m(
            "cycles_to_periodic",
            result.cycles as f64,
            "cycles integrated from rest to the periodic regime",
        ),
    ]
}
