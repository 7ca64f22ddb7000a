//! Two writers at once: a `poro run` waits while another process holds the lock of its
//! output directory (`DIR/.poro.lock`) and then writes its whole set; a `poro sweep` refuses
//! (exit 4) a journal whose lock (`DIR/.journal.jsonl.lock`) another sweep holds. Files are
//! never interleaved.

use super::super::sweep_common::{
    csv_without_wall_time, journal_ids, poro, poro_ok, write_file, SMALL_CASES, SMALL_SWEEP,
};
use super::{final_names, names, spawn, summary_without_wall_time};
use mol_io::OutputLock;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn a_run_waits_for_the_lock_of_its_directory_and_two_runs_never_interleave() {
    let dir = tempfile::tempdir().unwrap();
    let cwd = dir.path();
    let start = Instant::now();
    poro_ok(&["run", "--outputs", "cycle", "--out", "ref-a"], cwd);
    let duration = start.elapsed();
    poro_ok(
        &[
            "run",
            "--amplitude",
            "0.1",
            "--outputs",
            "cycle",
            "--out",
            "ref-b",
        ],
        cwd,
    );
    let out = cwd.join("out");
    std::fs::create_dir(&out).unwrap();
    let held = OutputLock::wait(&out.join(".poro.lock")).unwrap();
    let mut child = spawn(&["run", "--outputs", "cycle", "--out", "out"], cwd);
    // Five times its own duration: the run has computed and waits to write.
    let wait = (duration * 5).max(Duration::from_millis(500));
    std::thread::sleep(wait);
    assert!(child.try_wait().unwrap().is_none(), "it did not wait");
    assert_eq!(names(&out), [".poro.lock".to_string()].into());
    drop(held);
    assert!(child.wait().unwrap().success());
    let cycle = |d: &str| std::fs::read(cwd.join(d).join("cycle.csv")).unwrap();
    assert!(cycle("out") == cycle("ref-a"));
    // The lock file goes with its last holder.
    assert_eq!(names(&out), final_names(&out));

    // Two runs at once into one directory: both finish, and the files are one run's.
    for _ in 0..3 {
        let a = spawn(&["run", "--outputs", "cycle", "--out", "both"], cwd);
        let b = spawn(
            &[
                "run",
                "--amplitude",
                "0.1",
                "--outputs",
                "cycle",
                "--out",
                "both",
            ],
            cwd,
        );
        for mut child in [a, b] {
            assert!(child.wait().unwrap().success());
        }
        let summary = summary_without_wall_time(&cwd.join("both/summary.json"));
        let winner = if summary["parameters"]["amplitude"] == 0.1 {
            "ref-b"
        } else {
            "ref-a"
        };
        assert!(cycle("both") == cycle(winner));
        assert_eq!(
            summary,
            summary_without_wall_time(&cwd.join(winner).join("summary.json"))
        );
    }
}

#[test]
fn a_second_sweep_on_one_journal_is_refused_with_exit_4() {
    let dir = tempfile::tempdir().unwrap();
    let cwd = dir.path();
    let file = write_file(cwd, "small.toml", SMALL_SWEEP);
    let out = cwd.join("out");
    std::fs::create_dir(&out).unwrap();
    let lock = out.join(".journal.jsonl.lock");
    let held = OutputLock::try_acquire(&lock).unwrap();
    let refused = poro(&["sweep", &file, "--out", "out"], cwd);
    assert_eq!(refused.status.code(), Some(4));
    assert_eq!(
        String::from_utf8_lossy(&refused.stderr).trim_end(),
        format!(
            "poro: the sweep journal out/.journal.jsonl is in use: another poro process holds \
             its lock out/.journal.jsonl.lock; wait for it to finish or choose another --out"
        )
    );
    assert_eq!(names(&out), [".journal.jsonl.lock".to_string()].into());
    drop(held);

    // Two sweeps started together on one journal: whichever takes the lock runs; the other is
    // refused (exit 4) or, started after the first ended, finds every case done. Each case is
    // run once.
    let start = || {
        Command::new(env!("CARGO_BIN_EXE_poro"))
            .args(["sweep", &file, "--out", "out", "--jobs", "1"])
            .current_dir(cwd)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (start(), start());
    let codes: Vec<(Option<i32>, String)> = [a, b]
        .into_iter()
        .map(|child| {
            let out = child.wait_with_output().unwrap();
            (
                out.status.code(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            )
        })
        .collect();
    assert!(codes.iter().any(|(code, _)| *code == Some(0)), "{codes:?}");
    for (code, stderr) in &codes {
        match code {
            Some(0) => {}
            Some(4) => assert!(
                stderr.contains("is in use: another poro process"),
                "{stderr}"
            ),
            _ => panic!("{codes:?}"),
        }
    }
    poro_ok(&["sweep", &file, "--out", "whole"], cwd);
    assert_eq!(
        csv_without_wall_time(&out.join("sweep.csv")),
        csv_without_wall_time(&cwd.join("whole/sweep.csv"))
    );
    let mut ids = journal_ids(&out.join(".journal.jsonl"));
    ids.sort_unstable();
    assert_eq!(ids, (0..SMALL_CASES).collect::<Vec<_>>());
}
