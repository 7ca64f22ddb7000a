//! # mol-io
//!
//! Output files that survive faults:
//!
//! * [`write_atomic`]: write to a temporary file in the same directory, flush it to disk
//!   (`fsync`), then rename it over the target. Rename within one file system is atomic
//!   (POSIX `rename(2)`), so a run killed at any moment leaves either the previous complete file
//!   or the new complete one under the final name, never a half-written one; a temporary of a
//!   killed writer (`.NAME.tmp-PID-K`) may remain beside it and is never read.
//! * [`write_set`]: the files of one result, every one staged (written and flushed under its
//!   temporary name) before the first is renamed, so that a failure while writing (a full
//!   disk, a read-only file system) replaces nothing.
//! * [`OutputLock`]: an advisory lock file (`flock(2)` through `File::lock`) that serialises the
//!   writers of one directory or journal.
//!
//! Every failure is a [`WriteError`] naming the path and the operating system's reason.

mod atomic;
mod error;
mod lock;

pub use atomic::{create_dir, remove_if_present, write_atomic, write_set};
pub use error::{Action, WriteError};
pub use lock::{LockError, OutputLock};
