//! The failure of a file operation, naming the path and the operating system's reason.

use std::fmt;
use std::io;
use std::path::PathBuf;
use thiserror::Error;

/// What was being done to the path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Writing a file (its temporary, the flush, or the rename over the target).
    Write,
    /// Creating a directory.
    CreateDir,
    /// Removing a file.
    Remove,
    /// Opening or locking a lock file.
    Lock,
}

impl fmt::Display for Action {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Action::Write => "cannot write",
            Action::CreateDir => "cannot create directory",
            Action::Remove => "cannot remove",
            Action::Lock => "cannot lock",
        })
    }
}

/// A file operation that failed: `cannot write PATH: no space left on device (os error 28)`.
#[derive(Debug, Error)]
#[error("{action} {}: {}", .path.display(), reason(.source))]
pub struct WriteError {
    /// What was being done.
    pub action: Action,
    /// The file or directory (the final name of a file, not its temporary).
    pub path: PathBuf,
    /// The operating system's error.
    #[source]
    pub source: io::Error,
}

impl WriteError {
    /// The error of `action` on `path`.
    pub fn new(action: Action, path: impl Into<PathBuf>, source: io::Error) -> Self {
        Self {
            action,
            path: path.into(),
            source,
        }
    }
}

/// The operating system's message with a lower-case first letter, as it reads after a colon
/// (`No space left on device (os error 28)` → `no space left on device (os error 28)`).
fn reason(e: &io::Error) -> String {
    let text = e.to_string();
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().chain(chars).collect(),
        None => text,
    }
}

impl From<WriteError> for io::Error {
    /// The same kind, the message naming the path.
    fn from(e: WriteError) -> Self {
        io::Error::new(e.source.kind(), e.to_string())
    }
}
