//! One bound for every number in the JSON formats (problem, grasp, targets): a number beyond
//! [`crate::numbers::MAX_FORCE`] in magnitude is no length, force, angle or count these files
//! hold, and beyond ~1e154 its square overflows. Found by a scan of the number tokens (outside
//! strings), so the error has the line and column.

use super::problem_file::ParseFailure;
use crate::numbers::MAX_FORCE;

/// The first number token of `text` (JSON) beyond ±[`MAX_FORCE`], as an error at its place.
pub fn check_magnitudes(text: &str) -> Result<(), ParseFailure> {
    let bytes = text.as_bytes();
    let (mut line, mut line_start) = (1, 0);
    let mut in_string = false;
    let mut escaped = false;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if in_string {
            match b {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
        } else if b == b'"' {
            in_string = true;
        } else if b == b'-' || b.is_ascii_digit() {
            let end = bytes[i..]
                .iter()
                .position(|c| !(c.is_ascii_digit() || b"+-.eE".contains(c)))
                .map_or(bytes.len(), |p| i + p);
            let token = &text[i..end];
            if let Ok(x) = token.parse::<f64>() {
                if x.abs() > MAX_FORCE {
                    return Err(ParseFailure::Syntax {
                        field: ".".into(),
                        message: format!(
                            "the number {x:.3e} is beyond ±{MAX_FORCE:.0e}, the largest these files accept"
                        ),
                        line,
                        column: i - line_start + 1,
                    });
                }
            }
            i = end;
            continue;
        }
        if b == b'\n' {
            line += 1;
            line_start = i + 1;
        }
        i += 1;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_numbers_are_found_outside_strings() {
        assert!(check_magnitudes(r#"{"a": [1, -2.5e3, 1e12], "b": "1e200"}"#).is_ok());
        let Err(ParseFailure::Syntax { line, column, .. }) =
            check_magnitudes("{\n  \"a\": [0, -1e200]\n}")
        else {
            panic!("not found");
        };
        assert_eq!((line, column), (2, 12));
    }
}
