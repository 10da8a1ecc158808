//! Reading latitude–longitude environment images: OpenEXR (`.exr`) and Radiance RGBE (`.hdr`)
//! through the `image` crate, and portable float maps (`.pfm`) by [`parse_pfm`]. Every file is
//! read through [`brdfx_io::read_capped`]; every problem is one line naming the file.
//!
//! Texels come out row-major with the **top row first** (a PFM's rows, stored bottom first,
//! are flipped), linear RGB; a non-finite texel is an error, a negative channel (filtering
//! ringing in real captures) is read as zero.

use glam::Vec3;
use std::fmt;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// The largest environment file read, bytes.
pub const MAX_ENVIRONMENT_BYTES: u64 = 1 << 30;
/// The largest side of an environment image, texels.
pub const MAX_ENVIRONMENT_SIDE: u32 = 16384;
/// The largest number of texels of an environment image (2^25: 8192 × 4096).
pub const MAX_ENVIRONMENT_TEXELS: u64 = 1 << 25;

/// An environment image as read: `width × height` texels, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentImage {
    pub width: usize,
    pub height: usize,
    pub texels: Vec<Vec3>,
}

/// Why an environment image could not be read.
#[derive(Debug)]
pub enum EnvironmentFileError {
    Read(brdfx_io::ReadError),
    /// The file's content is wrong: the file and the problem, in one line.
    Format(PathBuf, String),
}

impl fmt::Display for EnvironmentFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnvironmentFileError::Read(e) => e.fmt(f),
            EnvironmentFileError::Format(path, problem) => {
                write!(f, "environment map '{}': {problem}", path.display())
            }
        }
    }
}

impl std::error::Error for EnvironmentFileError {}

/// Checks an image size against the caps.
fn check_size(width: u64, height: u64) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("the image is empty ({width}x{height})"));
    }
    let side = u64::from(MAX_ENVIRONMENT_SIDE);
    if width > side || height > side || width * height > MAX_ENVIRONMENT_TEXELS {
        return Err(format!(
            "{width}x{height} texels exceed the limit (each side at most {side}, at most \
             {MAX_ENVIRONMENT_TEXELS} texels)"
        ));
    }
    Ok(())
}

/// The texels of RGB float data, checked finite, negatives read as zero.
fn texels_from_floats(data: &[f32]) -> Result<Vec<Vec3>, String> {
    data.chunks_exact(3)
        .enumerate()
        .map(|(k, c)| {
            let c = Vec3::from_slice(c);
            if c.is_finite() {
                Ok(c.max(Vec3::ZERO))
            } else {
                Err(format!("texel {k} is not finite ({c})"))
            }
        })
        .collect()
}

/// Reads a portable float map: `PF` (RGB) or `Pf` (grey), whitespace, width, height, a scale
/// whose sign gives the byte order (negative: little-endian), one whitespace byte, then
/// `width · height` pixels of 4-byte floats, rows **bottom first**. Returns the texels top
/// row first.
pub fn parse_pfm(bytes: &[u8]) -> Result<EnvironmentImage, String> {
    let mut pos = 0usize;
    let mut token = |what: &str| -> Result<String, String> {
        while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        let start = pos;
        while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() && pos - start < 32 {
            pos += 1;
        }
        if start == pos {
            return Err(format!("the PFM header ends before its {what}"));
        }
        Ok(String::from_utf8_lossy(&bytes[start..pos]).into_owned())
    };
    let channels = match token("type")?.as_str() {
        "PF" => 3,
        "Pf" => 1,
        other => {
            return Err(format!(
                "not a PFM file (starts with '{}', expected 'PF' or 'Pf')",
                other.escape_default()
            ));
        }
    };
    let number = |text: String, what: &str| -> Result<u64, String> {
        text.parse().map_err(|_| {
            format!(
                "the PFM {what} '{}' is not a whole number",
                text.escape_default()
            )
        })
    };
    let width = number(token("width")?, "width")?;
    let height = number(token("height")?, "height")?;
    let scale_text = token("scale")?;
    let scale: f32 = scale_text
        .parse()
        .ok()
        .filter(|s: &f32| s.is_finite() && *s != 0.0)
        .ok_or_else(|| {
            format!(
                "the PFM scale '{}' is not a non-zero number",
                scale_text.escape_default()
            )
        })?;
    check_size(width, height)?;
    // Exactly one whitespace byte ends the header.
    let data_start = pos + 1;
    let count = (width * height) as usize * channels;
    let expected = count * 4;
    let available = bytes.len().saturating_sub(data_start);
    if available != expected {
        return Err(format!(
            "{width}x{height} PFM needs {expected} bytes of pixels, the file has {available}"
        ));
    }
    let little = scale < 0.0;
    let floats: Vec<f32> = bytes[data_start..]
        .chunks_exact(4)
        .map(|b| {
            let b = [b[0], b[1], b[2], b[3]];
            if little {
                f32::from_le_bytes(b)
            } else {
                f32::from_be_bytes(b)
            }
        })
        .collect();
    let rgb: Vec<f32> = if channels == 3 {
        floats
    } else {
        floats.iter().flat_map(|&g| [g; 3]).collect()
    };
    let (w, h) = (width as usize, height as usize);
    // Bottom row first in the file: flip to top first.
    let texels = texels_from_floats(&rgb)?
        .chunks(w)
        .rev()
        .flatten()
        .copied()
        .collect();
    Ok(EnvironmentImage {
        width: w,
        height: h,
        texels,
    })
}

/// Reads an `.exr` or `.hdr` image from memory with the `image` crate, its size checked
/// against the caps before the pixels are decoded.
fn decode_with_image(bytes: &[u8], format: image::ImageFormat) -> Result<EnvironmentImage, String> {
    let mut reader = image::ImageReader::with_format(Cursor::new(bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_ENVIRONMENT_SIDE);
    limits.max_image_height = Some(MAX_ENVIRONMENT_SIDE);
    limits.max_alloc = Some(MAX_ENVIRONMENT_TEXELS * 16 * 2);
    reader.limits(limits);
    let (width, height) = reader
        .into_dimensions()
        .map_err(|e| one_line(&e.to_string()))?;
    check_size(u64::from(width), u64::from(height))?;
    let mut reader = image::ImageReader::with_format(Cursor::new(bytes), format);
    let mut limits = image::Limits::default();
    limits.max_alloc = Some(MAX_ENVIRONMENT_TEXELS * 16 * 2);
    reader.limits(limits);
    let rgb = reader
        .decode()
        .map_err(|e| one_line(&e.to_string()))?
        .into_rgb32f();
    Ok(EnvironmentImage {
        width: width as usize,
        height: height as usize,
        texels: texels_from_floats(rgb.as_raw())?,
    })
}

/// `text` on one line.
fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Reads the environment image at `path` by its extension (`.exr`, `.hdr`, `.pfm`, any case).
pub fn read_environment_image(path: &Path) -> Result<EnvironmentImage, EnvironmentFileError> {
    let format_error = |problem: String| EnvironmentFileError::Format(path.to_path_buf(), problem);
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let format = match extension.as_deref() {
        Some("exr") => Some(image::ImageFormat::OpenExr),
        Some("hdr") => Some(image::ImageFormat::Hdr),
        Some("pfm") => None,
        _ => {
            return Err(format_error(
                "the file must end in .exr, .hdr or .pfm (an equirectangular image)".into(),
            ));
        }
    };
    let bytes = brdfx_io::read_capped(path, MAX_ENVIRONMENT_BYTES, "environment map")
        .map_err(EnvironmentFileError::Read)?;
    match format {
        Some(format) => decode_with_image(&bytes, format),
        None => parse_pfm(&bytes),
    }
    .map_err(format_error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::Frame;

    #[test]
    fn pfm_written_by_frames_reads_back_top_row_first() {
        let dir = tempfile::tempdir().unwrap();
        let mut frame = Frame::black(3, 2);
        frame.pixels[1] = [0.25, 0.5, 2.0];
        frame.pixels[5] = [7.0, 8.0, 9.0];
        for ext in ["pfm", "exr"] {
            let path = dir.path().join(format!("env.{ext}"));
            frame.save(&path, 0.0).unwrap();
            let image = read_environment_image(&path).unwrap();
            assert_eq!((image.width, image.height), (3, 2), "{ext}");
            assert_eq!(image.texels[1], Vec3::new(0.25, 0.5, 2.0), "{ext}");
            assert_eq!(image.texels[5], Vec3::new(7.0, 8.0, 9.0), "{ext}");
        }
    }

    #[test]
    fn big_endian_grey_pfm() {
        let mut bytes = b"Pf\n2 1\n1.0\n".to_vec();
        for v in [1.5f32, -2.0] {
            bytes.extend_from_slice(&v.to_be_bytes());
        }
        let image = parse_pfm(&bytes).unwrap();
        assert_eq!(image.texels, vec![Vec3::splat(1.5), Vec3::ZERO]);
    }

    #[test]
    fn hdr_files_are_read() {
        // A 2×1 Radiance file: header, blank line, size line, flat RGBE pixels
        // (mantissas 128, exponent 129: value 128/256 · 2^(129−128) = 1.0).
        let mut bytes = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n".to_vec();
        bytes.extend_from_slice(&[128, 128, 128, 129, 128, 0, 0, 129]);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sky.HDR");
        std::fs::write(&path, &bytes).unwrap();
        let image = read_environment_image(&path).unwrap();
        assert_eq!((image.width, image.height), (2, 1));
        assert_eq!(image.texels, vec![Vec3::ONE, Vec3::new(1.0, 0.0, 0.0)]);
    }

    #[test]
    fn malformed_files_give_one_line_errors() {
        let dir = tempfile::tempdir().unwrap();
        let mut nan = b"PF\n1 1\n-1.0\n".to_vec();
        for v in [f32::NAN, 0.0, 0.0] {
            nan.extend_from_slice(&v.to_le_bytes());
        }
        let cases: Vec<(&str, Vec<u8>, &str)> = vec![
            ("a.pfm", b"P6\n1 1\n255\n\0\0\0".to_vec(), "not a PFM"),
            ("b.pfm", b"PF\n".to_vec(), "before its width"),
            ("c.pfm", b"PF\n-3 2\n-1.0\n".to_vec(), "not a whole number"),
            ("d.pfm", b"PF\n2 2\nx\n".to_vec(), "scale"),
            (
                "e.pfm",
                b"PF\n2 2\n-1.0\n\0\0\0\0".to_vec(),
                "needs 48 bytes",
            ),
            (
                "f.pfm",
                b"PF\n100000 100000\n-1.0\n".to_vec(),
                "exceed the limit",
            ),
            ("g.pfm", b"PF\n0 5\n-1.0\n".to_vec(), "empty"),
            ("h.pfm", nan, "not finite"),
            ("i.exr", b"not an exr".to_vec(), "environment map"),
            (
                "j.hdr",
                b"#?RADIANCE\n\n-Y 99999999 +X 99999999\n".to_vec(),
                "environment map",
            ),
            ("k.png", b"".to_vec(), ".exr, .hdr or .pfm"),
        ];
        for (name, bytes, needle) in cases {
            let path = dir.path().join(name);
            std::fs::write(&path, bytes).unwrap();
            let err = read_environment_image(&path).unwrap_err().to_string();
            assert!(err.contains(needle), "{name}: {err}");
            assert!(err.contains(name), "{name}: {err}");
            assert_eq!(err.lines().count(), 1, "{name}: {err}");
        }
        let err = read_environment_image(&dir.path().join("missing.exr"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("cannot read environment map"), "{err}");
    }
}
