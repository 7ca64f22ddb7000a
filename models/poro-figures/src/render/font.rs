//! The TrueType font of the drawings, loaded at run time (no C font library is involved).
//!
//! The file named by the environment variable `POROFONT` is used if it is set; otherwise the
//! first of [`STANDARD_FONTS`] that exists (DejaVu Sans, Debian package `fonts-dejavu-core`).
//! The font is registered once per process with the plotting crate as the family
//! [`FAMILY`]; the SVG output names the same family, so a viewer substitutes its own
//! sans-serif face.

use ab_glyph::FontRef;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use thiserror::Error;

/// Environment variable naming a `.ttf` file to use instead of the standard paths.
pub const FONT_VARIABLE: &str = "POROFONT";

/// The family name under which the font is registered (and which the SVG names).
pub const FAMILY: &str = "sans-serif";

/// Where a font is looked for when `POROFONT` is unset, in this order.
pub const STANDARD_FONTS: [&str; 6] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/Library/Fonts/Arial Unicode.ttf",
];

/// No usable font.
#[derive(Debug, Clone, Error)]
#[error(
    "no usable TrueType font: tried {tried}; install the Debian package fonts-dejavu-core \
     or set {FONT_VARIABLE} to a .ttf file"
)]
pub struct FontNotFound {
    /// The paths tried and why each failed.
    pub tried: String,
}

/// The font file used and its parsed face (kept for the life of the process).
type Loaded = (PathBuf, FontRef<'static>);

static REGISTERED: OnceLock<Result<Loaded, FontNotFound>> = OnceLock::new();

/// Loads and registers the font (once per process); returns the file used.
pub fn ensure_font() -> Result<PathBuf, FontNotFound> {
    REGISTERED
        .get_or_init(load_and_register)
        .clone()
        .map(|(path, _)| path)
}

/// The parsed font face, for measuring and rasterising glyphs ([`super::text`]); loads and
/// registers the font first if needed.
pub fn face() -> Result<FontRef<'static>, FontNotFound> {
    REGISTERED
        .get_or_init(load_and_register)
        .clone()
        .map(|(_, face)| face)
}

fn load_and_register() -> Result<Loaded, FontNotFound> {
    let candidates: Vec<PathBuf> = match std::env::var_os(FONT_VARIABLE) {
        Some(path) => vec![PathBuf::from(path)],
        None => STANDARD_FONTS.iter().map(PathBuf::from).collect(),
    };
    let mut tried = Vec::new();
    for path in &candidates {
        match register(path) {
            Ok(face) => return Ok((path.clone(), face)),
            Err(why) => tried.push(format!("{} ({why})", path.display())),
        }
    }
    let source = if std::env::var_os(FONT_VARIABLE).is_some() {
        format!("{FONT_VARIABLE} = ")
    } else {
        String::new()
    };
    Err(FontNotFound {
        tried: format!("{source}{}", tried.join(", ")),
    })
}

fn register(path: &Path) -> Result<FontRef<'static>, String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    // The plotting crate keeps fonts for the life of the process; this runs once per process.
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    let not_a_font = "not a TrueType/OpenType font";
    let face = FontRef::try_from_slice(bytes).map_err(|_| not_a_font.to_string())?;
    plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, bytes)
        .map_err(|_| not_a_font.to_string())?;
    Ok(face)
}
