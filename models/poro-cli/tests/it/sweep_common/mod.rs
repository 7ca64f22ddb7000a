//! Helpers of the `poro sweep` tests: running the binary, reading `sweep.csv` and journals.

#![allow(dead_code)] // each test file uses a subset

use std::path::Path;
use std::process::{Command, Output};

/// A small sweep: Chebyshev n = 16, two cycles, loose tolerances (≈ 0.1 s a case). The
/// amplitude 0.45 with φ0 = 0.5 closes the pores of the Kozeny–Carman layer: error rows.
pub const SMALL_SWEEP: &str = "\
[base]
phi0 = 0.5
n = 16
rtol = 1e-6
atol = 1e-8
cycles = 2
samples = 21

[grid]
amplitude = [0.01, 0.02, 0.45]
period = [\"0.01pi\", \"0.1pi\", \"0.3pi\"]
";

/// Cases of [`SMALL_SWEEP`].
pub const SMALL_CASES: usize = 9;

/// Runs `poro` with `args` in `cwd`.
pub fn poro(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("poro runs")
}

/// Runs `poro` and asserts success.
pub fn poro_ok(args: &[&str], cwd: &Path) -> Output {
    let out = poro(args, cwd);
    assert!(
        out.status.success(),
        "poro {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The fields of a CSV line (RFC 4180 quotes), read by the `csv` crate.
pub fn fields(line: &str) -> Vec<String> {
    csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(line.as_bytes())
        .records()
        .next()
        .map(|r| {
            r.expect("a CSV record")
                .iter()
                .map(str::to_string)
                .collect()
        })
        .unwrap_or_default()
}

/// A sweep CSV as its header and rows of fields.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut lines = text.lines();
    let header = fields(lines.next().expect("a header"));
    (header, lines.map(fields).collect())
}

/// The CSV without its `wall_seconds` column: the part of a sweep that is a pure function of
/// the sweep file (the model is deterministic; only the measured wall time differs).
pub fn csv_without_wall_time(path: &Path) -> Vec<Vec<String>> {
    let (header, rows) = read_csv(path);
    let wall = header
        .iter()
        .position(|h| h == "wall_seconds")
        .expect("a wall_seconds column");
    std::iter::once(header)
        .chain(rows)
        .map(|mut r| {
            r.remove(wall);
            r
        })
        .collect()
}

/// The case ids recorded in a journal (every complete line after the header).
pub fn journal_ids(path: &Path) -> Vec<usize> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    text.split_inclusive('\n')
        .skip(1)
        .filter(|l| l.ends_with('\n'))
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).expect("a journal line");
            v["case"].as_u64().expect("a case id") as usize
        })
        .collect()
}

/// Writes `text` to `dir/name` and returns the path as a string.
pub fn write_file(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}
