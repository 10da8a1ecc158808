//! Workspace links: the workspace ([`crate::workspace`]'s TOML) in a URL's fragment, so that a
//! colleague who opens the link sees the same BRDFs, values, views and settings. The app
//! writes `#w=<base64url of the raw-DEFLATE-compressed TOML>` (RFC 1951, RFC 4648 §5 without
//! padding: a workspace's link is about 40 % as long as its percent-encoded text)
//! and reads that and the readable form `#workspace=<percent-encoded TOML>` (what a person or
//! a script writes by hand). The fragment never reaches a server, so a static host serves
//! every link. Files a link cannot carry (a MERL table, a `.brdf` file) are named by their
//! file names and must be supplied again (see [`crate::platform::files`]).
//!
//! Decoding is strict: a fragment that is not a workspace link is `None` (the page opens as
//! usual), and one that is but does not decode to a workspace (not base64url, a broken or
//! oversized DEFLATE stream, invalid UTF-8, a TOML error, a value outside its control's
//! range) is one line of error, as a workspace file is; inflating stops at the workspace
//! file's size limit, so a small link cannot expand into a large allocation.

use crate::state::AppState;
use crate::workspace::{self, MAX_WORKSPACE_BYTES};
use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use percent_encoding::{AsciiSet, CONTROLS, percent_decode_str, utf8_percent_encode};

/// What starts a readable workspace link's fragment (percent-encoded TOML).
pub const PREFIX: &str = "workspace=";

/// What starts a compact workspace link's fragment (deflated, base64url).
pub const COMPACT_PREFIX: &str = "w=";

/// DEFLATE's compression level for links (miniz's scale, 0–10): the best that is not slow.
const LEVEL: u8 = 9;

/// What a fragment may not hold unencoded (RFC 3986's fragment allows the rest), and `%`.
const ENCODED: &AsciiSet = &CONTROLS
    .add(b' ')
    .add(b'"')
    .add(b'#')
    .add(b'%')
    .add(b'<')
    .add(b'>')
    .add(b'[')
    .add(b'\\')
    .add(b']')
    .add(b'^')
    .add(b'`')
    .add(b'{')
    .add(b'|')
    .add(b'}')
    .add(b'+');

/// The fragment (without `#`) that reopens `state`.
pub fn fragment(state: &AppState) -> Result<String, String> {
    Ok(fragment_of_toml(&workspace::to_toml(state)?))
}

/// The compact fragment (without `#`) that carries a workspace's TOML `text`.
pub fn fragment_of_toml(text: &str) -> String {
    let deflated = miniz_oxide::deflate::compress_to_vec(text.as_bytes(), LEVEL);
    format!("{COMPACT_PREFIX}{}", URL_SAFE_NO_PAD.encode(deflated))
}

/// The readable fragment (without `#`) of a workspace's TOML `text`: percent-encoded.
pub fn readable_fragment_of_toml(text: &str) -> String {
    format!("{PREFIX}{}", utf8_percent_encode(text, ENCODED))
}

/// The workspace a fragment (without `#`) carries: `None` if it is not a workspace link;
/// otherwise the state and the problems of entries that could not be restored, or why it
/// cannot be opened.
pub fn parse(fragment: &str) -> Option<Result<(AppState, Vec<String>), String>> {
    if let Some(encoded) = fragment.strip_prefix(COMPACT_PREFIX) {
        return Some(inflate(encoded).and_then(decode));
    }
    let encoded = fragment.strip_prefix(PREFIX)?;
    Some(decode(percent_decode_str(encoded).collect()))
}

/// The bytes of a compact link's payload: base64url decoded, then inflated up to the
/// workspace size limit.
fn inflate(encoded: &str) -> Result<Vec<u8>, String> {
    let deflated = URL_SAFE_NO_PAD
        .decode(encoded)
        .map_err(|e| format!("the link's workspace is not base64url text: {e}"))?;
    let limit = MAX_WORKSPACE_BYTES as usize;
    miniz_oxide::inflate::decompress_to_vec_with_limit(&deflated, limit).map_err(|e| {
        if e.status == miniz_oxide::inflate::TINFLStatus::HasMoreOutput {
            format!(
                "the link's workspace is larger than {} KiB",
                MAX_WORKSPACE_BYTES / 1024
            )
        } else {
            format!("the link's workspace does not inflate (a cut or altered link?): {e}")
        }
    })
}

fn decode(bytes: Vec<u8>) -> Result<(AppState, Vec<String>), String> {
    if bytes.len() as u64 > MAX_WORKSPACE_BYTES {
        return Err(format!(
            "the link's workspace is larger than {} KiB",
            MAX_WORKSPACE_BYTES / 1024
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "the link's workspace is not UTF-8 text (byte {})",
            e.utf8_error().valid_up_to()
        )
    })?;
    workspace::from_toml(&text).map_err(|e| format!("the link's workspace: {}", one_line(&e)))
}

/// A TOML error (which spans lines, with a caret under the place) on one line.
fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::entry::BrdfEntry;

    fn state() -> AppState {
        let mut state = AppState::default();
        let mut entry = BrdfEntry::open("ggx", [1, 2, 3]).unwrap();
        entry
            .set("alpha", brdfx_core::ParamValue::Float(0.125))
            .unwrap();
        entry.label = "shiny # 100% [ggx] {a|b} + ü".to_string();
        state.entries.push(entry);
        state
            .entries
            .push(BrdfEntry::open("f416", [4, 5, 6]).unwrap());
        state.active_view = "lit-sphere".to_string();
        state.second_view = Some("polar".to_string());
        state.globals.theta_i_deg = 30.5;
        state.settings.albedo_samples = 512;
        state
    }

    #[test]
    fn a_link_reopens_the_same_workspace() {
        let original = state();
        let text = workspace::to_toml(&original).unwrap();
        let compact = fragment(&original).unwrap();
        assert!(compact.starts_with(COMPACT_PREFIX));
        let readable = readable_fragment_of_toml(&text);
        assert!(readable.starts_with(PREFIX));
        for link in [&compact, &readable] {
            assert!(
                !link.contains([' ', '"', '#', '\n', '[', '{', '|', '+', '/']) && link.is_ascii(),
                "{link}"
            );
            let (reopened, problems) = parse(link).unwrap().unwrap();
            assert!(problems.is_empty(), "{problems:?}");
            assert_eq!(workspace::to_toml(&reopened).unwrap(), text);
            assert_eq!(reopened.entries[0].label, "shiny # 100% [ggx] {a|b} + ü");
            assert_eq!(reopened.globals.theta_i_deg, 30.5);
        }
        // The compact form is what makes a link short enough to paste in a message.
        assert!(
            compact.len() * 2 < readable.len(),
            "{} against {} characters",
            compact.len(),
            readable.len()
        );
    }

    /// The compact form's payload is raw DEFLATE in base64url: decoded here with the
    /// standard's own alphabet table and a stored (uncompressed) DEFLATE block, both written
    /// by hand, independently of the encoder.
    #[test]
    fn a_compact_link_is_raw_deflate_in_base64url() {
        let text = "[view]\nactive = \"albedo\"\n";
        // A final stored block: BFINAL=1, BTYPE=00, then LEN and its complement, then bytes.
        let mut stored = vec![0b0000_0001];
        let len = text.len() as u16;
        stored.extend(len.to_le_bytes());
        stored.extend((!len).to_le_bytes());
        stored.extend(text.as_bytes());
        let alphabet = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
        let mut encoded = String::new();
        for chunk in stored.chunks(3) {
            let mut bits = [0u8; 3];
            bits[..chunk.len()].copy_from_slice(chunk);
            let n = u32::from(bits[0]) << 16 | u32::from(bits[1]) << 8 | u32::from(bits[2]);
            for k in 0..=chunk.len() {
                encoded.push(alphabet[(n >> (18 - 6 * k) & 63) as usize] as char);
            }
        }
        let (state, problems) = parse(&format!("w={encoded}")).unwrap().unwrap();
        assert!(problems.is_empty());
        assert_eq!(state.active_view, "albedo");
    }

    #[test]
    fn other_fragments_are_not_links() {
        assert!(parse("").is_none());
        assert!(parse("section-2").is_none());
        assert!(parse("Workspace=x").is_none());
    }

    #[test]
    fn a_link_that_does_not_decode_is_one_line_of_error() {
        let cases = [
            (
                "workspace=%FF%FE",
                "the link's workspace is not UTF-8 text (byte 0)",
            ),
            ("workspace=%zz", "the link's workspace: "),
            (
                "workspace=%5Bglobals%5D%0Atheta_i_deg%20%3D%20nan",
                "theta_i_deg",
            ),
            (
                "workspace=%5Bview%5D%0Aactive%20%3D%201",
                "the link's workspace: ",
            ),
        ];
        for (link, expected) in cases {
            let error = parse(link).unwrap().err().unwrap();
            assert!(error.contains(expected), "{link}: {error}");
            assert!(!error.contains('\n'), "{link}: {error}");
        }
        let huge = format!("{PREFIX}{}", "a".repeat(MAX_WORKSPACE_BYTES as usize + 1));
        assert!(parse(&huge).unwrap().unwrap_err().contains("larger than"));
        let good = fragment_of_toml("[view]\nactive = \"polar\"\n");
        let mut deflated = URL_SAFE_NO_PAD
            .decode(&good[COMPACT_PREFIX.len()..])
            .unwrap();
        deflated.truncate(deflated.len() / 2);
        let cut = format!("{COMPACT_PREFIX}{}", URL_SAFE_NO_PAD.encode(deflated));
        let compact_cases = [
            ("w=!!!".to_string(), "not base64url"),
            ("w=a".to_string(), "not base64url"),
            (cut, "does not inflate"),
            (
                fragment_of_toml("[view]\nactive = 1\n"),
                "the link's workspace: ",
            ),
            (
                format!("w={}", URL_SAFE_NO_PAD.encode([0xff, 0xfe])),
                "does not inflate",
            ),
        ];
        for (link, expected) in &compact_cases {
            let error = parse(link).unwrap().err().unwrap();
            assert!(error.contains(expected), "{link}: {error}");
            assert!(!error.contains('\n'), "{link}: {error}");
        }
        // A few hundred bytes that would inflate far beyond the limit stop at it.
        let bomb = fragment_of_toml(&"#".repeat(4 * MAX_WORKSPACE_BYTES as usize));
        assert!(bomb.len() < 40_000, "{}", bomb.len());
        assert!(parse(&bomb).unwrap().unwrap_err().contains("larger than"));
    }

    #[test]
    fn a_link_naming_a_file_it_cannot_carry_reports_it() {
        let link = format!(
            "{PREFIX}{}",
            utf8_percent_encode(
                "[[brdf]]\nsource = \"link-test/never-supplied.binary\"\n",
                ENCODED
            )
        );
        let (state, problems) = parse(&link).unwrap().unwrap();
        assert!(state.entries.is_empty());
        assert_eq!(problems.len(), 1);
        assert!(
            problems[0].contains("never-supplied.binary"),
            "{problems:?}"
        );
    }
}
