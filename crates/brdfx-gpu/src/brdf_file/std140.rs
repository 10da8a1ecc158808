//! The std140 uniform block `BrdfxParameters` that holds a file's parameters: floats, then
//! bools as `int`, then colours as `vec3` on 16-byte boundaries (the Explorer's grouping; file
//! order within a group), at least 16 bytes.

use super::{BrdfFile, BrdfParam};
use crate::error::{BrdfErrorKind, BrdfFileError, Result};
use brdfx_core::{ParamValue, ParamValues};

impl BrdfFile {
    /// The parameters in uniform-block order (floats, bools, colours; file order within).
    pub(super) fn block_order(&self) -> Vec<&BrdfParam> {
        self.block_indices()
            .into_iter()
            .map(|i| &self.params[i])
            .collect()
    }

    /// The indices into [`Self::params`] in uniform-block order.
    fn block_indices(&self) -> Vec<usize> {
        let mut ordered: Vec<usize> = (0..self.params.len()).collect();
        ordered.sort_by_key(|&i| self.params[i].group());
        ordered
    }

    /// The std140 byte offset of every parameter in [`Self::block_order`], and the block size.
    fn block_layout(&self) -> (Vec<usize>, usize) {
        let mut offset = 0usize;
        let mut offsets = Vec::new();
        for p in self.block_order() {
            if let BrdfParam::Colour { .. } = p {
                offset = offset.next_multiple_of(16);
                offsets.push(offset);
                offset += 12;
            } else {
                offsets.push(offset);
                offset += 4;
            }
        }
        (offsets, offset.next_multiple_of(16).max(16))
    }

    /// The bytes of the uniform block for `values` (which must be this file's parameters).
    pub fn uniform_bytes(&self, values: &ParamValues) -> Result<Vec<u8>> {
        let (offsets, size) = self.block_layout();
        let mut bytes = vec![0u8; size];
        // Values are in file order when they are this file's (linear); otherwise by name.
        let own = std::ptr::eq(values.specs(), self.specs);
        for (i, offset) in self.block_indices().into_iter().zip(offsets) {
            let p = &self.params[i];
            let value = if own {
                values.values().get(i).copied()
            } else {
                values.get(p.name())
            };
            let value = value.ok_or_else(|| BrdfFileError {
                path: self.path.clone(),
                line: None,
                kind: BrdfErrorKind::Value,
                message: format!("no value for parameter '{}'", p.name()),
            })?;
            let words: Vec<u8> = match value {
                ParamValue::Bool(b) => i32::from(b).to_le_bytes().to_vec(),
                other => bytemuck::cast_slice(&other.to_floats()).to_vec(),
            };
            bytes[offset..offset + words.len()].copy_from_slice(&words);
        }
        Ok(bytes)
    }
}
