//! The bundled font: DejaVu Sans (Bitstream Vera licence, see
//! `assets/LICENSE-DejaVu.txt`), registered with plotters' `ab_glyph`
//! backend so that no system font library (fontconfig, freetype) is needed.

use std::sync::OnceLock;

/// The family name the figures ask for.
pub const FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Registers the bundled font (once; later calls return the first result).
pub fn register() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, DEJAVU_SANS)
            .map_err(|_| "the bundled font DejaVuSans.ttf could not be parsed".to_string())
    })
    .clone()
}
