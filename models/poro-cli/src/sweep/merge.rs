//! `poro sweep --merge DIR [DIR...] --out DIR`: joins the shard CSVs of one sweep into the
//! `sweep.csv` the unsharded sweep writes.
//!
//! Every `sweep-shard-K-of-N.csv` in the given directories is read with its manifest. The merge
//! is refused (bad input, nothing written) unless all come from one sweep (same hash, case
//! count and N), every K in 1..=N appears exactly once, every row's case belongs to its shard,
//! and the rows together hold every case exactly once. The rows are written sorted by case id,
//! as text, so the result equals the unsharded `sweep.csv` (wall times aside).

use super::csv::{document, header};
use super::manifest::Manifest;
use super::shard::{csv_name, manifest_name, Shard};
use crate::CliError;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A shard CSV found in a directory.
struct Found {
    shard: Shard,
    csv: PathBuf,
    manifest: Manifest,
}

fn input(message: String) -> CliError {
    CliError::Input(message)
}

/// The shard CSVs in `dir`, sorted by file name, with their manifests.
fn shards_in(dir: &Path) -> Result<Vec<Found>, CliError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        input(format!(
            "cannot read shard directory {}: {e}",
            dir.display()
        ))
    })?;
    let mut shards: Vec<Shard> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| Shard::from_file_name(&e.file_name().to_string_lossy()))
        .collect();
    shards.sort();
    if shards.is_empty() {
        return Err(input(format!(
            "{} holds no sweep-shard-K-of-N.csv to merge",
            dir.display()
        )));
    }
    shards
        .into_iter()
        .map(|shard| {
            let csv = dir.join(csv_name(Some(shard)));
            let path = dir.join(manifest_name(Some(shard)));
            let manifest = Manifest::read(&path)?.ok_or_else(|| {
                input(format!(
                    "{} has no manifest {}: the shard did not finish; rerun it (it resumes)",
                    csv.display(),
                    path.display()
                ))
            })?;
            if manifest.shard != Some(shard.to_string()) {
                return Err(input(format!(
                    "{} describes shard {:?}, not {shard}",
                    path.display(),
                    manifest.shard
                )));
            }
            Ok(Found {
                shard,
                csv,
                manifest,
            })
        })
        .collect()
}

/// Checks that `found` are the N shards of one sweep, each once; returns (hash, cases).
fn check_complete(found: &[Found]) -> Result<(String, usize), CliError> {
    let first = &found[0];
    let (hash, cases, n) = (
        &first.manifest.sweep_hash,
        first.manifest.cases,
        first.shard.count,
    );
    let mut by_index: BTreeMap<usize, &Found> = BTreeMap::new();
    for f in found {
        if f.manifest.sweep_hash != *hash || f.manifest.cases != cases || f.shard.count != n {
            return Err(input(format!(
                "{} and {} come from different sweeps or shardings \
                 (hash {} with {} cases in {} shards, hash {} with {} cases in {} shards)",
                first.csv.display(),
                f.csv.display(),
                hash,
                cases,
                n,
                f.manifest.sweep_hash,
                f.manifest.cases,
                f.shard.count
            )));
        }
        if let Some(other) = by_index.insert(f.shard.index, f) {
            return Err(input(format!(
                "shard {} is given twice: {} and {}",
                f.shard,
                other.csv.display(),
                f.csv.display()
            )));
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_index.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(input(format!(
            "shards missing: {} (of sweep {hash})",
            missing.join(", ")
        )));
    }
    Ok((hash.clone(), cases))
}

/// Reads the rows of one shard CSV into `rows`, checking each case belongs to it, once.
fn read_rows(f: &Found, cases: usize, rows: &mut BTreeMap<usize, String>) -> Result<(), CliError> {
    let name = f.csv.display();
    let text = std::fs::read_to_string(&f.csv)?;
    let mut lines = text.lines();
    if lines.next() != Some(header().as_str()) {
        return Err(input(format!(
            "{name}: not a sweep CSV (its header differs)"
        )));
    }
    let mut count = 0;
    for line in lines {
        let id = line
            .split(',')
            .next()
            .and_then(|s| s.parse::<usize>().ok())
            .filter(|&id| id < cases && f.shard.contains(id))
            .ok_or_else(|| {
                input(format!(
                    "{name}: row `{line}` is not a case of shard {}",
                    f.shard
                ))
            })?;
        if rows.insert(id, line.to_string()).is_some() {
            return Err(input(format!("{name}: case {id} appears twice")));
        }
        count += 1;
    }
    if count != f.manifest.rows {
        return Err(input(format!(
            "{name} has {count} rows, its manifest says {}",
            f.manifest.rows
        )));
    }
    Ok(())
}

/// Runs `poro sweep --merge DIRS --out OUT`.
pub fn execute(dirs: &[PathBuf], out: &Path) -> Result<(), CliError> {
    let mut found = Vec::new();
    for dir in dirs {
        found.extend(shards_in(dir)?);
    }
    let (hash, cases) = check_complete(&found)?;
    let mut rows = BTreeMap::new();
    for f in &found {
        read_rows(f, cases, &mut rows)?;
    }
    if rows.len() != cases {
        return Err(input(format!(
            "the shards hold {} of the {cases} cases of sweep {hash}",
            rows.len()
        )));
    }
    let manifest_path = out.join(manifest_name(None));
    Manifest::check_replaceable(&manifest_path, &hash)?;
    std::fs::create_dir_all(out)?;
    let csv = out.join(csv_name(None));
    mol_io::write_atomic(&csv, document(rows.values()).as_bytes())?;
    Manifest::new(&hash, cases, None, cases).write(&manifest_path)?;
    say!(
        "poro sweep: merged {} shards, {cases} cases; wrote {}",
        found.len(),
        csv.display()
    );
    Ok(())
}
