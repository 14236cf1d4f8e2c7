//! Tables: which fields of a line a command reads (`--columns`, by header name, 1-based index
//! or range), and how the other fields pass through.

use crate::input::{self, Delim};

/// One end of a range, or a single column.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Col {
    /// 1-based index.
    Index(usize),
    /// A header name.
    Name(String),
}

/// One item of a column list.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Item {
    One(Col),
    /// Both ends included.
    Range(Col, Col),
}

/// A parsed column list such as `q[0]..q[3]`, `2-5` or `qw,qx,qy,qz`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ColumnSpec {
    /// The option and text as given, for messages (`--columns 'qx,qy'`).
    pub what: String,
    items: Vec<Item>,
    /// No list given: every column that no other option reads (see [`ColumnSpec::others`]).
    others: bool,
}

fn col(text: &str, quoted: bool) -> Result<Col, String> {
    if !quoted && !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit()) {
        match text.parse::<usize>() {
            Ok(0) => Err("columns are numbered from 1".into()),
            Ok(k) => Ok(Col::Index(k)),
            Err(_) => Err(format!("column number {text} is too large")),
        }
    } else if text.is_empty() {
        Err("an empty column name".into())
    } else {
        Ok(Col::Name(text.to_string()))
    }
}

impl ColumnSpec {
    /// Parses the list of `option` (for messages): items separated by commas; an item is a
    /// header name, a 1-based index, `A-B` (indices) or `A..B` (names or indices), both ends
    /// included. A name with a comma, `..` or digits only is written in double quotes.
    pub fn parse(option: &str, text: &str) -> Result<ColumnSpec, String> {
        let what = format!("{option} '{text}'");
        let fail = |msg: String| format!("{what}: {msg}");
        let mut items = Vec::new();
        // Items and the two ends of a range, outside quotes.
        let mut bounds: Vec<(String, bool)> = Vec::new();
        let mut cur = String::new();
        let mut quoted = false;
        let mut chars = text.chars().peekable();
        let mut finish_item = |bounds: &mut Vec<(String, bool)>| -> Result<(), String> {
            let item = match bounds.as_slice() {
                [(t, q)] => {
                    let t = if *q { t.clone() } else { t.trim().to_string() };
                    match t.split_once('-') {
                        Some((a, b))
                            if !q
                                && !a.is_empty()
                                && !b.is_empty()
                                && (a.bytes().chain(b.bytes())).all(|c| c.is_ascii_digit()) =>
                        {
                            Item::Range(col(a, false)?, col(b, false)?)
                        }
                        _ => Item::One(col(&t, *q)?),
                    }
                }
                [(a, qa), (b, qb)] => {
                    let a = if *qa { a.clone() } else { a.trim().to_string() };
                    let b = if *qb { b.clone() } else { b.trim().to_string() };
                    Item::Range(col(&a, *qa)?, col(&b, *qb)?)
                }
                _ => return Err("a range has two ends (A..B)".into()),
            };
            items.push(item);
            bounds.clear();
            Ok(())
        };
        let mut cur_quoted = false;
        while let Some(c) = chars.next() {
            if quoted {
                if c == '"' {
                    if chars.peek() == Some(&'"') {
                        chars.next();
                        cur.push('"');
                    } else {
                        quoted = false;
                    }
                } else {
                    cur.push(c);
                }
            } else if c == '"' && cur.trim().is_empty() {
                cur.clear();
                quoted = true;
                cur_quoted = true;
            } else if c == ',' {
                bounds.push((std::mem::take(&mut cur), cur_quoted));
                cur_quoted = false;
                finish_item(&mut bounds).map_err(fail)?;
            } else if c == '.' && chars.peek() == Some(&'.') {
                chars.next();
                bounds.push((std::mem::take(&mut cur), cur_quoted));
                cur_quoted = false;
            } else if cur_quoted && !c.is_whitespace() {
                return Err(fail("text after a quoted name".into()));
            } else {
                cur.push(c);
            }
        }
        if quoted {
            return Err(fail("a quote is not closed".into()));
        }
        bounds.push((cur, cur_quoted));
        finish_item(&mut bounds).map_err(fail)?;
        Ok(ColumnSpec {
            what,
            items,
            others: false,
        })
    }

    /// The columns of `option` when it is not given beside a time column: every column that
    /// no other option reads (`rot integrate --time 1` reads x, y, z from the three others).
    pub fn others(option: &str) -> ColumnSpec {
        ColumnSpec {
            what: format!("{option} (not given: the columns not read otherwise)"),
            items: Vec::new(),
            others: true,
        }
    }

    /// True for [`ColumnSpec::others`].
    pub fn is_others(&self) -> bool {
        self.others
    }

    /// True if the list names a column (it then needs `--header`).
    pub fn uses_names(&self) -> bool {
        self.items.iter().any(|i| match i {
            Item::One(c) => matches!(c, Col::Name(_)),
            Item::Range(a, b) => matches!(a, Col::Name(_)) || matches!(b, Col::Name(_)),
        })
    }

    /// The 0-based field indices, in the order listed, of a line of `nfields` fields whose
    /// header (if any) holds `names`. `found_in` says where the names or count come from, for
    /// messages ("the header", "line 1").
    pub fn resolve(
        &self,
        names: Option<&[String]>,
        nfields: usize,
        found_in: &str,
    ) -> Result<Vec<usize>, String> {
        let index = |c: &Col| -> Result<usize, String> {
            match c {
                Col::Index(k) if *k <= nfields => Ok(k - 1),
                Col::Index(k) => Err(format!(
                    "{}: there is no column {k}, {found_in} has {nfields}",
                    self.what
                )),
                Col::Name(n) => {
                    let names = names.ok_or_else(|| {
                        format!(
                            "{}: \"{n}\" is a column name, and names need --header",
                            self.what
                        )
                    })?;
                    names.iter().position(|h| h == n).ok_or_else(|| {
                        format!(
                            "{}: no column named \"{n}\"; {found_in} has {}",
                            self.what,
                            list_names(names)
                        )
                    })
                }
            }
        };
        let mut out = Vec::new();
        for item in &self.items {
            match item {
                Item::One(c) => out.push(index(c)?),
                Item::Range(a, b) => {
                    let (i, j) = (index(a)?, index(b)?);
                    if j < i {
                        return Err(format!(
                            "{}: the range from column {} to column {} goes backwards",
                            self.what,
                            i + 1,
                            j + 1
                        ));
                    }
                    out.extend(i..=j);
                }
            }
        }
        Ok(out)
    }
}

/// The names of a header for a message: `"a", "b", …` (at most 30, then how many more).
fn list_names(names: &[String]) -> String {
    let mut s = format!("{} columns: ", names.len());
    for (k, n) in names.iter().enumerate() {
        if k == 30 {
            s.push_str(&format!(", … ({} more)", names.len() - 30));
            break;
        }
        if k > 0 {
            s.push_str(", ");
        }
        s.push_str(&format!("\"{}\"", n.escape_debug()));
    }
    s
}

/// How a command reads the fields of a table line and writes them back.
#[derive(Clone, Debug)]
pub struct Table {
    /// How fields are separated.
    pub delim: Delim,
    /// Fields per line (every line must have as many).
    pub nfields: usize,
    /// The field of each number the command reads, in the command's order.
    pub selected: Vec<usize>,
    /// Per field: read by the command, so not passed through.
    pub taken: Vec<bool>,
    /// The field where the output is written (the others taken are dropped).
    pub out_at: usize,
    /// The header's names (unquoted), with `--header`.
    pub names: Option<Vec<String>>,
    /// `rot mean --group-by`: the field whose value groups lines.
    pub group: Option<usize>,
    /// `--time`: the field of each line's time stamp (passed through).
    pub time: Option<usize>,
}

impl Table {
    /// A table of `nfields` fields from which the command reads `selected` (in its order; the
    /// output goes where `selected[out_first]` is).
    pub fn new(
        delim: Delim,
        nfields: usize,
        selected: Vec<usize>,
        out_first: usize,
        names: Option<Vec<String>>,
    ) -> Table {
        let mut taken = vec![false; nfields];
        for &i in &selected {
            taken[i] = true;
        }
        let out_at = selected[out_first];
        Table {
            delim,
            nfields,
            selected,
            taken,
            out_at,
            names,
            group: None,
            time: None,
        }
    }

    /// A field's name: the header's, else its 1-based index.
    pub fn name(&self, field: usize) -> String {
        match &self.names {
            Some(n) => n[field].clone(),
            None => (field + 1).to_string(),
        }
    }
}

/// The unquoted names of a header line split into `spans`; an error (byte offset, message)
/// if a name repeats.
pub fn header_names(line: &[u8], spans: &[(u32, u32)]) -> Result<Vec<String>, (usize, String)> {
    let mut names: Vec<String> = Vec::with_capacity(spans.len());
    for (k, &(a, b)) in spans.iter().enumerate() {
        let name =
            String::from_utf8_lossy(&input::unquote(&line[a as usize..b as usize])).into_owned();
        if let Some(first) = names.iter().position(|n| *n == name) {
            return Err((
                a as usize,
                format!(
                    "the header repeats the name \"{}\" (columns {} and {})",
                    name.escape_debug(),
                    first + 1,
                    k + 1
                ),
            ));
        }
        names.push(name);
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn names_indices_and_ranges_resolve() {
        let h = names(&["timestamp", "q[0]", "q[1]", "q[2]", "q[3]", "a,b", "7"]);
        let r = |s: &str| {
            ColumnSpec::parse("--columns", s)
                .unwrap()
                .resolve(Some(&h), 7, "the header")
        };
        assert_eq!(r("q[0]..q[3]").unwrap(), [1, 2, 3, 4]);
        assert_eq!(r("2-5").unwrap(), [1, 2, 3, 4]);
        assert_eq!(r("2..5").unwrap(), [1, 2, 3, 4]);
        assert_eq!(r("q[3], q[0],3").unwrap(), [4, 1, 2]);
        assert_eq!(r("\"a,b\",\"7\",7").unwrap(), [5, 6, 6]);
        assert_eq!(r("timestamp..2").unwrap(), [0, 1]);
        assert!(r("qx")
            .unwrap_err()
            .contains("no column named \"qx\"; the header has 7 columns: \"timestamp\", \"q[0]\""));
        assert!(r("8")
            .unwrap_err()
            .contains("there is no column 8, the header has 7"));
        assert!(r("5-2").unwrap_err().contains("goes backwards"));
        let spec = ColumnSpec::parse("--columns", "qx,2").unwrap();
        assert!(spec.uses_names());
        assert!(spec
            .resolve(None, 7, "line 1")
            .unwrap_err()
            .contains("names need --header"));
        assert!(!ColumnSpec::parse("--columns", "2-5,7")
            .unwrap()
            .uses_names());
        for bad in ["0", "1,,2", "\"a", "1..2..3", "\"a\"b"] {
            assert!(ColumnSpec::parse("--columns", bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_repeated_header_name_is_located() {
        let line = b"t,x,y,x";
        let spans = [(0, 1), (2, 3), (4, 5), (6, 7)];
        assert_eq!(
            header_names(line, &spans).unwrap_err(),
            (
                6,
                "the header repeats the name \"x\" (columns 2 and 4)".into()
            )
        );
    }
}
