//! The SI columns of a dimensional scenario's outputs (`crate::scenario::si`), added after the
//! dimensionless ones (which keep their names and values):
//!
//! * `cycle.csv`: [`CYCLE_SI_HEADER`] = `t_s,a_m,sigma_piston_Pa,qf_piston_m_per_s,qf_mid_m_per_s`;
//! * `profiles.csv` and `probes.csv`: [`POINT_SI_HEADER`] =
//!   `X_m,x_m,u_s_m,v_s_m_per_s,v_f_m_per_s,q_f_m_per_s,sigma_Pa,p_Pa`.
//!
//! Each is the dimensionless value times its scale (paper §2.9): time T_pe, lengths and
//! displacements L, stress and pressure M, velocities and fluxes L/T_pe; φ and Δφ have no unit.

use crate::output::{cycle_rows, numbers_document, point_row, CYCLE_HEADER};
use crate::scenario::si::SiScales;
use poroelastic::simulation::{self, PointFields};
use std::io;

/// The SI columns added to `cycle.csv`.
pub const CYCLE_SI_HEADER: &str = "t_s,a_m,sigma_piston_Pa,qf_piston_m_per_s,qf_mid_m_per_s";

/// The SI columns added to `profiles.csv` and `probes.csv`.
pub const POINT_SI_HEADER: &str = "X_m,x_m,u_s_m,v_s_m_per_s,v_f_m_per_s,q_f_m_per_s,sigma_Pa,p_Pa";

/// A row of `cycle.csv` ([`CYCLE_HEADER`]) followed by its SI columns.
pub fn cycle_row_si(row: [f64; 6], s: &SiScales) -> [f64; 11] {
    let (t, l, m, v) = (
        s.poroelastic_time(),
        s.thickness,
        s.aggregate_modulus,
        s.velocity(),
    );
    [
        row[0],
        row[1],
        row[2],
        row[3],
        row[4],
        row[5],
        row[0] * t,
        row[1] * l,
        row[3] * m,
        row[4] * v,
        row[5] * v,
    ]
}

/// The SI columns of one point of a profile or probe.
pub fn point_si(p: &PointFields, s: &SiScales) -> [f64; 8] {
    let (l, m, v) = (s.thickness, s.aggregate_modulus, s.velocity());
    [
        p.lagrangian * l,
        p.x * l,
        p.u_s * l,
        p.v_s * v,
        p.v_f * v,
        p.q_f * v,
        p.sigma * m,
        p.p * m,
    ]
}

/// `cycle.csv` of a dimensional run: the dimensionless columns, then the SI ones.
pub fn cycle_csv_si(result: &simulation::RunResult, s: &SiScales) -> io::Result<String> {
    numbers_document(
        &format!("{CYCLE_HEADER},{CYCLE_SI_HEADER}"),
        cycle_rows(result).map(|row| cycle_row_si(row, s)),
    )
}

/// A table of points (`profiles.csv`, `probes.csv`) with `header`: each point with its first
/// column (`t_frac` or `t`), its ten fields and its SI columns.
fn points_csv_si<'a>(
    header: &str,
    points: impl Iterator<Item = (f64, &'a PointFields)>,
    s: &SiScales,
) -> io::Result<String> {
    numbers_document(
        &format!("{header},{POINT_SI_HEADER}"),
        points.map(|(first, p)| {
            let mut out = [0.0; 19];
            out[..11].copy_from_slice(&point_row(first, p));
            out[11..].copy_from_slice(&point_si(p, s));
            out
        }),
    )
}

/// `profiles.csv` of a dimensional run (rows in the order of `crate::output::profile_rows`).
pub fn profiles_csv_si(result: &simulation::RunResult, s: &SiScales) -> io::Result<String> {
    let points = result
        .profiles
        .iter()
        .flat_map(|snapshot| snapshot.points.iter().map(|p| (snapshot.t_frac, p)));
    points_csv_si(crate::output::PROFILES_HEADER, points, s)
}

/// `probes.csv` of a dimensional run (rows in the order of `crate::output::probe_rows`).
pub fn probes_csv_si(result: &simulation::RunResult, s: &SiScales) -> io::Result<String> {
    let points = result
        .samples
        .iter()
        .flat_map(|sample| sample.probes.iter().map(|p| (sample.t, p)));
    points_csv_si(crate::output::PROBES_HEADER, points, s)
}
