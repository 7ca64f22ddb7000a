//! The Slurm job-array script of `docs/sweep.md` (`examples/sweeps/slurm-array.sh`): its tasks,
//! run with the variables Slurm sets for an array `--array=1-3`, merge into the unsharded
//! `sweep.csv`; a task submitted again alone (with the shard count given) resumes; the script
//! in the documentation is the file.

use crate::sweep_common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn script() -> PathBuf {
    repository().join("examples/sweeps/slurm-array.sh")
}

/// Runs the script as array task `id` of an array of `count` tasks, as Slurm would.
fn array_task(id: usize, count: usize, args: &[&str], cwd: &Path) -> Output {
    Command::new("bash")
        .arg(script())
        .args(args)
        .current_dir(cwd)
        .env("PORO", env!("CARGO_BIN_EXE_poro"))
        .env("SLURM_JOB_ID", format!("{}", 4200 + id))
        .env("SLURM_ARRAY_JOB_ID", "4200")
        .env("SLURM_ARRAY_TASK_ID", id.to_string())
        .env("SLURM_ARRAY_TASK_COUNT", count.to_string())
        .env("SLURM_ARRAY_TASK_MIN", "1")
        .env("SLURM_ARRAY_TASK_MAX", count.to_string())
        .env("SLURM_CPUS_PER_TASK", "1")
        .output()
        .expect("bash runs")
}

#[test]
fn the_array_tasks_merge_into_the_unsharded_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "study.toml", SMALL_SWEEP);
    poro_ok(&["sweep", &file, "--out", "whole"], dir.path());
    for id in 1..=3 {
        let task = array_task(id, 3, &[&file, "results"], dir.path());
        assert!(
            task.status.success(),
            "task {id}: {}",
            String::from_utf8_lossy(&task.stderr)
        );
    }
    poro_ok(
        &["sweep", "--merge", "results", "--out", "results"],
        dir.path(),
    );
    assert_eq!(
        csv_without_wall_time(&dir.path().join("results/sweep.csv")),
        csv_without_wall_time(&dir.path().join("whole/sweep.csv"))
    );
    // Task 2 submitted again alone (`sbatch --array=2 … 3`): Slurm counts one task, the
    // argument keeps the shard 2/3, and the journal makes it run nothing.
    let again = array_task(2, 1, &[&file, "results", "3"], dir.path());
    assert!(again.status.success());
    let stdout = String::from_utf8_lossy(&again.stdout);
    assert!(
        stdout.contains("in shard 2/3") && stdout.contains("0 run now"),
        "{stdout}"
    );
}

#[test]
fn outside_a_job_array_the_script_says_how_to_submit_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new("bash")
        .arg(script())
        .args(["study.toml", "results"])
        .current_dir(dir.path())
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("SLURM_ARRAY_TASK_COUNT")
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("sbatch --array=1-N"));
    assert!(!dir.path().join("results").exists());
}

#[test]
fn the_script_in_the_documentation_is_the_file() {
    let doc = std::fs::read_to_string(repository().join("docs/sweep.md")).unwrap();
    let file = std::fs::read_to_string(script()).unwrap();
    let start = doc
        .find("```bash\n#!/bin/bash\n# One shard of a poro sweep")
        .expect("docs/sweep.md shows the script")
        + "```bash\n".len();
    let end = start + doc[start..].find("```").unwrap();
    assert_eq!(&doc[start..end], file);
}
