//! `poro sweep --merge DIR [DIR...] --out DIR`: joins the shard CSVs of one sweep into the
//! `sweep.csv` the unsharded sweep writes.
//!
//! Every `sweep-shard-K-of-N.csv` in the given directories is read with its manifest. The merge
//! is refused (bad input, nothing written) unless all come from one sweep (same hash, case
//! count and N), every K in 1..=N appears exactly once, every row's case belongs to its shard,
//! and the rows together hold every case exactly once. The rows are written sorted by case id,
//! as text, so the result equals the unsharded `sweep.csv` (wall times aside).

use super::csv::{document, header};
use super::error::SweepError;
use super::manifest::Manifest;
use super::shard::{csv_name, manifest_name, Shard};
use crate::console::Console;
use crate::error::CliError;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A shard CSV found in a directory.
struct Found {
    shard: Shard,
    csv: PathBuf,
    manifest: Manifest,
}

/// The shard CSVs in `dir`, sorted by file name, with their manifests.
fn shards_in(dir: &Path) -> Result<Vec<Found>, CliError> {
    let entries = std::fs::read_dir(dir).map_err(|source| SweepError::UnreadableShards {
        dir: dir.to_path_buf(),
        source,
    })?;
    let mut shards: Vec<Shard> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| Shard::from_file_name(&e.file_name().to_string_lossy()))
        .collect();
    shards.sort();
    if shards.is_empty() {
        return Err(SweepError::NoShards {
            dir: dir.to_path_buf(),
        }
        .into());
    }
    shards
        .into_iter()
        .map(|shard| {
            let csv = dir.join(csv_name(Some(shard)));
            let path = dir.join(manifest_name(Some(shard)));
            let manifest = Manifest::read(&path)?.ok_or_else(|| SweepError::UnfinishedShard {
                csv: csv.clone(),
                manifest: path.clone(),
            })?;
            if manifest.shard != Some(shard.to_string()) {
                return Err(SweepError::MisnamedShard {
                    path,
                    found: manifest.shard,
                    shard,
                }
                .into());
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
            return Err(SweepError::MixedShards {
                first: first.csv.clone(),
                other: f.csv.clone(),
                hash: hash.clone(),
                cases,
                count: n,
                other_hash: f.manifest.sweep_hash.clone(),
                other_cases: f.manifest.cases,
                other_count: f.shard.count,
            }
            .into());
        }
        if let Some(other) = by_index.insert(f.shard.index, f) {
            return Err(SweepError::ShardTwice {
                shard: f.shard,
                first: other.csv.clone(),
                second: f.csv.clone(),
            }
            .into());
        }
    }
    let missing: Vec<Shard> = (1..=n)
        .filter(|k| !by_index.contains_key(k))
        .map(|index| Shard { index, count: n })
        .collect();
    if !missing.is_empty() {
        return Err(SweepError::ShardsMissing {
            missing,
            hash: hash.clone(),
        }
        .into());
    }
    Ok((hash.clone(), cases))
}

/// Reads the rows of one shard CSV into `rows`, checking each case belongs to it, once.
fn read_rows(f: &Found, cases: usize, rows: &mut BTreeMap<usize, String>) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&f.csv)?;
    let mut lines = text.lines();
    if lines.next() != Some(header().as_str()) {
        return Err(SweepError::NotASweepCsv {
            path: f.csv.clone(),
        }
        .into());
    }
    let mut count = 0;
    for line in lines {
        let id = super::csv::split(line)
            .and_then(|fields| fields.first().and_then(|s| s.parse::<usize>().ok()))
            .filter(|&id| id < cases && f.shard.contains(id))
            .ok_or_else(|| SweepError::ForeignRow {
                path: f.csv.clone(),
                row: line.to_string(),
                shard: f.shard,
            })?;
        if rows.insert(id, line.to_string()).is_some() {
            return Err(SweepError::CaseTwice {
                path: f.csv.clone(),
                id,
            }
            .into());
        }
        count += 1;
    }
    if count != f.manifest.rows {
        return Err(SweepError::RowCount {
            path: f.csv.clone(),
            rows: count,
            expected: f.manifest.rows,
        }
        .into());
    }
    Ok(())
}

/// Runs `poro sweep --merge DIRS --out OUT`.
pub fn execute(dirs: &[PathBuf], out: &Path, console: &dyn Console) -> Result<(), CliError> {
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
        return Err(SweepError::CasesMissing {
            found: rows.len(),
            cases,
            hash,
        }
        .into());
    }
    let manifest_path = out.join(manifest_name(None));
    Manifest::check_replaceable(&manifest_path, &hash)?;
    mol_io::create_dir(out)?;
    let csv = out.join(csv_name(None));
    let manifest = Manifest::new(&hash, cases, None, cases).text();
    mol_io::write_set(
        &[
            (&csv, document(rows.values()).as_bytes()),
            (&manifest_path, manifest.as_bytes()),
        ],
        &[],
    )?;
    say!(
        console,
        "poro sweep: merged {} shards, {cases} cases; wrote {}",
        found.len(),
        csv.display()
    );
    Ok(())
}
