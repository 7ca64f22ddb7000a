//! The manifest beside each sweep CSV (`sweep.json`, `sweep-shard-K-of-N.json`): which sweep
//! the rows belong to, so that shards can be merged without the sweep file and a directory is
//! never silently reused for a different sweep.
//!
//! ```json
//! {"poro_sweep": 1, "sweep_hash": "9f3c…", "cases": 36, "shard": "2/3", "rows": 12}
//! ```

use super::error::SweepError;
use super::shard::Shard;
use crate::error::CliError;
use serde::{Deserialize, Serialize};
use std::io;
use std::path::Path;

/// Contents of a manifest.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Format version, 1.
    pub poro_sweep: u32,
    /// Hash of the whole sweep.
    pub sweep_hash: String,
    /// Cases of the whole sweep.
    pub cases: usize,
    /// `K/N`, or `None` for the whole sweep.
    pub shard: Option<String>,
    /// Rows of the CSV beside it.
    pub rows: usize,
}

impl Manifest {
    /// The manifest of `rows` rows of `shard` of the sweep `hash` with `cases` cases.
    pub fn new(hash: &str, cases: usize, shard: Option<Shard>, rows: usize) -> Self {
        Self {
            poro_sweep: 1,
            sweep_hash: hash.to_string(),
            cases,
            shard: shard.map(|s| s.to_string()),
            rows,
        }
    }

    /// Reads the manifest at `path` (`Ok(None)` if there is none).
    pub fn read(path: &Path) -> Result<Option<Manifest>, CliError> {
        let text = match std::fs::read_to_string(path) {
            Ok(text) => text,
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(e.into()),
        };
        serde_json::from_str(&text).map(Some).map_err(|source| {
            SweepError::NotAManifest {
                path: path.to_path_buf(),
                source,
            }
            .into()
        })
    }

    /// Refuses (bad input) to replace the results of a different sweep at `path`.
    pub fn check_replaceable(path: &Path, hash: &str) -> Result<(), CliError> {
        match Manifest::read(path)? {
            Some(m) if m.sweep_hash != hash => Err(SweepError::OtherResults {
                path: path.to_path_buf(),
                found: m.sweep_hash,
                hash: hash.to_string(),
            }
            .into()),
            _ => Ok(()),
        }
    }

    /// The manifest as its file holds it: one line of JSON.
    pub fn text(&self) -> String {
        // A struct of strings and numbers always serialises.
        let mut text = serde_json::to_string(self).unwrap_or_default();
        text.push('\n');
        text
    }
}
