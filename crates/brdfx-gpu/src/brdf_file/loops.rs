//! Loops in the user's shader. A loop cannot be bounded in general: drivers cut long loops
//! short (lavapipe after 65 535 iterations) and return whatever the shader computed by then,
//! so a loop whose condition is constant (`while (true)`, `for (;;)`, `do … while (true)`) and
//! whose body has no `break` or `return` is reported as a warning; results of files with such
//! loops are not trustworthy.

use super::lexing::{bracketed, identifiers};
use std::collections::HashSet;

/// The offsets of the loops of `code` (comment-free; `words` its identifiers) that cannot end
/// by themselves: a constant condition (`true`, a non-zero number, an empty `for` condition)
/// and no `break` or `return` in the body. naga's own output (`while(true)` with a `break`)
/// is not reported.
pub(super) fn unbounded_loops(code: &str, words: &[(usize, &str)]) -> Vec<usize> {
    let constant = |condition: &str| {
        let c = condition.trim();
        c.is_empty() || c == "true" || c.parse::<f64>().is_ok_and(|x| x != 0.0)
    };
    let after = |offset: usize, word: &str| code[offset + word.len()..].trim_start();
    // A statement's text: a `{ … }` block, else up to its `;`.
    let statement = |text: &str| -> String {
        bracketed(text, '{', '}')
            .map(str::to_string)
            .unwrap_or_else(|| text.split(';').next().unwrap_or("").to_string())
    };
    let exits = |body: &str| identifiers(body).any(|(_, w)| w == "break" || w == "return");
    let mut found = Vec::new();
    let mut do_tails = HashSet::new();
    for (k, &(offset, word)) in words.iter().enumerate() {
        let rest = after(offset, word);
        let unbounded = match word {
            "do" => {
                let body = statement(rest);
                // The `while` that ends this `do`: the first one after the body.
                let tail = words[k + 1..]
                    .iter()
                    .find(|(o, w)| *w == "while" && *o >= offset + word.len() + body.len())
                    .copied();
                tail.is_some_and(|(o, w)| {
                    do_tails.insert(o);
                    bracketed(after(o, w), '(', ')').is_some_and(constant) && !exits(&body)
                })
            }
            "while" if !do_tails.contains(&offset) => {
                bracketed(rest, '(', ')').is_some_and(|condition| {
                    let body = statement(rest[condition.len() + 2..].trim_start());
                    constant(condition) && !exits(&body)
                })
            }
            "for" => bracketed(rest, '(', ')').is_some_and(|header| {
                let parts: Vec<&str> = header.split(';').collect();
                let body = statement(rest[header.len() + 2..].trim_start());
                parts.len() == 3 && constant(parts[1]) && !exits(&body)
            }),
            _ => false,
        };
        if unbounded {
            found.push(offset);
        }
    }
    found
}
