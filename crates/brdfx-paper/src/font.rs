//! The one typeface of every figure: DejaVu Sans, embedded in the binary (`fonts/`, with its
//! licence) and registered with plotters as `sans-serif`, so that text never depends on the
//! fonts a machine has installed.

use plotters::style::{FontStyle, register_font};
use std::sync::OnceLock;

/// The family name every figure asks plotters for.
pub const FAMILY: &str = "sans-serif";

/// DejaVu Sans 2.37 (Bitstream Vera licence, `fonts/LICENSE`).
const DEJAVU_SANS: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// Registers the embedded font once; every drawing entry point calls this first. Fails only if
/// the embedded file were not a font (a build defect, reported rather than panicking).
pub fn ensure_registered() -> Result<(), String> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok());
    if ok {
        Ok(())
    } else {
        Err("the embedded DejaVu Sans font could not be read".to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::style::{FontDesc, IntoFont};

    #[test]
    fn the_embedded_font_measures_text() {
        ensure_registered().unwrap();
        let font: FontDesc = (FAMILY, 20.0).into_font();
        let (w, h) = font.box_size("f416 − f_B (1/sr)").unwrap();
        assert!(w > 100 && h > 10, "{w}×{h}");
    }
}
