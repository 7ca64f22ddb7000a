//! Parsing numbers that may carry a factor of π: `0.3pi`, `pi`, `2*pi`, `10π`, `0.94`.

use serde::{Deserialize, Serialize};

/// A number that may be written as a multiple of π in TOML (`period = "0.3pi"`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PiNumber {
    /// A plain number.
    Number(f64),
    /// A string such as `"0.3pi"`.
    Text(String),
}

/// Parses `s` as a number, optionally followed by `pi` or `π` (optionally joined by `*`).
/// Returns `None` when `s` is not of that form.
pub fn parse_pi_number(s: &str) -> Option<f64> {
    let t = s.trim();
    let (number, factor) = if let Some(stripped) = t.strip_suffix("pi") {
        (stripped, std::f64::consts::PI)
    } else if let Some(stripped) = t.strip_suffix('π') {
        (stripped, std::f64::consts::PI)
    } else {
        (t, 1.0)
    };
    let number = number.trim().trim_end_matches('*').trim();
    let value = if number.is_empty() && factor != 1.0 {
        1.0
    } else {
        number.parse::<f64>().ok()?
    };
    let v = value * factor;
    v.is_finite().then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn pi_suffixes_are_understood() {
        assert_eq!(parse_pi_number("0.3pi"), Some(0.3 * PI));
        assert_eq!(parse_pi_number("pi"), Some(PI));
        assert_eq!(parse_pi_number("2*pi"), Some(2.0 * PI));
        assert_eq!(parse_pi_number("10π"), Some(10.0 * PI));
        assert_eq!(parse_pi_number(" 0.94 "), Some(0.94));
        assert_eq!(parse_pi_number("1e-3pi"), Some(1e-3 * PI));
        assert_eq!(parse_pi_number("abc"), None);
        assert_eq!(parse_pi_number("pipi"), None);
        assert_eq!(parse_pi_number("inf"), None);
    }
}
