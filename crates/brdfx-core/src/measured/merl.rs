//! MERL `.binary` files (W. Matusik et al., "A Data-Driven Reflectance Model", SIGGRAPH 2003):
//! a header of three little-endian `i32` dimensions (90, 90, 180), then `3 · 1 458 000`
//! little-endian `f64` values, channel after channel (all red, then green, then blue), each bin in
//! the order of [`Bin::index`]. A stored value times its channel's scale (red 1/1500, green
//! 1.15/1500, blue 1.66/1500, from MERL's `BRDFRead.cpp`) is `f` in sr⁻¹ without the cosine; a
//! negative value marks a bin that was not measured. See `docs/merl-format.md`.
//!
//! [`MerlTable::parse`] checks everything before it accepts a file: the length against the
//! header, the dimensions against the grid, every value finite in `f64` and, once scaled, within
//! `f32`'s range (the table holds `f32`, so a stored value above about `3.4e38 · 1500` would
//! otherwise become infinity); [`MerlTable::to_bytes`] writes the same layout back.

use super::grid::{BIN_COUNT, Bin, PHI_D_BINS, THETA_D_BINS, THETA_H_BINS};
use std::fmt;

/// Per-channel factors from stored values to sr⁻¹ (MERL's `RED_SCALE`, `GREEN_SCALE`,
/// `BLUE_SCALE`).
pub const CHANNEL_SCALES: [f64; 3] = [1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0];

/// Bytes of the header: three `i32` dimensions.
pub const HEADER_BYTES: usize = 12;

/// Bytes of a complete file: `12 + 3 · 1 458 000 · 8 = 34 992 012`.
pub const FILE_BYTES: usize = HEADER_BYTES + 3 * BIN_COUNT * 8;

/// The read cap callers pass to `brdfx_io::read_capped`: a little above [`FILE_BYTES`], so that
/// a padded file reaches [`MerlTable::parse`] and is refused with its reason.
pub const READ_CAP_BYTES: u64 = FILE_BYTES as u64 + 1024 * 1024;

/// The value written for a bin that was not measured (any negative value reads as one).
const UNMEASURED: f64 = -1.0;

/// Why a MERL file was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum MerlError {
    /// Shorter than the header.
    NoHeader { bytes: usize },
    /// The header's dimensions are not the MERL grid's.
    Dimensions { dims: [i32; 3] },
    /// The length disagrees with the header.
    Length { bytes: usize },
    /// A value is NaN or infinite.
    NotFinite {
        channel: usize,
        bin: Bin,
        value: f64,
    },
    /// A finite value that, scaled to sr⁻¹, exceeds `f32::MAX` (the table's precision).
    OutOfRange {
        channel: usize,
        bin: Bin,
        value: f64,
    },
    /// Every bin is marked unmeasured.
    NothingMeasured,
}

const CHANNELS: [&str; 3] = ["red", "green", "blue"];

impl fmt::Display for MerlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MerlError::NoHeader { bytes } => write!(
                f,
                "not a MERL file: {bytes} bytes, shorter than the {HEADER_BYTES}-byte header"
            ),
            MerlError::Dimensions { dims } => write!(
                f,
                "not a MERL file: the header gives dimensions {} × {} × {}, the MERL grid is {THETA_H_BINS} × {THETA_D_BINS} × {PHI_D_BINS}",
                dims[0], dims[1], dims[2]
            ),
            MerlError::Length { bytes } if *bytes < FILE_BYTES => write!(
                f,
                "truncated MERL file: {bytes} bytes, the header promises {FILE_BYTES}"
            ),
            MerlError::Length { bytes } => write!(
                f,
                "padded MERL file: {bytes} bytes, {} more than the {FILE_BYTES} the header promises",
                bytes - FILE_BYTES
            ),
            MerlError::NotFinite {
                channel,
                bin,
                value,
            } => write!(
                f,
                "MERL file holds {value} in the {} channel at bin (θh {}, θd {}, φd {})",
                CHANNELS[*channel], bin.theta_h, bin.theta_d, bin.phi_d
            ),
            MerlError::OutOfRange {
                channel,
                bin,
                value,
            } => write!(
                f,
                "MERL file holds {value:e} in the {} channel at bin (θh {}, θd {}, φd {}), beyond the f32 range of a table once scaled",
                CHANNELS[*channel], bin.theta_h, bin.theta_d, bin.phi_d
            ),
            MerlError::NothingMeasured => {
                write!(f, "MERL file marks every bin as unmeasured")
            }
        }
    }
}

impl std::error::Error for MerlError {}

/// A full MERL table in sr⁻¹ (scales applied), one RGB triple per bin in [`Bin::index`] order.
/// A negative channel marks an unmeasured bin.
#[derive(Clone, Debug, PartialEq)]
pub struct MerlTable {
    values: Vec<[f32; 3]>,
}

impl MerlTable {
    /// A table from one RGB triple per bin (sr⁻¹; negative: unmeasured); `None` unless there
    /// are exactly [`BIN_COUNT`] finite triples.
    pub fn new(values: Vec<[f32; 3]>) -> Option<Self> {
        (values.len() == BIN_COUNT && values.iter().flatten().all(|x| x.is_finite()))
            .then_some(Self { values })
    }

    /// Parses a whole `.binary` file (see the module documentation for what is checked).
    pub fn parse(bytes: &[u8]) -> Result<Self, MerlError> {
        let header = bytes
            .get(..HEADER_BYTES)
            .ok_or(MerlError::NoHeader { bytes: bytes.len() })?;
        let dim = |k: usize| i32::from_le_bytes(header[4 * k..4 * k + 4].try_into().unwrap());
        let dims = [dim(0), dim(1), dim(2)];
        if dims != [THETA_H_BINS as i32, THETA_D_BINS as i32, PHI_D_BINS as i32] {
            return Err(MerlError::Dimensions { dims });
        }
        if bytes.len() != FILE_BYTES {
            return Err(MerlError::Length { bytes: bytes.len() });
        }
        let data = &bytes[HEADER_BYTES..];
        let mut values = vec![[0.0f32; 3]; BIN_COUNT];
        for (channel, plane) in data.chunks_exact(8 * BIN_COUNT).enumerate() {
            for (index, raw) in plane.chunks_exact(8).enumerate() {
                let value = f64::from_le_bytes(raw.try_into().unwrap());
                if !value.is_finite() {
                    return Err(MerlError::NotFinite {
                        channel,
                        bin: Bin::from_index(index),
                        value,
                    });
                }
                let scaled = if value < 0.0 {
                    UNMEASURED as f32
                } else {
                    (value * CHANNEL_SCALES[channel]) as f32
                };
                if !scaled.is_finite() {
                    return Err(MerlError::OutOfRange {
                        channel,
                        bin: Bin::from_index(index),
                        value,
                    });
                }
                values[index][channel] = scaled;
            }
        }
        let table = Self { values };
        if table.unmeasured_bins() == BIN_COUNT {
            return Err(MerlError::NothingMeasured);
        }
        Ok(table)
    }

    /// The file's bytes: header, then the three channels of stored (unscaled) values.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(FILE_BYTES);
        for dim in [THETA_H_BINS, THETA_D_BINS, PHI_D_BINS] {
            bytes.extend_from_slice(&(dim as i32).to_le_bytes());
        }
        for (channel, scale) in CHANNEL_SCALES.iter().enumerate() {
            for rgb in &self.values {
                let value = rgb[channel];
                let stored = if value < 0.0 {
                    UNMEASURED
                } else {
                    value as f64 / scale
                };
                bytes.extend_from_slice(&stored.to_le_bytes());
            }
        }
        bytes
    }

    /// The RGB triple of one bin (sr⁻¹; a negative channel: unmeasured).
    #[inline]
    pub fn get(&self, bin: Bin) -> [f32; 3] {
        self.values[bin.index()]
    }

    /// Every bin's triple in [`Bin::index`] order.
    pub fn values(&self) -> &[[f32; 3]] {
        &self.values
    }

    /// Replaces one bin's triple (sr⁻¹), e.g. to add noise to a synthetic table; a negative or
    /// non-finite channel marks the bin unmeasured in that channel.
    pub fn set(&mut self, bin: Bin, rgb: [f32; 3]) {
        self.values[bin.index()] = rgb.map(|c| {
            if c.is_finite() && c >= 0.0 {
                c
            } else {
                UNMEASURED as f32
            }
        });
    }

    /// How many bins have at least one unmeasured channel.
    pub fn unmeasured_bins(&self) -> usize {
        self.values
            .iter()
            .filter(|rgb| rgb.iter().any(|&c| c < 0.0))
            .count()
    }
}
