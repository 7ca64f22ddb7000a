//! Physical quantities written with a unit (`2mm`, `0.5MPa`, `1Hz`, `2s`, `1e-15m^4/Ns`), read
//! into SI base units for `poro units` and the dimensional keys of a scenario.
//!
//! A quantity is a number, optionally followed by one of the units of its [`Dimension`]
//! (blanks between them allowed, units case-sensitive as in SI: `mm` is not `Mm`). A bare
//! number is in SI base units. The accepted units (documented in `docs/cli.md`):
//!
//! | dimension | SI unit | also accepted |
//! |---|---|---|
//! | length | `m` | `cm`, `mm`, `um`, `µm`, `nm` |
//! | pressure (modulus, stress) | `Pa` | `kPa`, `MPa`, `GPa` |
//! | viscosity | `Pa.s` (also `Pa·s`, `Pas`, `Pa*s`) | `mPa.s` (and the same spellings), `cP` |
//! | frequency | `Hz` | `mHz`, `kHz`; or a time (`2s`), read as the period 1/f |
//! | time | `s` | `ms`, `min`, `h` |
//! | intrinsic permeability | `m^2` (also `m2`, `m²`) | |
//! | hydraulic permeability | `m^4/Ns` (also `m^4/(N.s)`, `m^4/(N·s)`, `m4/Ns`) | |

/// What a quantity measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// Metres.
    Length,
    /// Pascals.
    Pressure,
    /// Pascal seconds.
    Viscosity,
    /// Hertz (or a period, a time).
    Frequency,
    /// Seconds.
    Time,
    /// Square metres.
    IntrinsicPermeability,
    /// m⁴/(N·s).
    HydraulicPermeability,
}

impl Dimension {
    /// The units accepted, with their factor to the SI base unit.
    fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Dimension::Length => &[
                ("m", 1.0),
                ("cm", 1e-2),
                ("mm", 1e-3),
                ("um", 1e-6),
                ("µm", 1e-6),
                ("μm", 1e-6),
                ("nm", 1e-9),
            ],
            Dimension::Pressure => &[("Pa", 1.0), ("kPa", 1e3), ("MPa", 1e6), ("GPa", 1e9)],
            Dimension::Viscosity => &[("Pa.s", 1.0), ("mPa.s", 1e-3), ("cP", 1e-3)],
            Dimension::Frequency => &[("Hz", 1.0), ("mHz", 1e-3), ("kHz", 1e3)],
            Dimension::Time => &[("s", 1.0), ("ms", 1e-3), ("min", 60.0), ("h", 3600.0)],
            Dimension::IntrinsicPermeability => &[("m^2", 1.0)],
            Dimension::HydraulicPermeability => &[("m^4/N.s", 1.0)],
        }
    }

    /// The SI unit, as printed.
    pub fn si_unit(self) -> &'static str {
        match self {
            Dimension::Length => "m",
            Dimension::Pressure => "Pa",
            Dimension::Viscosity => "Pa·s",
            Dimension::Frequency => "Hz",
            Dimension::Time => "s",
            Dimension::IntrinsicPermeability => "m²",
            Dimension::HydraulicPermeability => "m⁴/(N·s)",
        }
    }

    /// What is allowed, in words (for error messages).
    pub fn allowed(self) -> String {
        let units: Vec<&str> = self.units().iter().map(|(u, _)| *u).collect();
        let extra = if self == Dimension::Frequency {
            " or a period with a time unit (s, ms, min, h)"
        } else {
            ""
        };
        format!(
            "a positive number in {} or with a unit: {}{extra}",
            self.si_unit(),
            units.join(", ")
        )
    }
}

/// A quantity read from text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The value in the SI base unit of its dimension.
    pub si: f64,
    /// Whether the text named a unit (a bare number is in SI units, but the reader may have
    /// meant another quantity: `poro units` says so for a bare permeability).
    pub unit_given: bool,
}

/// Spellings that mean the same unit: `·`, `*` and blanks as `.`, parentheses dropped,
/// `²`/`2` and `⁴`/`4` after `m` as powers, `Pas` as `Pa.s`, `Ns` as `N.s`.
fn normalise(unit: &str) -> String {
    let mut u: String = unit
        .chars()
        .filter(|c| !matches!(c, '(' | ')'))
        .map(|c| match c {
            '·' | '*' | ' ' => '.',
            c => c,
        })
        .collect();
    for (from, to) in [
        ("m²", "m^2"),
        ("m⁴", "m^4"),
        ("m4/", "m^4/"),
        ("/Ns", "/N.s"),
        ("Pas", "Pa.s"),
    ] {
        u = u.replace(from, to);
    }
    if u == "m2" {
        u = "m^2".to_string();
    }
    u
}

/// The quantity of `dimension` written `text`, or what is allowed.
pub fn parse_quantity(text: &str, dimension: Dimension) -> Result<Quantity, String> {
    let text = text.trim();
    // The longest prefix that reads as a number is the value; the rest is the unit.
    let split = (1..=text.len())
        .rev()
        .filter(|&i| text.is_char_boundary(i))
        .find(|&i| text[..i].trim().parse::<f64>().is_ok());
    let Some(split) = split else {
        return Err(dimension.allowed());
    };
    let value: f64 = text[..split]
        .trim()
        .parse()
        .map_err(|_| dimension.allowed())?;
    let unit = text[split..].trim();
    if !(value > 0.0 && value.is_finite()) {
        return Err(dimension.allowed());
    }
    if unit.is_empty() {
        return Ok(Quantity {
            si: value,
            unit_given: false,
        });
    }
    let unit = normalise(unit);
    if let Some((_, factor)) = dimension.units().iter().find(|(u, _)| *u == unit) {
        return Ok(Quantity {
            si: value * factor,
            unit_given: true,
        });
    }
    if dimension == Dimension::Frequency {
        if let Some((_, factor)) = Dimension::Time.units().iter().find(|(u, _)| *u == unit) {
            return Ok(Quantity {
                si: 1.0 / (value * factor),
                unit_given: true,
            });
        }
    }
    Err(dimension.allowed())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si(text: &str, d: Dimension) -> f64 {
        parse_quantity(text, d).unwrap().si
    }

    #[test]
    fn units_convert_to_si_and_bare_numbers_are_si() {
        assert_eq!(si("2mm", Dimension::Length), 2e-3);
        assert_eq!(si(" 2 mm ", Dimension::Length), 2e-3);
        assert_eq!(si("200um", Dimension::Length), 200.0 * 1e-6);
        assert_eq!(si("0.5MPa", Dimension::Pressure), 0.5e6);
        assert_eq!(si("1e-3Pa.s", Dimension::Viscosity), 1e-3);
        assert_eq!(si("1 mPa·s", Dimension::Viscosity), 1e-3);
        assert_eq!(si("1cP", Dimension::Viscosity), 1e-3);
        assert_eq!(si("1Hz", Dimension::Frequency), 1.0);
        assert_eq!(si("2s", Dimension::Frequency), 0.5);
        assert_eq!(si("2min", Dimension::Time), 120.0);
        assert_eq!(si("1e-15m^4/Ns", Dimension::HydraulicPermeability), 1e-15);
        assert_eq!(
            si("1e-15 m^4/(N·s)", Dimension::HydraulicPermeability),
            1e-15
        );
        assert_eq!(si("7.5e-18m^2", Dimension::IntrinsicPermeability), 7.5e-18);
        assert_eq!(si("7.5e-18m²", Dimension::IntrinsicPermeability), 7.5e-18);
        let bare = parse_quantity("1e-15", Dimension::IntrinsicPermeability).unwrap();
        assert_eq!((bare.si, bare.unit_given), (1e-15, false));
    }

    #[test]
    fn wrong_units_and_values_say_what_is_allowed() {
        for (text, d) in [
            ("2kg", Dimension::Length),
            ("2Mm", Dimension::Length),
            ("1e-15m^4/Ns", Dimension::IntrinsicPermeability),
            ("-1mm", Dimension::Length),
            ("0", Dimension::Pressure),
            ("mm", Dimension::Length),
            ("inf", Dimension::Length),
            ("2Pa", Dimension::Frequency),
        ] {
            let message = parse_quantity(text, d).unwrap_err();
            assert!(
                message.starts_with("a positive number in "),
                "{text}: {message}"
            );
        }
        assert_eq!(
            Dimension::Length.allowed(),
            "a positive number in m or with a unit: m, cm, mm, um, µm, μm, nm"
        );
    }
}
