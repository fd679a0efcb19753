//! The mesh file formats: each parser turns a file's bytes into vertices and triangles, or
//! fails with where (`line 12`, `triangle 40`, `header`) and what is wrong. Messages never
//! quote the file's content.

mod msh;
mod obj;
mod ply;
mod stl;

pub use msh::msh;
pub use obj::{obj, vertex_line as obj_vertex_line};
pub use ply::ply;
pub use stl::stl;

/// Where a parse failed and why.
pub type Failure = (String, String);

/// `line N` for a 0-based line index.
fn line(n: usize) -> String {
    format!("line {}", n + 1)
}

/// The lines of a byte buffer (`\n` or `\r\n` endings).
fn lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    bytes
        .split(|&b| b == b'\n')
        .map(|l| l.strip_suffix(b"\r").unwrap_or(l))
}

/// The whitespace-separated words of a line that must be text.
fn words(line: &[u8], n: usize) -> Result<std::str::SplitAsciiWhitespace<'_>, Failure> {
    std::str::from_utf8(line)
        .map(str::split_ascii_whitespace)
        .map_err(|_| (self::line(n), "not UTF-8 text".to_string()))
}

/// Three finite coordinates from the words of a line, or a message saying what is missing.
fn coordinates<'a>(words: impl Iterator<Item = &'a str>) -> Result<[f64; 3], String> {
    let mut xyz = [0.0; 3];
    let mut count = 0;
    for (k, w) in words.take(3).enumerate() {
        match w.parse::<f64>() {
            Ok(x) if x.is_finite() => xyz[k] = x,
            _ => return Err(format!("coordinate {} is not a finite number", k + 1)),
        }
        count += 1;
    }
    if count < 3 {
        return Err(format!("needs 3 coordinates, has {count}"));
    }
    Ok(xyz)
}
