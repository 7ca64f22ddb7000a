//! The label markup of the drawings and its layout: subscripts and superscripts as in the
//! paper (`u_s/A`, `Δφ/Δφ^M`, `v_s/v_s^*`, `T^{−1/2}`).
//!
//! Markup: `_` and `^` make what follows a subscript / superscript: a group `{…}` (one level;
//! without its closing brace it runs to the end), else the run of letters and digits that
//! follows (`T_pe`, `A_max`, `φ_0`), else the one character (`v_s^*`); `\_`, `\^`,
//! `\\` are the characters themselves, and a `_` or `^` with nothing after it is literal. An
//! apostrophe is set as the prime U+2032 (`σ'` → σ′), as TeX sets it.
//!
//! Layout (in pixels of a text of em size `s`, y measured upward from the baseline): scripts are
//! set at [`SCRIPT`]·s, a subscript's baseline [`SUB_DROP`]·s below the base line and a
//! superscript's [`SUP_RISE`]·s above it; each piece starts where the previous one ends,
//! except that a subscript directly followed by a superscript (or the reverse) is stacked: both
//! start at the same x and the text continues after the wider (as TeX sets `v_s^*`). The text's
//! box reaches [`ASCENT`]·size above and [`DESCENT`]·size below each piece's baseline.

/// Size of a script relative to the base size.
pub const SCRIPT: f64 = 0.7;
/// Drop of a subscript's baseline, as a fraction of the base size.
pub const SUB_DROP: f64 = 0.22;
/// Rise of a superscript's baseline, as a fraction of the base size.
pub const SUP_RISE: f64 = 0.4;
/// Height of the text above its baseline, as a fraction of its size (DejaVu Sans' ascender is
/// 0.76 em, the figure the SVG backend assumes for the top of a text).
pub const ASCENT: f64 = 0.76;
/// Depth of the text below its baseline, as a fraction of its size (DejaVu Sans' descender).
pub const DESCENT: f64 = 0.24;

/// The vertical position of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// On the baseline.
    Base,
    /// Subscript.
    Sub,
    /// Superscript.
    Sup,
}

/// A maximal piece of text at one level.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Run {
    /// The characters.
    pub text: String,
    /// Where they sit.
    pub level: Level,
}

/// Parses `markup` into runs (adjacent characters of one level merged; no empty run).
pub fn parse(markup: &str) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    let mut push = |c: char, level: Level| match runs.last_mut() {
        Some(r) if r.level == level => r.text.push(c),
        _ => runs.push(Run {
            text: c.to_string(),
            level,
        }),
    };
    let mut chars = markup.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => push(chars.next().unwrap_or('\\'), Level::Base),
            '_' | '^' if chars.peek().is_some() => {
                let level = if c == '_' { Level::Sub } else { Level::Sup };
                if chars.peek() == Some(&'{') {
                    chars.next();
                    for g in chars.by_ref() {
                        if g == '}' {
                            break;
                        }
                        push(g, level);
                    }
                } else if let Some(g) = chars.next() {
                    push(g, level);
                    if g.is_alphanumeric() {
                        while let Some(&w) = chars.peek().filter(|w| w.is_alphanumeric()) {
                            push(w, level);
                            chars.next();
                        }
                    }
                }
            }
            '\'' => push('′', Level::Base),
            _ => push(c, Level::Base),
        }
    }
    runs
}

/// The text of `markup` without its markup (`Δφ^M` → `ΔφM`).
pub fn plain(markup: &str) -> String {
    parse(markup).into_iter().map(|r| r.text).collect()
}

/// A run placed: its text, where its baseline starts, and its size.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The characters.
    pub text: String,
    /// Start of the piece along the baseline, pixels from the start of the text.
    pub x: f64,
    /// Height of the piece's baseline above the text's baseline, pixels.
    pub rise: f64,
    /// Em size of the piece, pixels.
    pub size: f64,
}

/// A laid-out line of text.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The pieces, in order.
    pub pieces: Vec<Piece>,
    /// Advance width of the whole text, pixels.
    pub width: f64,
    /// Height of the box above the baseline, pixels.
    pub ascent: f64,
    /// Depth of the box below the baseline, pixels.
    pub descent: f64,
}

/// Lays out `markup` at em size `size`; `advance(text, size)` is the advance width of a piece
/// of plain text at that size.
pub fn layout(markup: &str, size: f64, advance: impl Fn(&str, f64) -> f64) -> Line {
    let mut pieces = Vec::new();
    let (mut x, mut ascent, mut descent) = (0.0f64, ASCENT * size, DESCENT * size);
    // The last script if it is not yet stacked with another: its level, start and end.
    let mut pending: Option<(Level, f64, f64)> = None;
    for run in parse(markup) {
        let (piece_size, rise) = match run.level {
            Level::Base => (size, 0.0),
            Level::Sub => (SCRIPT * size, -SUB_DROP * size),
            Level::Sup => (SCRIPT * size, SUP_RISE * size),
        };
        let width = advance(&run.text, piece_size);
        let start = match pending {
            Some((level, start, end)) if run.level != Level::Base && run.level != level => {
                x = end.max(start + width);
                pending = None;
                start
            }
            _ => {
                let start = x;
                x += width;
                pending = (run.level != Level::Base).then_some((run.level, start, x));
                start
            }
        };
        ascent = ascent.max(rise + ASCENT * piece_size);
        descent = descent.max(DESCENT * piece_size - rise);
        pieces.push(Piece {
            text: run.text,
            x: start,
            rise,
            size: piece_size,
        });
    }
    Line {
        pieces,
        width: x,
        ascent,
        descent,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn run(text: &str, level: Level) -> Run {
        Run {
            text: text.into(),
            level,
        }
    }

    /// Every character advances half its size: widths are exact.
    fn mono(text: &str, size: f64) -> f64 {
        0.5 * size * text.chars().count() as f64
    }

    #[test]
    fn scripts_of_one_character_and_of_a_group() {
        assert_eq!(
            parse("Δφ/Δφ^M"),
            [run("Δφ/Δφ", Level::Base), run("M", Level::Sup)]
        );
        assert_eq!(
            parse("u_s/A"),
            [
                run("u", Level::Base),
                run("s", Level::Sub),
                run("/A", Level::Base)
            ]
        );
        assert_eq!(
            parse("T^{−1/2} x"),
            [
                run("T", Level::Base),
                run("−1/2", Level::Sup),
                run(" x", Level::Base)
            ]
        );
        // A word is one script; a non-alphanumeric character is one.
        assert_eq!(
            parse("T_pe [s]"),
            [
                run("T", Level::Base),
                run("pe", Level::Sub),
                run(" [s]", Level::Base)
            ]
        );
        assert_eq!(
            parse("RMS_X |φ|"),
            [
                run("RMS", Level::Base),
                run("X", Level::Sub),
                run(" |φ|", Level::Base)
            ]
        );
        assert_eq!(
            parse("v_s^*/c"),
            [
                run("v", Level::Base),
                run("s", Level::Sub),
                run("*", Level::Sup),
                run("/c", Level::Base)
            ]
        );
        // Escapes, a trailing marker and an unclosed group.
        assert_eq!(parse(r"a\_b^"), [run("a_b^", Level::Base)]);
        assert_eq!(
            parse("x_{ab"),
            [run("x", Level::Base), run("ab", Level::Sub)]
        );
        assert_eq!(plain("v_s/v_s^*"), "vs/vs*");
        assert_eq!(plain("σ'/A"), "σ′/A");
    }

    #[test]
    fn pieces_sit_at_their_offsets_and_sizes() {
        // u_s/A at 20 px: "u" 10 px wide, "s" at 14 px is 7 px wide and 4.4 px down.
        let line = layout("u_s/A", 20.0, mono);
        let p = &line.pieces;
        assert_eq!(p.len(), 3);
        assert_abs_diff_eq!(p[0].x, 0.0);
        assert_abs_diff_eq!(p[1].x, 10.0);
        assert_abs_diff_eq!(p[1].size, 14.0, epsilon = 1e-12);
        assert_abs_diff_eq!(p[1].rise, -4.4, epsilon = 1e-12);
        assert_abs_diff_eq!(p[2].x, 17.0, epsilon = 1e-12);
        assert_abs_diff_eq!(line.width, 37.0, epsilon = 1e-12);
        // The subscript deepens the box: 0.24·14 + 4.4 = 7.76 > 0.24·20.
        assert_abs_diff_eq!(line.descent, 7.76, epsilon = 1e-12);
        assert_abs_diff_eq!(line.ascent, 15.2, epsilon = 1e-12);
        // Δφ^M: the superscript raises the top to 8 + 0.76·14 = 18.64.
        let line = layout("Δφ^M", 20.0, mono);
        assert_abs_diff_eq!(line.pieces[1].rise, 8.0, epsilon = 1e-12);
        assert_abs_diff_eq!(line.ascent, 18.64, epsilon = 1e-12);
    }

    #[test]
    fn a_superscript_stacks_on_a_subscript() {
        // v_{ss}^* at 20 px: "ss" (14 px) and "*" (7 px) both start at 10; the text continues
        // after the wider, and a further base run starts at 24.
        let line = layout("v_{ss}^*/c", 20.0, mono);
        let p = &line.pieces;
        assert_abs_diff_eq!(p[1].x, 10.0);
        assert_abs_diff_eq!(p[2].x, 10.0);
        assert_abs_diff_eq!(p[3].x, 24.0, epsilon = 1e-12);
        assert_abs_diff_eq!(line.width, 44.0, epsilon = 1e-12);
        // A second subscript after a stacked pair does not stack again.
        let line = layout("v_s^*_t", 20.0, mono);
        assert_abs_diff_eq!(line.pieces[3].x, 17.0, epsilon = 1e-12);
    }
}
