//! A hardware-independent cost of the lobes: their instructions in the SPIR-V that naga's
//! SPIR-V back end writes for the shader library, counted by opcode.
//!
//! The library is compiled once (WGSL → naga → SPIR-V 1.0 with debug names), the words are
//! split into instructions (`word count << 16 | opcode`), functions are found by their
//! `OpName`, and each function's instructions are counted by class. Calls are followed: a
//! function's inclusive count adds the inclusive count of every function it calls, once per
//! call site (naga does not inline), so `lobe_f416` includes *both* `f_4` and `f_16` — what a
//! GPU executes when the lanes of one warp fall on both sides of the join, or when a compiler
//! turns the branch into a select. [`LobeCost::path_cost`] gives the one-sided paths.
//!
//! Opcodes and extended-instruction numbers are the `spirv` crate's ([`spirv::Op`],
//! [`spirv::GlslStd450Op`], generated from Khronos's SPIR-V grammar), named as in the SPIR-V
//! specification (`OpFMul`, `OpExtInst Pow`).

use crate::error::{GpuError, Result};
use crate::shaders::{library_prelude, parse_wgsl};
use spirv::{GlslStd450Op, Op};
use std::collections::BTreeMap;

/// The core instructions this module counts (arithmetic, comparison, select, conversion and
/// branch); bookkeeping instructions (loads, stores, composites, labels, …) are not counted.
const COUNTED: &[Op] = &[
    Op::ConvertFToU,
    Op::ConvertFToS,
    Op::ConvertSToF,
    Op::ConvertUToF,
    Op::Bitcast,
    Op::FNegate,
    Op::IAdd,
    Op::FAdd,
    Op::ISub,
    Op::FSub,
    Op::IMul,
    Op::FMul,
    Op::UDiv,
    Op::FDiv,
    Op::UMod,
    Op::FMod,
    Op::VectorTimesScalar,
    Op::Dot,
    Op::LogicalEqual,
    Op::LogicalOr,
    Op::LogicalAnd,
    Op::LogicalNot,
    Op::Select,
    Op::IEqual,
    Op::INotEqual,
    Op::UGreaterThan,
    Op::UGreaterThanEqual,
    Op::ULessThan,
    Op::ULessThanEqual,
    Op::FOrdEqual,
    Op::FOrdNotEqual,
    Op::FOrdLessThan,
    Op::FOrdGreaterThan,
    Op::FOrdLessThanEqual,
    Op::FOrdGreaterThanEqual,
    Op::ShiftRightLogical,
    Op::ShiftLeftLogical,
    Op::BitwiseAnd,
    Op::BranchConditional,
    Op::Switch,
];

/// The name of a counted core instruction (`OpFMul`), or `None` for one not counted.
fn counted_opcode_name(op: Op) -> Option<String> {
    COUNTED.contains(&op).then(|| format!("Op{op:?}"))
}

/// The name of a GLSL.std.450 extended instruction (`OpExtInst Pow`; `OpExtInst #n` for a
/// number the grammar does not know).
fn glsl_std_450_name(instruction: u32) -> String {
    match GlslStd450Op::from_u32(instruction) {
        Some(op) => format!("OpExtInst {op:?}"),
        None => format!("OpExtInst #{instruction}"),
    }
}

/// Instruction counts of one function, by opcode name.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OpcodeCounts(pub BTreeMap<String, u32>);

impl OpcodeCounts {
    /// All counted (arithmetic, comparison, select, conversion, branch) instructions.
    pub fn total(&self) -> u32 {
        self.0.values().sum()
    }

    /// The instructions that compute values: everything but conditional branches and switches.
    pub fn arithmetic(&self) -> u32 {
        self.0
            .iter()
            .filter(|(name, _)| !matches!(name.as_str(), "OpBranchConditional" | "OpSwitch"))
            .map(|(_, n)| n)
            .sum()
    }

    pub fn get(&self, name: &str) -> u32 {
        self.0.get(name).copied().unwrap_or(0)
    }

    fn add(&mut self, other: &OpcodeCounts) {
        for (name, n) in &other.0 {
            *self.0.entry(name.clone()).or_default() += n;
        }
    }

    /// `name: count` pairs, most frequent first.
    pub fn listing(&self) -> String {
        let mut entries: Vec<(&String, &u32)> = self.0.iter().collect();
        entries.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
        entries
            .iter()
            .map(|(name, n)| format!("{name} {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The cost of one lobe function.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LobeCost {
    /// The WGSL function (`lobe_blinn`, `lobe_f416`, …).
    pub function: String,
    /// Its own instructions plus those of everything it calls.
    pub inclusive: OpcodeCounts,
    /// The functions it calls (once per call site).
    pub calls: Vec<String>,
}

impl LobeCost {
    /// The arithmetic count of the path that skips the callee `not_taken` (e.g. the epicentre
    /// path of `lobe_f416` skips `cosine_power_16_of_x`).
    pub fn path_cost(&self, costs: &SpirvCosts, not_taken: &str) -> u32 {
        let skipped = costs
            .function(not_taken)
            .map_or(0, |c| c.inclusive.arithmetic());
        self.inclusive.arithmetic().saturating_sub(skipped)
    }
}

/// Inclusive costs of every function of a SPIR-V module.
#[derive(Clone, Debug, Default)]
pub struct SpirvCosts {
    functions: BTreeMap<String, LobeCost>,
}

impl SpirvCosts {
    pub fn function(&self, name: &str) -> Option<&LobeCost> {
        self.functions.get(name)
    }

    /// Parses SPIR-V words.
    pub fn from_words(words: &[u32]) -> Result<SpirvCosts> {
        let bad = |message: &str| GpuError::Shader {
            what: "SPIR-V".to_string(),
            message: message.to_string(),
        };
        if words.len() < 5 || words[0] != 0x0723_0203 {
            return Err(bad("not a SPIR-V module"));
        }
        let mut names: BTreeMap<u32, String> = BTreeMap::new();
        // (function id, own counts, callee ids)
        let mut bodies: Vec<(u32, OpcodeCounts, Vec<u32>)> = Vec::new();
        let mut current: Option<(u32, OpcodeCounts, Vec<u32>)> = None;
        let mut at = 5;
        while at < words.len() {
            let count = (words[at] >> 16) as usize;
            if count == 0 || at + count > words.len() {
                return Err(bad("truncated instruction"));
            }
            // An opcode the grammar does not know is not counted.
            let op = Op::from_u32(words[at] & 0xffff);
            let operands = &words[at + 1..at + count];
            match op {
                Some(Op::Name) if !operands.is_empty() => {
                    names.insert(operands[0], literal_string(&operands[1..]));
                }
                Some(Op::Function) if operands.len() >= 2 => {
                    current = Some((operands[1], OpcodeCounts::default(), Vec::new()));
                }
                Some(Op::FunctionEnd) => bodies.extend(current.take()),
                Some(Op::FunctionCall) if operands.len() >= 3 => {
                    if let Some((_, _, calls)) = current.as_mut() {
                        calls.push(operands[2]);
                    }
                }
                Some(Op::ExtInst) if operands.len() >= 4 => {
                    if let Some((_, counts, _)) = current.as_mut() {
                        *counts.0.entry(glsl_std_450_name(operands[3])).or_default() += 1;
                    }
                }
                _ => {
                    if let (Some((_, counts, _)), Some(name)) =
                        (current.as_mut(), op.and_then(counted_opcode_name))
                    {
                        *counts.0.entry(name).or_default() += 1;
                    }
                }
            }
            at += count;
        }
        let name_of = |id: u32| names.get(&id).cloned().unwrap_or_else(|| format!("%{id}"));
        let own: BTreeMap<u32, (OpcodeCounts, Vec<u32>)> = bodies
            .into_iter()
            .map(|(id, counts, calls)| (id, (counts, calls)))
            .collect();
        let mut functions = BTreeMap::new();
        for &id in own.keys() {
            let mut inclusive = OpcodeCounts::default();
            let mut calls = Vec::new();
            let mut stack = vec![(id, 0)];
            while let Some((f, depth)) = stack.pop() {
                if depth > 64 {
                    return Err(bad("call graph too deep"));
                }
                if let Some((counts, callees)) = own.get(&f) {
                    inclusive.add(counts);
                    for &callee in callees {
                        if f == id {
                            calls.push(name_of(callee));
                        }
                        stack.push((callee, depth + 1));
                    }
                }
            }
            functions.insert(
                name_of(id),
                LobeCost {
                    function: name_of(id),
                    inclusive,
                    calls,
                },
            );
        }
        Ok(SpirvCosts { functions })
    }
}

/// A SPIR-V literal string (UTF-8, nul-terminated, packed little-endian into words).
fn literal_string(words: &[u32]) -> String {
    let bytes: Vec<u8> = words
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .take_while(|&b| b != 0)
        .collect();
    String::from_utf8_lossy(&bytes).into_owned()
}

/// The lobe functions `brdfx bench --gpu` reports, with a display name.
pub const BENCH_LOBES: [(&str, &str); 5] = [
    ("powf Blinn", "lobe_blinn"),
    ("f_4", "lobe_f4"),
    ("f_16", "lobe_f16"),
    ("f_416", "lobe_f416"),
    ("Schlick", "lobe_schlick"),
];

/// The shader library (all lobes) compiled to SPIR-V by naga, with debug names.
pub fn library_spirv() -> Result<Vec<u32>> {
    let source = format!(
        "{}\n@compute @workgroup_size(1)\nfn brdfx_entry() {{}}\n",
        library_prelude()
    );
    let (module, info) = parse_wgsl("lobe library", &source)?;
    let options = naga::back::spv::Options {
        flags: naga::back::spv::WriterFlags::DEBUG,
        ..Default::default()
    };
    naga::back::spv::write_vec(&module, &info, &options, None).map_err(|e| GpuError::Shader {
        what: "lobe library (SPIR-V back end)".to_string(),
        message: e.to_string(),
    })
}

/// The costs of every function of the shader library.
pub fn library_costs() -> Result<SpirvCosts> {
    SpirvCosts::from_words(&library_spirv()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lobes_have_the_expected_instructions() {
        let costs = library_costs().unwrap();
        let blinn = costs.function("lobe_blinn").unwrap();
        assert_eq!(
            blinn.inclusive.get("OpExtInst Pow"),
            1,
            "{}",
            blinn.inclusive.listing()
        );
        let f4 = costs.function("lobe_f4").unwrap();
        let f16 = costs.function("lobe_f16").unwrap();
        // f_16 squares twice more than f_4; neither calls a transcendental.
        assert_eq!(f16.inclusive.get("OpFMul"), f4.inclusive.get("OpFMul") + 2);
        assert_eq!(f4.inclusive.get("OpExtInst Pow"), 0);
        let f416 = costs.function("lobe_f416").unwrap();
        assert_eq!(f416.inclusive.get("OpBranchConditional"), 1);
        assert!(f416.calls.iter().any(|c| c == "cosine_power_4_of_x"));
        assert!(f416.calls.iter().any(|c| c == "cosine_power_16_of_x"));
        // Both members are in the static count; either path alone is cheaper than both.
        let epicentre = f416.path_cost(&costs, "cosine_power_16_of_x");
        assert!(epicentre < f416.inclusive.arithmetic());
        assert!(epicentre < f16.inclusive.arithmetic() + 2);
        assert!(
            costs
                .function("lobe_schlick")
                .unwrap()
                .inclusive
                .get("OpFDiv")
                == 1
        );
    }

    #[test]
    fn refuses_what_is_not_spirv() {
        assert!(SpirvCosts::from_words(&[1, 2, 3]).is_err());
        assert!(SpirvCosts::from_words(&[0x0723_0203, 0, 0, 0, 0, 0x0005_0000]).is_err());
    }
}
