//! Parser messages that never quote a file's content.
//!
//! A path given as a task, grasp or problem file may name any readable file (a credentials
//! file, a system file). serde's messages quote the values they reject (`invalid type: string
//! "…"`) and parsers may echo the offending line; an error must name the file, the line and the
//! field, never repeat what the file holds. [`redact`] keeps a message's words and the names of
//! fields (short identifiers between backticks, as serde writes `unknown field `x`, expected
//! `y``) and drops every quoted value.

/// Longest backtick-quoted identifier kept in a message.
const MAX_NAME: usize = 40;

/// `message` without the values it quotes: `string "…"` becomes `a string`, and text between
/// backticks is kept only when it is a short identifier (letters, digits, `_`, `-`, `.`).
pub fn redact(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("string \"") {
            out.push_str("a string");
            rest = skip_quoted(after);
        } else if let Some(after) = rest.strip_prefix('`') {
            let end = after.find('`').unwrap_or(after.len());
            let quoted = &after[..end];
            if is_name(quoted) {
                out.push('`');
                out.push_str(quoted);
                out.push('`');
            } else {
                out.push_str("(a value)");
            }
            rest = after.get(end + 1..).unwrap_or("");
        } else {
            let c = rest.chars().next().unwrap_or(' ');
            out.push(if c.is_control() { ' ' } else { c });
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The text after a Rust-debug-quoted string's closing quote (`after` starts inside it).
fn skip_quoted(after: &str) -> &str {
    let mut escaped = false;
    for (i, c) in after.char_indices() {
        match c {
            '\\' if !escaped => escaped = true,
            '"' if !escaped => return &after[i + 1..],
            _ => escaped = false,
        }
    }
    ""
}

/// A field or variant name: short, letters, digits, `_`, `-`, `.`.
fn is_name(text: &str) -> bool {
    !text.is_empty()
        && text.len() <= MAX_NAME
        && text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c))
}

#[cfg(test)]
mod tests {
    use super::redact;

    #[test]
    fn values_are_dropped_and_field_names_kept() {
        assert_eq!(
            redact(r#"invalid type: string "AKIA SECRET \"x\"", expected f64"#),
            "invalid type: a string, expected f64"
        );
        assert_eq!(
            redact("unknown field `wrenchs`, expected `wrenches` or `frame`"),
            "unknown field `wrenchs`, expected `wrenches` or `frame`"
        );
        assert_eq!(
            redact("unknown variant `-----BEGIN PRIVATE KEY-----`, expected `cone`"),
            "unknown variant (a value), expected `cone`"
        );
        assert_eq!(redact("line\nbreak"), "line break");
    }
}
