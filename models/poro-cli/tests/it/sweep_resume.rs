//! An interrupted sweep resumes without losing or repeating a finished case, and gives the
//! same `sweep.csv` as an uninterrupted one (wall times aside): with a journal cut off by hand
//! (a torn last line included) and with a `poro sweep` process killed mid-way.

use crate::sweep_common::*;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn sweep(file: &str, out: &Path, extra: &[&str], cwd: &Path) {
    let out = out.to_string_lossy();
    let mut args = vec!["sweep", file, "--out", &out];
    args.extend(extra);
    poro_ok(&args, cwd);
}

#[test]
fn a_journal_cut_mid_line_resumes_to_the_uninterrupted_csv() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    let whole = dir.path().join("whole");
    sweep(&file, &whole, &[], dir.path());
    let (header, rows) = read_csv(&whole.join("sweep.csv"));
    assert_eq!(rows.len(), SMALL_CASES);
    let ids: Vec<String> = rows.iter().map(|r| r[0].clone()).collect();
    let expected: Vec<String> = (0..SMALL_CASES).map(|i| i.to_string()).collect();
    assert_eq!(ids, expected, "rows sorted by case id");
    let status = header.iter().position(|h| h == "status").unwrap();
    let errors = rows.iter().filter(|r| r[status] == "error").count();
    // A = 0.45 closes the pores at each of the three periods; the other six cases run.
    assert_eq!(errors, 3);

    // The journal of a run killed after 4 cases, in the middle of writing the 5th line.
    let journal = std::fs::read_to_string(whole.join(".journal.jsonl")).unwrap();
    let lines: Vec<&str> = journal.split_inclusive('\n').collect();
    assert_eq!(lines.len(), SMALL_CASES + 1, "header + one line per case");
    let kept: String = lines[..5].concat();
    let torn = &lines[5][..lines[5].len() / 2];
    let resumed = dir.path().join("resumed");
    std::fs::create_dir(&resumed).unwrap();
    std::fs::write(resumed.join(".journal.jsonl"), format!("{kept}{torn}")).unwrap();
    sweep(&file, &resumed, &["--jobs", "2"], dir.path());

    assert_eq!(
        csv_without_wall_time(&resumed.join("sweep.csv")),
        csv_without_wall_time(&whole.join("sweep.csv"))
    );
    // The four journalled cases were not rerun: their rows, wall time included, are the
    // journal's text; the torn line is gone and every case is recorded once.
    let (_, again) = read_csv(&resumed.join("sweep.csv"));
    let kept_ids = journal_ids(&whole.join(".journal.jsonl"))[..4].to_vec();
    for id in &kept_ids {
        let row = again.iter().find(|r| r[0] == id.to_string()).unwrap();
        let first = rows.iter().find(|r| r[0] == id.to_string()).unwrap();
        assert_eq!(row, first, "case {id} rerun");
    }
    let mut recorded = journal_ids(&resumed.join(".journal.jsonl"));
    assert_eq!(&recorded[..4], &kept_ids[..]);
    recorded.sort_unstable();
    assert_eq!(recorded, (0..SMALL_CASES).collect::<Vec<_>>());

    // A finished sweep rerun runs nothing and writes the same file.
    let before = std::fs::read(resumed.join("sweep.csv")).unwrap();
    sweep(&file, &resumed, &[], dir.path());
    assert_eq!(std::fs::read(resumed.join("sweep.csv")).unwrap(), before);
    assert_eq!(
        journal_ids(&resumed.join(".journal.jsonl")).len(),
        SMALL_CASES
    );
}

/// A sweep of 48 cases of ≈ 50 ms each (20 cycles each): a few seconds on one thread, long
/// enough to be killed mid-way after the first case is journalled.
const LONGER_SWEEP: &str = "\
[base]
phi0 = 0.5
n = 32
rtol = 1e-8
atol = 1e-10
cycles = 20
samples = 21

[grid]
amplitude = [0.01, 0.02, 0.03, 0.04]
elasticity = [\"linear\", \"hencky\"]
period = [\"0.1pi\", \"0.2pi\", \"0.3pi\", \"0.4pi\", \"0.5pi\", \"0.6pi\"]
";

#[test]
fn a_killed_sweep_resumes_without_losing_or_repeating_a_case() {
    let cases = 48;
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "longer.toml", LONGER_SWEEP);
    let killed = dir.path().join("killed");
    let journal = killed.join(".journal.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args([
            "sweep",
            &file,
            "--out",
            &killed.to_string_lossy(),
            "--jobs",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while journal_ids(&journal).is_empty() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no case finished"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done = journal_ids(&journal).len();
    assert!(
        (1..cases).contains(&done),
        "killed after {done} of {cases} cases: not mid-way"
    );
    assert!(
        !killed.join("sweep.csv").exists(),
        "a CSV of an unfinished sweep"
    );

    sweep(&file, &killed, &[], dir.path());
    let whole = dir.path().join("whole");
    sweep(&file, &whole, &[], dir.path());
    assert_eq!(
        csv_without_wall_time(&killed.join("sweep.csv")),
        csv_without_wall_time(&whole.join("sweep.csv"))
    );
    // One journal line per case: none was run twice, none lost.
    let mut ids = journal_ids(&journal);
    assert_eq!(ids.len(), cases);
    ids.sort_unstable();
    assert_eq!(ids, (0..cases).collect::<Vec<_>>());
}

#[test]
fn a_different_sweep_in_the_same_directory_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    let out = dir.path().join("out");
    sweep(&file, &out, &[], dir.path());
    let before = std::fs::read(out.join(".journal.jsonl")).unwrap();
    let csv = std::fs::read(out.join("sweep.csv")).unwrap();
    let other = write_file(
        dir.path(),
        "other.toml",
        &SMALL_SWEEP.replace("rtol = 1e-6", "rtol = 1e-7"),
    );
    let result = poro(&["sweep", &other, "--out", "out"], dir.path());
    assert_eq!(result.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(stderr.contains("different sweep"), "{stderr}");
    assert_eq!(std::fs::read(out.join(".journal.jsonl")).unwrap(), before);
    assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), csv);
}
