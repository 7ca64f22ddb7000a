//! Atomic replacement of files: a temporary in the target's directory, written and flushed
//! (`fsync`), then renamed over the target (`rename(2)` is atomic within one file system).

use crate::error::{Action, WriteError};
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Distinguishes the temporaries of concurrent writers within one process.
static WRITER: AtomicU64 = AtomicU64::new(0);

/// A file written and flushed under its temporary name, not yet renamed.
struct Staged {
    tmp: PathBuf,
    path: PathBuf,
}

impl Staged {
    /// Writes `contents` to a temporary beside `path` and flushes it to disk.
    fn new(path: &Path, contents: &[u8]) -> Result<Self, WriteError> {
        let failed = |source| WriteError::new(Action::Write, path, source);
        let dir = path.parent().unwrap_or_else(|| Path::new("."));
        let name = path.file_name().ok_or_else(|| {
            failed(io::Error::new(
                io::ErrorKind::InvalidInput,
                "the path has no file name",
            ))
        })?;
        let tmp = dir.join(format!(
            ".{}.tmp-{}-{}",
            name.to_string_lossy(),
            std::process::id(),
            WRITER.fetch_add(1, Ordering::Relaxed)
        ));
        let written = (|| {
            let mut file = fs::File::create(&tmp)?;
            file.write_all(contents)?;
            file.sync_all()
        })();
        match written {
            Ok(()) => Ok(Self {
                tmp,
                path: path.to_path_buf(),
            }),
            Err(source) => {
                let _ = fs::remove_file(&tmp);
                Err(failed(source))
            }
        }
    }

    /// Renames the temporary over the target.
    fn commit(self) -> Result<(), WriteError> {
        fs::rename(&self.tmp, &self.path).map_err(|source| {
            let _ = fs::remove_file(&self.tmp);
            WriteError::new(Action::Write, &self.path, source)
        })
    }

    /// Removes the temporary.
    fn discard(self) {
        let _ = fs::remove_file(&self.tmp);
    }
}

/// Writes `contents` to `path` atomically: `path` is the previous complete file until the new
/// one replaces it whole.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), WriteError> {
    Staged::new(path, contents)?.commit()
}

/// Writes the files `writes` (path, contents) and removes the files `removes` (those of an
/// earlier result that this one does not have), as one result: every file is first staged
/// (written and flushed under its temporary name); only when all are staged are they renamed
/// over their targets in the order given, the removals made before the last rename (the last
/// file, e.g. a summary, marks the set complete). A failure while staging (a full disk, a
/// read-only directory) removes the temporaries and changes no file; a kill during the
/// renames leaves every file complete, each the earlier one or the new one.
pub fn write_set(writes: &[(&Path, &[u8])], removes: &[&Path]) -> Result<(), WriteError> {
    let mut staged = Vec::with_capacity(writes.len());
    for (path, contents) in writes {
        match Staged::new(path, contents) {
            Ok(s) => staged.push(s),
            Err(e) => {
                staged.into_iter().for_each(Staged::discard);
                return Err(e);
            }
        }
    }
    let last = staged.pop();
    let mut staged = staged.into_iter();
    let renamed = (|| {
        for s in staged.by_ref() {
            s.commit()?;
        }
        for path in removes {
            remove_if_present(path)?;
        }
        last.map_or(Ok(()), Staged::commit)
    })();
    staged.for_each(Staged::discard);
    renamed
}

/// Removes `path` if it exists.
pub fn remove_if_present(path: &Path) -> Result<(), WriteError> {
    match fs::remove_file(path) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => {
            Err(WriteError::new(Action::Remove, path, e))
        }
        _ => Ok(()),
    }
}

/// Creates the directory `dir` and its parents if missing; a `dir` that exists as something
/// other than a directory is an error saying so.
pub fn create_dir(dir: &Path) -> Result<(), WriteError> {
    let failed = |source| WriteError::new(Action::CreateDir, dir, source);
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => Err(failed(io::Error::new(
            io::ErrorKind::NotADirectory,
            "it exists and is not a directory",
        ))),
        Err(_) => fs::create_dir_all(dir).map_err(failed),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn atomic_write_replaces_whole_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        write_atomic(&path, b"a,b\n1,2\n").unwrap();
        write_atomic(&path, b"a,b\n3,4\n").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "a,b\n3,4\n");
        assert_eq!(names(dir.path()), ["out.csv"]);
    }

    #[test]
    fn a_set_renames_in_order_and_removes_what_it_does_not_write() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, old) = (
            dir.path().join("a.csv"),
            dir.path().join("summary.json"),
            dir.path().join("probes.csv"),
        );
        fs::write(&old, "old").unwrap();
        write_set(&[(&a, b"1\n"), (&b, b"{}")], &[&old]).unwrap();
        assert_eq!(fs::read(&a).unwrap(), b"1\n");
        assert_eq!(fs::read(&b).unwrap(), b"{}");
        assert_eq!(names(dir.path()), ["a.csv", "summary.json"]);
    }

    #[test]
    fn a_set_that_cannot_be_staged_changes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.csv");
        fs::write(&a, "old").unwrap();
        // The second file's directory does not exist: staging fails before any rename.
        let b = dir.path().join("missing").join("b.csv");
        let e = write_set(&[(&a, b"new"), (&b, b"new")], &[]).unwrap_err();
        assert_eq!(e.path, b);
        assert_eq!(e.action, Action::Write);
        let message = e.to_string();
        assert!(
            message.starts_with(&format!("cannot write {}: no such file", b.display())),
            "{message}"
        );
        assert_eq!(fs::read(&a).unwrap(), b"old");
        assert_eq!(names(dir.path()), ["a.csv"]);
    }

    #[test]
    fn a_file_where_a_directory_should_be_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("out");
        fs::write(&file, "").unwrap();
        let e = create_dir(&file).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "cannot create directory {}: it exists and is not a directory",
                file.display()
            )
        );
        create_dir(&dir.path().join("x/y")).unwrap();
        assert!(dir.path().join("x/y").is_dir());
    }
}
