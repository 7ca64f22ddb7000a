//! A load table: CSV rows `t,value` (an optional header line `t,value`, blank lines and lines
//! starting with `#` ignored), at least two rows, `t ≥ 0` strictly increasing, every number
//! finite. Read into the monotone cubic of [`super::pchip`]. A bad row is a
//! [`PoroError::Table`] naming the file, the line (from 1) and the offending text.

use super::pchip::MonotoneCubic;
use crate::PoroError;

/// The header a table may start with.
pub const TABLE_HEADER: &str = "t,value";

/// Parses the text of the table file `path` (the name is for messages only).
pub fn parse_table(path: &str, text: &str) -> Result<MonotoneCubic, PoroError> {
    let bad = |line: usize, value: &str, reason: String| PoroError::Table {
        path: path.to_string(),
        line,
        value: value.to_string(),
        reason,
    };
    let (mut t, mut f) = (Vec::new(), Vec::new());
    let mut last_line = 0;
    let mut seen_row = false;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        last_line = line;
        let row = raw.trim();
        if row.is_empty() || row.starts_with('#') {
            continue;
        }
        let header = !seen_row && row.replace(' ', "").eq_ignore_ascii_case(TABLE_HEADER);
        seen_row = true;
        if header {
            continue;
        }
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if fields.len() != 2 {
            return Err(bad(
                line,
                row,
                format!("{} fields; a row is `t,value`", fields.len()),
            ));
        }
        let number = |text: &str, what: &str| -> Result<f64, PoroError> {
            match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(bad(line, text, format!("{what} is not a finite number"))),
            }
        };
        let (time, value) = (number(fields[0], "t")?, number(fields[1], "value")?);
        if time < 0.0 {
            return Err(bad(line, fields[0], "t must be ≥ 0".to_string()));
        }
        if let Some(&previous) = t.last() {
            if time <= previous {
                return Err(bad(
                    line,
                    fields[0],
                    format!("t must increase strictly (the row before has t = {previous})"),
                ));
            }
        }
        t.push(time);
        f.push(value);
    }
    if t.len() < 2 {
        return Err(bad(
            last_line.max(1),
            text.lines().last().unwrap_or(""),
            format!("{} rows; a table needs at least 2", t.len()),
        ));
    }
    // Rows were checked above: finite, increasing, at least two.
    MonotoneCubic::new(t, f).ok_or_else(|| bad(1, "", "not a valid table".to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_rows_with_or_without_a_header() {
        let p = parse_table("a.csv", "t,value\n0,0\n# comment\n\n1, 0.5\n2,0.5\n").unwrap();
        assert_eq!(p.knots(), [0.0, 1.0, 2.0]);
        assert_eq!(p.values(), [0.0, 0.5, 0.5]);
        let q = parse_table("b.csv", "0,0\n1,0.5\n").unwrap();
        assert_eq!(q.values(), [0.0, 0.5]);
    }

    #[test]
    fn names_the_file_line_and_value_of_a_bad_row() {
        let cases = [
            ("0,0\n1,0.1\n0.5,0.2\n", 3, "0.5", "increase"),
            ("0,0\n1,abc\n", 2, "abc", "value"),
            ("0,0\n1,0.1,7\n", 2, "1,0.1,7", "fields"),
            ("0,0\n-1,0.1\n", 2, "-1", "≥ 0"),
            ("0,0\n1,inf\n", 2, "inf", "finite"),
            ("t,value\n0,0\n", 2, "0,0", "at least 2"),
        ];
        for (text, line, value, reason) in cases {
            match parse_table("load.csv", text) {
                Err(PoroError::Table {
                    path,
                    line: l,
                    value: v,
                    reason: r,
                }) => {
                    assert_eq!(path, "load.csv");
                    assert_eq!((l, v.as_str()), (line, value), "{text}");
                    assert!(r.contains(reason), "{r}");
                }
                other => panic!("{text}: {other:?}"),
            }
        }
    }
}
