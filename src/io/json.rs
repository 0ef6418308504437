//! The little JSON that GLB import needs: a whole document parsed into
//! values. `serde_json` would add more to the browser build (about 150 KB
//! with serde's derive) than all of this module's readers together.

/// A JSON value. Objects keep their members in file order; glTF objects are
/// small, so lookups scan them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Json {
    Null,
    Bool(bool),
    Number(f64),
    String(String),
    Array(Vec<Json>),
    Object(Vec<(String, Json)>),
}

/// How deep arrays and objects may nest: glTF needs about five levels, and
/// the limit keeps a hostile file from exhausting the stack.
const MAX_DEPTH: usize = 64;

impl Json {
    /// Parses a whole document (surrounding whitespace allowed), or says
    /// where it stops being JSON.
    pub fn parse(bytes: &[u8]) -> Result<Json, String> {
        let mut p = Parser { bytes, at: 0 };
        let value = p.value(0)?;
        p.skip_space();
        if p.at != bytes.len() {
            return Err(p.error("text after the end of the document"));
        }
        Ok(value)
    }

    /// The member `key` of an object.
    pub fn get(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Object(members) => members.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    /// The elements of an array (none for anything else).
    pub fn items(&self) -> &[Json] {
        match self {
            Json::Array(items) => items,
            _ => &[],
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match *self {
            Json::Number(n) => Some(n),
            _ => None,
        }
    }

    /// A non-negative integer that fits in usize.
    pub fn as_usize(&self) -> Option<usize> {
        let n = self.as_f64()?;
        (n >= 0.0 && n.fract() == 0.0 && n <= u32::MAX as f64).then_some(n as usize)
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Json::String(s) => Some(s),
            _ => None,
        }
    }
}

struct Parser<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Parser<'_> {
    fn error(&self, what: &str) -> String {
        format!("{what} at byte {}", self.at)
    }

    fn skip_space(&mut self) {
        while matches!(self.bytes.get(self.at), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    fn eat(&mut self, word: &[u8]) -> bool {
        let found = self.bytes[self.at..].starts_with(word);
        if found {
            self.at += word.len();
        }
        found
    }

    fn value(&mut self, depth: usize) -> Result<Json, String> {
        if depth > MAX_DEPTH {
            return Err(self.error("arrays and objects nested too deep"));
        }
        self.skip_space();
        match self.bytes.get(self.at) {
            None => Err(self.error("the document ends where a value should be")),
            Some(b'{') => {
                self.at += 1;
                let mut members = Vec::new();
                self.skip_space();
                if self.eat(b"}") {
                    return Ok(Json::Object(members));
                }
                loop {
                    self.skip_space();
                    if self.bytes.get(self.at) != Some(&b'"') {
                        return Err(self.error("expected a member name"));
                    }
                    let key = self.string()?;
                    self.skip_space();
                    if !self.eat(b":") {
                        return Err(self.error("expected ':'"));
                    }
                    let value = self.value(depth + 1)?;
                    members.push((key, value));
                    self.skip_space();
                    if self.eat(b"}") {
                        return Ok(Json::Object(members));
                    }
                    if !self.eat(b",") {
                        return Err(self.error("expected ',' or '}'"));
                    }
                }
            }
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                self.skip_space();
                if self.eat(b"]") {
                    return Ok(Json::Array(items));
                }
                loop {
                    items.push(self.value(depth + 1)?);
                    self.skip_space();
                    if self.eat(b"]") {
                        return Ok(Json::Array(items));
                    }
                    if !self.eat(b",") {
                        return Err(self.error("expected ',' or ']'"));
                    }
                }
            }
            Some(b'"') => self.string().map(Json::String),
            Some(b't') if self.eat(b"true") => Ok(Json::Bool(true)),
            Some(b'f') if self.eat(b"false") => Ok(Json::Bool(false)),
            Some(b'n') if self.eat(b"null") => Ok(Json::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => Err(self.error("expected a value")),
        }
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.at;
        while matches!(
            self.bytes.get(self.at),
            Some(b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9')
        ) {
            self.at += 1;
        }
        std::str::from_utf8(&self.bytes[start..self.at])
            .ok()
            .and_then(|s| s.parse().ok())
            .filter(|n: &f64| n.is_finite())
            .map(Json::Number)
            .ok_or_else(|| self.error("a malformed number"))
    }

    /// A string, from its opening quote.
    fn string(&mut self) -> Result<String, String> {
        self.at += 1;
        let mut out = Vec::new();
        loop {
            let Some(&b) = self.bytes.get(self.at) else {
                return Err(self.error("a string that does not end"));
            };
            self.at += 1;
            match b {
                b'"' => break,
                b'\\' => {
                    let Some(&e) = self.bytes.get(self.at) else {
                        return Err(self.error("a string that does not end"));
                    };
                    self.at += 1;
                    let c = match e {
                        b'"' => '"',
                        b'\\' => '\\',
                        b'/' => '/',
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => self.unicode_escape()?,
                        _ => return Err(self.error("an unknown escape")),
                    };
                    out.extend_from_slice(c.encode_utf8(&mut [0; 4]).as_bytes());
                }
                _ => out.push(b),
            }
        }
        String::from_utf8(out).map_err(|_| self.error("a string that is not UTF-8"))
    }

    /// The character of `\uXXXX` (after the `u`), joining surrogate pairs.
    fn unicode_escape(&mut self) -> Result<char, String> {
        let high = self.hex4()?;
        let code = if (0xd800..0xdc00).contains(&high) {
            if !self.eat(b"\\u") {
                return Err(self.error("a lone surrogate"));
            }
            let low = self.hex4()?;
            if !(0xdc00..0xe000).contains(&low) {
                return Err(self.error("a lone surrogate"));
            }
            0x10000 + ((high - 0xd800) << 10) + (low - 0xdc00)
        } else {
            high
        };
        char::from_u32(code).ok_or_else(|| self.error("a lone surrogate"))
    }

    fn hex4(&mut self) -> Result<u32, String> {
        let digits = self
            .bytes
            .get(self.at..self.at + 4)
            .and_then(|d| std::str::from_utf8(d).ok())
            .and_then(|d| u32::from_str_radix(d, 16).ok())
            .ok_or_else(|| self.error("a malformed \\u escape"))?;
        self.at += 4;
        Ok(digits)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_what_gltf_uses() {
        let doc = Json::parse(
            br#" {"asset": {"version": "2.0"}, "n": [1, -2.5e1, 0], "ok": true,
                 "none": null, "s": "a\"\u00e9\ud83d\ude00\n", "empty": {}, "list": []} "#,
        )
        .unwrap();
        assert_eq!(
            doc.get("asset")
                .and_then(|a| a.get("version"))
                .and_then(Json::as_str),
            Some("2.0")
        );
        let n: Vec<f64> = doc
            .get("n")
            .unwrap()
            .items()
            .iter()
            .filter_map(Json::as_f64)
            .collect();
        assert_eq!(n, vec![1.0, -25.0, 0.0]);
        assert_eq!(doc.get("n").unwrap().items()[0].as_usize(), Some(1));
        assert_eq!(doc.get("n").unwrap().items()[1].as_usize(), None);
        assert_eq!(doc.get("ok"), Some(&Json::Bool(true)));
        assert_eq!(doc.get("none"), Some(&Json::Null));
        assert_eq!(doc.get("s").and_then(Json::as_str), Some("a\"é😀\n"));
        assert_eq!(doc.get("empty"), Some(&Json::Object(vec![])));
        assert!(doc.get("list").unwrap().items().is_empty());
    }

    #[test]
    fn says_where_it_stops_being_json() {
        assert_eq!(
            Json::parse(b"{\"a\" 1}").unwrap_err(),
            "expected ':' at byte 5"
        );
        assert_eq!(
            Json::parse(b"[1,]").unwrap_err(),
            "expected a value at byte 3"
        );
        assert_eq!(
            Json::parse(b"[1] x").unwrap_err(),
            "text after the end of the document at byte 4"
        );
        assert_eq!(
            Json::parse(b"\"abc").unwrap_err(),
            "a string that does not end at byte 4"
        );
        assert_eq!(
            Json::parse(b"1e999").unwrap_err(),
            "a malformed number at byte 5"
        );
        let deep = "[".repeat(100) + &"]".repeat(100);
        assert!(
            Json::parse(deep.as_bytes())
                .unwrap_err()
                .starts_with("arrays and objects nested too deep")
        );
    }
}
