//! The cost side of the cost–accuracy table: operation counts read off the formulas as the core
//! implements them, and measured nanoseconds per evaluation.
//!
//! **Counting rule.** Per evaluation of one `c`: every `+ − × ÷` and negation is one
//! *arithmetic* operation; every `min`, `max`, comparison and select is one *compare*;
//! `powf`, `exp` and `acos` are listed as *transcendental* calls (each costs tens of arithmetic
//! operations). Constants folded at compile time (`1/a`, `n` converted once) are free; a
//! division by the power of two `a` is counted as one operation (the compiler makes it a
//! multiplication). The pieces, from `brdfx_core::lobe`:
//! * `x = n(1 − min(c, 1))`: 2 arithmetic, 1 compare;
//! * `f_a(x) = max(0, 1 − x/a)^(2^S)`: 2 arithmetic, 1 compare, then `S = log2 a` squarings;
//! * scalar two-piece lobe: `x`, one compare with `x_merge`, then one member — so the cost
//!   depends on the zone (epicentre: `f_a`'s squarings, beyond: `f_b`'s);
//! * batched two-piece lobe (branch-free, `brdfx_core::batch`): `x`, compare, select of `1/a` or
//!   `1/b`, `max(0, 1 − x k)`, all `log2 b` squarings, a final select;
//! * `powf` Blinn: clamp (2 compares) and `powf`; Schlick `c/(n − n c + c)`: clamp, 4 arithmetic;
//!   Gauss `exp(−n γ²/2)`, `γ = acos c`: clamp, `acos`, 4 arithmetic, `exp`.

use crate::lobes::LobeKind;
use brdfx_core::batch::Lobe;
use brdfx_core::lobe::{CosinePower, LobeZone};
use brdfx_core::timing::{highlight_inputs, time_lobe};
use serde::Serialize;

/// Operations of one evaluation along one code path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct OpCount {
    pub arithmetic: u32,
    pub compare: u32,
    /// Transcendental calls, e.g. `"powf"`, `"acos+exp"`, or `""` for none.
    pub transcendental: &'static str,
}

/// A lobe's operation counts: scalar epicentre path, scalar attenuation path, batched path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct LobeOps {
    pub scalar_epicentre: OpCount,
    pub scalar_attenuation: OpCount,
    pub batch: OpCount,
}

const fn ops(arithmetic: u32, compare: u32, transcendental: &'static str) -> OpCount {
    OpCount {
        arithmetic,
        compare,
        transcendental,
    }
}

/// `x` plus one member `f_a` (see the module's counting rule).
fn member(power: CosinePower) -> OpCount {
    ops(4 + power.squarings(), 2, "")
}

/// The operation counts of `kind` by the module's counting rule.
pub fn op_count(kind: LobeKind) -> LobeOps {
    let same = |count| LobeOps {
        scalar_epicentre: count,
        scalar_attenuation: count,
        batch: count,
    };
    match kind {
        LobeKind::Blinn => same(ops(0, 2, "powf")),
        LobeKind::Power(power) => same(member(power)),
        LobeKind::Pair { near, far, .. } => {
            let with_join_compare = |m: OpCount| ops(m.arithmetic, m.compare + 1, "");
            LobeOps {
                scalar_epicentre: with_join_compare(member(near)),
                scalar_attenuation: with_join_compare(member(far)),
                batch: ops(4 + far.squarings(), 5, ""),
            }
        }
        LobeKind::Schlick => same(ops(4, 2, "")),
        LobeKind::Gauss => same(ops(4, 2, "acos+exp")),
    }
}

/// Measured nanoseconds per evaluation (median of repeated runs), from
/// [`brdfx_core::timing::time_lobe`], the harness `brdfx bench` uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Timing {
    /// [`Lobe::eval`] once per input, inputs through `black_box`, in shuffled order.
    pub scalar_ns: f64,
    /// The same over the inputs sorted by angle (predictable branches).
    pub scalar_coherent_ns: f64,
    /// [`Lobe::eval_batch`] over all inputs at once, per input.
    pub batch_ns: f64,
}

/// The timing set-up: inputs, shininess and repetitions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimingSetup {
    pub n: u32,
    pub inputs: usize,
    pub repeats: usize,
    /// `std::thread::available_parallelism()` of the machine (the timings use one thread).
    pub available_parallelism: usize,
    pub input_distribution: &'static str,
}

impl TimingSetup {
    /// The set-up of the cost table: `n = 120`, 4096 inputs (in L1 cache), 31 repeats.
    pub fn standard() -> Self {
        Self {
            n: 120,
            inputs: 4096,
            repeats: 31,
            available_parallelism: std::thread::available_parallelism().map_or(1, |p| p.get()),
            input_distribution: "c = cos γ, γ evenly spaced over [0, 1.25·lim(n)], in a fixed \
                                 shuffled order (brdfx_core::timing::highlight_inputs)",
        }
    }

    /// The inputs, [`brdfx_core::timing::highlight_inputs`]: the highlight and a margin past
    /// its cut, shuffled so that a two-piece lobe's branch cannot be predicted.
    pub fn inputs(&self) -> Vec<f32> {
        highlight_inputs(self.inputs, self.n as f32)
    }

    /// The share of the inputs, percent, that a two-piece lobe serves with its near member
    /// (0 for other lobes).
    pub fn near_branch_share_percent(&self, kind: LobeKind) -> f64 {
        let Lobe::TwoPiece(lobe) = kind.at(self.n) else {
            return 0.0;
        };
        let inputs = self.inputs();
        let near = inputs
            .iter()
            .filter(|&&c| lobe.zone(c) == LobeZone::Epicentre)
            .count();
        100.0 * near as f64 / inputs.len().max(1) as f64
    }

    /// Times every lobe at the set-up's `n`, after one discarded warm-up pass over the first
    /// (so that the first row does not pay for the CPU leaving its idle state).
    pub fn time_all(&self, kinds: &[LobeKind]) -> Vec<Timing> {
        let inputs = self.inputs();
        if let Some(first) = kinds.first() {
            self.time(&first.at(self.n), &inputs);
        }
        kinds
            .iter()
            .map(|kind| self.time(&kind.at(self.n), &inputs))
            .collect()
    }

    /// Times `lobe` on `inputs`.
    pub fn time(&self, lobe: &Lobe, inputs: &[f32]) -> Timing {
        let t = time_lobe(lobe, inputs, self.repeats);
        Timing {
            scalar_ns: t.scalar_ns,
            scalar_coherent_ns: t.scalar_coherent_ns,
            batch_ns: t.batch_ns,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::join::JoinRule;

    #[test]
    fn counts_follow_the_rule() {
        let f4 = op_count(LobeKind::F4).scalar_epicentre;
        let f16 = op_count(LobeKind::F16).scalar_epicentre;
        assert_eq!((f4.arithmetic, f4.compare), (6, 2));
        assert_eq!(f16.arithmetic - f4.arithmetic, 2, "two more squarings");
        let f416 = op_count(LobeKind::f416(JoinRule::Exact));
        assert_eq!(f416.scalar_epicentre.arithmetic, f4.arithmetic);
        assert_eq!(f416.scalar_attenuation.arithmetic, f16.arithmetic);
        assert_eq!(f416.batch.arithmetic, f16.arithmetic);
        assert_eq!(op_count(LobeKind::Blinn).batch.transcendental, "powf");
    }

    #[test]
    fn inputs_are_a_fixed_shuffle_of_the_highlight() {
        let setup = TimingSetup {
            inputs: 100,
            ..TimingSetup::standard()
        };
        let a = setup.inputs();
        assert_eq!(a, setup.inputs());
        assert!(a.iter().all(|c| (0.0..=1.0).contains(c)));
        assert!(a.windows(2).any(|w| w[0] < w[1]) && a.windows(2).any(|w| w[0] > w[1]));
        let share = setup.near_branch_share_percent(LobeKind::F416);
        assert!(share > 0.0 && share < 50.0, "{share}");
        assert_eq!(setup.near_branch_share_percent(LobeKind::F16), 0.0);
    }

    #[test]
    fn timing_is_positive() {
        let setup = TimingSetup {
            inputs: 64,
            repeats: 3,
            ..TimingSetup::standard()
        };
        let t = setup.time(&LobeKind::F416.at(120), &setup.inputs());
        assert!(t.scalar_ns > 0.0 && t.batch_ns > 0.0);
    }
}
