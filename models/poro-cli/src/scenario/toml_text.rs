//! Reading TOML text into a typed value, with errors located in the file: the line and column
//! of the offending text (from the TOML reader's byte span), the line itself and a marker under
//! it, as in
//!
//! ```text
//! scenario file s.toml: line 2, column 8: invalid basic string, expected `"`
//!   2 | period = "0.3pi
//!     |        ^^^^^^^
//! ```

use super::error::ScenarioError;
use serde::de::DeserializeOwned;

/// Parses `text`, the contents of the `what` (`scenario file`, `sweep file`) named `path`.
pub fn parse<T: DeserializeOwned>(
    what: &'static str,
    path: &str,
    text: &str,
) -> Result<T, ScenarioError> {
    toml::from_str(text).map_err(|e| locate(what, path, text, &e))
}

/// The error `e` of reading `text`, located by its span when it has one.
pub fn locate(what: &'static str, path: &str, text: &str, e: &toml::de::Error) -> ScenarioError {
    let message = e.message().trim_end().to_string();
    let Some(span) = e.span().filter(|s| s.start <= text.len()) else {
        return ScenarioError::File {
            what,
            path: path.to_string(),
            message,
        };
    };
    // The span may end inside a multi-byte character; walk back to a boundary.
    let mut start = span.start;
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let source_line = text[line_start..line_end]
        .trim_end_matches('\r')
        .to_string();
    let column = text[line_start..start].chars().count() + 1;
    let mut end = span.end.clamp(start, line_end);
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    ScenarioError::Syntax {
        what,
        path: path.to_string(),
        line: text[..line_start].matches('\n').count() + 1,
        column,
        width: text[start..end].chars().count(),
        source_line,
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Doc {
        phi0: Option<f64>,
        period: Option<String>,
    }

    #[test]
    fn a_syntax_error_names_the_line_column_and_offending_text() {
        let text = "phi0 = 0.5\nperiod = \"0.3pi\n";
        let message = parse::<Doc>("scenario file", "s.toml", text)
            .unwrap_err()
            .to_string();
        let lines: Vec<&str> = message.lines().collect();
        assert!(
            lines[0].starts_with("scenario file s.toml: line 2, column "),
            "{message}"
        );
        assert!(lines[0].contains("invalid basic string"), "{message}");
        assert_eq!(lines[1], "  2 | period = \"0.3pi");
        // The marker sits under the column named in the first line.
        let column: usize = lines[0]
            .split("column ")
            .nth(1)
            .and_then(|s| s.split(':').next())
            .and_then(|s| s.parse().ok())
            .unwrap();
        let marker = lines[2].strip_prefix("    | ").unwrap();
        assert_eq!(marker.find('^'), Some(column - 1), "{message}");
    }

    #[test]
    fn a_type_error_points_at_the_value() {
        let text = "phi0 = \"half\"\n";
        let e = parse::<Doc>("scenario file", "s.toml", text).unwrap_err();
        match e {
            ScenarioError::Syntax {
                line,
                column,
                width,
                ..
            } => assert_eq!((line, column, width), (1, 8, 6)),
            other => panic!("{other}"),
        }
    }
}
