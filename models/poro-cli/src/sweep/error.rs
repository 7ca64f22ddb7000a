//! Bad input of `poro sweep` (exit 2, nothing written): the sweep file, an earlier run's
//! journal or manifest in the output directory, and the shards given to `--merge`.

use super::shard::Shard;
use crate::scenario::ScenarioError;
use std::path::PathBuf;
use thiserror::Error;

/// A sweep that cannot run or merge.
#[derive(Debug, Error)]
pub enum SweepError {
    /// Neither a sweep file nor `--merge` was given.
    #[error("poro sweep needs a sweep file or --merge")]
    NothingToDo,
    /// The sweep file cannot be read or parsed.
    #[error(transparent)]
    File(#[from] ScenarioError),
    /// A top-level key other than `[base]` and `[grid]`.
    #[error("sweep file {path}: unknown top-level key `{key}`; allowed: [base], [grid]")]
    UnknownTopLevel {
        /// The sweep file.
        path: String,
        /// The key.
        key: String,
    },
    /// `base` or `grid` is not a table.
    #[error("sweep file {path}: `{name}` must be a table, found {found}")]
    NotATable {
        /// The sweep file.
        path: String,
        /// `base` or `grid`.
        name: &'static str,
        /// The TOML type found.
        found: &'static str,
    },
    /// `probes` in a sweep.
    #[error("sweep file {path}: `probes` is not a sweep key: a sweep records piston values only")]
    Probes {
        /// The sweep file.
        path: String,
    },
    /// `outputs` in a sweep.
    #[error(
        "sweep file {path}: `outputs` is not a sweep key: a sweep writes one row of sweep.csv \
         per case"
    )]
    Outputs {
        /// The sweep file.
        path: String,
    },
    /// A loading-protocol key (or `drainage`) in a sweep.
    #[error(
        "sweep file {path}: `{key}` is not a sweep key: a sweep runs the periodic sine loading \
         under displacement control of the layer drained through the piston to its periodic \
         regime"
    )]
    Protocol {
        /// The sweep file.
        path: String,
        /// The key.
        key: &'static str,
    },
    /// `[base]` is not a partial scenario.
    #[error("sweep file {path}: [base]: {message}")]
    Base {
        /// The sweep file.
        path: String,
        /// What the scenario reader says.
        message: String,
    },
    /// A `[grid]` key that is not a scenario key a sweep may vary.
    #[error(
        "sweep file {path}: [grid] key `{key}` is not a scenario key; allowed: {}",
        .allowed.join(", ")
    )]
    UnknownGridKey {
        /// The sweep file.
        path: String,
        /// The key.
        key: String,
        /// The keys a grid may vary.
        allowed: Vec<&'static str>,
    },
    /// A key in both tables.
    #[error("sweep file {path}: `{key}` is in both [base] and [grid]; keep one")]
    InBoth {
        /// The sweep file.
        path: String,
        /// The key.
        key: &'static str,
    },
    /// A grid value that is not a non-empty list.
    #[error("sweep file {path}: [grid] `{key}` = {value} must be a non-empty list of values")]
    NotAList {
        /// The sweep file.
        path: String,
        /// The key.
        key: &'static str,
        /// The value given.
        value: String,
    },
    /// A grid list with a repeated value.
    #[error("sweep file {path}: [grid] `{key}` lists the value {value} twice")]
    Repeated {
        /// The sweep file.
        path: String,
        /// The key.
        key: &'static str,
        /// The repeated value.
        value: String,
    },
    /// More cases than [`super::cases::MAX_CASES`].
    #[error("sweep file {path}: the grid has more than {max} cases")]
    TooManyCases {
        /// The sweep file.
        path: String,
        /// The limit.
        max: usize,
    },
    /// A case whose scenario is invalid.
    #[error("sweep file {path}: case {id} ({label}): {reason}")]
    InvalidCase {
        /// The sweep file.
        path: String,
        /// The case id.
        id: usize,
        /// Its grid values, `key = value, …`.
        label: String,
        /// What the scenario reader or the model says.
        reason: String,
    },
    /// The journal's first line is not a journal header.
    #[error("{} is not a poro sweep journal; remove it or choose another --out", .path.display())]
    NotAJournal {
        /// The journal.
        path: PathBuf,
    },
    /// A journal of another sweep or shard.
    #[error(
        "{} belongs to a different sweep (hash {found_hash}, {found_cases} cases, shard \
         {found_shard}) than this one (hash {hash}, {cases} cases, shard {shard}): choose \
         another --out or remove the journal",
        .path.display()
    )]
    OtherJournal {
        /// The journal.
        path: PathBuf,
        /// Its sweep hash.
        found_hash: String,
        /// Its case count.
        found_cases: usize,
        /// Its shard (`none` without one).
        found_shard: String,
        /// This sweep's hash.
        hash: String,
        /// This sweep's case count.
        cases: usize,
        /// This run's shard (`none` without one).
        shard: String,
    },
    /// A damaged journal line before the last.
    #[error(
        "{}: line {line} is damaged (only the last line may be torn); remove the journal to \
         start the sweep afresh",
        .path.display()
    )]
    DamagedJournal {
        /// The journal.
        path: PathBuf,
        /// The damaged line, from 1.
        line: usize,
    },
    /// A manifest that does not parse.
    #[error("{}: not a sweep manifest: {source}", .path.display())]
    NotAManifest {
        /// The manifest.
        path: PathBuf,
        /// The JSON error.
        source: serde_json::Error,
    },
    /// The output directory holds the results of another sweep.
    #[error(
        "{} holds the results of a different sweep (hash {found}, this one {hash}): choose \
         another --out",
        .path.display()
    )]
    OtherResults {
        /// The manifest.
        path: PathBuf,
        /// Its sweep hash.
        found: String,
        /// This sweep's hash.
        hash: String,
    },
    /// A shard directory that cannot be read.
    #[error("cannot read shard directory {}: {source}", .dir.display())]
    UnreadableShards {
        /// The directory.
        dir: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A shard directory without shard CSVs.
    #[error("{} holds no sweep-shard-K-of-N.csv to merge", .dir.display())]
    NoShards {
        /// The directory.
        dir: PathBuf,
    },
    /// A shard CSV without its manifest.
    #[error(
        "{} has no manifest {}: the shard did not finish; rerun it (it resumes)",
        .csv.display(), .manifest.display()
    )]
    UnfinishedShard {
        /// The shard CSV.
        csv: PathBuf,
        /// The manifest expected beside it.
        manifest: PathBuf,
    },
    /// A manifest describing another shard than its file name.
    #[error("{} describes shard {found:?}, not {shard}", .path.display())]
    MisnamedShard {
        /// The manifest.
        path: PathBuf,
        /// The shard it describes.
        found: Option<String>,
        /// The shard of its file name.
        shard: Shard,
    },
    /// Shards of different sweeps or shardings.
    #[error(
        "{} and {} come from different sweeps or shardings (hash {hash} with {cases} cases in \
         {count} shards, hash {other_hash} with {other_cases} cases in {other_count} shards)",
        .first.display(), .other.display()
    )]
    MixedShards {
        /// The first shard CSV.
        first: PathBuf,
        /// The one that differs.
        other: PathBuf,
        /// The first one's sweep hash.
        hash: String,
        /// Its case count.
        cases: usize,
        /// Its shard count N.
        count: usize,
        /// The other one's sweep hash.
        other_hash: String,
        /// Its case count.
        other_cases: usize,
        /// Its shard count N.
        other_count: usize,
    },
    /// A shard given twice.
    #[error("shard {shard} is given twice: {} and {}", .first.display(), .second.display())]
    ShardTwice {
        /// The shard.
        shard: Shard,
        /// Its first CSV.
        first: PathBuf,
        /// Its second CSV.
        second: PathBuf,
    },
    /// Shards missing from a merge.
    #[error("shards missing: {} (of sweep {hash})", .missing.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", "))]
    ShardsMissing {
        /// The missing shards.
        missing: Vec<Shard>,
        /// The sweep.
        hash: String,
    },
    /// A CSV whose header is not that of a sweep.
    #[error("{}: not a sweep CSV (its header differs)", .path.display())]
    NotASweepCsv {
        /// The CSV.
        path: PathBuf,
    },
    /// A row that is not a case of its shard.
    #[error("{}: row `{row}` is not a case of shard {shard}", .path.display())]
    ForeignRow {
        /// The CSV.
        path: PathBuf,
        /// The row.
        row: String,
        /// The shard.
        shard: Shard,
    },
    /// A case twice in a shard CSV.
    #[error("{}: case {id} appears twice", .path.display())]
    CaseTwice {
        /// The CSV.
        path: PathBuf,
        /// The case.
        id: usize,
    },
    /// A shard CSV whose row count differs from its manifest's.
    #[error("{} has {rows} rows, its manifest says {expected}", .path.display())]
    RowCount {
        /// The CSV.
        path: PathBuf,
        /// Rows found.
        rows: usize,
        /// Rows of the manifest.
        expected: usize,
    },
    /// Shards that together miss cases.
    #[error("the shards hold {found} of the {cases} cases of sweep {hash}")]
    CasesMissing {
        /// Cases found.
        found: usize,
        /// Cases of the sweep.
        cases: usize,
        /// The sweep.
        hash: String,
    },
}
