//! Rendered frames and how they are written.
//!
//! By extension: `.png` is 8-bit sRGB after exposure (radiance × `2^exposure`, clamped to
//! `[0, 1]`, then the sRGB transfer curve); `.exr` and `.pfm` are linear radiance in 32-bit
//! float, untouched by exposure. Rows are stored top first in memory; PFM's bottom-first order
//! is handled on writing.

use image::{ImageBuffer, Rgb, RgbImage};
use std::fmt;
use std::io::Write;
use std::path::Path;

/// What the shading saw at a pixel's first sample, for the first light (see
/// [`AuxBuffers::first_light`]). Cosines are in the shading frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitSample {
    /// `c = N·H`, the variable of the half-vector lobes.
    pub n_dot_h: f32,
    pub n_dot_l: f32,
    pub n_dot_v: f32,
}

/// Per-pixel extras, filled when [`crate::RenderOptions::aux`] is set.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct AuxBuffers {
    /// Fraction of the pixel's samples that hit the object, `[0, 1]`.
    pub coverage: Vec<f32>,
    /// At the first sample: `Some` where the object is hit, both `N·L` and `N·V` are positive
    /// for the first light and (with shadows on) the light is not blocked; `None` elsewhere.
    pub first_light: Vec<Option<LitSample>>,
}

/// A rendered image: linear RGB radiance (W·m⁻²·sr⁻¹), row-major, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<[f32; 3]>,
    pub aux: Option<AuxBuffers>,
}

/// Why a frame could not be written.
#[derive(Debug)]
pub enum OutputError {
    UnknownFormat(String),
    Io(String, std::io::Error),
    Encode(String, image::ImageError),
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutputError::UnknownFormat(path) => write!(
                f,
                "cannot tell the image format of '{path}': use .png (8-bit sRGB), .exr or .pfm (linear float)"
            ),
            OutputError::Io(path, e) => write!(f, "cannot write '{path}': {e}"),
            OutputError::Encode(path, e) => write!(f, "cannot encode '{path}': {e}"),
        }
    }
}

impl std::error::Error for OutputError {}

/// The sRGB transfer curve (IEC 61966-2-1) of a linear value in `[0, 1]`.
#[inline]
pub fn srgb_encode(linear: f32) -> f32 {
    let x = linear.clamp(0.0, 1.0);
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// A linear value to an 8-bit sRGB code after multiplying by `scale` (NaN gives 0).
#[inline]
pub fn srgb8(linear: f32, scale: f32) -> u8 {
    let v = linear * scale;
    let v = if v.is_nan() { 0.0 } else { v };
    (srgb_encode(v) * 255.0 + 0.5) as u8
}

impl Frame {
    /// A black frame.
    pub fn black(width: u32, height: u32) -> Frame {
        Frame {
            width,
            height,
            pixels: vec![[0.0; 3]; (width as usize) * (height as usize)],
            aux: None,
        }
    }

    /// The radiance at pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> [f32; 3] {
        self.pixels[(y * self.width + x) as usize]
    }

    /// The 8-bit sRGB image after `exposure` stops.
    pub fn to_srgb8(&self, exposure: f32) -> RgbImage {
        let scale = exposure.exp2();
        let mut bytes = Vec::with_capacity(self.pixels.len() * 3);
        for p in &self.pixels {
            bytes.extend(p.iter().map(|&c| srgb8(c, scale)));
        }
        ImageBuffer::from_raw(self.width, self.height, bytes).expect("buffer size matches")
    }

    /// Writes the frame; the format follows the extension (see the module documentation).
    pub fn save(&self, path: &Path, exposure: f32) -> Result<(), OutputError> {
        let name = path.display().to_string();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("png") => self
                .to_srgb8(exposure)
                .save_with_format(path, image::ImageFormat::Png)
                .map_err(|e| OutputError::Encode(name, e)),
            Some("exr") => {
                let data: Vec<f32> = self.pixels.iter().flatten().copied().collect();
                let img: ImageBuffer<Rgb<f32>, Vec<f32>> =
                    ImageBuffer::from_raw(self.width, self.height, data)
                        .expect("buffer size matches");
                img.save_with_format(path, image::ImageFormat::OpenExr)
                    .map_err(|e| OutputError::Encode(name, e))
            }
            Some("pfm") => self.write_pfm(path).map_err(|e| OutputError::Io(name, e)),
            _ => Err(OutputError::UnknownFormat(name)),
        }
    }

    /// Portable float map: `PF`, size, `-1.0` (little-endian), rows bottom first.
    fn write_pfm(&self, path: &Path) -> std::io::Result<()> {
        let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
        write!(out, "PF\n{} {}\n-1.0\n", self.width, self.height)?;
        for row in self.pixels.chunks(self.width as usize).rev() {
            for c in row.iter().flatten() {
                out.write_all(&c.to_le_bytes())?;
            }
        }
        out.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_curve_end_points() {
        assert_eq!(srgb8(0.0, 1.0), 0);
        assert_eq!(srgb8(1.0, 1.0), 255);
        assert_eq!(srgb8(5.0, 1.0), 255);
        assert_eq!(srgb8(f32::NAN, 1.0), 0);
        assert_eq!(srgb8(0.5, 2.0), 255);
        // Linear 0.214 is about mid grey.
        assert!((srgb8(0.214, 1.0) as i32 - 128).abs() <= 1);
    }

    #[test]
    fn writes_every_format() {
        let dir = std::env::temp_dir().join(format!("brdfx-render-out-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut frame = Frame::black(3, 2);
        frame.pixels[1] = [0.25, 0.5, 2.0];
        for ext in ["png", "exr", "pfm"] {
            let path = dir.join(format!("f.{ext}"));
            frame.save(&path, 1.0).unwrap();
            assert!(std::fs::metadata(&path).unwrap().len() > 0);
        }
        let exr = image::open(dir.join("f.exr")).unwrap().into_rgb32f();
        assert_eq!(exr.get_pixel(1, 0).0, [0.25, 0.5, 2.0]);
        let png = image::open(dir.join("f.png")).unwrap().into_rgb8();
        assert_eq!(png.get_pixel(1, 0).0, [srgb8(0.25, 2.0), 255, 255]);
        let pfm = std::fs::read(dir.join("f.pfm")).unwrap();
        assert_eq!(pfm.len(), "PF\n3 2\n-1.0\n".len() + 3 * 2 * 12);
        assert!(frame.save(&dir.join("f.bmp"), 0.0).is_err());
    }
}
