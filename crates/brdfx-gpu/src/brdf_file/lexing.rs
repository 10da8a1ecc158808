//! The little lexing the shader checks need: comments blanked out (line structure kept),
//! identifiers with their offsets, and bracketed spans.

/// The shader text with comments replaced by spaces (newlines kept), for the checks below.
pub(super) fn strip_comments(shader: &str) -> String {
    let bytes = shader.as_bytes();
    let mut out = String::with_capacity(shader.len());
    let mut i = 0;
    let mut start = 0;
    while i < bytes.len() {
        if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'/') {
            out.push_str(&shader[start..i]);
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            start = i;
        } else if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
            out.push_str(&shader[start..i]);
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                out.push(if bytes[i] == b'\n' { '\n' } else { ' ' });
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            out.push_str("  ");
            start = i;
        } else {
            i += 1;
        }
    }
    out.push_str(&shader[start.min(shader.len())..]);
    out
}

/// The identifiers of `code` with their byte offsets.
pub(super) fn identifiers(code: &str) -> impl Iterator<Item = (usize, &str)> {
    let bytes = code.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_alphabetic() || c == b'_' {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                return Some((start, &code[start..i]));
            }
            if c.is_ascii_digit() {
                // Skip a number with its suffix (1.0f, 0x7fu) so that no identifier starts in it.
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                    i += 1;
                }
                continue;
            }
            i += 1;
        }
        None
    })
}

/// The text from `text`'s first character up to the bracket that closes it (`open`/`close`),
/// without either; `None` if `text` does not start with `open` or never closes.
pub(super) fn bracketed(text: &str, open: char, close: char) -> Option<&str> {
    let inner = text.strip_prefix(open)?;
    let mut depth = 1usize;
    for (i, c) in inner.char_indices() {
        if c == open {
            depth += 1;
        } else if c == close {
            depth -= 1;
            if depth == 0 {
                return Some(&inner[..i]);
            }
        }
    }
    None
}
