//! The lobes this study compares, as kinds that build a [`brdfx_core::batch::Lobe`] for any `n`.
//!
//! Every lobe is the core's; this module only names them and fixes the join each uses.
//! `f416` is the paper's lobe with its published Chebyshev join (the paper evaluates the
//! approximated `merge(n)`); `f416-exact` and `f416-pow2` use the exact join and the
//! power-of-two form of the pieces; `fa,b` are the generalised pairs with the exact join.

use brdfx_core::batch::Lobe;
use brdfx_core::join::JoinRule;
use brdfx_core::lobe::{CosinePower, TwoPieceLobe};

/// A lobe family, parameterised by the shininess `n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LobeKind {
    /// Blinn's `c^n` by `powf`: the reference of every error metric.
    Blinn,
    /// One cosine-power member `f_a`.
    Power(CosinePower),
    /// `f_a` in the epicentre joined to `f_b` beyond, with the given join rule.
    Pair {
        near: CosinePower,
        far: CosinePower,
        join: JoinRule,
    },
    /// Schlick's rational form.
    Schlick,
    /// `exp(−n γ²/2)`.
    Gauss,
}

impl LobeKind {
    pub const F4: Self = Self::Power(CosinePower::A4);
    pub const F16: Self = Self::Power(CosinePower::A16);
    /// The paper's `f_416` with its published (Chebyshev) join.
    pub const F416: Self = Self::f416(JoinRule::PaperChebyshev);

    /// `f_416` with the given join rule.
    pub const fn f416(join: JoinRule) -> Self {
        Self::Pair {
            near: CosinePower::A4,
            far: CosinePower::A16,
            join,
        }
    }

    /// The lobe for shininess `n`.
    pub fn at(self, n: u32) -> Lobe {
        let n = n as f32;
        match self {
            Self::Blinn => Lobe::Blinn { n },
            Self::Power(power) => Lobe::CosinePower { power, n },
            Self::Pair { near, far, join } => Lobe::TwoPiece(TwoPieceLobe::new(near, far, n, join)),
            Self::Schlick => Lobe::Schlick { n },
            Self::Gauss => Lobe::Gauss { n },
        }
    }

    /// A label for tables, CSV headers and legends: `powf`, `f4`, `f416`, `f416-exact`,
    /// `f416-pow2`, `f2,8`, `schlick`, `gauss`.
    pub fn label(self) -> String {
        match self {
            Self::Blinn => "powf".to_string(),
            Self::Power(power) => format!("f{}", power.exponent()),
            Self::Pair { near, far, join } => {
                if (near, far) == (CosinePower::A4, CosinePower::A16) {
                    match join {
                        JoinRule::PaperChebyshev => "f416".to_string(),
                        other => format!("f416-{}", other.name()),
                    }
                } else {
                    format!("f{},{}", near.exponent(), far.exponent())
                }
            }
            Self::Schlick => "schlick".to_string(),
            Self::Gauss => "gauss".to_string(),
        }
    }

    /// Every pair `f_a,b`, `a < b` from `2 … 64`, with the exact join.
    pub fn exact_pairs() -> Vec<Self> {
        let mut pairs = Vec::new();
        for near in CosinePower::ALL {
            for far in CosinePower::ALL.into_iter().filter(|f| *f > near) {
                pairs.push(Self::Pair {
                    near,
                    far,
                    join: JoinRule::Exact,
                });
            }
        }
        pairs
    }

    /// The cost–accuracy table's lobes: `f_2 … f_64`, `f_416` with each join, every exact pair
    /// except `(4, 16)` (that one is `f416-exact`), Schlick, Gauss and `powf`.
    pub fn cost_study() -> Vec<Self> {
        let mut kinds: Vec<Self> = CosinePower::ALL.into_iter().map(Self::Power).collect();
        kinds.extend(JoinRule::ALL.map(Self::f416));
        kinds.extend(
            Self::exact_pairs()
                .into_iter()
                .filter(|k| *k != Self::f416(JoinRule::Exact)),
        );
        kinds.extend([Self::Schlick, Self::Gauss, Self::Blinn]);
        kinds
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_unique_in_the_cost_study() {
        let labels: Vec<String> = LobeKind::cost_study().iter().map(|k| k.label()).collect();
        let mut unique = labels.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), labels.len(), "{labels:?}");
        assert_eq!(labels.len(), 6 + 3 + 14 + 3);
        assert!(labels.contains(&"f416".to_string()));
        assert!(labels.contains(&"f2,8".to_string()));
    }
}
