//! Faults while writing, provoked against the `poro` binary: SIGKILL at random moments
//! ([`kill`]), a full disk, a read-only directory, an output path that is a file and a
//! directory removed mid-run ([`disk`]), two writers at once ([`lock`]).
//!
//! The disk faults need a small file system of their own: a tmpfs mounted for the test (CI runs
//! as root). Where mounting is refused (not root, no `mount`), those tests print why and pass
//! without asserting anything else.

mod disk;
mod kill;
mod lock;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// Starts `poro` with `args` in `cwd`, its output discarded.
fn spawn(args: &[&str], cwd: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_poro"))
        .args(args)
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("poro starts")
}

/// The names in `dir` (none if it does not exist).
fn names(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

/// The names in `dir` that are not hidden (the outputs under their final names).
fn final_names(dir: &Path) -> BTreeSet<String> {
    names(dir)
        .into_iter()
        .filter(|n| !n.starts_with('.'))
        .collect()
}

/// Whether `name` is a temporary of `mol_io::write_atomic` (`.NAME.tmp-PID-K`).
fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.contains(".tmp-")
}

/// `summary.json` at `path` parsed, without its wall-clock time (the one value that differs
/// between two runs of one scenario).
fn summary_without_wall_time(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut value: serde_json::Value = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()));
    value["stats"]
        .as_object_mut()
        .expect("summary.json has stats")
        .remove("wall_seconds");
    value
}

/// A tmpfs mounted for a test, unmounted on drop.
struct Tmpfs {
    path: PathBuf,
}

impl Tmpfs {
    /// Mounts a tmpfs of `size` (e.g. `128k`) at `path` (created), or why it cannot.
    fn mount(path: &Path, size: &str) -> Result<Self, String> {
        std::fs::create_dir_all(path).map_err(|e| e.to_string())?;
        let out = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(path)
            .output()
            .map_err(|e| format!("cannot run mount: {e}"))?;
        if out.status.success() {
            Ok(Self {
                path: path.to_path_buf(),
            })
        } else {
            Err(format!(
                "mount -t tmpfs refused: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
    }

    /// Remounts it read-only, or why it cannot.
    fn remount_read_only(&self) -> Result<(), String> {
        let out = Command::new("mount")
            .args(["-o", "remount,ro"])
            .arg(&self.path)
            .output()
            .map_err(|e| format!("cannot run mount: {e}"))?;
        out.status.success().then_some(()).ok_or_else(|| {
            format!(
                "mount -o remount,ro refused: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            )
        })
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg("-l").arg(&self.path).status();
    }
}

/// Mounts a tmpfs or prints why the test is skipped (`None`).
fn tmpfs_or_skip(test: &str, path: &Path, size: &str) -> Option<Tmpfs> {
    match Tmpfs::mount(path, size) {
        Ok(m) => Some(m),
        Err(reason) => {
            println!("{test}: skipped: {reason}");
            None
        }
    }
}
