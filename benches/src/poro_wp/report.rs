//! The Markdown tables of `docs/benchmarks.md`, from the measured points: per case the Pareto
//! front, the cheapest configuration at each error level `1e-3 … 1e-12`, and the comparison
//! with the paper's set-up (time to reach its error 3.5e-7, and whether 1e-8 is reached).

use super::pareto::{cheapest_at, front, time_to_reach};
use super::peers::{is_peer, PeerPoints};
use crate::wp_csv::WpRecord;
use std::fmt::Write;

/// The paper's RMS relative error of φ(a, t) on the figure-2 case (Chebyshev 300, ode15s, 1e-8).
pub const PAPER_ERROR: f64 = 3.5e-7;
/// The paper's time for the 10 cycles, on its machine.
pub const PAPER_SECONDS: f64 = 13.0;

fn config(r: &WpRecord) -> String {
    format!(
        "{} N={} {} rtol={:.0e}",
        r.discretisation, r.n, r.method, r.rtol
    )
}

/// Who measured a point: `ours`, or the peer solver (`diffsol`, `scipy`).
fn source(r: &WpRecord) -> &str {
    if is_peer(&r.method) {
        r.method.split('-').next().unwrap_or("peer")
    } else {
        "ours"
    }
}

/// The Markdown of one case. The Pareto front is that of our points and the peers' points of
/// the case together (column `source`); the cheapest configuration per error level and the
/// comparison with the paper are ours alone; the peers' own fronts follow in a table of their
/// own (`peer_table`).
pub fn case_tables(
    case: &str,
    points: &[WpRecord],
    paper: &[WpRecord],
    peer_runs: &PeerPoints,
) -> String {
    let of_case = |rows: &[WpRecord]| -> Vec<WpRecord> {
        rows.iter().filter(|p| p.case == case).cloned().collect()
    };
    let mine = of_case(points);
    let theirs = of_case(&peer_runs.peers);
    let f = front(&mine);
    let together: Vec<WpRecord> = mine.iter().chain(&theirs).cloned().collect();
    let shown = front(&together);
    let mut s = String::new();
    if theirs.is_empty() {
        let _ = writeln!(
            s,
            "\n#### Case `{case}`: Pareto front ({} points measured, {} on the front)\n",
            mine.len(),
            f.len()
        );
    } else {
        let _ = writeln!(
            s,
            "\n#### Case `{case}`: Pareto front with the peers ({} points measured + {} peer points, {} on the front, {} of them peers)\n",
            mine.len(),
            theirs.len(),
            shown.len(),
            shown.iter().filter(|r| is_peer(&r.method)).count()
        );
    }
    // The `source` column only where there are peers to tell apart.
    let (head, rule) = if theirs.is_empty() {
        ("", "")
    } else {
        (" source |", "---|")
    };
    let _ = writeln!(s, "| time [ms] | RMS error | max error | discretisation | N | integrator | rtol | steps | f evals | Jacobians | LUs |{head}");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|{rule}");
    for r in &shown {
        let cell = if theirs.is_empty() {
            String::new()
        } else {
            format!(" {} |", source(r))
        };
        let _ = writeln!(
            s,
            "| {:.2} | {:.2e} | {:.2e} | {} | {} | {} | {:.0e} | {} | {} | {} | {} |{}",
            r.seconds_median * 1e3,
            r.error_rms,
            r.error_max,
            r.discretisation,
            r.n,
            r.method,
            r.rtol,
            r.steps,
            r.rhs_evals,
            r.jacobian_evals,
            r.factorizations,
            cell
        );
    }
    if !theirs.is_empty() {
        s.push_str(&peer_table(case, &mine, &of_case(&peer_runs.own), &theirs));
    }
    let _ = writeln!(s, "\nCheapest configuration per error level (`{case}`):\n");
    let _ = writeln!(s, "| RMS error ≤ | time [ms] | configuration |");
    let _ = writeln!(s, "|---|---|---|");
    for k in 3..=12 {
        let level = 10f64.powi(-k);
        match cheapest_at(&f, level) {
            Some(r) => {
                let _ = writeln!(
                    s,
                    "| 1e-{k} | {:.2} | {} |",
                    r.seconds_median * 1e3,
                    config(r)
                );
            }
            None => {
                let _ = writeln!(s, "| 1e-{k} | – | not reached |");
            }
        }
    }
    let mine_paper: Vec<&WpRecord> = paper.iter().filter(|p| p.case == case).collect();
    if !mine_paper.is_empty() {
        let _ = writeln!(s, "\nThe paper's set-up measured here (`{case}`):\n");
        let _ = writeln!(
            s,
            "| set-up | time [s] | RMS error | max error | steps | f evals | Jacobians | LUs |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for r in &mine_paper {
            let _ = writeln!(
                s,
                "| Chebyshev N={} {} rtol={:.0e} | {:.3} | {:.2e} | {:.2e} | {} | {} | {} | {} |",
                r.n,
                r.method,
                r.rtol,
                r.seconds_median,
                r.error_rms,
                r.error_max,
                r.steps,
                r.rhs_evals,
                r.jacobian_evals,
                r.factorizations
            );
        }
        let best_paper_like = mine_paper
            .iter()
            .find(|r| r.method == "ode15s-fd-dense" && r.n == 300);
        let reach = time_to_reach(&f, PAPER_ERROR);
        let cheapest = cheapest_at(&f, PAPER_ERROR);
        let _ = writeln!(s);
        if let (Some(t), Some(c)) = (reach, cheapest) {
            let _ = writeln!(
                s,
                "Our front reaches the paper's error {PAPER_ERROR:.1e} in {:.2} ms (log–log interpolation on the front; the cheapest measured point at or below it: {}, {:.2} ms, RMS error {:.2e}): {:.0}× faster than the paper's {PAPER_SECONDS} s on its machine{}.",
                t * 1e3,
                config(c),
                c.seconds_median * 1e3,
                c.error_rms,
                PAPER_SECONDS / t,
                match best_paper_like {
                    Some(p) => format!(
                        ", {:.0}× faster than the ode15s-type set-up measured here in the same run ({:.2} s)",
                        p.seconds_median / t,
                        p.seconds_median
                    ),
                    None => String::new(),
                }
            );
        }
        match cheapest_at(&f, 1e-8) {
            Some(c) => {
                let _ = writeln!(
                    s,
                    "1e-8 is reached: cheapest {} in {:.2} ms (RMS error {:.2e}).",
                    config(c),
                    c.seconds_median * 1e3,
                    c.error_rms
                );
            }
            None => {
                let _ = writeln!(s, "1e-8 is not reached by any measured configuration.");
            }
        }
    }
    s
}

/// Each peer method's Pareto front on `case` (all peer points `theirs`), each point against the
/// cheapest of our points reaching its error: on the same discretisation and N, among the
/// grid's points `mine` and our BDF timed in the peer runs `own` (like for like; `–` where
/// neither has that N or reaches the error there), and among the grid's points in any
/// configuration.
fn peer_table(case: &str, mine: &[WpRecord], own: &[WpRecord], theirs: &[WpRecord]) -> String {
    let ms = |r: Option<&WpRecord>| {
        r.map_or("–".to_string(), |r| {
            format!("{:.2}", r.seconds_median * 1e3)
        })
    };
    let ours_front = front(mine);
    let mut methods: Vec<&str> = Vec::new();
    for p in theirs {
        if !methods.contains(&p.method.as_str()) {
            methods.push(&p.method);
        }
    }
    let mut s = String::new();
    let _ = writeln!(s, "\nPeers (`{case}`; measured by `benches/peers/`, a separate session): each peer method's front, against our cheapest point at its error:\n");
    let _ = writeln!(s, "| peer method | discretisation | N | rtol | time [ms] | RMS error | steps | f evals | Jacobians | LUs | ours, same discretisation and N (grid or peer run) [ms] | ours, any configuration (grid) [ms] |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for m in methods {
        let of_method: Vec<WpRecord> = theirs.iter().filter(|p| p.method == m).cloned().collect();
        for r in front(&of_method) {
            let same: Vec<WpRecord> = mine
                .iter()
                .chain(own)
                .filter(|p| p.discretisation == r.discretisation && p.n == r.n)
                .cloned()
                .collect();
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.0e} | {:.2} | {:.2e} | {} | {} | {} | {} | {} | {} |",
                r.method,
                r.discretisation,
                r.n,
                r.rtol,
                r.seconds_median * 1e3,
                r.error_rms,
                r.steps,
                r.rhs_evals,
                r.jacobian_evals,
                r.factorizations,
                ms(cheapest_at(&front(&same), r.error_rms)),
                ms(cheapest_at(&ours_front, r.error_rms))
            );
        }
    }
    s
}
