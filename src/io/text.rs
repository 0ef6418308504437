//! Splitting the text formats (OBJ, ASCII STL and PLY) into
//! whitespace-separated words, keeping count of lines for messages.

/// The words of a text, in order, with the line each is on.
pub(crate) struct Words<'a> {
    bytes: &'a [u8],
    at: usize,
    line: usize,
}

impl<'a> Words<'a> {
    /// The words of `bytes`, whose first line is line `first_line`.
    pub fn new(bytes: &'a [u8], first_line: usize) -> Self {
        Words {
            bytes,
            at: 0,
            line: first_line,
        }
    }

    /// The line of the word last returned (or where the text ran out).
    pub fn line(&self) -> usize {
        self.line
    }

    /// How many bytes are left after the word last returned.
    pub fn rest_len(&self) -> usize {
        self.bytes.len() - self.at
    }

    /// Skips the rest of the current line.
    pub fn skip_line(&mut self) {
        match self.bytes[self.at..].iter().position(|&b| b == b'\n') {
            Some(n) => self.at += n,
            None => self.at = self.bytes.len(),
        }
    }
}

impl<'a> Iterator for Words<'a> {
    type Item = &'a [u8];

    fn next(&mut self) -> Option<&'a [u8]> {
        let rest = &self.bytes[self.at..];
        let mut start = 0;
        while let Some(&b) = rest.get(start) {
            if !b.is_ascii_whitespace() {
                break;
            }
            if b == b'\n' {
                self.line += 1;
            }
            start += 1;
        }
        if start == rest.len() {
            self.at = self.bytes.len();
            return None;
        }
        let len = rest[start..]
            .iter()
            .position(|b| b.is_ascii_whitespace())
            .unwrap_or(rest.len() - start);
        self.at += start + len;
        Some(&rest[start..start + len])
    }
}

/// The number a word spells, as the nearest f32 ("nan" and "inf" included:
/// the caller refuses them with the vertex's number).
pub(crate) fn parse_f32(word: &[u8]) -> Option<f32> {
    std::str::from_utf8(word).ok()?.parse().ok()
}

/// The integer a word spells.
pub(crate) fn parse_i64(word: &[u8]) -> Option<i64> {
    std::str::from_utf8(word).ok()?.parse().ok()
}

/// A word from the file as it can appear in a one-line message: quoted,
/// control characters shown as '?', long words cut.
pub(crate) fn quote(word: &[u8]) -> String {
    const MAX: usize = 24;
    let text: String = String::from_utf8_lossy(&word[..word.len().min(MAX)])
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .collect();
    let ellipsis = if word.len() > MAX { "…" } else { "" };
    format!("\"{text}{ellipsis}\"")
}

/// Where a text file holds a byte no text has (a NUL or another control
/// character), which tells random or binary bytes from text early.
pub(crate) fn first_binary_byte(bytes: &[u8]) -> Option<usize> {
    bytes
        .iter()
        .position(|&b| (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0b | 0x0c)) || b == 0x7f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_know_their_line() {
        let mut w = Words::new(b"  solid a\r\n\n facet  normal\t0 0 1\nend", 1);
        assert_eq!(w.next(), Some(&b"solid"[..]));
        assert_eq!(w.line(), 1);
        w.skip_line();
        assert_eq!(w.next(), Some(&b"facet"[..]));
        assert_eq!(w.line(), 3);
        assert_eq!(w.by_ref().take(4).count(), 4);
        assert_eq!(w.next(), Some(&b"end"[..]));
        assert_eq!(w.line(), 4);
        assert_eq!(w.next(), None);
    }

    #[test]
    fn numbers_and_quotes() {
        assert_eq!(parse_f32(b"-1.5e2"), Some(-150.0));
        assert!(parse_f32(b"nan").unwrap().is_nan());
        assert_eq!(parse_f32(b"1,5"), None);
        assert_eq!(parse_i64(b"-12"), Some(-12));
        assert_eq!(parse_i64(b"1.0"), None);
        assert_eq!(quote(b"a\x01b\xff"), "\"a?b\u{fffd}\"");
        assert_eq!(quote(&[b'x'; 30]), format!("\"{}…\"", "x".repeat(24)));
        assert_eq!(first_binary_byte(b"v 1 2 3\r\n\tf 1 2 3"), None);
        assert_eq!(first_binary_byte(b"v 1\0"), Some(3));
    }
}
