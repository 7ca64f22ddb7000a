//! `--shard K/N` runs the cases with id mod N = K − 1; `--merge` joins the shards into the
//! unsharded `sweep.csv` (wall times aside), and refuses incomplete or foreign sets of shards.

use crate::sweep_common::*;

#[test]
fn three_shards_merged_equal_the_unsharded_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_file(dir.path(), "small.toml", SMALL_SWEEP);
    poro_ok(&["sweep", &file, "--out", "whole"], dir.path());
    // Shards 1 and 3 share a directory (a cluster file system); shard 2 has its own.
    for (k, out) in [(1, "a"), (2, "b"), (3, "a")] {
        let shard = format!("{k}/3");
        poro_ok(
            &[
                "sweep", &file, "--out", out, "--shard", &shard, "--jobs", "1",
            ],
            dir.path(),
        );
        let (_, rows) = read_csv(
            &dir.path()
                .join(out)
                .join(format!("sweep-shard-{k}-of-3.csv")),
        );
        let ids: Vec<usize> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
        let expected: Vec<usize> = (0..SMALL_CASES).filter(|i| i % 3 == k - 1).collect();
        assert_eq!(ids, expected, "shard {shard}");
    }
    // Incomplete: shard 2 missing.
    let result = poro(&["sweep", "--merge", "a", "--out", "merged"], dir.path());
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("2/3"));
    assert!(!dir.path().join("merged").exists());
    // Shard 2 given twice.
    let result = poro(
        &["sweep", "--merge", "a", "b", "b", "--out", "merged"],
        dir.path(),
    );
    assert_eq!(result.status.code(), Some(2));
    assert!(!dir.path().join("merged").exists());

    poro_ok(
        &["sweep", "--merge", "a", "b", "--out", "merged"],
        dir.path(),
    );
    assert_eq!(
        csv_without_wall_time(&dir.path().join("merged/sweep.csv")),
        csv_without_wall_time(&dir.path().join("whole/sweep.csv"))
    );
    assert_eq!(
        std::fs::read_to_string(dir.path().join("merged/sweep.json")).unwrap(),
        std::fs::read_to_string(dir.path().join("whole/sweep.json")).unwrap(),
        "the merged manifest is the unsharded one"
    );
}

#[test]
fn shards_of_different_sweeps_do_not_merge() {
    let dir = tempfile::tempdir().unwrap();
    let one = write_file(dir.path(), "one.toml", SMALL_SWEEP);
    let other = write_file(
        dir.path(),
        "other.toml",
        &SMALL_SWEEP.replace("0.01, 0.02, 0.45", "0.01, 0.03, 0.45"),
    );
    poro_ok(&["sweep", &one, "--out", "a", "--shard", "1/2"], dir.path());
    poro_ok(
        &["sweep", &other, "--out", "b", "--shard", "2/2"],
        dir.path(),
    );
    let result = poro(
        &["sweep", "--merge", "a", "b", "--out", "merged"],
        dir.path(),
    );
    assert_eq!(result.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(stderr.contains("different sweeps"), "{stderr}");
    assert!(!dir.path().join("merged").exists());
    for bad in ["0/2", "3/2", "2", "x/y"] {
        let result = poro(&["sweep", &one, "--out", "c", "--shard", bad], dir.path());
        assert_eq!(result.status.code(), Some(2), "--shard {bad}");
    }
    assert!(!dir.path().join("c").exists());
}
