//! SIGKILL of `poro run`, `poro sweep` and `poro figure` at random moments: at least
//! [`KILLS`] kills each, at delays drawn (seeded) uniformly over 1.5 × the measured duration
//! of the command, every other one over 0.7 … 1.3 × it (where the files are written). After
//! every kill no file under its final name is partial: each is byte-identical to a complete
//! reference (the earlier run's or this one's; `summary.json` equal as JSON but for its wall
//! time); after the last one the rerun (which resumes a sweep from its journal) completes with
//! the reference results.

use super::super::sweep_common::{
    csv_without_wall_time, journal_ids, poro_ok, write_file, SMALL_CASES, SMALL_SWEEP,
};
use super::{final_names, is_temporary, names, spawn, summary_without_wall_time};
use proptest::prelude::RngExt;
use proptest::test_runner::{RngAlgorithm, TestRng};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::{Duration, Instant};

/// Kills of each command.
const KILLS: usize = 20;

/// What a kill campaign saw.
#[derive(Debug, Default)]
struct Campaign {
    /// Processes killed while running.
    kills: usize,
    /// Processes that finished before their kill was due.
    completions: usize,
}

/// Starts `args` in `cwd` again and again, killing each run (SIGKILL, `Child::kill`) after a
/// delay drawn uniformly from [0, 1.5 `duration`) or, every other run, from
/// [0.7 `duration`, 1.3 `duration`) (near the end, where the files are written) until [`KILLS`] runs were killed while
/// running; `after` checks the files after every run, `completed` is called after a run that
/// finished first (with its success asserted), whose delay then bounds `duration` from above.
fn kill_at_random_moments(
    seed: u8,
    args: &[&str],
    cwd: &Path,
    mut duration: Duration,
    after: &mut dyn FnMut(),
    completed: &mut dyn FnMut(),
) -> Campaign {
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]);
    let mut campaign = Campaign::default();
    let mut attempts = 0;
    while campaign.kills < KILLS {
        attempts += 1;
        assert!(
            attempts <= 10 * KILLS,
            "{args:?}: too few runs were killed: {campaign:?}"
        );
        let mut child = spawn(args, cwd);
        // Every other kill falls near the end, where the files are written.
        let fraction = if attempts % 2 == 0 {
            rng.random_range(0.7..1.3)
        } else {
            rng.random_range(0.0..1.5)
        };
        let delay = duration.mul_f64(fraction);
        std::thread::sleep(delay);
        match child.try_wait().unwrap() {
            Some(status) => {
                assert!(status.success(), "{args:?}: {status}");
                campaign.completions += 1;
                // It ran in less than `delay`: the measured duration was long (a busy
                // machine), and the later delays are drawn over this shorter one.
                duration = duration.min(delay);
                after();
                completed();
            }
            None => {
                child.kill().unwrap();
                child.wait().unwrap();
                campaign.kills += 1;
                after();
            }
        }
    }
    println!("{args:?}: {campaign:?}, duration at the end {duration:?}");
    campaign
}

/// The files of `dir` by name (the hidden ones left out).
fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    final_names(dir)
        .into_iter()
        .map(|n| {
            let bytes = std::fs::read(dir.join(&n)).unwrap();
            (n, bytes)
        })
        .collect()
}

/// Every hidden name in `dir` is a temporary of a killed writer or the lock file `lock`.
fn only_temporaries_hidden(dir: &Path, lock: &str) {
    for n in names(dir) {
        assert!(
            !n.starts_with('.') || is_temporary(&n) || n == lock || n.ends_with(".jsonl"),
            "{n} in {}",
            dir.display()
        );
    }
}

fn copy_into(files: &BTreeMap<String, Vec<u8>>, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
}

#[test]
fn a_killed_run_leaves_the_earlier_or_the_new_complete_files() {
    let dir = tempfile::tempdir().unwrap();
    let cwd = dir.path();
    // The earlier run (A = 0.1) and this one (the figure-2 case), complete, as references.
    poro_ok(&["run", "--amplitude", "0.1", "--out", "old"], cwd);
    let start = Instant::now();
    poro_ok(&["run", "--out", "new"], cwd);
    let duration = start.elapsed();
    let (old, new) = (contents(&cwd.join("old")), contents(&cwd.join("new")));
    let files = [
        "cycle.csv",
        "profiles.csv",
        "run.png",
        "run.svg",
        "summary.json",
    ];
    assert_eq!(
        final_names(&cwd.join("new")),
        files.map(String::from).into()
    );
    let out = cwd.join("out");
    copy_into(&old, &out);
    let (old_summary, new_summary) = (
        summary_without_wall_time(&cwd.join("old/summary.json")),
        summary_without_wall_time(&cwd.join("new/summary.json")),
    );
    // Kills that left the earlier set, a mix, the new set.
    let mut seen = [0; 3];
    let mut after = || {
        assert_eq!(final_names(&out), files.map(String::from).into());
        only_temporaries_hidden(&out, ".poro.lock");
        let mut fresh = 0;
        for name in files {
            let is_new = if name == "summary.json" {
                let s = summary_without_wall_time(&out.join(name));
                assert!(s == old_summary || s == new_summary, "{name} is neither");
                s == new_summary
            } else {
                let bytes = std::fs::read(out.join(name)).unwrap();
                assert!(
                    bytes == old[name] || bytes == new[name],
                    "{name} is neither"
                );
                bytes == new[name]
            };
            fresh += usize::from(is_new);
        }
        seen[usize::from(fresh > 0) + usize::from(fresh == files.len())] += 1;
    };
    let mut completed = || {
        // Complete: every file is the new one; back to the earlier set for the next kill.
        assert_eq!(contents(&out).len(), files.len());
        for name in files.iter().filter(|n| **n != "summary.json") {
            assert!(std::fs::read(out.join(name)).unwrap() == new[*name]);
        }
        copy_into(&old, &out);
    };
    let args = ["run", "--out", "out"];
    kill_at_random_moments(1, &args, cwd, duration, &mut after, &mut completed);
    println!("runs that left the earlier files, a mix, the new files: {seen:?}");
    poro_ok(&args, cwd);
    for name in files.iter().filter(|n| **n != "summary.json") {
        assert!(
            std::fs::read(out.join(name)).unwrap() == new[*name],
            "{name}"
        );
    }
    assert_eq!(
        summary_without_wall_time(&out.join("summary.json")),
        new_summary
    );
}

#[test]
fn a_killed_sweep_resumes_to_the_same_rows_and_never_leaves_a_partial_csv() {
    let dir = tempfile::tempdir().unwrap();
    let cwd = dir.path();
    let file = write_file(cwd, "small.toml", SMALL_SWEEP);
    let start = Instant::now();
    poro_ok(&["sweep", &file, "--out", "whole", "--jobs", "2"], cwd);
    let duration = start.elapsed();
    let reference = csv_without_wall_time(&cwd.join("whole/sweep.csv"));
    assert_eq!(reference.len(), 1 + SMALL_CASES);
    let manifest_of = |dir: &Path| -> Option<serde_json::Value> {
        let text = std::fs::read_to_string(dir.join("sweep.json")).ok()?;
        Some(serde_json::from_str(&text).expect("sweep.json is JSON"))
    };
    let reference_manifest = manifest_of(&cwd.join("whole")).unwrap();
    let out = cwd.join("out");
    let journal = out.join(".journal.jsonl");
    let mut after = || {
        only_temporaries_hidden(&out, ".journal.jsonl.lock");
        let names = final_names(&out);
        assert!(
            names.iter().all(|n| n == "sweep.csv" || n == "sweep.json"),
            "{names:?}"
        );
        if names.contains("sweep.csv") {
            assert_eq!(csv_without_wall_time(&out.join("sweep.csv")), reference);
        }
        if let Some(m) = manifest_of(&out) {
            assert_eq!(m, reference_manifest);
        }
        // The journal's header is whole (written atomically); no case is in it twice.
        if let Ok(text) = std::fs::read_to_string(&journal) {
            let header = text.split_inclusive('\n').next().unwrap();
            assert!(header.ends_with('\n'), "a torn journal header");
            serde_json::from_str::<serde_json::Value>(header).unwrap();
            let mut ids = journal_ids(&journal);
            let all = ids.len();
            ids.sort_unstable();
            ids.dedup();
            assert_eq!(ids.len(), all, "a case ran twice");
        }
    };
    let mut completed = || {
        assert_eq!(csv_without_wall_time(&out.join("sweep.csv")), reference);
        // Start afresh, so that the next kills fall within the cases again.
        std::fs::remove_dir_all(&out).unwrap();
    };
    let args = ["sweep", &file, "--out", "out", "--jobs", "2"];
    kill_at_random_moments(2, &args, cwd, duration, &mut after, &mut completed);
    poro_ok(&args, cwd);
    assert_eq!(csv_without_wall_time(&out.join("sweep.csv")), reference);
    let mut ids = journal_ids(&journal);
    ids.sort_unstable();
    assert_eq!(ids, (0..SMALL_CASES).collect::<Vec<_>>());
}

#[test]
fn a_killed_figure_leaves_complete_files_only() {
    let dir = tempfile::tempdir().unwrap();
    let cwd = dir.path();
    let start = Instant::now();
    poro_ok(&["figure", "example", "--quick", "--out", "ref"], cwd);
    let duration = start.elapsed();
    let reference = contents(&cwd.join("ref"));
    assert_eq!(reference.len(), 4, "{:?}", reference.keys());
    let out = cwd.join("out");
    let mut after = || {
        only_temporaries_hidden(&out, "");
        for (name, bytes) in contents(&out) {
            assert!(
                reference.get(&name) == Some(&bytes),
                "{name} is partial or foreign"
            );
        }
    };
    let mut completed = || {
        assert_eq!(contents(&out), reference);
        std::fs::remove_dir_all(&out).unwrap();
    };
    let args = ["figure", "example", "--quick", "--out", "out"];
    kill_at_random_moments(3, &args, cwd, duration, &mut after, &mut completed);
    poro_ok(&args, cwd);
    assert_eq!(contents(&out), reference);
}
