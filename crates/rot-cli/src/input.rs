//! Reading input: a line reader with bounded memory, the number tokenizer of plain lines, and
//! the RFC 4180 field splitter of tables (with delimiter detection).

use std::io::{self, BufRead};

use crate::precision::Real;

/// The longest line accepted, in bytes (without its `\n`).
pub const MAX_LINE: usize = 1 << 20;

/// One line from [`LineReader::next_line`].
pub enum Line<'a> {
    /// The line's bytes, without the `\n`.
    Text(&'a [u8]),
    /// The line was longer than the limit; its bytes were discarded. Holds its length.
    TooLong(u64),
}

/// Reads lines into one reused buffer, never holding more than `max` bytes of a line: a longer
/// line is skipped to its end and reported as [`Line::TooLong`].
pub struct LineReader<R> {
    inner: R,
    buf: Vec<u8>,
    max: usize,
    consumed: u64,
    /// Bytes of `inner`'s buffer lent out as the last line, consumed on the next call.
    lent: usize,
}

impl<R: BufRead> LineReader<R> {
    /// A reader over `inner` with a line limit of `max` bytes.
    pub fn new(inner: R, max: usize) -> Self {
        LineReader {
            inner,
            buf: Vec::with_capacity(256),
            max,
            consumed: 0,
            lent: 0,
        }
    }

    /// Bytes read so far (for the progress bar).
    pub fn consumed(&self) -> u64 {
        self.consumed
    }

    /// The next line, or `None` at the end of input.
    pub fn next_line(&mut self) -> io::Result<Option<Line<'_>>> {
        self.inner.consume(std::mem::take(&mut self.lent));
        self.buf.clear();
        // Fast path: the whole line is in `inner`'s buffer; lend it out without a copy.
        let found = loop {
            match self.inner.fill_buf() {
                Ok(a) => break memchr::memchr(b'\n', a).filter(|&i| i <= self.max),
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            }
        };
        if let Some(i) = found {
            // `fill_buf` again returns the same, still unconsumed, bytes without reading.
            let avail = self.inner.fill_buf()?;
            self.lent = i + 1;
            self.consumed += self.lent as u64;
            return Ok(Some(Line::Text(&avail[..i])));
        }
        let mut len: u64 = 0;
        let mut any = false;
        loop {
            let avail = match self.inner.fill_buf() {
                Ok(a) => a,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if avail.is_empty() {
                if !any {
                    return Ok(None);
                }
                break;
            }
            any = true;
            let (take, done) = match memchr::memchr(b'\n', avail) {
                Some(i) => (i, true),
                None => (avail.len(), false),
            };
            len += take as u64;
            if len <= self.max as u64 {
                self.buf.extend_from_slice(&avail[..take]);
            }
            let used = take + usize::from(done);
            self.inner.consume(used);
            self.consumed += used as u64;
            if done {
                break;
            }
        }
        if len > self.max as u64 {
            Ok(Some(Line::TooLong(len)))
        } else {
            Ok(Some(Line::Text(&self.buf)))
        }
    }
}

/// What is wrong with a line's numbers; `pos` is the byte offset of the offending field.
#[derive(Debug, PartialEq)]
pub enum FieldError {
    /// A field that does not parse as a number.
    NotANumber { pos: usize, len: usize },
    /// NaN or infinity written out.
    NotFinite { pos: usize, len: usize },
    /// A finite number too large for the precision.
    Overflow { pos: usize, len: usize },
    /// Two commas in a row, or a comma at the start or end.
    Empty { pos: usize },
    /// More numbers than the representation holds; `pos` is the first extra one.
    TooMany { pos: usize, found: usize },
    /// Fewer numbers than the representation holds; `pos` is the end of the line.
    TooFew { pos: usize, found: usize },
}

#[inline]
fn is_space(b: u8) -> bool {
    b == b' ' || b == b'\t' || b == b'\r'
}

#[inline]
fn is_sep(b: u8) -> bool {
    b == b',' || is_space(b)
}

/// The length of `line` without its trailing whitespace.
fn trimmed_end(line: &[u8]) -> usize {
    let mut end = line.len();
    while end > 0 && is_space(line[end - 1]) {
        end -= 1;
    }
    end
}

/// The numbers of a line, between separators of commas and/or whitespace.
///
/// `line` has its comment already removed. Returns `Ok(false)` for a blank line, `Ok(true)`
/// once `out` holds exactly `out.len()` finite numbers; `starts` (as long as `out`) gets the
/// byte offset of each.
pub fn parse_numbers<F: Real>(
    line: &[u8],
    out: &mut [F],
    starts: &mut [usize],
) -> Result<bool, FieldError> {
    let n = line.len();
    let mut i = 0;
    while i < n && is_space(line[i]) {
        i += 1;
    }
    if i == n {
        return Ok(false);
    }
    if line[i] == b',' {
        return Err(FieldError::Empty { pos: i });
    }
    let mut count = 0;
    while i < n {
        let start = i;
        let Some(slot) = out.get_mut(count) else {
            return Err(FieldError::TooMany {
                pos: start,
                found: count_fields(line),
            });
        };
        // The number is read where it stands; the field must end right after it.
        match F::parse_prefix(&line[start..]) {
            Some((v, len)) if start + len == n || is_sep(line[start + len]) => {
                i = start + len;
                *slot = finite(v, &line[start..i], start)?;
            }
            _ => {
                while i < n && !is_sep(line[i]) {
                    i += 1;
                }
                return Err(FieldError::NotANumber {
                    pos: start,
                    len: i - start,
                });
            }
        }
        if let Some(s) = starts.get_mut(count) {
            *s = start;
        }
        count += 1;
        while i < n && is_space(line[i]) {
            i += 1;
        }
        if i < n && line[i] == b',' {
            i += 1;
            while i < n && is_space(line[i]) {
                i += 1;
            }
            if i == n {
                // A comma ends the line: the number is missing right after it (trailing
                // whitespace, such as the `\r` of a CRLF line end, does not move the column).
                return Err(FieldError::Empty {
                    pos: trimmed_end(line),
                });
            }
            if line[i] == b',' {
                return Err(FieldError::Empty { pos: i });
            }
        }
    }
    if count < out.len() {
        return Err(FieldError::TooFew {
            pos: trimmed_end(line),
            found: count,
        });
    }
    Ok(true)
}

/// `value`, parsed from `field` at byte offset `pos`, if finite.
#[inline]
fn finite<F: Real>(value: F, field: &[u8], pos: usize) -> Result<F, FieldError> {
    let len = field.len();
    if value.is_finite() {
        Ok(value)
    } else if field.iter().any(|b| matches!(b, b'i' | b'I' | b'n' | b'N')) {
        Err(FieldError::NotFinite { pos, len })
    } else {
        Err(FieldError::Overflow { pos, len })
    }
}

/// One whole field as a number (Rust's float syntax).
#[inline]
fn parse_field<F: Real>(field: &[u8], pos: usize) -> Result<F, FieldError> {
    let len = field.len();
    match F::parse_prefix(field) {
        Some((v, used)) if used == len => finite(v, field, pos),
        _ => Err(FieldError::NotANumber { pos, len }),
    }
}

/// How many fields a line holds (for the message about too many).
fn count_fields(line: &[u8]) -> usize {
    line.split(|&b| is_sep(b)).filter(|f| !f.is_empty()).count()
}

/// The 1-based character position of byte offset `pos` in `line` (UTF-8 continuation bytes
/// do not start a character).
pub fn column(line: &[u8], pos: usize) -> usize {
    let pos = pos.min(line.len());
    line[..pos].iter().filter(|&&b| b & 0xC0 != 0x80).count() + 1
}

/// `field` quoted for a message: lossy UTF-8, escaped, at most 40 characters.
pub fn quote(field: &[u8]) -> String {
    let text = String::from_utf8_lossy(field);
    let mut s = String::from("\"");
    for (k, ch) in text.chars().enumerate() {
        if k == 40 {
            s.push_str("...");
            break;
        }
        s.extend(ch.escape_debug());
    }
    s.push('"');
    s
}

/// `line` without a UTF-8 byte-order mark at its start.
pub fn strip_bom(line: &[u8]) -> &[u8] {
    line.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(line)
}

/// `line` up to its first `#` (the rest is a comment).
#[inline]
pub fn strip_comment(line: &[u8]) -> &[u8] {
    match memchr::memchr(b'#', line) {
        Some(i) => &line[..i],
        None => line,
    }
}

/// How the fields of a table line are separated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delim {
    /// One byte: `,`, `\t` or `;` (each occurrence separates two fields; empty fields count).
    Byte(u8),
    /// Runs of spaces and tabs (leading and trailing ones ignored).
    Whitespace,
}

impl Delim {
    /// The delimiters `--delimiter` accepts, for messages.
    pub const NAMES: &'static str = "comma (,), tab (\\t), semicolon (;), whitespace (space)";

    /// Parses `--delimiter`: `,` / `comma`, `\t` / `tab` (or a tab character), `;` /
    /// `semicolon`, `space` / `whitespace` / ` `.
    pub fn parse(s: &str) -> Result<Delim, String> {
        Ok(match s {
            "," | "comma" => Delim::Byte(b','),
            "\t" | "\\t" | "tab" => Delim::Byte(b'\t'),
            ";" | "semicolon" => Delim::Byte(b';'),
            " " | "space" | "whitespace" => Delim::Whitespace,
            _ => {
                return Err(format!(
                    "unknown delimiter \"{}\"; expected {}",
                    s.escape_debug(),
                    Delim::NAMES
                ))
            }
        })
    }

    /// The delimiter of a line: the most frequent of `,`, tab and `;` outside quotes (in that
    /// order on a tie), or whitespace when the line has none of them.
    pub fn detect(line: &[u8]) -> Delim {
        let mut counts = [0usize; 3];
        let mut quoted = false;
        for &b in line {
            match b {
                b'"' => quoted = !quoted,
                b',' if !quoted => counts[0] += 1,
                b'\t' if !quoted => counts[1] += 1,
                b';' if !quoted => counts[2] += 1,
                _ => {}
            }
        }
        let best = (0..3).max_by_key(|&k| (counts[k], 3 - k)).unwrap_or(0);
        if counts[best] == 0 {
            Delim::Whitespace
        } else {
            Delim::Byte([b',', b'\t', b';'][best])
        }
    }

    /// The byte written between fields (a space for whitespace).
    pub fn byte(self) -> u8 {
        match self {
            Delim::Byte(b) => b,
            Delim::Whitespace => b' ',
        }
    }
}

/// What is wrong with a table line's quoting; `pos` is a byte offset in the line.
#[derive(Debug, PartialEq)]
pub enum SplitError {
    /// A quoted field whose closing quote is missing (fields spanning lines are not read).
    Unclosed { pos: usize },
    /// Text after a quoted field's closing quote, before the next delimiter.
    AfterQuote { pos: usize },
}

impl SplitError {
    /// The byte offset and the message.
    pub fn describe(&self) -> (usize, String) {
        match *self {
            SplitError::Unclosed { pos } => (
                pos,
                "quoted field is not closed on its line (a field may not span lines)".into(),
            ),
            SplitError::AfterQuote { pos } => (
                pos,
                "text after the closing quote of a quoted field (write a quote inside one as \"\")"
                    .into(),
            ),
        }
    }
}

#[inline]
fn is_blank(b: u8) -> bool {
    b == b' ' || b == b'\t'
}

/// The end of a quoted field that starts at `open` (the offset of its `"`): the offset just
/// after its closing quote (`""` inside is a quote).
#[inline]
fn closing_quote(line: &[u8], open: usize) -> Result<usize, SplitError> {
    let mut j = open + 1;
    loop {
        match memchr::memchr(b'"', &line[j..]) {
            None => return Err(SplitError::Unclosed { pos: open }),
            Some(k) => {
                j += k + 1;
                if line.get(j) == Some(&b'"') {
                    j += 1;
                } else {
                    return Ok(j);
                }
            }
        }
    }
}

/// Splits a table line (without its line end) into fields, RFC 4180 style: `spans` gets each
/// field's raw text as `(start, end)` byte offsets, quotes and surrounding spaces included, so
/// that a field can be written back exactly as it was. A field whose first non-space byte is
/// `"` is quoted: delimiters inside it are text, `""` is a quote. Empty fields are fields.
pub fn split_fields(
    line: &[u8],
    delim: Delim,
    spans: &mut Vec<(u32, u32)>,
) -> Result<(), SplitError> {
    let n = line.len();
    // Lines are at most MAX_LINE (1 MiB) long: offsets fit in u32.
    let span = |a: usize, b: usize| (a as u32, b as u32);
    match delim {
        Delim::Byte(d) => {
            let mut i = 0;
            loop {
                let mut j = i;
                while j < n && line[j] == b' ' {
                    j += 1;
                }
                let end = if j < n && line[j] == b'"' {
                    let mut e = closing_quote(line, j)?;
                    while e < n && line[e] == b' ' {
                        e += 1;
                    }
                    if e < n && line[e] != d {
                        return Err(SplitError::AfterQuote { pos: e });
                    }
                    e
                } else {
                    memchr::memchr(d, &line[j..]).map_or(n, |k| j + k)
                };
                spans.push(span(i, end));
                if end == n {
                    return Ok(());
                }
                i = end + 1;
            }
        }
        Delim::Whitespace => {
            let mut i = 0;
            loop {
                while i < n && is_blank(line[i]) {
                    i += 1;
                }
                if i == n {
                    return Ok(());
                }
                let start = i;
                if line[i] == b'"' {
                    i = closing_quote(line, i)?;
                    if i < n && !is_blank(line[i]) {
                        return Err(SplitError::AfterQuote { pos: i });
                    }
                } else {
                    while i < n && !is_blank(line[i]) {
                        i += 1;
                    }
                }
                spans.push(span(start, i));
            }
        }
    }
}

/// A field's text for reading a number: without surrounding spaces and quotes. Returns the
/// text and its byte offset in the line.
#[inline]
pub fn number_text(line: &[u8], (start, end): (u32, u32)) -> (&[u8], usize) {
    let (mut a, mut b) = (start as usize, end as usize);
    while a < b && is_blank(line[a]) {
        a += 1;
    }
    while b > a && is_blank(line[b - 1]) {
        b -= 1;
    }
    if b - a >= 2 && line[a] == b'"' && line[b - 1] == b'"' {
        a += 1;
        b -= 1;
    }
    (&line[a..b], a)
}

/// A field's value as text: without surrounding spaces, unquoted (`""` read as `"`).
pub fn unquote(raw: &[u8]) -> std::borrow::Cow<'_, [u8]> {
    let (mut a, mut b) = (0, raw.len());
    while a < b && is_blank(raw[a]) {
        a += 1;
    }
    while b > a && is_blank(raw[b - 1]) {
        b -= 1;
    }
    let t = &raw[a..b];
    if t.len() >= 2 && t[0] == b'"' && t[t.len() - 1] == b'"' {
        let inner = &t[1..t.len() - 1];
        if memchr::memchr(b'"', inner).is_none() {
            return inner.into();
        }
        let mut v = Vec::with_capacity(inner.len());
        let mut k = 0;
        while k < inner.len() {
            v.push(inner[k]);
            k += if inner[k] == b'"' && inner.get(k + 1) == Some(&b'"') {
                2
            } else {
                1
            };
        }
        v.into()
    } else {
        t.into()
    }
}

/// Parses one number field (already without spaces and quotes) at byte offset `pos`.
#[inline]
pub fn parse_number<F: Real>(field: &[u8], pos: usize) -> Result<F, FieldError> {
    if field.is_empty() {
        return Err(FieldError::Empty { pos });
    }
    parse_field(field, pos)
}

/// A 64-bit integer field (a time stamp in microseconds or nanoseconds), exactly: no rounding
/// through a float. Surrounding spaces and quotes are allowed.
pub fn parse_i64(field: &[u8]) -> Option<i64> {
    let t = unquote(field);
    std::str::from_utf8(&t).ok()?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(line: &str, n: usize) -> Result<Vec<f64>, FieldError> {
        let mut out = vec![0.0; n];
        let mut starts = vec![0; n];
        parse_numbers(line.as_bytes(), &mut out, &mut starts)
            .map(|full| if full { out } else { vec![] })
    }

    #[test]
    fn commas_and_or_whitespace_separate_numbers() {
        for line in [
            "1,2,3",
            "1 2 3",
            "1, 2, 3",
            " 1 ,2\t, 3 ",
            "1\t2\t3\r",
            "1,2 3",
        ] {
            assert_eq!(parse(line, 3).unwrap(), vec![1.0, 2.0, 3.0], "{line:?}");
        }
        assert_eq!(parse("  \t\r", 3).unwrap(), Vec::<f64>::new());
        assert_eq!(parse("", 3).unwrap(), Vec::<f64>::new());
    }

    #[test]
    fn bad_fields_are_located() {
        assert_eq!(
            parse("1,x,3", 3),
            Err(FieldError::NotANumber { pos: 2, len: 1 })
        );
        assert_eq!(
            parse("1,nan,3", 3),
            Err(FieldError::NotFinite { pos: 2, len: 3 })
        );
        assert_eq!(
            parse("1,-inf,3", 3),
            Err(FieldError::NotFinite { pos: 2, len: 4 })
        );
        assert_eq!(
            parse("1,1e999,3", 3),
            Err(FieldError::Overflow { pos: 2, len: 5 })
        );
        assert_eq!(parse("1,,3", 3), Err(FieldError::Empty { pos: 2 }));
        assert_eq!(parse(",1,2,3", 3), Err(FieldError::Empty { pos: 0 }));
        assert_eq!(parse("1,2,3,", 3), Err(FieldError::Empty { pos: 6 }));
        assert_eq!(parse("1,2,3, \r", 3), Err(FieldError::Empty { pos: 6 }));
        assert_eq!(
            parse("1,2,3,4 5", 3),
            Err(FieldError::TooMany { pos: 6, found: 5 })
        );
        assert_eq!(
            parse("1,2 ", 3),
            Err(FieldError::TooFew { pos: 3, found: 2 })
        );
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        let line = "é,ü,x".as_bytes();
        assert_eq!(column(line, 6), 5);
        assert_eq!(column(b"abc", 0), 1);
    }

    #[test]
    fn long_lines_are_reported_without_being_held() {
        let mut data = vec![b'1'; 5000];
        data.extend_from_slice(b"\nshort\nlast");
        let mut r = LineReader::new(io::BufReader::with_capacity(64, &data[..]), 100);
        assert!(matches!(r.next_line().unwrap(), Some(Line::TooLong(5000))));
        assert!(r.buf.capacity() <= 256);
        assert!(matches!(r.next_line().unwrap(), Some(Line::Text(b"short"))));
        assert!(matches!(r.next_line().unwrap(), Some(Line::Text(b"last"))));
        assert!(r.next_line().unwrap().is_none());
    }

    #[test]
    fn f32_fields_parse_directly_to_the_nearest_f32() {
        // Just below the midpoint 1 + 3·2⁻²⁴ of two f32 values: the nearest f32 is 1 + 2⁻²³.
        // Rounding to f64 first would land on the midpoint and round (to even) up to 1 + 2⁻²².
        let mut out = [0f32; 1];
        parse_numbers(b"1.00000017881393432617187499", &mut out, &mut [0]).unwrap();
        assert_eq!(out[0], 1.0 + f32::EPSILON);
    }

    fn split(line: &str, d: Delim) -> Result<Vec<String>, SplitError> {
        let mut spans = Vec::new();
        split_fields(line.as_bytes(), d, &mut spans)?;
        Ok(spans
            .iter()
            .map(|&(a, b)| line[a as usize..b as usize].to_string())
            .collect())
    }

    #[test]
    fn rfc_4180_fields_keep_their_raw_text() {
        let c = Delim::Byte(b',');
        assert_eq!(
            split(r#"1,"a, ""b""",,x y "#, c).unwrap(),
            ["1", r#""a, ""b""""#, "", "x y "]
        );
        assert_eq!(split("", c).unwrap(), [""]);
        assert_eq!(split("a,", c).unwrap(), ["a", ""]);
        assert_eq!(split(r#" "q" ,2"#, c).unwrap(), [r#" "q" "#, "2"]);
        assert_eq!(split(r#"1,"open"#, c), Err(SplitError::Unclosed { pos: 2 }));
        assert_eq!(
            split(r#"1,"a"b,2"#, c),
            Err(SplitError::AfterQuote { pos: 5 })
        );
        // A quote inside an unquoted field is text.
        assert_eq!(split(r#"5"x,2"#, c).unwrap(), [r#"5"x"#, "2"]);
        let w = Delim::Whitespace;
        assert_eq!(
            split("  1\t 2 \"a b\"  ", w).unwrap(),
            ["1", "2", "\"a b\""]
        );
        assert_eq!(split("   ", w).unwrap(), Vec::<String>::new());
    }

    #[test]
    fn the_delimiter_is_the_most_frequent_outside_quotes() {
        assert_eq!(Delim::detect(b"a,b,c"), Delim::Byte(b','));
        assert_eq!(Delim::detect(b"a\tb\tc"), Delim::Byte(b'\t'));
        assert_eq!(Delim::detect(b"a;b;c,d"), Delim::Byte(b';'));
        assert_eq!(Delim::detect(b"\"a,b,c\";d"), Delim::Byte(b';'));
        assert_eq!(Delim::detect(b"1 2 3"), Delim::Whitespace);
        assert_eq!(Delim::parse("tab").unwrap(), Delim::Byte(b'\t'));
        assert!(Delim::parse("|").unwrap_err().contains("unknown delimiter"));
    }

    #[test]
    fn fields_unquote_and_integers_stay_exact() {
        assert_eq!(&*unquote(br#" "a ""b"" c" "#), br#"a "b" c"#);
        assert_eq!(&*unquote(b" plain "), b"plain");
        assert_eq!(number_text(br#"x, "1.5" ,y"#, (2, 9)), (&b"1.5"[..], 4));
        assert_eq!(
            parse_i64(b"1700000000123456789"),
            Some(1_700_000_000_123_456_789)
        );
        assert_eq!(parse_i64(b"\"-42\""), Some(-42));
        assert_eq!(parse_i64(b"1.5"), None);
    }
}
