//! Mutation of a seed corpus, as a proptest strategy: an input is a seed file changed by a
//! short list of edits (flip, insert, delete, duplicate, splice from another seed, replace a
//! number with an extreme one, insert a token of the target's format). The strategy shrinks
//! towards fewer edits, so a failure is reported with the smallest change to a seed that
//! still fails.

use proptest::prelude::*;
use std::path::{Path, PathBuf};

/// Numbers that break arithmetic: extremes, signed zeros, non-finite, huge exponents.
pub const EXTREME_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1e-45",
    "1e-38",
    "1e-12",
    "3e38",
    "3.4028235e38",
    "1e39",
    "-1e30",
    "5e9",
    "nan",
    "inf",
    "-inf",
    "1e309",
    "4294967296",
    "-2147483649",
    "65536",
    "1e-30",
    "179.9999",
    "1e9",
];

/// The seed files of corpus `name` (`corpus/<name>/*`, sorted), as bytes.
pub fn seeds(name: &str) -> Vec<Vec<u8>> {
    let dir = corpus_dir(name);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("corpus {}: {e}", dir.display()))
        .map(|entry| entry.expect("a corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "corpus {} is empty", dir.display());
    paths
        .iter()
        .map(|p| std::fs::read(p).expect("a corpus file"))
        .collect()
}

/// The folder of corpus `name`.
pub fn corpus_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus")
        .join(name)
}

/// One edit; positions and lengths are taken modulo the input's length when applied.
#[derive(Clone, Debug)]
pub enum Edit {
    /// XOR one byte with a non-zero mask.
    Flip { at: usize, mask: u8 },
    /// Insert one byte.
    InsertByte { at: usize, byte: u8 },
    /// Remove up to `len` bytes.
    Delete { at: usize, len: usize },
    /// Copy up to `len` bytes from `from` to `at` (repeats a line, a block, a nesting level).
    Duplicate { from: usize, len: usize, at: usize },
    /// Insert a slice of another seed.
    Splice {
        seed: usize,
        from: usize,
        len: usize,
        at: usize,
    },
    /// Replace the number found at or after `at` by an extreme one.
    ReplaceNumber { at: usize, number: usize },
    /// Insert a token of the target's format.
    InsertToken { at: usize, token: usize },
}

/// Applies `edits` to `seed`; `others` are the corpus (for splices), `tokens` the target's
/// dictionary.
pub fn apply(seed: &[u8], edits: &[Edit], others: &[Vec<u8>], tokens: &[&str]) -> Vec<u8> {
    let mut data = seed.to_vec();
    let modulo = |x: usize, n: usize| if n == 0 { 0 } else { x % n };
    for edit in edits {
        let n = data.len();
        match *edit {
            Edit::Flip { at, mask } if n > 0 => data[modulo(at, n)] ^= mask.max(1),
            Edit::Flip { .. } => {}
            Edit::InsertByte { at, byte } => data.insert(modulo(at, n + 1), byte),
            Edit::Delete { at, len } if n > 0 => {
                let at = modulo(at, n);
                let end = (at + len).min(n);
                data.drain(at..end);
            }
            Edit::Delete { .. } => {}
            Edit::Duplicate { from, len, at } if n > 0 => {
                let from = modulo(from, n);
                let end = (from + len).min(n);
                let piece = data[from..end].to_vec();
                let at = modulo(at, n + 1);
                data.splice(at..at, piece);
            }
            Edit::Duplicate { .. } => {}
            Edit::Splice {
                seed,
                from,
                len,
                at,
            } => {
                let other = &others[modulo(seed, others.len())];
                if !other.is_empty() {
                    let from = modulo(from, other.len());
                    let end = (from + len).min(other.len());
                    let at = modulo(at, n + 1);
                    data.splice(at..at, other[from..end].iter().copied());
                }
            }
            Edit::ReplaceNumber { at, number } => {
                let start = modulo(at, n + 1);
                if let Some(offset) = data[start..].iter().position(u8::is_ascii_digit) {
                    let begin = start + offset;
                    let end = data[begin..]
                        .iter()
                        .position(|b| !(b.is_ascii_digit() || b"+-.eE".contains(b)))
                        .map_or(data.len(), |k| begin + k);
                    let replacement = EXTREME_NUMBERS[modulo(number, EXTREME_NUMBERS.len())];
                    data.splice(begin..end, replacement.bytes());
                }
            }
            Edit::InsertToken { at, token } if !tokens.is_empty() => {
                let token = tokens[modulo(token, tokens.len())];
                let at = modulo(at, n + 1);
                data.splice(at..at, token.bytes());
            }
            Edit::InsertToken { .. } => {}
        }
    }
    data
}

/// One edit, any kind.
fn edit() -> impl Strategy<Value = Edit> {
    let at = any::<usize>;
    prop_oneof![
        (at(), any::<u8>()).prop_map(|(at, mask)| Edit::Flip { at, mask }),
        (at(), any::<u8>()).prop_map(|(at, byte)| Edit::InsertByte { at, byte }),
        (at(), 1usize..64).prop_map(|(at, len)| Edit::Delete { at, len }),
        (any::<usize>(), 1usize..256, at()).prop_map(|(from, len, at)| Edit::Duplicate {
            from,
            len,
            at
        }),
        (any::<usize>(), any::<usize>(), 1usize..256, at()).prop_map(|(seed, from, len, at)| {
            Edit::Splice {
                seed,
                from,
                len,
                at,
            }
        }),
        (at(), any::<usize>()).prop_map(|(at, number)| Edit::ReplaceNumber { at, number }),
        (at(), any::<usize>()).prop_map(|(at, token)| Edit::InsertToken { at, token }),
    ]
}

/// Inputs for a target: a seed of `corpus` (by index) with 0 to 8 edits.
pub fn inputs(corpus: Vec<Vec<u8>>, tokens: &'static [&'static str]) -> BoxedStrategy<Vec<u8>> {
    let count = corpus.len();
    (0..count, prop::collection::vec(edit(), 0..8))
        .prop_map(move |(seed, edits)| apply(&corpus[seed], &edits, &corpus, tokens))
        .boxed()
}

/// The number of cases per target: `BRDFX_FUZZ_CASES`, else `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("BRDFX_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edits_stay_in_bounds() {
        let seed = b"v 1 2 3\n".to_vec();
        let others = vec![seed.clone(), Vec::new()];
        let edits = [
            Edit::Flip { at: 99, mask: 0 },
            Edit::Delete { at: 3, len: 1000 },
            Edit::Duplicate {
                from: 7,
                len: 9,
                at: 1000,
            },
            Edit::Splice {
                seed: 1,
                from: 0,
                len: 5,
                at: 0,
            },
            Edit::ReplaceNumber { at: 0, number: 5 },
            Edit::InsertToken { at: 2, token: 0 },
        ];
        let out = apply(&seed, &edits, &others, &["f "]);
        assert!(!out.is_empty());
        assert_eq!(apply(b"", &edits, &others, &[]), b"");
    }

    #[test]
    fn numbers_are_replaced_whole() {
        let out = apply(
            b"x = 12.5e3;",
            &[Edit::ReplaceNumber { at: 0, number: 5 }],
            &[],
            &[],
        );
        assert_eq!(out, b"x = 3e38;");
    }
}
