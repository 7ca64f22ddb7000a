//! An advisory lock file: writers of one directory (or one journal) that take the same lock
//! file never write at the same time. The lock is `flock(2)` on the open file (`File::lock`,
//! `File::try_lock`): it is released when the holder closes the file or ends, however it ends
//! (a killed process holds no lock), and it binds only processes that take it.
//!
//! The holder removes the file when it releases the lock, so a directory holds no lock file
//! between writers (a killed holder leaves it, empty, to be reused). Removing a lock file is
//! safe with one more check on the Unix side: a process that waited on the file while its
//! holder removed it holds a lock on a file no longer at the path, so after taking the lock
//! each process checks that the path still names the file it locked (same device and inode)
//! and otherwise starts again.

use crate::error::{Action, WriteError};
use std::fs::{File, OpenOptions, TryLockError};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why [`OutputLock::try_acquire`] did not take the lock.
#[derive(Debug, Error)]
pub enum LockError {
    /// Another process holds it.
    #[error("{} is held by another process", .path.display())]
    Held {
        /// The lock file.
        path: PathBuf,
    },
    /// The lock file cannot be opened or locked.
    #[error(transparent)]
    Io(#[from] WriteError),
}

/// A held lock on a lock file, released on drop (the file removed first, on Unix).
#[derive(Debug)]
pub struct OutputLock {
    // Held open for the lock's lifetime: closing the file releases the lock.
    _file: File,
    path: PathBuf,
}

fn open(path: &Path) -> Result<File, WriteError> {
    OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(path)
        .map_err(|e| WriteError::new(Action::Lock, path, e))
}

/// Whether `path` still names the open `file` (it was not removed or replaced meanwhile).
#[cfg(unix)]
fn still_at(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::metadata(path)) {
        (Ok(a), Ok(b)) => (a.dev(), a.ino()) == (b.dev(), b.ino()),
        _ => false,
    }
}

/// Without device and inode numbers the file is never removed, so it is still there.
#[cfg(not(unix))]
fn still_at(_file: &File, _path: &Path) -> bool {
    true
}

impl OutputLock {
    /// Takes the lock of the file `path` (created if missing), waiting while another process
    /// holds it.
    pub fn wait(path: &Path) -> Result<Self, WriteError> {
        loop {
            let file = open(path)?;
            file.lock()
                .map_err(|e| WriteError::new(Action::Lock, path, e))?;
            if still_at(&file, path) {
                return Ok(Self {
                    _file: file,
                    path: path.to_path_buf(),
                });
            }
        }
    }

    /// Takes the lock of the file `path` (created if missing), or [`LockError::Held`] at once
    /// when another process holds it.
    pub fn try_acquire(path: &Path) -> Result<Self, LockError> {
        loop {
            let file = open(path)?;
            match file.try_lock() {
                Ok(()) if still_at(&file, path) => {
                    return Ok(Self {
                        _file: file,
                        path: path.to_path_buf(),
                    })
                }
                Ok(()) => continue,
                Err(TryLockError::WouldBlock) => {
                    return Err(LockError::Held {
                        path: path.to_path_buf(),
                    })
                }
                Err(TryLockError::Error(e)) => {
                    return Err(WriteError::new(Action::Lock, path, e).into())
                }
            }
        }
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        // Removed while still locked: a waiter then finds the path gone and starts again.
        #[cfg(unix)]
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_refuses_a_second_holder_until_released_and_removes_its_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(".lock");
        let first = OutputLock::try_acquire(&path).unwrap();
        // A second open file description conflicts even within one process (flock semantics).
        match OutputLock::try_acquire(&path) {
            Err(LockError::Held { path: held }) => assert_eq!(held, path),
            other => panic!("expected Held, got {other:?}"),
        }
        assert_eq!(first.path(), path);
        assert_eq!(std::fs::read(&path).unwrap(), b"");
        drop(first);
        assert!(!path.exists());
        let waited = OutputLock::wait(&path).unwrap();
        assert!(path.exists());
        drop(waited);
        assert!(!path.exists());
    }

    #[test]
    fn a_waiter_on_a_removed_lock_file_takes_the_new_one() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(".lock");
        let first = OutputLock::wait(&path).unwrap();
        let waiter = {
            let path = path.clone();
            std::thread::spawn(move || OutputLock::wait(&path).unwrap())
        };
        // The waiter blocks on the first file; released (and removed), it must end up holding
        // a lock on the file at the path, which then refuses a third holder.
        std::thread::sleep(std::time::Duration::from_millis(50));
        drop(first);
        let second = waiter.join().unwrap();
        assert!(path.exists());
        assert!(matches!(
            OutputLock::try_acquire(&path),
            Err(LockError::Held { .. })
        ));
        drop(second);
    }
}
