//! A full disk, a read-only output directory, an output path that is a file, and an output
//! directory removed while the run computes: exit 1 with a message naming the path and the
//! operating system's reason, no partial file, and every file of the earlier run intact.

use super::super::sweep_common::{poro, poro_ok, write_file, SMALL_SWEEP};
use super::{names, tmpfs_or_skip};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::Duration;

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Every file in `dir` by name, hidden ones included.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    names(dir)
        .into_iter()
        .map(|n| {
            let bytes = std::fs::read(dir.join(&n)).unwrap();
            (n, bytes)
        })
        .collect()
}

#[test]
fn a_full_disk_exits_1_naming_the_file_and_keeps_the_earlier_run() {
    let dir = tempfile::tempdir().unwrap();
    let disk = dir.path().join("disk");
    // 128 KiB: the earlier run's cycle.csv (12 KB) and summary.json fit, this run's
    // profiles.csv (0.2 MB) and run.png (0.6 MB) do not.
    let Some(_mount) = tmpfs_or_skip("full disk", &disk, "128k") else {
        return;
    };
    let out = disk.join("out");
    let out_arg = out.to_string_lossy().into_owned();
    poro_ok(
        &["run", "--outputs", "cycle", "--out", &out_arg],
        dir.path(),
    );
    let earlier = snapshot(&out);
    assert_eq!(
        earlier.keys().collect::<Vec<_>>(),
        ["cycle.csv", "summary.json"]
    );
    let failed = poro(
        &["run", "--amplitude", "0.15", "--out", &out_arg],
        dir.path(),
    );
    assert_eq!(failed.status.code(), Some(1), "{}", stderr(&failed));
    let message = stderr(&failed);
    assert!(
        message.starts_with(&format!(
            "poro: cannot write outputs: cannot write {}/",
            out.display()
        )),
        "{message}"
    );
    assert!(message.contains(": no space left on device"), "{message}");
    // Nothing replaced, nothing partial, no temporary left.
    assert_eq!(snapshot(&out), earlier);

    // A figure on the full disk: the same, and the directory holds no partial file.
    let figs = disk.join("figs");
    let failed = poro(
        &[
            "figure",
            "example",
            "--quick",
            "--out",
            &figs.to_string_lossy(),
        ],
        dir.path(),
    );
    assert_eq!(failed.status.code(), Some(1), "{}", stderr(&failed));
    let message = stderr(&failed);
    assert!(
        message.contains(&format!(
            "cannot write {}/example.png: no space",
            figs.display()
        )),
        "{message}"
    );
    assert!(names(&figs).is_empty(), "{:?}", names(&figs));
}

#[test]
fn a_read_only_directory_exits_1_naming_the_path_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let disk = dir.path().join("ro");
    let Some(mount) = tmpfs_or_skip("read-only directory", &disk, "4m") else {
        return;
    };
    let out = disk.join("out");
    let out_arg = out.to_string_lossy().into_owned();
    poro_ok(
        &["run", "--outputs", "cycle", "--out", &out_arg],
        dir.path(),
    );
    let sweep_file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    if let Err(reason) = mount.remount_read_only() {
        println!("read-only directory: skipped: {reason}");
        return;
    }
    let earlier = snapshot(&out);
    let runs: [(&[&str], &str); 3] = [
        (&["run", "--out", &out_arg], ".poro.lock"),
        (
            &["sweep", &sweep_file, "--out", &out_arg],
            ".journal.jsonl.lock",
        ),
        (
            &["figure", "example", "--quick", "--out", &out_arg],
            "example.png",
        ),
    ];
    for (args, named) in runs {
        let failed = poro(args, dir.path());
        assert_eq!(
            failed.status.code(),
            Some(1),
            "{args:?}: {}",
            stderr(&failed)
        );
        let message = stderr(&failed);
        assert!(
            message.contains(&format!("{}/{named}: read-only file system", out.display())),
            "{args:?}: {message}"
        );
        assert_eq!(snapshot(&out), earlier);
    }
}

#[test]
fn an_output_path_that_is_a_file_exits_1_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("taken");
    std::fs::write(&file, "a file").unwrap();
    let sweep_file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    let runs: [&[&str]; 3] = [
        &["run", "--outputs", "cycle", "--out", "taken"],
        &["sweep", &sweep_file, "--out", "taken"],
        &["figure", "table-tpe", "--quick", "--out", "taken"],
    ];
    for args in runs {
        let failed = poro(args, dir.path());
        assert_eq!(
            failed.status.code(),
            Some(1),
            "{args:?}: {}",
            stderr(&failed)
        );
        assert!(
            stderr(&failed)
                .contains("cannot create directory taken: it exists and is not a directory"),
            "{args:?}: {}",
            stderr(&failed)
        );
        assert_eq!(std::fs::read(&file).unwrap(), b"a file");
    }
}

#[test]
fn an_output_directory_removed_mid_run_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    // The linearised case of warnings_cli takes ≈ 1.3 s in the test build; the directory
    // goes after 0.3 s, while the model computes.
    let child = Command::new(env!("CARGO_BIN_EXE_poro"))
        .args([
            "run",
            "--phi0",
            "0.8",
            "--amplitude",
            "0.05",
            "--period",
            "5e-4",
            "--formulation",
            "linearised",
            "--outputs",
            "cycle",
            "--out",
            "out",
        ])
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(300));
    std::fs::remove_dir(&out).unwrap();
    let failed = child.wait_with_output().unwrap();
    assert_eq!(failed.status.code(), Some(1), "{}", stderr(&failed));
    assert_eq!(
        stderr(&failed).trim_end(),
        "poro: cannot write outputs: the output directory out was removed during the run; \
         nothing was written"
    );
    assert!(!out.exists());
}
