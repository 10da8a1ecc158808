//! Rendered frames and how they are written.
//!
//! By extension: `.png` is 8-bit sRGB after exposure (radiance × `2^exposure`, clamped to
//! `[0, 1]`, then the sRGB transfer curve); `.exr` and `.pfm` are linear radiance in 32-bit
//! float, untouched by exposure. Rows are stored top first in memory; PFM's bottom-first order
//! is handled on writing.
//!
//! Every file is encoded in memory and written atomically ([`brdfx_io::write_atomic`]): a
//! failure leaves an existing file as it was. A frame with a NaN or infinite value is refused
//! ([`Frame::check_finite`]) in every format, the 8-bit one included, so no image we write
//! hides one. [`check_output_path`] checks a destination before any work is done.

use image::{ImageBuffer, Rgb, RgbImage};
use std::fmt;
use std::path::Path;

/// The image formats a frame can be written as, chosen by the file's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// `.png`: 8-bit sRGB after exposure.
    Png,
    /// `.exr`: OpenEXR, linear 32-bit float.
    Exr,
    /// `.pfm`: portable float map, linear 32-bit float.
    Pfm,
}

impl ImageFormat {
    /// The format `path`'s extension names (case-insensitive).
    pub fn from_path(path: &Path) -> Result<ImageFormat, OutputError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("png") => Ok(ImageFormat::Png),
            Some("exr") => Ok(ImageFormat::Exr),
            Some("pfm") => Ok(ImageFormat::Pfm),
            _ => Err(OutputError::UnknownFormat(path.display().to_string())),
        }
    }
}

/// Checks, before rendering, that a frame can be written to `path`: a known extension, not an
/// existing directory, and the nearest existing folder above it a folder (missing folders
/// are created on writing; nothing is created here).
pub fn check_output_path(path: &Path) -> Result<ImageFormat, OutputError> {
    let format = ImageFormat::from_path(path)?;
    let bad = |reason: &str| OutputError::BadPath(path.display().to_string(), reason.to_string());
    if path.is_dir() {
        return Err(bad("it is a directory"));
    }
    let mut ancestor = path.parent();
    while let Some(dir) = ancestor.filter(|d| !d.as_os_str().is_empty()) {
        if dir.exists() {
            if !dir.is_dir() {
                return Err(bad(&format!("'{}' is not a folder", dir.display())));
            }
            break;
        }
        ancestor = dir.parent();
    }
    Ok(format)
}

/// Writes `image` as a PNG file at `path`, atomically.
pub fn save_png(image: &RgbImage, path: &Path) -> Result<(), OutputError> {
    let name = path.display().to_string();
    let mut bytes = std::io::Cursor::new(Vec::new());
    image
        .write_to(&mut bytes, image::ImageFormat::Png)
        .map_err(|e| OutputError::Encode(name.clone(), e))?;
    write_file(path, bytes.get_ref())
}

/// Writes `bytes` to `path` atomically, as an [`OutputError`].
fn write_file(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    brdfx_io::write_atomic(path, bytes)
        .map_err(|e| OutputError::Io(path.display().to_string(), e.source))
}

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
    /// The destination cannot be written (a directory, or under a file); the reason.
    BadPath(String, String),
    /// A pixel holds a NaN or an infinity: the first one, row by row from the top.
    NonFinite {
        x: u32,
        y: u32,
        value: [f32; 3],
    },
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
            OutputError::BadPath(path, reason) => write!(f, "cannot write '{path}': {reason}"),
            OutputError::NonFinite { x, y, value } => write!(
                f,
                "the frame is not finite at pixel ({x}, {y}) (radiance {:?}); nothing was written \
                 (is a point light on the surface?)",
                value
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

    /// The frame of per-pixel radiance `sums` (row by row from the top, `width · height` of
    /// them) averaged over `count` samples (`1` for `0`).
    pub fn averaged(width: u32, height: u32, sums: &[[f64; 3]], count: u32) -> Frame {
        let mut frame = Frame::black(width, height);
        let scale = 1.0 / f64::from(count.max(1));
        for (pixel, sum) in frame.pixels.iter_mut().zip(sums) {
            *pixel = sum.map(|c| (c * scale) as f32);
        }
        frame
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

    /// The first pixel (row by row from the top) with a NaN or infinite channel, as an error.
    pub fn check_finite(&self) -> Result<(), OutputError> {
        let width = self.width.max(1) as usize;
        match self
            .pixels
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            None => Ok(()),
            Some(i) => Err(OutputError::NonFinite {
                x: (i % width) as u32,
                y: (i / width) as u32,
                value: self.pixels[i],
            }),
        }
    }

    /// Writes the frame; the format follows the extension (see the module documentation).
    /// A non-finite frame or an unknown extension writes nothing.
    pub fn save(&self, path: &Path, exposure: f32) -> Result<(), OutputError> {
        let format = ImageFormat::from_path(path)?;
        self.check_finite()?;
        let name = path.display().to_string();
        match format {
            ImageFormat::Png => save_png(&self.to_srgb8(exposure), path),
            ImageFormat::Exr => {
                let data: Vec<f32> = self.pixels.iter().flatten().copied().collect();
                let img: ImageBuffer<Rgb<f32>, Vec<f32>> =
                    ImageBuffer::from_raw(self.width, self.height, data)
                        .expect("buffer size matches");
                let mut bytes = std::io::Cursor::new(Vec::new());
                img.write_to(&mut bytes, image::ImageFormat::OpenExr)
                    .map_err(|e| OutputError::Encode(name, e))?;
                write_file(path, bytes.get_ref())
            }
            ImageFormat::Pfm => write_file(path, &self.pfm_bytes()),
        }
    }

    /// Portable float map: `PF`, size, `-1.0` (little-endian), rows bottom first.
    fn pfm_bytes(&self) -> Vec<u8> {
        let header = format!("PF\n{} {}\n-1.0\n", self.width, self.height);
        let mut out = Vec::with_capacity(header.len() + 12 * self.pixels.len());
        out.extend_from_slice(header.as_bytes());
        for row in self.pixels.chunks(self.width.max(1) as usize).rev() {
            for c in row.iter().flatten() {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        out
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

    #[test]
    fn non_finite_frames_are_refused_and_nothing_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let mut frame = Frame::black(4, 3);
        frame.pixels[2 * 4 + 1] = [1.0, f32::INFINITY, 0.0];
        frame.pixels[2 * 4 + 3] = [f32::NAN; 3];
        for ext in ["png", "exr", "pfm"] {
            let path = dir.path().join(format!("f.{ext}"));
            std::fs::write(&path, b"old").unwrap();
            let err = frame.save(&path, 0.0).unwrap_err().to_string();
            assert!(err.contains("pixel (1, 2)"), "{err}");
            assert_eq!(std::fs::read(&path).unwrap(), b"old", "{ext} kept");
        }
    }

    #[test]
    fn output_paths_are_checked_before_work() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(
            check_output_path(&dir.path().join("new/deeper/x.EXR")).unwrap(),
            ImageFormat::Exr
        );
        assert!(!dir.path().join("new").exists(), "nothing is created");
        let err = check_output_path(&dir.path().join("x.jpg")).unwrap_err();
        assert!(err.to_string().contains(".png"), "{err}");
        std::fs::write(dir.path().join("file"), b"").unwrap();
        let err = check_output_path(&dir.path().join("file/x.png")).unwrap_err();
        assert!(err.to_string().contains("is not a folder"), "{err}");
        let sub = dir.path().join("sub.png");
        std::fs::create_dir(&sub).unwrap();
        assert!(check_output_path(&sub).is_err());
    }
}
