//! Printing to the terminal that survives a reader who has gone.
//!
//! `println!` panics when standard output is a closed pipe (`poro stress | head`); `say!` and
//! `complain!` write a line and drop the error instead, so the command goes on to write its
//! files and exits with its own code.

/// `println!` that ignores write errors (a closed pipe).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// `eprintln!` that ignores write errors.
macro_rules! complain {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}
