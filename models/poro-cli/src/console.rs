//! Where a command's lines and progress go: library code never prints; it tells a [`Console`].
//!
//! [`Terminal`] is the binary's: standard output and error, where a failed write (a closed
//! pipe, `poro stress | head`) is dropped, so the command still writes its files and exits
//! with its own code; progress is an indicatif bar on standard error (hidden when that is not
//! a terminal). [`Silent`] drops everything (tests, bindings that report on their own).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::Write as _;

/// The progress of a number of items (the cases of a sweep).
pub trait Progress: Sync {
    /// One more item is done.
    fn advance(&self);
    /// All items are done: clear the display.
    fn finish(&self);
}

/// A sink for what a command reports.
pub trait Console: Sync {
    /// One line of the command's report (standard output for the binary).
    fn say(&self, line: &str);
    /// One line about a failure (standard error for the binary).
    fn complain(&self, line: &str);
    /// A progress display for `total` items of which `done` are done already.
    fn progress(&self, total: u64, done: u64) -> Box<dyn Progress + '_>;
}

/// Standard output and error, ignoring write errors; an indicatif progress bar.
#[derive(Debug, Clone, Copy, Default)]
pub struct Terminal;

struct Bar(ProgressBar);

impl Progress for Bar {
    fn advance(&self) {
        self.0.inc(1);
    }
    fn finish(&self) {
        self.0.finish_and_clear();
    }
}

impl Console for Terminal {
    fn say(&self, line: &str) {
        let _ = writeln!(std::io::stdout(), "{line}");
    }
    fn complain(&self, line: &str) {
        let _ = writeln!(std::io::stderr(), "{line}");
    }
    fn progress(&self, total: u64, done: u64) -> Box<dyn Progress + '_> {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:40} {pos}/{len} cases, {elapsed} elapsed, eta {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_position(done);
        Box::new(Bar(bar))
    }
}

/// Drops every line and shows no progress.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

struct NoProgress;

impl Progress for NoProgress {
    fn advance(&self) {}
    fn finish(&self) {}
}

impl Console for Silent {
    fn say(&self, _line: &str) {}
    fn complain(&self, _line: &str) {}
    fn progress(&self, _total: u64, _done: u64) -> Box<dyn Progress + '_> {
        Box::new(NoProgress)
    }
}

/// A formatted line to a [`Console`]: `say!(console, "{x}")`.
macro_rules! say {
    ($console:expr, $($arg:tt)*) => {
        $console.say(&format!($($arg)*))
    };
}
