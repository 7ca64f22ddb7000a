//! Bad input in a scenario: each error names the parameter (or the file, line and column), the
//! value given and what is allowed. All of them are exit code 2 of `poro`.

use thiserror::Error;

/// Bad input: names the parameter, its value and the allowed range.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// A value outside its range.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The scenario key.
        name: &'static str,
        /// The value given, as written.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// A name that is none of the allowed ones.
    #[error(
        "parameter `{name}` = {value} is out of range: allowed one of {}",
        .allowed.join(", ")
    )]
    UnknownName {
        /// The scenario key.
        name: &'static str,
        /// The name given.
        value: String,
        /// The names accepted (in any case).
        allowed: Vec<&'static str>,
    },
    /// A constitutive law with an unknown parameter, a malformed `key=value` or a parameter
    /// out of range (the model's message names the law, the parameter, the value and the
    /// allowed range).
    #[error("parameter `{name}`: {source}")]
    Law {
        /// The scenario key, `elasticity` or `permeability`.
        name: &'static str,
        /// The model's error.
        source: poroelastic::PoroError,
    },
    /// A value of the wrong type, or a key that is no scenario key, given as a `key = value`
    /// pair rather than in a file (`ScenarioFile::from_table`).
    #[error("{}", named(.name, .message))]
    Value {
        /// The key.
        name: String,
        /// What the reader says, e.g. `invalid type: string "half", expected f64`, or the
        /// message of a misspelt name, which names its parameter itself.
        message: String,
    },
    /// A TOML file that does not parse, or a key of the wrong type, located in the file.
    #[error(
        "{what} {path}: line {line}, column {column}: {message}\n  {line} | {source_line}\n  \
         {gutter} | {marker}",
        gutter = " ".repeat(.line.to_string().len()),
        marker = caret(*.column, *.width),
    )]
    Syntax {
        /// `scenario file` or `sweep file`.
        what: &'static str,
        /// The file name.
        path: String,
        /// Line of the error, from 1.
        line: usize,
        /// Column of the error, from 1 (in characters).
        column: usize,
        /// Characters of the offending text on that line (at least 1).
        width: usize,
        /// The offending line.
        source_line: String,
        /// What the TOML reader says.
        message: String,
    },
    /// A TOML error without a place in the file.
    #[error("{what} {path}: {message}")]
    File {
        /// `scenario file` or `sweep file`.
        what: &'static str,
        /// The file name.
        path: String,
        /// What the TOML reader says.
        message: String,
    },
    /// The file cannot be read.
    #[error("cannot read {what} {path}: {source}")]
    Unreadable {
        /// `scenario file` or `sweep file`.
        what: &'static str,
        /// The file name.
        path: String,
        /// Why.
        source: std::io::Error,
    },
}

/// `message` about the value of `name`, prefixed by the parameter unless it names it already
/// (the message of [`ScenarioError::UnknownName`]).
fn named(name: &str, message: &str) -> String {
    let prefix = format!("parameter `{name}`");
    if message.starts_with(&prefix) {
        message.to_string()
    } else {
        format!("{prefix}: {message}")
    }
}

/// `^` under columns `column .. column + width` (1-based).
fn caret(column: usize, width: usize) -> String {
    format!(
        "{}{}",
        " ".repeat(column.saturating_sub(1)),
        "^".repeat(width.max(1))
    )
}

impl ScenarioError {
    /// [`ScenarioError::OutOfRange`] of any displayable value and range.
    pub fn out_of_range(
        name: &'static str,
        value: impl ToString,
        allowed: impl ToString,
    ) -> ScenarioError {
        ScenarioError::OutOfRange {
            name,
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}
