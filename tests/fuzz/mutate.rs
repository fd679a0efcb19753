//! A seeded, structure-aware mutator: numbers replaced by hostile values, lines and tokens
//! deleted, repeated and swapped, elements nested deep, dictionary words of the format inserted,
//! bytes flipped, counts overwritten, inputs truncated and spliced. Deterministic for a seed.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Largest input the mutator makes (so that one run stays fast; size limits are tested apart).
pub const MAX_INPUT: usize = 256 * 1024;

/// Numbers that break naive code.
const HOSTILE_NUMBERS: &[&str] = &[
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e200",
    "-1e200",
    "1e13",
    "1e12",
    "0",
    "-0",
    "-1",
    "1",
    "2",
    "1e-320",
    "1e-300",
    "4294967296",
    "4294967295",
    "2147483648",
    "-2147483649",
    "99999999999999999999",
    "0.5",
    "-0.5",
    "3.0000001",
    "1e400",
    "0x10",
    "1_000",
    "+1",
    ".",
    "-",
    "1e",
    "",
];

/// The mutator's state: its random stream and the format's dictionary.
pub struct Mutator {
    rng: ChaCha8Rng,
    dictionary: &'static [&'static str],
    binary: bool,
}

impl Mutator {
    /// A mutator for a format with `dictionary` words (binary formats get byte-level
    /// mutations only).
    pub fn new(seed: u64, dictionary: &'static [&'static str], binary: bool) -> Self {
        Mutator {
            rng: ChaCha8Rng::seed_from_u64(seed),
            dictionary,
            binary,
        }
    }

    /// An index below `n` (0 for an empty range).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            self.rng.random_range(0..n)
        }
    }

    /// 1 to 4 stacked mutations of `input` (one half the time, so that most inputs stay close
    /// to valid and reach past the parser), `others` (the format's seeds) for splicing.
    pub fn mutate(&mut self, input: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
        let mut data = input.to_vec();
        let count = 1 + self.below(4).saturating_sub(self.below(2) * 2);
        for _ in 0..count {
            let choice = self.below(if self.binary { 6 } else { 16 });
            match choice {
                0 => self.flip_byte(&mut data),
                1 => self.delete_range(&mut data),
                2 => self.insert_bytes(&mut data),
                3 => self.truncate(&mut data),
                4 => self.splice(&mut data, others),
                5 => self.overwrite_word(&mut data),
                6..=8 => self.replace_number(&mut data),
                9 => self.line_op(&mut data),
                10 => self.repeat_line(&mut data),
                11 => self.insert_word(&mut data),
                12 => self.nest(&mut data),
                13 => self.replace_attribute(&mut data),
                14 => self.swap_tokens(&mut data),
                _ => self.duplicate_chunk(&mut data),
            }
            data.truncate(MAX_INPUT);
        }
        data
    }

    fn flip_byte(&mut self, data: &mut [u8]) {
        if !data.is_empty() {
            let i = self.below(data.len());
            data[i] ^= 1 << self.below(8);
        }
    }

    fn delete_range(&mut self, data: &mut Vec<u8>) {
        if !data.is_empty() {
            let start = self.below(data.len());
            let len = 1 + self.below((data.len() - start).min(64));
            data.drain(start..start + len);
        }
    }

    fn insert_bytes(&mut self, data: &mut Vec<u8>) {
        let at = self.below(data.len() + 1);
        let bytes: Vec<u8> = match self.below(4) {
            0 => vec![0xff],
            1 => vec![0xc3],
            2 => vec![0],
            _ => (0..1 + self.below(8))
                .map(|_| self.below(256) as u8)
                .collect(),
        };
        data.splice(at..at, bytes);
    }

    fn truncate(&mut self, data: &mut Vec<u8>) {
        let n = self.below(data.len() + 1);
        data.truncate(n);
    }

    fn splice(&mut self, data: &mut Vec<u8>, others: &[Vec<u8>]) {
        if others.is_empty() || data.is_empty() {
            return;
        }
        let other = &others[self.below(others.len())];
        if other.is_empty() {
            return;
        }
        let from = self.below(other.len());
        let len = 1 + self.below((other.len() - from).min(4096));
        let at = self.below(data.len() + 1);
        data.splice(at..at, other[from..from + len].iter().copied());
    }

    /// A 4-byte little-endian word overwritten with a count that breaks size arithmetic.
    fn overwrite_word(&mut self, data: &mut [u8]) {
        if data.len() < 4 {
            return;
        }
        let values: [u32; 8] = [
            0,
            1,
            3,
            0x7fff_ffff,
            0x8000_0000,
            0xffff_ffff,
            0x0100_0000,
            255,
        ];
        let v = values[self.below(values.len())];
        // Often a header word (MSH counts, the STL count at 80).
        let at = match self.below(3) {
            0 => 4 * self.below(4.min(data.len() / 4)),
            1 if data.len() >= 84 => 80,
            _ => self.below(data.len() - 3),
        };
        data[at..at + 4].copy_from_slice(&v.to_le_bytes());
    }

    /// Byte ranges of number-like tokens.
    fn numbers(data: &[u8]) -> Vec<(usize, usize)> {
        let mut found = Vec::new();
        let mut i = 0;
        while i < data.len() {
            if data[i].is_ascii_digit()
                || (data[i] == b'-' && data.get(i + 1).is_some_and(u8::is_ascii_digit))
            {
                let start = i;
                i += 1;
                while i < data.len() && (data[i].is_ascii_digit() || b".eE+-".contains(&data[i])) {
                    i += 1;
                }
                found.push((start, i));
            } else {
                i += 1;
            }
        }
        found
    }

    fn replace_number(&mut self, data: &mut Vec<u8>) {
        let numbers = Self::numbers(data);
        if numbers.is_empty() {
            return self.insert_word(data);
        }
        let (start, end) = numbers[self.below(numbers.len())];
        let new = match self.below(3) {
            0 => format!("{}", self.rng.random_range(-1e6..1e6f64)),
            1 => format!("{}", self.below(1 << 20) as i64 - (1 << 19)),
            _ => HOSTILE_NUMBERS[self.below(HOSTILE_NUMBERS.len())].to_string(),
        };
        data.splice(start..end, new.into_bytes());
    }

    /// Byte ranges of lines (without their newline).
    fn lines(data: &[u8]) -> Vec<(usize, usize)> {
        let mut found = Vec::new();
        let mut start = 0;
        for (i, &b) in data.iter().enumerate() {
            if b == b'\n' {
                found.push((start, i));
                start = i + 1;
            }
        }
        if start < data.len() {
            found.push((start, data.len()));
        }
        found
    }

    /// A line deleted, duplicated or swapped with another.
    fn line_op(&mut self, data: &mut Vec<u8>) {
        let lines = Self::lines(data);
        if lines.is_empty() {
            return;
        }
        let (s, e) = lines[self.below(lines.len())];
        match self.below(3) {
            0 => {
                data.drain(s..(e + 1).min(data.len()));
            }
            1 => {
                let mut line = data[s..e].to_vec();
                line.push(b'\n');
                data.splice(s..s, line);
            }
            _ => {
                let (s2, e2) = lines[self.below(lines.len())];
                if e < s2 {
                    let (a, b) = (data[s..e].to_vec(), data[s2..e2].to_vec());
                    data.splice(s2..e2, a);
                    data.splice(s..e, b);
                }
            }
        }
    }

    /// A line repeated many times (amplification: element counts, repeated names).
    fn repeat_line(&mut self, data: &mut Vec<u8>) {
        let lines = Self::lines(data);
        if lines.is_empty() {
            return;
        }
        let (s, e) = lines[self.below(lines.len())];
        let mut line = data[s..e].to_vec();
        line.push(b'\n');
        let times = [2, 10, 100, 1000][self.below(4)];
        let block: Vec<u8> = line.repeat(times);
        data.splice(s..s, block);
    }

    fn insert_word(&mut self, data: &mut Vec<u8>) {
        if self.dictionary.is_empty() {
            return self.insert_bytes(data);
        }
        let word = self.dictionary[self.below(self.dictionary.len())];
        // At a line start half the time.
        let lines = Self::lines(data);
        let at = if !lines.is_empty() && self.below(2) == 0 {
            lines[self.below(lines.len())].0
        } else {
            self.below(data.len() + 1)
        };
        data.splice(at..at, word.bytes());
    }

    /// A line wrapped in many levels of an opening and closing word (`<body>`, `[`, `{`).
    fn nest(&mut self, data: &mut Vec<u8>) {
        let pairs: [(&str, &str); 5] = [
            ("<body>", "</body>"),
            ("<default class=\"n\">", "</default>"),
            ("[", "]"),
            ("{\"a\":", "}"),
            ("<x>", "</x>"),
        ];
        let (open, close) = pairs[self.below(pairs.len())];
        let depth = [10, 100, 1000, 5000][self.below(4)];
        let lines = Self::lines(data);
        let (s, e) = if lines.is_empty() {
            (0, 0)
        } else {
            lines[self.below(lines.len())]
        };
        data.splice(e..e, close.repeat(depth).into_bytes());
        data.splice(s..s, open.repeat(depth).into_bytes());
    }

    /// The value of a `key="value"` (or `key = value`) replaced.
    fn replace_attribute(&mut self, data: &mut Vec<u8>) {
        let quotes: Vec<usize> = data
            .iter()
            .enumerate()
            .filter(|(_, &b)| b == b'"')
            .map(|(i, _)| i)
            .collect();
        if quotes.len() < 2 {
            return self.replace_number(data);
        }
        let k = self.below(quotes.len() - 1);
        let (s, e) = (quotes[k] + 1, quotes[k + 1]);
        let values = [
            "",
            "1 -1",
            "0 0 0",
            "nan nan nan",
            "1 2",
            "1 2 3 4 5 6 7",
            "-1 -1 -1",
            "x",
            "main",
            "a",
            "mesh",
            "box",
            "sphere",
            "plane",
            "ellipsoid",
            "cylinder",
            "capsule",
            "slide",
            "ball",
            "free",
            "true",
            "false",
            "1e308 0 0",
            "0 0 1e-300",
            "../finger.xml",
            "finger.xml",
            "box.obj",
            "/dev/zero",
            "radian",
        ];
        let v = values[self.below(values.len())];
        data.splice(s..e, v.bytes());
    }

    fn swap_tokens(&mut self, data: &mut [u8]) {
        if data.len() < 2 {
            return;
        }
        let (a, b) = (self.below(data.len()), self.below(data.len()));
        data.swap(a, b);
    }

    fn duplicate_chunk(&mut self, data: &mut Vec<u8>) {
        if data.is_empty() {
            return;
        }
        let start = self.below(data.len());
        let len = 1 + self.below((data.len() - start).min(2048));
        let chunk = data[start..start + len].to_vec();
        let at = self.below(data.len() + 1);
        data.splice(at..at, chunk);
    }
}
