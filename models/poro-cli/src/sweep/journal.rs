//! The journal of finished cases: what makes a sweep resumable.
//!
//! `DIR/.journal[-shard-K-of-N].jsonl` is JSON lines. The first line, written atomically when
//! the journal is created, names the sweep (its hash, the number of cases, the shard); each
//! further line `{"case":ID,"row":"…"}` is the finished `sweep.csv` row of one case, appended
//! with a single write and flushed to disk (`fsync`) before the case counts as done. A process
//! killed at any moment therefore leaves complete lines plus at most one torn last line, which
//! the next start ignores (cutting the file back to the last complete line) and whose case runs
//! again; every case with a complete line is kept and never rerun. Rows are stored as text, so
//! the CSV rebuilt from the journal is the text first written.
//!
//! One process at a time may use a journal (a second one would rerun the same cases): `poro
//! sweep` holds its lock file (`super::lock_path`) from before it reads the journal until it
//! ends.

use super::csv::{columns, split};
use super::error::SweepError;
use super::shard::Shard;
use crate::error::CliError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{self, Write as _};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The first line of a journal: which sweep and shard it belongs to.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// Format version, 1.
    pub poro_sweep_journal: u32,
    /// [`super::cases::sweep_hash`] of the whole sweep.
    pub sweep_hash: String,
    /// Cases of the whole sweep.
    pub cases: usize,
    /// `K/N`, or `None` for the unsharded sweep.
    pub shard: Option<String>,
}

impl Header {
    /// The header of a journal of `shard` of the sweep with `hash` and `cases` cases.
    pub fn new(hash: &str, cases: usize, shard: Option<Shard>) -> Self {
        Self {
            poro_sweep_journal: 1,
            sweep_hash: hash.to_string(),
            cases,
            shard: shard.map(|s| s.to_string()),
        }
    }
}

/// One finished case.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    case: usize,
    row: String,
}

/// A journal read back from disk.
#[derive(Debug, Default)]
pub struct Loaded {
    /// Rows of the finished cases by id.
    pub rows: BTreeMap<usize, String>,
    /// Length in bytes of the complete, valid part (the header and whole case lines).
    valid_len: u64,
    /// Whether a torn last line followed it.
    pub torn: bool,
}

fn entry(line: &str, header: &Header, belongs: &dyn Fn(usize) -> bool) -> Option<Entry> {
    let e: Entry = serde_json::from_str(line).ok()?;
    let fields = split(&e.row)?;
    let ok = e.case < header.cases
        && belongs(e.case)
        && fields.len() == columns()
        && fields[0] == e.case.to_string();
    ok.then_some(e)
}

/// Reads the journal at `path` (`Ok(None)` if there is none). Refuses (bad input) a journal of
/// another sweep or shard, and one damaged anywhere but in its last line.
pub fn load(
    path: &Path,
    header: &Header,
    belongs: &dyn Fn(usize) -> bool,
) -> Result<Option<Loaded>, CliError> {
    let bytes = match std::fs::read(path) {
        Ok(bytes) => bytes,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.into()),
    };
    let mut lines = bytes.split_inclusive(|&b| b == b'\n');
    let first = lines.next().unwrap_or_default();
    let not_a_journal = || SweepError::NotAJournal {
        path: path.to_path_buf(),
    };
    let whole = first.strip_suffix(b"\n").ok_or_else(not_a_journal)?;
    let found: Header = serde_json::from_slice(whole).map_err(|_| not_a_journal())?;
    if found != *header {
        return Err(SweepError::OtherJournal {
            path: path.to_path_buf(),
            found_hash: found.sweep_hash,
            found_cases: found.cases,
            found_shard: found.shard.unwrap_or_else(|| "none".into()),
            hash: header.sweep_hash.clone(),
            cases: header.cases,
            shard: header.shard.clone().unwrap_or_else(|| "none".into()),
        }
        .into());
    }
    let mut loaded = Loaded {
        valid_len: first.len() as u64,
        ..Loaded::default()
    };
    let rest: Vec<&[u8]> = lines.collect();
    for (i, line) in rest.iter().enumerate() {
        let last = i + 1 == rest.len();
        // A line counts only whole: valid UTF-8 up to its line break.
        let parsed = line
            .strip_suffix(b"\n")
            .and_then(|l| std::str::from_utf8(l).ok())
            .and_then(|l| entry(l, header, belongs));
        match parsed {
            Some(e) => {
                // A case recorded twice (two processes on one journal) keeps its first row.
                loaded.rows.entry(e.case).or_insert(e.row);
                loaded.valid_len += line.len() as u64;
            }
            None if last => loaded.torn = true,
            None => {
                return Err(SweepError::DamagedJournal {
                    path: path.to_path_buf(),
                    line: i + 2,
                }
                .into())
            }
        }
    }
    Ok(Some(loaded))
}

/// An open journal, appended to by the worker threads.
#[derive(Debug)]
pub struct Journal {
    file: Mutex<File>,
    path: PathBuf,
}

impl Journal {
    /// Opens the journal for appending: creates it with its header (atomically) if `loaded`
    /// is `None`, otherwise cuts a torn last line off.
    pub fn open(path: &Path, header: &Header, loaded: Option<&Loaded>) -> io::Result<Self> {
        match loaded {
            None => {
                let mut line = serde_json::to_string(header).map_err(io::Error::other)?;
                line.push('\n');
                mol_io::write_atomic(path, line.as_bytes())?;
            }
            Some(l) if l.torn => {
                let file = OpenOptions::new().write(true).open(path)?;
                file.set_len(l.valid_len)?;
                file.sync_all()?;
            }
            Some(_) => {}
        }
        let file = OpenOptions::new().append(true).open(path)?;
        Ok(Self {
            file: Mutex::new(file),
            path: path.to_path_buf(),
        })
    }

    /// Records case `id` as finished with `row`: one write of the whole line, then `fsync`.
    pub fn append(&self, id: usize, row: &str) -> io::Result<()> {
        let mut line = serde_json::to_string(&Entry {
            case: id,
            row: row.to_string(),
        })
        .map_err(io::Error::other)?;
        line.push('\n');
        let mut file = self
            .file
            .lock()
            .map_err(|_| io::Error::other(format!("{}: a writer panicked", self.path.display())))?;
        file.write_all(line.as_bytes())
            .and_then(|()| file.sync_data())
            // The error names the journal (a full disk: `no space left on device`).
            .map_err(|e| mol_io::WriteError::new(mol_io::Action::Write, &self.path, e).into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::sweep::csv::{header as csv_header, row};

    fn error_row(id: usize) -> String {
        row(id, &Scenario::default(), &Err("failed".into()), 0.0)
    }

    #[test]
    fn a_torn_last_line_is_cut_off_and_complete_lines_are_kept() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(".journal.jsonl");
        let header = Header::new("abc", 4, None);
        let all = |_: usize| true;
        let journal = Journal::open(&path, &header, None).unwrap();
        journal.append(0, &error_row(0)).unwrap();
        journal.append(2, &error_row(2)).unwrap();
        drop(journal);
        let whole = std::fs::read(&path).unwrap();
        // A kill in the middle of the next write leaves part of a line.
        let mut torn = whole.clone();
        torn.extend_from_slice(&br#"{"case":3,"row":"3,0.7"#[..]);
        std::fs::write(&path, &torn).unwrap();
        let loaded = load(&path, &header, &all).unwrap().unwrap();
        assert!(loaded.torn);
        assert_eq!(loaded.rows.keys().copied().collect::<Vec<_>>(), [0, 2]);
        assert_eq!(loaded.rows[&2], error_row(2));
        Journal::open(&path, &header, Some(&loaded)).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), whole);
        assert_eq!(csv_header().split(',').count(), columns());
    }

    #[test]
    fn another_sweep_or_a_damaged_middle_line_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(".journal.jsonl");
        let header = Header::new("abc", 4, None);
        let all = |_: usize| true;
        Journal::open(&path, &header, None)
            .unwrap()
            .append(1, &error_row(1))
            .unwrap();
        let other = Header::new("abd", 4, None);
        let message = load(&path, &other, &all).unwrap_err().to_string();
        assert!(message.contains("different sweep"), "{message}");
        // Header, case 1, garbage, case 1 again: the garbage is not the last line.
        let text = std::fs::read_to_string(&path).unwrap();
        let case_line = text.lines().nth(1).unwrap();
        std::fs::write(&path, format!("{text}garbage\n{case_line}\n")).unwrap();
        let message = load(&path, &header, &all).unwrap_err().to_string();
        assert!(message.contains("line 3 is damaged"), "{message}");
    }
}
