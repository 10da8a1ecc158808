//! Workspace links: the workspace ([`crate::workspace`]'s TOML) in a URL's fragment,
//! `#workspace=<percent-encoded TOML>`, so that a colleague who opens the link sees the same
//! BRDFs, values, views and settings. The fragment never reaches a server, so a static host
//! serves every link. Files a link cannot carry (a MERL table, a `.brdf` file) are named by
//! their file names and must be supplied again (see [`crate::platform::files`]).
//!
//! Decoding is strict: a fragment that is not a workspace link is `None` (the page opens as
//! usual), and one that is but does not decode to a workspace (invalid UTF-8, a TOML error,
//! a value outside its control's range) is one line of error, as a workspace file is.

use crate::state::AppState;
use crate::workspace::{self, MAX_WORKSPACE_BYTES};
use percent_encoding::{AsciiSet, CONTROLS, percent_decode_str, utf8_percent_encode};

/// What starts a workspace link's fragment.
pub const PREFIX: &str = "workspace=";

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

/// The fragment (without `#`) that carries a workspace's TOML `text`.
pub fn fragment_of_toml(text: &str) -> String {
    format!("{PREFIX}{}", utf8_percent_encode(text, ENCODED))
}

/// The workspace a fragment (without `#`) carries: `None` if it is not a workspace link;
/// otherwise the state and the problems of entries that could not be restored, or why it
/// cannot be opened.
pub fn parse(fragment: &str) -> Option<Result<(AppState, Vec<String>), String>> {
    let encoded = fragment.strip_prefix(PREFIX)?;
    Some(decode(encoded))
}

fn decode(encoded: &str) -> Result<(AppState, Vec<String>), String> {
    let bytes: Vec<u8> = percent_decode_str(encoded).collect();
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
        let link = fragment(&original).unwrap();
        assert!(link.starts_with(PREFIX));
        assert!(
            !link.contains([' ', '"', '#', '\n', '[', '{', '|', '+']) && link.is_ascii(),
            "{link}"
        );
        let (reopened, problems) = parse(&link).unwrap().unwrap();
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(
            workspace::to_toml(&reopened).unwrap(),
            workspace::to_toml(&original).unwrap()
        );
        assert_eq!(reopened.entries[0].label, "shiny # 100% [ggx] {a|b} + ü");
        assert_eq!(reopened.globals.theta_i_deg, 30.5);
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
