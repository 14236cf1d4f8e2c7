//! Writing rows: numbers as shortest round-trip text (or `--precision N` significant digits),
//! as CSV, TSV or JSON lines, with the pass-through fields of a table put back in place.

use std::io::{self, Write};

use crate::input::{self, Delim};
use crate::precision::Real;
use crate::table::Table;

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated (a table keeps its own delimiter unless `--format` is given).
    Csv,
    /// Tab-separated.
    Tsv,
    /// One JSON object per line (keys from the header or the output's names; a table without
    /// a header gives arrays).
    Jsonl,
}

/// How numbers are written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NumberStyle {
    /// Significant digits (1 to 17); `None` for the shortest text that reads back exactly.
    pub precision: Option<usize>,
}

/// Bytes of output gathered before they are written.
const OUT_BUFFER: usize = 64 * 1024;

/// Buffered output of rows: rows are written straight into one buffer, handed to the writer
/// when it holds 64 KiB.
pub struct Output<W: Write> {
    w: W,
    line: Vec<u8>,
    fmt: zmij::Buffer,
    style: NumberStyle,
    /// `None` for JSON lines; else the byte between fields.
    sep: Option<u8>,
    /// Pass-through fields keep their original separators (the table's delimiter is the
    /// output's).
    keep_seps: bool,
}

impl<W: Write> Output<W> {
    /// Comma-separated output to `w`, buffered, in shortest round-trip text.
    pub fn new(w: W) -> Self {
        Self::with(w, Some(b','), NumberStyle::default())
    }

    /// Output to `w` with `sep` between fields (`None`: JSON lines).
    pub fn with(w: W, sep: Option<u8>, style: NumberStyle) -> Self {
        Output {
            w,
            line: Vec::with_capacity(OUT_BUFFER + 4096),
            fmt: zmij::Buffer::new(),
            style,
            sep,
            keep_seps: false,
        }
    }

    /// Sets up the output of a table read with `delim`: `format` if given, else the
    /// table's own delimiter (pass-through fields then keep their bytes exactly).
    pub fn set_table(&mut self, delim: Delim, format: Option<Format>) {
        let own = delim.byte();
        self.sep = match format {
            None => Some(own),
            Some(Format::Csv) => Some(b','),
            Some(Format::Tsv) => Some(b'\t'),
            Some(Format::Jsonl) => None,
        };
        self.keep_seps = self.sep == Some(own) && delim != Delim::Whitespace;
    }

    /// True for JSON lines.
    pub fn is_json(&self) -> bool {
        self.sep.is_none()
    }

    #[inline]
    fn number<F: Real>(&mut self, v: F) {
        let v = v.without_negative_zero();
        match self.style.precision {
            None => {
                let text = self.fmt.format_finite(v);
                push_short(&mut self.line, text.as_bytes());
            }
            Some(p) => push_significant(&mut self.line, v.to_f64(), p),
        }
    }

    #[inline]
    fn numbers<F: Real>(&mut self, values: &[F], sep: u8) {
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(sep);
            }
            self.number(v);
        }
    }

    /// Writes one row of numbers (`names` are the JSON keys).
    #[inline]
    pub fn row<F: Real>(&mut self, values: &[F], names: &[String]) -> io::Result<()> {
        self.keyed_row(None, values, names)
    }

    /// Writes a row keyed by a text field first (`rot mean --group-by`): the key (raw, as it
    /// was in the input, or unquoted into JSON), then the numbers.
    #[inline]
    pub fn keyed_row<F: Real>(
        &mut self,
        key: Option<(&str, &[u8])>,
        values: &[F],
        names: &[String],
    ) -> io::Result<()> {
        match self.sep {
            Some(sep) => {
                if let Some((_, raw)) = key {
                    self.line.extend_from_slice(raw);
                    self.line.push(sep);
                }
                self.numbers(values, sep);
            }
            None => {
                self.line.push(b'{');
                if let Some((name, raw)) = key {
                    json_string(&mut self.line, name.as_bytes());
                    self.line.push(b':');
                    json_value(&mut self.line, raw);
                    self.line.push(b',');
                }
                for (i, (&v, name)) in values.iter().zip(names).enumerate() {
                    if i > 0 {
                        self.line.push(b',');
                    }
                    json_string(&mut self.line, name.as_bytes());
                    self.line.push(b':');
                    self.number(v);
                }
                self.line.push(b'}');
            }
        }
        self.line.push(b'\n');
        self.end_row()
    }

    /// Writes a text row (a header): `names` joined by the separator, quoted where needed.
    pub fn text_row(&mut self, names: &[String]) -> io::Result<()> {
        let Some(sep) = self.sep else { return Ok(()) };
        for (i, n) in names.iter().enumerate() {
            if i > 0 {
                self.line.push(sep);
            }
            push_field(&mut self.line, n.as_bytes(), sep);
        }
        self.line.push(b'\n');
        self.end_row()
    }

    /// The pass-through fields `from..to` of a table row, each after a separator if anything
    /// came before it.
    #[inline]
    fn pass_through(
        &mut self,
        line: &[u8],
        spans: &[(u32, u32)],
        table: &Table,
        sep: u8,
        range: std::ops::Range<usize>,
        wrote: &mut bool,
    ) {
        for i in range {
            if table.taken[i] {
                continue;
            }
            if *wrote {
                self.line.push(sep);
            }
            *wrote = true;
            let (a, b) = spans[i];
            let raw = &line[a as usize..b as usize];
            if self.keep_seps {
                self.line.extend_from_slice(raw);
            } else {
                push_raw_field(&mut self.line, raw, sep);
            }
        }
    }

    /// Writes a table row: `line`'s fields (`spans`) in place, exactly as they were, except
    /// those `table` takes, which are replaced by `values` where the first of them was.
    /// `out_names` are the JSON keys of the values.
    #[inline]
    pub fn table_row<F: Real>(
        &mut self,
        line: &[u8],
        spans: &[(u32, u32)],
        table: &Table,
        values: &[F],
        out_names: &[String],
    ) -> io::Result<()> {
        match self.sep {
            Some(sep) => {
                let mut wrote = false;
                self.pass_through(line, spans, table, sep, 0..table.out_at, &mut wrote);
                if wrote {
                    self.line.push(sep);
                }
                self.numbers(values, sep);
                wrote = true;
                let n = spans.len();
                self.pass_through(line, spans, table, sep, table.out_at + 1..n, &mut wrote);
            }
            None => self.json_table_row(line, spans, table, |o| {
                for (i, (&v, name)) in values.iter().zip(out_names).enumerate() {
                    if i > 0 {
                        o.line.push(b',');
                    }
                    if table.names.is_some() {
                        json_string(&mut o.line, name.as_bytes());
                        o.line.push(b':');
                    }
                    o.number(v);
                }
            }),
        }
        self.line.push(b'\n');
        self.end_row()
    }

    /// Writes a table's header: as [`Output::table_row`] with the output's names in place of
    /// the numbers (nothing for JSON lines, whose keys are the names).
    pub fn table_header(
        &mut self,
        line: &[u8],
        spans: &[(u32, u32)],
        table: &Table,
        out_names: &[String],
    ) -> io::Result<()> {
        let Some(sep) = self.sep else { return Ok(()) };
        let mut wrote = false;
        self.pass_through(line, spans, table, sep, 0..table.out_at, &mut wrote);
        for n in out_names {
            if wrote {
                self.line.push(sep);
            }
            wrote = true;
            push_field(&mut self.line, n.as_bytes(), sep);
        }
        let n = spans.len();
        self.pass_through(line, spans, table, sep, table.out_at + 1..n, &mut wrote);
        self.line.push(b'\n');
        self.end_row()
    }

    fn json_table_row(
        &mut self,
        line: &[u8],
        spans: &[(u32, u32)],
        table: &Table,
        values: impl FnOnce(&mut Self),
    ) {
        let object = table.names.is_some();
        self.line.push(if object { b'{' } else { b'[' });
        let mut first = true;
        let mut values = Some(values);
        for (i, &(a, b)) in spans.iter().enumerate() {
            if i != table.out_at && table.taken[i] {
                continue;
            }
            if !first {
                self.line.push(b',');
            }
            first = false;
            if i == table.out_at {
                if let Some(f) = values.take() {
                    f(self);
                }
                continue;
            }
            if let Some(names) = &table.names {
                json_string(&mut self.line, names[i].as_bytes());
                self.line.push(b':');
            }
            json_value(&mut self.line, &line[a as usize..b as usize]);
        }
        self.line.push(if object { b'}' } else { b']' });
    }

    /// After a row: hands the buffer to the writer once it holds 64 KiB.
    #[inline]
    fn end_row(&mut self) -> io::Result<()> {
        if self.line.len() >= OUT_BUFFER {
            self.write_out()
        } else {
            Ok(())
        }
    }

    fn write_out(&mut self) -> io::Result<()> {
        let r = self.w.write_all(&self.line);
        self.line.clear();
        r
    }

    /// Writes and flushes everything written so far.
    pub fn flush(&mut self) -> io::Result<()> {
        self.write_out()?;
        self.w.flush()
    }
}

/// Appends `s` (a number's text, at most 32 bytes) by two overlapping moves of a fixed size,
/// which compile inline, where `extend_from_slice` calls `memcpy` for each number.
#[inline(always)]
fn push_short(buf: &mut Vec<u8>, s: &[u8]) {
    let n = s.len();
    if !(4..=32).contains(&n) {
        buf.extend_from_slice(s);
        return;
    }
    buf.reserve(32);
    let at = buf.len();
    // SAFETY: `buf` has room for 32 more bytes and `s` holds `n` bytes, 4 <= n <= 32; each
    // copy reads and writes `k <= n` bytes from offset 0 and from `n - k`, inside both.
    unsafe {
        let (src, dst) = (s.as_ptr(), buf.as_mut_ptr().add(at));
        let k = if n >= 16 {
            16
        } else if n >= 8 {
            8
        } else {
            4
        };
        macro_rules! two {
            ($k:literal) => {{
                std::ptr::copy_nonoverlapping(src, dst, $k);
                std::ptr::copy_nonoverlapping(src.add(n - $k), dst.add(n - $k), $k);
            }};
        }
        match k {
            16 => two!(16),
            8 => two!(8),
            _ => two!(4),
        }
        buf.set_len(at + n);
    }
}

/// A small text buffer on the stack.
struct Stack {
    buf: [u8; 40],
    len: usize,
}

impl std::fmt::Write for Stack {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let end = self.len + s.len();
        self.buf
            .get_mut(self.len..end)
            .ok_or(std::fmt::Error)?
            .copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// `x` (finite) with `p` significant digits (1 to 17), as C's `%.{p}g`: fixed notation for
/// exponents from −4 to `p − 1`, scientific (`1.5e-7`) otherwise, trailing zeros removed.
/// Formatted once (`{:.*e}`, correctly rounded) on the stack; the digits are then placed.
pub fn push_significant(buf: &mut Vec<u8>, x: f64, p: usize) {
    use std::fmt::Write as _;
    let p = p.clamp(1, 17);
    let mut t = Stack {
        buf: [0; 40],
        len: 0,
    };
    if write!(t, "{:.*e}", p - 1, x).is_err() {
        return;
    }
    let text = &t.buf[..t.len];
    let (neg, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let e_at = text.iter().position(|&b| b == b'e').unwrap_or(text.len());
    let exp: i32 = std::str::from_utf8(&text[(e_at + 1).min(text.len())..])
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    // The significant digits, without the point.
    let mut digits = [0u8; 17];
    let mut nd = 0;
    for &b in &text[..e_at] {
        if b.is_ascii_digit() && nd < 17 {
            digits[nd] = b;
            nd += 1;
        }
    }
    // Trailing zeros go (C's %g without #).
    while nd > 1 && digits[nd - 1] == b'0' {
        nd -= 1;
    }
    let digits = &digits[..nd];
    if neg && !(nd == 1 && digits[0] == b'0') {
        buf.push(b'-');
    }
    if (-4..p as i32).contains(&exp) {
        if exp >= 0 {
            let int = exp as usize + 1;
            for k in 0..int {
                buf.push(*digits.get(k).unwrap_or(&b'0'));
            }
            if nd > int {
                buf.push(b'.');
                buf.extend_from_slice(&digits[int..]);
            }
        } else {
            buf.extend_from_slice(b"0.");
            for _ in 0..(-exp - 1) {
                buf.push(b'0');
            }
            buf.extend_from_slice(digits);
        }
    } else {
        buf.push(digits[0]);
        if nd > 1 {
            buf.push(b'.');
            buf.extend_from_slice(&digits[1..]);
        }
        let _ = write!(Vec2(buf), "e{exp}");
    }
}

/// `fmt::Write` into a byte vector.
struct Vec2<'a>(&'a mut Vec<u8>);

impl std::fmt::Write for Vec2<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.0.extend_from_slice(s.as_bytes());
        Ok(())
    }
}

/// A field written into a row separated by `sep`: in double quotes (inner quotes doubled) if
/// it holds `sep`, a quote, or a line end.
pub fn push_field(buf: &mut Vec<u8>, text: &[u8], sep: u8) {
    if text
        .iter()
        .any(|&b| b == sep || b == b'"' || b == b'\n' || b == b'\r')
    {
        buf.push(b'"');
        for &b in text {
            if b == b'"' {
                buf.push(b'"');
            }
            buf.push(b);
        }
        buf.push(b'"');
    } else {
        buf.extend_from_slice(text);
    }
}

/// A pass-through field's raw text into a row separated by another delimiter than its own:
/// as it was if quoted (or free of `sep` and quotes), else quoted.
fn push_raw_field(buf: &mut Vec<u8>, raw: &[u8], sep: u8) {
    let t = trim_blank(raw);
    if t.len() >= 2 && t[0] == b'"' && t[t.len() - 1] == b'"' {
        buf.extend_from_slice(t);
    } else {
        push_field(buf, t, sep);
    }
}

fn trim_blank(t: &[u8]) -> &[u8] {
    let (mut a, mut b) = (0, t.len());
    while a < b && (t[a] == b' ' || t[a] == b'\t') {
        a += 1;
    }
    while b > a && (t[b - 1] == b' ' || t[b - 1] == b'\t') {
        b -= 1;
    }
    &t[a..b]
}

/// `text` as a JSON string (lossy UTF-8).
pub fn json_string(buf: &mut Vec<u8>, text: &[u8]) {
    use std::io::Write as _;
    buf.push(b'"');
    for ch in String::from_utf8_lossy(text).chars() {
        match ch {
            '"' => buf.extend_from_slice(b"\\\""),
            '\\' => buf.extend_from_slice(b"\\\\"),
            '\n' => buf.extend_from_slice(b"\\n"),
            '\r' => buf.extend_from_slice(b"\\r"),
            '\t' => buf.extend_from_slice(b"\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(buf, "\\u{:04x}", c as u32);
            }
            c => {
                let mut b = [0u8; 4];
                buf.extend_from_slice(c.encode_utf8(&mut b).as_bytes());
            }
        }
    }
    buf.push(b'"');
}

/// A pass-through field as a JSON value: its text as a number when it is one in JSON's
/// grammar (an integer time stamp keeps every digit), else as a string (unquoted first).
pub fn json_value(buf: &mut Vec<u8>, raw: &[u8]) {
    let t = trim_blank(raw);
    if is_json_number(t) {
        buf.extend_from_slice(t);
    } else {
        json_string(buf, &input::unquote(raw));
    }
}

/// True if `t` is a number in JSON's grammar: `-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?`.
fn is_json_number(t: &[u8]) -> bool {
    let mut i = 0;
    let n = t.len();
    let digits = |i: &mut usize| {
        let s = *i;
        while *i < n && t[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > s
    };
    if i < n && t[i] == b'-' {
        i += 1;
    }
    if i < n && t[i] == b'0' {
        i += 1;
    } else if !digits(&mut i) {
        return false;
    }
    if i < n && t[i] == b'.' {
        i += 1;
        if !digits(&mut i) {
            return false;
        }
    }
    if i < n && (t[i] == b'e' || t[i] == b'E') {
        i += 1;
        if i < n && (t[i] == b'+' || t[i] == b'-') {
            i += 1;
        }
        if !digits(&mut i) {
            return false;
        }
    }
    i == n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sig(x: f64, p: usize) -> String {
        let mut b = Vec::new();
        push_significant(&mut b, x, p);
        String::from_utf8(b).unwrap()
    }

    #[test]
    fn precision_gives_significant_digits_as_c_g_does() {
        assert_eq!(sig(std::f64::consts::FRAC_1_SQRT_2, 6), "0.707107");
        assert_eq!(sig(1.0, 6), "1");
        assert_eq!(sig(-0.5, 3), "-0.5");
        assert_eq!(sig(123456.7, 3), "1.23e5");
        assert_eq!(sig(99.96, 3), "100");
        assert_eq!(sig(1.5e-7, 4), "1.5e-7");
        assert_eq!(sig(0.0001234567, 3), "0.000123");
        assert_eq!(sig(0.0, 5), "0");
        assert_eq!(sig(std::f64::consts::PI, 17), "3.1415926535897931");
        assert_eq!(sig(-1.5e-7, 4), "-1.5e-7");
        assert_eq!(sig(-0.0001, 2), "-0.0001");
        assert_eq!(sig(-0.0, 3), "0");
        assert_eq!(sig(123.0, 3), "123");
        assert_eq!(sig(1234.5, 3), "1.23e3");
        assert_eq!(sig(0.5, 1), "0.5");
        assert_eq!(sig(1e300, 3), "1e300");
        // Against C's %g (Python's '%.{p}g', exponents written Rust's way), many values.
        for (x, p, c) in [
            (0.000123456, 3, "0.000123"),
            (0.0000123456, 3, "1.23e-5"),
            (99999.5, 5, "1e5"),
            (99999.4, 5, "99999"),
            (-45.678, 4, "-45.68"),
            (7.0, 17, "7"),
        ] {
            assert_eq!(sig(x, p), c, "{x} {p}");
        }
    }

    #[test]
    fn short_copies_append_exactly() {
        for n in 0..=40 {
            let s: Vec<u8> = (0..n as u8).map(|k| b'a' + k % 26).collect();
            let mut b = b"x".to_vec();
            push_short(&mut b, &s);
            assert_eq!(&b[1..], &s[..], "{n}");
        }
    }

    #[test]
    fn fields_are_quoted_only_when_needed_and_json_numbers_stay_exact() {
        let mut b = Vec::new();
        push_field(&mut b, b"a,b \"c\"", b',');
        assert_eq!(b, br#""a,b ""c""""#);
        let mut b = Vec::new();
        push_field(&mut b, b"a,b", b'\t');
        assert_eq!(b, b"a,b");
        for (t, yes) in [
            ("1700000000123456789", true),
            ("-0.5e-3", true),
            ("01", false),
            ("1.", false),
            ("nan", false),
            ("", false),
        ] {
            assert_eq!(is_json_number(t.as_bytes()), yes, "{t}");
        }
        let mut b = Vec::new();
        json_value(&mut b, br#""Hand, ""L""""#);
        assert_eq!(b, br#""Hand, \"L\"""#);
    }
}
