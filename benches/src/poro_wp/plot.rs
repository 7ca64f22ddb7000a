//! The figures of the study, drawn by the `poro-figures` renderer (PNG, SVG and the plotted
//! curves as CSV):
//!
//! * `wp_<case>`: RMS relative error of φ(a, t) against the median time, log–log; panel (a) one
//!   curve per integrator (the Pareto front of its points over every discretisation and N),
//!   panel (b) one curve per discretisation family (front over every integrator); the overall
//!   front dashed in black and the paper-like set-up as single markers. Where the peers measured
//!   the case ([`super::peers`]), panel (c) draws them against the same overall front and our
//!   BDF timed in the peer runs' process: one curve per peer method (the Pareto front of its
//!   points over every discretisation and N), diffsol dotted, scipy dashed, the colour by
//!   method family (BDF blue, ESDIRK34 / LSODA magenta, TR-BDF2 / Radau grey).
//! * `wp_scaling`: time against N, seconds per step and cell against N (flat = O(N) per step),
//!   time against cycles, and time and cycles to the periodic regime against T.

use super::pareto::front;
use super::peers::PeerPoints;
use super::scaling::ScalingRow;
use crate::wp_csv::WpRecord;
use poro_figures::model::{Accent, Axis, Colour, Figure, LineStyle, Panel, Series};

fn name_of(case: &str) -> &'static str {
    match case {
        "figure2" => "wp_figure2",
        "fast" => "wp_fast",
        "slow" => "wp_slow",
        _ => "wp_other",
    }
}

fn curves(points: &[&WpRecord], key: impl Fn(&WpRecord) -> String) -> Vec<Series> {
    let mut keys: Vec<String> = Vec::new();
    for p in points {
        let k = key(p);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let count = keys.len().max(2) as f64 - 1.0;
    keys.iter()
        .enumerate()
        .map(|(i, k)| {
            let mine: Vec<WpRecord> = points
                .iter()
                .filter(|p| &key(p) == k)
                .map(|p| (*p).clone())
                .collect();
            let xy = front(&mine)
                .iter()
                .map(|r| (r.seconds_median, r.error_rms))
                .collect();
            Series::line(xy, Colour::Shade(0.85 * i as f64 / count))
                .labelled(k.clone())
                .with_markers()
        })
        .collect()
}

fn overall(points: &[&WpRecord]) -> Series {
    let all: Vec<WpRecord> = points.iter().map(|p| (*p).clone()).collect();
    let xy = front(&all)
        .iter()
        .map(|r| (r.seconds_median, r.error_rms))
        .collect();
    Series::line(xy, Colour::Black)
        .styled(LineStyle::Dashed)
        .labelled("front")
}

fn paper_series(paper: &[WpRecord]) -> Vec<Series> {
    paper
        .iter()
        .map(|p| {
            Series::line(
                vec![(p.seconds_median, p.error_rms)],
                Colour::Accent(Accent::Red),
            )
            .styled(LineStyle::None)
            .with_markers()
            .labelled(format!("{} N={}", p.method, p.n))
        })
        .collect()
}

/// Line style and colour of a peer method's curve: the solver by the style, the method
/// family by the colour.
fn peer_look(method: &str) -> (LineStyle, Colour) {
    let style = if method.starts_with("scipy-") {
        LineStyle::Dashed
    } else {
        LineStyle::Dotted
    };
    let colour = if method.ends_with("-bdf") {
        Accent::Blue
    } else if method.ends_with("-esdirk34") || method.ends_with("-lsoda") {
        Accent::Magenta
    } else {
        Accent::Grey
    };
    (style, Colour::Accent(colour))
}

/// One curve per peer method of `peers`: the front of its points, labelled by the method.
fn peer_series(peers: &[WpRecord]) -> Vec<Series> {
    let mut methods: Vec<&str> = Vec::new();
    for p in peers {
        if !methods.contains(&p.method.as_str()) {
            methods.push(&p.method);
        }
    }
    methods
        .iter()
        .map(|m| {
            let mine: Vec<WpRecord> = peers.iter().filter(|p| p.method == *m).cloned().collect();
            let xy = front(&mine)
                .iter()
                .map(|r| (r.seconds_median, r.error_rms))
                .collect();
            let (style, colour) = peer_look(m);
            Series::line(xy, colour)
                .styled(style)
                .with_markers()
                .labelled(*m)
        })
        .collect()
}

/// Panel (c): the peers' curves, our overall front `ours` and our BDF of the peer runs. The
/// time axis runs to 1000× the slowest point so that the legend (upper right) sits over empty
/// space rather than over the peers' points, the slowest of all.
fn peer_panel(ours: Series, own: &[WpRecord], peers: &[WpRecord]) -> Panel {
    let times = peers.iter().chain(own).map(|r| r.seconds_median);
    let (lo, hi) = ours
        .points
        .iter()
        .map(|p| p.0)
        .chain(times)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), t| {
            (lo.min(t), hi.max(t))
        });
    let own_xy = front(own)
        .iter()
        .map(|r| (r.seconds_median, r.error_rms))
        .collect();
    let mut series = vec![ours];
    if !own.is_empty() {
        series.push(
            Series::line(own_xy, Colour::Shade(0.0))
                .with_markers()
                .labelled("bdf (ours, peer run)"),
        );
    }
    series.extend(peer_series(peers));
    Panel {
        title: "(c) against the peers".to_string(),
        x: Axis::log("median time of 10 cycles [s]").with_range(lo / 2.0, hi * 1e3),
        y: Axis::log("RMS relative error of φ(a, t), 10th cycle"),
        series,
    }
}

/// The work-precision figure of `case` from the grid's `points`, the paper-like points and the
/// peer runs' points (only those of `case` are used; panel (c) only when there are peers).
pub fn case_figure(
    case: &str,
    points: &[WpRecord],
    paper: &[WpRecord],
    peer_runs: &PeerPoints,
) -> Figure {
    let mine: Vec<&WpRecord> = points
        .iter()
        .filter(|p| p.case == case && p.error_rms > 0.0)
        .collect();
    let paper: Vec<WpRecord> = paper.iter().filter(|p| p.case == case).cloned().collect();
    let of_case = |rows: &[WpRecord]| -> Vec<WpRecord> {
        rows.iter()
            .filter(|p| p.case == case && p.error_rms > 0.0)
            .cloned()
            .collect()
    };
    let (peers, own) = (of_case(&peer_runs.peers), of_case(&peer_runs.own));
    let axes = || {
        (
            Axis::log("median time of 10 cycles [s]"),
            Axis::log("RMS relative error of φ(a, t), 10th cycle"),
        )
    };
    let mut by_method = curves(&mine, |p| p.method.clone());
    by_method.push(overall(&mine));
    by_method.extend(paper_series(&paper));
    let mut by_disc = curves(&mine, |p| p.discretisation.clone());
    by_disc.push(overall(&mine));
    by_disc.extend(paper_series(&paper));
    let (x1, y1) = axes();
    let (x2, y2) = axes();
    let mut panels = vec![
        Panel {
            title: "(a) per integrator".to_string(),
            x: x1,
            y: y1,
            series: by_method,
        },
        Panel {
            title: "(b) per discretisation".to_string(),
            x: x2,
            y: y2,
            series: by_disc,
        },
    ];
    if !peers.is_empty() {
        panels.push(peer_panel(overall(&mine), &own, &peers));
    }
    Figure {
        name: name_of(case),
        title: format!("Work-precision, case {case} (10 cycles from rest)"),
        columns: 2,
        panels,
        table: None,
        measurements: Vec::new(),
    }
}

fn scaling_series(
    rows: &[ScalingRow],
    study: &str,
    disc: Option<&str>,
    y: impl Fn(&ScalingRow) -> f64,
    colour: Colour,
    label: &str,
) -> Series {
    let xy = rows
        .iter()
        .filter(|r| r.study == study && disc.is_none_or(|d| r.discretisation == d))
        .map(|r| (r.value, y(r)))
        .collect();
    Series::line(xy, colour).with_markers().labelled(label)
}

/// The scaling figure.
pub fn scaling_figure(rows: &[ScalingRow]) -> Figure {
    let per_step_n = |r: &ScalingRow| r.seconds_median / (r.steps as f64 * r.n as f64);
    let fv = Colour::Shade(0.0);
    let cheb = Colour::Shade(0.6);
    Figure {
        name: "wp_scaling",
        title: "Scaling of a run: N, cycles, T (BDF, figure-2 case unless stated)".to_string(),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) time against N (10 cycles, rtol 1e-6)".to_string(),
                x: Axis::log("N"),
                y: Axis::log("median time [s]"),
                series: vec![
                    scaling_series(
                        rows,
                        "n",
                        Some("finite-volume"),
                        |r| r.seconds_median,
                        fv,
                        "finite volume",
                    ),
                    scaling_series(
                        rows,
                        "n",
                        Some("chebyshev"),
                        |r| r.seconds_median,
                        cheb,
                        "Chebyshev",
                    ),
                ],
            },
            Panel {
                title: "(b) time per step and unknown".to_string(),
                x: Axis::log("N"),
                y: Axis::log("s / (step · N)"),
                series: vec![
                    scaling_series(
                        rows,
                        "n",
                        Some("finite-volume"),
                        per_step_n,
                        fv,
                        "finite volume",
                    ),
                    scaling_series(rows, "n", Some("chebyshev"), per_step_n, cheb, "Chebyshev"),
                ],
            },
            Panel {
                title: "(c) time against cycles (Chebyshev N = 32)".to_string(),
                x: Axis::log("cycles"),
                y: Axis::log("median time [s]"),
                series: vec![scaling_series(
                    rows,
                    "cycles",
                    None,
                    |r| r.seconds_median,
                    cheb,
                    "Chebyshev 32",
                )],
            },
            Panel {
                title: "(d) until periodic against T (A = 0.1, Chebyshev N = 48)".to_string(),
                x: Axis::log("T/π"),
                y: Axis::log("time [s] / cycles"),
                series: vec![
                    scaling_series(rows, "period", None, |r| r.seconds_median, cheb, "time [s]"),
                    scaling_series(rows, "period", None, |r| r.cycles as f64, fv, "cycles"),
                ],
            },
        ],
        table: None,
        measurements: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poro_wp::peers;
    use crate::wp_csv::{parse_csv, HEADER};

    #[test]
    fn a_peer_row_becomes_a_curve_labelled_by_its_method() {
        let ours = parse_csv(&format!(
            "{HEADER}\n\
             figure2,bdf,chebyshev,16,1e-7,1e-9,1.2e-9,2.7e-9,9.56e-3,5,1588,2849,35,84\n"
        ))
        .unwrap();
        let peer = peers::from_csv(&format!(
            "{HEADER}\n\
             figure2,scipy-lsoda,chebyshev,300,1e-8,1e-10,8.6e-10,1e-9,4.57,5,3506,5001,481,481\n"
        ))
        .unwrap();
        let fig = case_figure("figure2", &ours, &[], &peer);
        assert_eq!(fig.panels.len(), 3);
        let s: Vec<&Series> = fig.panels[2]
            .series
            .iter()
            .filter(|s| s.label.as_deref() == Some("scipy-lsoda"))
            .collect();
        assert_eq!(s.len(), 1);
        assert_eq!(s[0].points, vec![(4.57, 8.6e-10)]);
        assert_eq!(s[0].style, LineStyle::Dashed);
        // Peers of another case add no panel to this one.
        assert_eq!(case_figure("fast", &ours, &[], &peer).panels.len(), 2);
    }
}
