//! The streaming loop shared by every subcommand. A reading side (on a second thread unless
//! `threads` is off) reads lines, splits a table's fields and parses the numbers into blocks
//! of rows; the writing side hands each block to a [`Job`] (which converts it with
//! `rot_core::batch`) and writes its rows, the pass-through fields of a table in place, or
//! folds them into groups (`mean`). Bad lines are reported with their line and column, in
//! line order, after every row before them is written.

use std::io::{self, BufRead, Write};
use std::time::{Duration, Instant};

use std::collections::HashSet;
use std::sync::mpsc;

use crate::input::{self, Delim, FieldError, Line, LineReader, MAX_LINE};
use crate::output::{Format, NumberStyle, Output};
use crate::precision::{Precision, Real};
use crate::stamps::{self, Stamp};
use crate::table::{self, ColumnSpec, Table};

/// Exit status for bad input (and usage errors, as clap uses).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit status for a failure to read or write.
pub const EXIT_IO: u8 = 1;

/// [`Fault::field`] of a fault in the row's time stamp (`--time`).
pub const TIME_FIELD: usize = usize::MAX;

/// A row of a block that is not a valid rotation.
pub struct Fault {
    /// The row's index in the block.
    pub row: usize,
    /// The index of the first number at fault (0 when the whole row is), or [`TIME_FIELD`].
    pub field: usize,
    /// Why; empty for a row left out without a word, because its output needs a later row
    /// that is at fault (and reported).
    pub message: String,
}

/// A block of rows converted by a [`Job`], and the job's scratch space (reused from block to
/// block, so a run allocates only while its first blocks grow the buffers).
pub struct Block<F> {
    /// The output numbers: for each input row, [`Job::output_shape`]'s rows one after the other.
    pub values: Vec<F>,
    /// Per input row: whether its Euler angles are gimbal-locked (the runner warns).
    pub locked: Vec<bool>,
    /// The rows that are not rotations, in ascending order; their output is not written.
    pub faults: Vec<Fault>,
    /// Scratch: one quaternion `[x, y, z, w]` per row.
    pub quats: Vec<F>,
    /// Scratch: more numbers per row.
    pub scratch: Vec<F>,
    /// Scratch: more numbers per row.
    pub scratch2: Vec<F>,
    /// The rows' time stamps (a table read with a time column), one per row, set by the
    /// runner before [`Job::convert`]; empty without a time column.
    pub times: Vec<Stamp>,
    /// The rows held back by the job ([`Job::holds_back`]), to go before the next block.
    held: Option<Pending<F>>,
}

impl<F: Real> Block<F> {
    /// An empty block.
    pub fn new() -> Self {
        Block {
            values: Vec::new(),
            locked: Vec::new(),
            faults: Vec::new(),
            quats: Vec::new(),
            scratch: Vec::new(),
            scratch2: Vec::new(),
            times: Vec::new(),
            held: None,
        }
    }

    /// Empties the results and sizes `values` (`values_per_row` each, contents unspecified)
    /// and `locked` for `rows` rows (all false).
    pub fn reset(&mut self, rows: usize, values_per_row: usize) {
        // The job writes every value of the rows not at fault (the others are not read):
        // old values need no clearing.
        self.values.resize(rows * values_per_row, F::default());
        self.locked.clear();
        self.locked.resize(rows, false);
        self.faults.clear();
    }
}

impl<F: Real> Default for Block<F> {
    fn default() -> Self {
        Block::new()
    }
}

/// `v` resized to `n` values (contents unspecified, to be overwritten) and borrowed.
pub fn sized<F: Real>(v: &mut Vec<F>, n: usize) -> &mut [F] {
    v.resize(n, F::default());
    &mut v[..n]
}

/// One subcommand's work on blocks of rows of numbers.
pub trait Job<P: Precision> {
    /// How many numbers a line holds.
    fn arity(&self) -> usize;
    /// What a line must hold, for messages, e.g. `"4 numbers (quat-xyzw: x, y, z, w)"`.
    fn describe(&self) -> String;
    /// How many output rows one input row gives, and how many numbers each holds.
    fn output_shape(&self) -> (usize, usize);
    /// The names of an output row's numbers (a header's, JSON's keys).
    fn output_names(&self) -> Vec<String>;
    /// Converts the rows of `input` (`arity` finite numbers each, one row after the other):
    /// fills `block` (after [`Block::reset`] for as many rows) with their output numbers,
    /// gimbal-lock flags and faults. A row's result does not depend on the other rows of the
    /// block, except for the jobs that follow a stream through time (`integrate`,
    /// `velocity`, `unwrap`), which keep what they need of the rows before.
    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>);
    /// After [`Job::convert`]: how many rows at the end of the block have no output yet
    /// because it needs rows that follow (`velocity`'s central differences). The runner
    /// writes the others and gives these rows again at the start of the next block (or alone,
    /// after [`Job::end_of_input`]).
    fn holds_back(&self) -> usize {
        0
    }
    /// No rows follow the next block: its [`Job::convert`] must give every row an output.
    fn end_of_input(&mut self) {}
    /// True for a job that reduces groups of rows to one (`mean`): each converted row is
    /// given to [`Job::fold`] instead of written, and [`Job::emit`] gives a group's result.
    fn reduces(&self) -> bool {
        false
    }
    /// Adds a converted row (its output numbers) to the current group.
    fn fold(&mut self, _row: &[P::Real]) {}
    /// The current group's output row and its gimbal-lock flag; starts a new group.
    fn emit(&mut self) -> Result<(&[P::Real], bool), String> {
        Err("this command does not reduce rows".into())
    }
}

/// How a run is set up.
pub struct Settings {
    /// The first line holds names: read them, write a header.
    pub header: bool,
    /// Report bad lines, skip them, go on.
    pub skip_invalid: bool,
    /// Draw a progress bar on stderr for an input of this many bytes.
    pub progress_total: Option<u64>,
    /// Where the input comes from, for messages.
    pub input_name: String,
    /// Read lines as tables (`--columns`, `--delimiter`); `None`: lines of numbers only.
    pub table: Option<TableSettings>,
    /// `--names`: the output's names instead of the job's.
    pub names: Option<Vec<String>>,
    /// `--format`; `None`: CSV (a table keeps its delimiter).
    pub format: Option<Format>,
    /// `--precision`.
    pub style: NumberStyle,
    /// Read and parse on a second thread while this one converts and writes.
    pub threads: bool,
}

impl Settings {
    /// Lines of numbers, comma-separated output, shortest round-trip text.
    pub fn plain(input_name: &str) -> Settings {
        Settings {
            header: false,
            skip_invalid: false,
            progress_total: None,
            input_name: input_name.into(),
            table: None,
            names: None,
            format: None,
            style: NumberStyle::default(),
            threads: false,
        }
    }
}

/// One set of columns a job reads (a rotation, a vector, a weight).
pub struct ColumnSet {
    /// Which columns.
    pub spec: ColumnSpec,
    /// How many numbers the set holds.
    pub count: usize,
    /// What they are, for messages: `"quat-xyzw (x, y, z, w)"`.
    pub what: String,
}

/// How a table is read.
pub struct TableSettings {
    /// The job's column sets, in the order of its numbers.
    pub sets: Vec<ColumnSet>,
    /// The set whose first column receives the output.
    pub out_set: usize,
    /// `--delimiter`; `None`: detected on the first line.
    pub delimiter: Option<Delim>,
    /// `rot mean --group-by`: the column whose value groups contiguous lines.
    pub group_by: Option<ColumnSpec>,
    /// `--time`: the column of time stamps (read exactly, see [`stamps`]; passed through).
    pub time: Option<ColumnSpec>,
}

/// The progress bar: redrawn at most every 150 ms, erased at the end.
struct Progress {
    total: u64,
    start: Instant,
    last: Instant,
    shown: bool,
}

impl Progress {
    fn new(total: u64) -> Progress {
        let now = Instant::now();
        Progress {
            total,
            start: now,
            last: now,
            shown: false,
        }
    }

    fn draw(&mut self, err: &mut impl Write, done: u64, rows: u64) {
        let now = Instant::now();
        if now.duration_since(self.last) < Duration::from_millis(150) {
            return;
        }
        self.last = now;
        self.shown = true;
        let frac = if self.total == 0 {
            1.0
        } else {
            (done as f64 / self.total as f64).min(1.0)
        };
        const WIDTH: usize = 30;
        let filled = (frac * WIDTH as f64) as usize;
        let secs = now.duration_since(self.start).as_secs_f64().max(1e-9);
        let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
        let _ = write!(
            err,
            "\r\x1b[2K[{}{}] {:3.0}%  {:.1}/{:.1} MiB  {} rows  {:.0} rows/s",
            "=".repeat(filled),
            " ".repeat(WIDTH - filled),
            frac * 100.0,
            mib(done),
            mib(self.total),
            rows,
            rows as f64 / secs
        );
        let _ = err.flush();
    }

    fn clear(&mut self, err: &mut impl Write) {
        if self.shown {
            let _ = err.write_all(b"\r\x1b[2K");
            self.shown = false;
        }
    }
}

/// How a run ended.
enum Stop {
    /// Bad input (exit 2); the message is already on stderr.
    BadInput,
    /// Output closed by the reader (e.g. `| head`): stop quietly.
    BrokenPipe,
    /// A read or write failure; the message is already on stderr.
    Io,
}

/// Runs `job` over every line of `input`, writing to `stdout`, diagnostics to `stderr`.
/// Returns the exit status.
pub fn run<P, J, R, W, E>(job: &mut J, input: R, stdout: W, stderr: E, settings: &Settings) -> u8
where
    P: Precision,
    J: Job<P>,
    R: BufRead + Send,
    W: Write,
    E: Write,
{
    let sep = match settings.format {
        None | Some(Format::Csv) => Some(b','),
        Some(Format::Tsv) => Some(b'\t'),
        Some(Format::Jsonl) => None,
    };
    let mut runner = Runner {
        out: Output::with(stdout, sep, settings.style),
        err: io::BufWriter::new(stderr),
        progress: settings.progress_total.map(Progress::new),
        skip_invalid: settings.skip_invalid,
        skipped: 0,
        rows: 0,
        names: settings.names.clone().unwrap_or_else(|| job.output_names()),
        table: None,
        group: Group::default(),
    };
    let result = runner
        .stream::<P, J, R>(job, input, settings)
        .and_then(|()| runner.end_group(job));
    let flushed = runner.out.flush();
    if let Some(p) = runner.progress.as_mut() {
        p.clear(&mut runner.err);
    }
    let status = match (result, flushed) {
        (Err(Stop::BrokenPipe), _) => 0,
        (_, Err(e)) if e.kind() == io::ErrorKind::BrokenPipe => 0,
        (_, Err(e)) => {
            let _ = writeln!(runner.err, "error: writing output: {e}");
            EXIT_IO
        }
        (Err(Stop::BadInput), Ok(())) => EXIT_BAD_INPUT,
        (Err(Stop::Io), Ok(())) => EXIT_IO,
        (Ok(()), Ok(())) => {
            if runner.skipped > 0 {
                let s = if runner.skipped == 1 { "" } else { "s" };
                let _ = writeln!(
                    runner.err,
                    "warning: skipped {} invalid line{s}, {} rows converted",
                    runner.skipped, runner.rows
                );
            }
            0
        }
    };
    let _ = runner.err.flush();
    status
}

/// The group `rot mean` is folding.
#[derive(Default)]
struct Group {
    /// Rows folded into it.
    open: bool,
    /// Its key's raw text (`--group-by`).
    key: Vec<u8>,
    /// Its last line.
    last_line: u64,
    /// The keys of the groups already written, to refuse one that comes back.
    seen: HashSet<Vec<u8>>,
}

struct Runner<W: Write, E: Write> {
    out: Output<W>,
    err: io::BufWriter<E>,
    progress: Option<Progress>,
    skip_invalid: bool,
    skipped: u64,
    rows: u64,
    /// The output's names.
    names: Vec<String>,
    /// The table's layout, once its first line is read.
    table: Option<Table>,
    group: Group,
}

/// Rows per block at most.
const BLOCK_ROWS: usize = 2048;
/// Output numbers per block at most: fewer rows when one row gives many numbers (`slerp`
/// with many `t`), so memory stays bounded.
const BLOCK_VALUES: usize = 1 << 15;
/// Numbers a row holds at most (`align --pairs 9 --weights`: 63).
pub const MAX_ARITY: usize = 64;
/// Bytes of table lines held per block at most.
const BLOCK_BYTES: usize = 1 << 20;

/// Parsed rows waiting for their block to be converted.
struct Pending<F> {
    /// `arity` numbers per row.
    values: Vec<F>,
    /// Each row's line number.
    lines: Vec<u64>,
    /// Each row's numbers' byte offsets in its line (`arity` per row).
    starts: Vec<u32>,
    /// Tables: the rows' lines one after the other, and where each starts.
    text: Vec<u8>,
    text_at: Vec<usize>,
    /// Tables: each row's field spans (`nfields` per row), relative to its line.
    spans: Vec<(u32, u32)>,
    /// Tables with a time column: each row's time stamp and its byte offset in the line.
    times: Vec<Stamp>,
    time_starts: Vec<u32>,
    /// Bytes of input read up to the end of the block (for the progress bar).
    consumed: u64,
}

impl<F> Pending<F> {
    /// An empty block for `cap` rows of `arity` numbers.
    fn new(cap: usize, arity: usize) -> Self {
        Pending {
            values: Vec::with_capacity(cap * arity),
            lines: Vec::with_capacity(cap),
            starts: Vec::with_capacity(cap * arity),
            text: Vec::new(),
            text_at: Vec::new(),
            spans: Vec::new(),
            times: Vec::new(),
            time_starts: Vec::new(),
            consumed: 0,
        }
    }

    fn clear(&mut self) {
        self.values.clear();
        self.lines.clear();
        self.starts.clear();
        self.text.clear();
        self.text_at.clear();
        self.spans.clear();
        self.times.clear();
        self.time_starts.clear();
    }

    /// Appends rows `from..` of `other` (rows of `arity` numbers; `nfields` spans each for a
    /// table, none for lines of numbers).
    fn append_rows(&mut self, other: &Self, from: usize, arity: usize, nfields: usize)
    where
        F: Copy,
    {
        let n = other.lines.len();
        self.values
            .extend_from_slice(&other.values[from * arity..n * arity]);
        self.lines.extend_from_slice(&other.lines[from..]);
        self.starts
            .extend_from_slice(&other.starts[from * arity..n * arity]);
        if !other.text_at.is_empty() {
            let base = other.text_at[from];
            let shift = self.text.len();
            self.text_at
                .extend(other.text_at[from..].iter().map(|&a| a - base + shift));
            self.text.extend_from_slice(&other.text[base..]);
            self.spans
                .extend_from_slice(&other.spans[from * nfields..n * nfields]);
        }
        if !other.times.is_empty() {
            self.times.extend_from_slice(&other.times[from..]);
            self.time_starts
                .extend_from_slice(&other.time_starts[from..]);
        }
    }

    /// Row `i`'s line and field spans (tables).
    fn line(&self, i: usize, nfields: usize) -> (&[u8], &[(u32, u32)]) {
        let end = self.text_at.get(i + 1).copied().unwrap_or(self.text.len());
        (
            &self.text[self.text_at[i]..end],
            &self.spans[i * nfields..(i + 1) * nfields],
        )
    }
}

/// A table line and its field spans.
type TableLine<'a> = (&'a [u8], &'a [(u32, u32)]);

/// A table line without the `\r` of a CRLF line end.
fn without_cr(t: &[u8]) -> &[u8] {
    t.strip_suffix(b"\r").unwrap_or(t)
}

/// A header line's text and field spans.
type HeaderLine = (Vec<u8>, Vec<(u32, u32)>);

/// What the reading thread hands to the writing one, in line order.
enum Msg<F> {
    /// A block of parsed rows.
    Rows(Pending<F>),
    /// A bad line: skipped with a warning, or the end of the run.
    Bad {
        line: u64,
        column: usize,
        msg: String,
    },
    /// The end of the run: `error: {0}` (bad input).
    Fatal(String),
    /// The end of the run: `error: {0}` (a read failure).
    ReadFailed(String),
    /// Lines of numbers with `--header`: the header line was read.
    PlainHeader,
    /// A table's layout, from its first line; with its header's text and spans.
    Table {
        table: Table,
        header: Option<HeaderLine>,
    },
}

/// The reading side of a run: lines in, parsed rows and messages out.
struct Reader<'a> {
    settings: &'a Settings,
    arity: usize,
    cap: usize,
    /// What a line of numbers holds, for messages.
    describe: String,
}

impl Reader<'_> {
    /// Reads every line of `input`, parses it and sends blocks of rows and messages (in
    /// line order) through `send`, which returns false once the writing side has stopped.
    /// `spare` gives an empty block to fill.
    fn produce<F: Real, R: BufRead>(
        &self,
        input: R,
        send: &mut dyn FnMut(Msg<F>) -> bool,
        spare: &mut dyn FnMut() -> Pending<F>,
    ) {
        let (arity, cap, settings) = (self.arity, self.cap, self.settings);
        let skip = settings.skip_invalid;
        let mut reader = LineReader::new(input, MAX_LINE);
        let mut pending = spare();
        // At most MAX_ARITY numbers a row.
        let mut vals = [F::default(); MAX_ARITY];
        assert!(
            arity <= MAX_ARITY,
            "a job reads at most {MAX_ARITY} numbers a row"
        );
        let mut starts = vec![0usize; arity];
        let mut spans: Vec<(u32, u32)> = Vec::new();
        let mut line_no: u64 = 0;
        let mut header_pending = settings.header;
        let mut table: Option<Table> = None;
        let mut consumed;
        // Sends the rows so far, then `msg`; false to stop reading.
        macro_rules! send {
            ($msg:expr) => {{
                if !pending.lines.is_empty() {
                    pending.consumed = consumed;
                    let full = std::mem::replace(&mut pending, spare());
                    if !send(Msg::Rows(full)) {
                        return;
                    }
                }
                if !send($msg) {
                    return;
                }
            }};
        }
        // A bad line: sent; the end of reading unless --skip-invalid.
        macro_rules! bad {
            ($line:expr, $column:expr, $msg:expr) => {{
                // Evaluated before the line's borrow of the reader ends.
                let (line, column, msg) = ($line, $column, $msg);
                send!(Msg::Bad { line, column, msg });
                if !skip {
                    return;
                }
                continue;
            }};
        }
        macro_rules! fatal {
            ($msg:expr) => {{
                let msg = $msg;
                send!(Msg::Fatal(msg));
                return;
            }};
        }
        loop {
            // Input read before this line, for the progress bar (the line borrows the reader).
            consumed = reader.consumed();
            let line = match reader.next_line() {
                Ok(Some(line)) => line,
                Ok(None) => break,
                Err(e) => {
                    let msg = format!("reading {}: {e}", settings.input_name);
                    send!(Msg::ReadFailed(msg));
                    return;
                }
            };
            line_no += 1;
            let text = match line {
                Line::Text(t) => t,
                Line::TooLong(len) => {
                    let msg = format!(
                        "line is {len} bytes long, more than the limit of {MAX_LINE} bytes (1 MiB)"
                    );
                    if settings.table.is_some() && table.is_none() && header_pending {
                        // A table's header sets up its shape: nothing to skip to.
                        fatal!(format!("line {line_no}, column 1: {msg}"));
                    }
                    if header_pending {
                        // Lines of numbers: the header is not read, only skipped.
                        header_pending = false;
                        send!(Msg::PlainHeader);
                        continue;
                    }
                    bad!(line_no, 1, msg);
                }
            };
            let text = if line_no == 1 {
                input::strip_bom(text)
            } else {
                text
            };
            let Some(ts) = &settings.table else {
                if header_pending {
                    header_pending = false;
                    send!(Msg::PlainHeader);
                    continue;
                }
                // Lines of numbers.
                let body = input::strip_comment(text);
                match input::parse_numbers(body, &mut vals[..arity], &mut starts) {
                    Ok(false) => continue,
                    Ok(true) => {
                        // One push each: no call to memcpy for a few numbers.
                        for &v in &vals[..arity] {
                            pending.values.push(v);
                        }
                        pending.lines.push(line_no);
                        // Lines are at most MAX_LINE (1 MiB) long: offsets fit.
                        pending.starts.extend(starts.iter().map(|&s| s as u32));
                        if pending.lines.len() == cap {
                            pending.consumed = consumed;
                            let full = std::mem::replace(&mut pending, spare());
                            if !send(Msg::Rows(full)) {
                                return;
                            }
                        }
                    }
                    Err(e) => {
                        let (pos, msg) = describe_field_error::<F>(&e, body, &self.describe);
                        bad!(line_no, input::column(text, pos), msg);
                    }
                }
                continue;
            };
            // A table line.
            let text = without_cr(text);
            if text.iter().all(|&b| b == b' ' || b == b'\t') {
                continue;
            }
            if table.is_none() {
                let delim = ts.delimiter.unwrap_or_else(|| Delim::detect(text));
                spans.clear();
                if let Err(e) = input::split_fields(text, delim, &mut spans) {
                    let (pos, msg) = e.describe();
                    let column = input::column(text, pos);
                    if header_pending {
                        // The header is the table's shape: nothing to skip to.
                        fatal!(format!("line {line_no}, column {column}: {msg}"));
                    }
                    bad!(line_no, column, msg);
                }
                let names = if header_pending {
                    match table::header_names(text, &spans) {
                        Ok(n) => Some(n),
                        Err((pos, msg)) => fatal!(format!(
                            "line {line_no}, column {}: {msg}",
                            input::column(text, pos)
                        )),
                    }
                } else {
                    None
                };
                let found_in = if names.is_some() {
                    "the header".to_string()
                } else {
                    format!("line {line_no}")
                };
                let t = match layout(ts, delim, spans.len(), names, &found_in) {
                    Ok(t) => t,
                    // A first line that does not fit the columns: the next may.
                    Err(msg) if !header_pending && skip => bad!(line_no, 1, msg),
                    Err(msg) => fatal!(msg),
                };
                table = Some(t.clone());
                let header = header_pending.then(|| (text.to_vec(), spans.clone()));
                send!(Msg::Table { table: t, header });
                if header_pending {
                    header_pending = false;
                    continue;
                }
            }
            let Some(t) = &table else { continue };
            spans.clear();
            if let Err(e) = input::split_fields(text, t.delim, &mut spans) {
                let (pos, msg) = e.describe();
                bad!(line_no, input::column(text, pos), msg);
            }
            if spans.len() != t.nfields {
                let pos = if spans.len() > t.nfields {
                    spans[t.nfields].0 as usize
                } else {
                    text.len()
                };
                let msg = format!(
                    "expected {} fields (as {}), found {}",
                    t.nfields,
                    if t.names.is_some() {
                        "the header has"
                    } else {
                        "the first line has"
                    },
                    spans.len()
                );
                bad!(line_no, input::column(text, pos), msg);
            }
            let mut failed = None;
            for (k, &f) in t.selected.iter().enumerate() {
                let (field, pos) = input::number_text(text, spans[f]);
                match input::parse_number::<F>(field, pos) {
                    Ok(v) => {
                        vals[k] = v;
                        starts[k] = pos;
                    }
                    Err(e) => {
                        failed = Some(describe_field_error::<F>(&e, text, &self.describe));
                        break;
                    }
                }
            }
            if let Some((pos, msg)) = failed {
                bad!(line_no, input::column(text, pos), msg);
            }
            if let Some(ti) = t.time {
                let (field, pos) = input::number_text(text, spans[ti]);
                match stamps::parse_stamp(field) {
                    Ok(stamp) => {
                        pending.times.push(stamp);
                        pending.time_starts.push(pos as u32);
                    }
                    Err(e) => bad!(line_no, input::column(text, pos), e.describe(field)),
                }
            }
            for &v in &vals[..arity] {
                pending.values.push(v);
            }
            pending.lines.push(line_no);
            pending.starts.extend(starts.iter().map(|&s| s as u32));
            pending.text_at.push(pending.text.len());
            pending.text.extend_from_slice(text);
            pending.spans.extend_from_slice(&spans);
            if pending.lines.len() == cap || pending.text.len() >= BLOCK_BYTES {
                pending.consumed = consumed;
                let full = std::mem::replace(&mut pending, spare());
                if !send(Msg::Rows(full)) {
                    return;
                }
            }
        }
        if !pending.lines.is_empty() {
            pending.consumed = reader.consumed();
            send(Msg::Rows(pending));
        }
    }
}

impl<W: Write, E: Write> Runner<W, E> {
    /// Takes one message of the reading side: converts and writes a block of rows (faults
    /// reported, gimbal locks warned, in line order), or reports a bad line, or sets up the
    /// table. `Err` ends the run.
    fn take<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        msg: Msg<P::Real>,
        block: &mut Block<P::Real>,
        settings: &Settings,
    ) -> Result<Option<Pending<P::Real>>, Stop> {
        match msg {
            Msg::Rows(mut p) => {
                if let Some(pr) = self.progress.as_mut() {
                    pr.draw(&mut self.err, p.consumed, self.rows);
                }
                self.convert_block(job, block, &mut p)?;
                Ok(Some(p))
            }
            Msg::Bad { line, column, msg } => {
                if !self.skip_invalid {
                    // The stream ends before the bad line: rows held back are written first.
                    self.write_held(job, block)?;
                }
                self.bad(line, column, format_args!("{msg}"))?;
                Ok(None)
            }
            Msg::Fatal(msg) => {
                self.write_held(job, block)?;
                if let Err(e) = self.out.flush() {
                    return Err(self.write_failed(e));
                }
                self.diag(format_args!("error: {msg}"));
                Err(Stop::BadInput)
            }
            Msg::ReadFailed(msg) => {
                self.write_held(job, block)?;
                if let Err(e) = self.out.flush() {
                    return Err(self.write_failed(e));
                }
                self.diag(format_args!("error: {msg}"));
                Err(Stop::Io)
            }
            Msg::PlainHeader => {
                if !self.out.is_json() {
                    let names = self.names.clone();
                    self.write_text_row(&names)?;
                }
                Ok(None)
            }
            Msg::Table { table, header } => {
                self.out.set_table(table.delim, settings.format);
                if let Some((text, spans)) = header {
                    let r = if job.reduces() {
                        let mut names = Vec::new();
                        if let Some(g) = table.group {
                            names.push(table.name(g));
                        }
                        names.extend(self.names.iter().cloned());
                        self.out.text_row(&names)
                    } else {
                        self.out.table_header(&text, &spans, &table, &self.names)
                    };
                    if let Err(e) = r {
                        return Err(self.write_failed(e));
                    }
                }
                self.table = Some(table);
                Ok(None)
            }
        }
    }

    /// Reads `input` on a second thread (lines, fields, numbers) while this one converts
    /// and writes, blocks of rows passing between them in line order; or all on this
    /// thread for small inputs.
    fn stream<P: Precision, J: Job<P>, R: BufRead + Send>(
        &mut self,
        job: &mut J,
        input: R,
        settings: &Settings,
    ) -> Result<(), Stop> {
        let arity = job.arity();
        let (per_row, width) = job.output_shape();
        let cap = (BLOCK_VALUES / (per_row * width).max(1)).clamp(1, BLOCK_ROWS);
        let reader = Reader {
            settings,
            arity,
            cap,
            describe: job.describe(),
        };
        let new_block = || Pending::new(cap, arity);
        let mut block = Block::new();
        if !settings.threads {
            // One pool of emptied blocks for both closures.
            let pool = std::cell::RefCell::new(Vec::<Pending<P::Real>>::new());
            let mut result = Ok(());
            let mut send = |m: Msg<P::Real>| match self.take(job, m, &mut block, settings) {
                Ok(Some(mut p)) => {
                    p.clear();
                    pool.borrow_mut().push(p);
                    true
                }
                Ok(None) => true,
                Err(e) => {
                    result = Err(e);
                    false
                }
            };
            let mut spare = || pool.borrow_mut().pop().unwrap_or_else(new_block);
            reader.produce(input, &mut send, &mut spare);
            return result.and_then(|()| self.write_held(job, &mut block));
        }
        std::thread::scope(|scope| {
            // At most 2 blocks wait between the two sides: memory stays bounded (a block
            // is being filled, 2 wait, one is converted).
            let (tx, rx) = mpsc::sync_channel::<Msg<P::Real>>(2);
            let (back, spares) = mpsc::channel::<Pending<P::Real>>();
            let reading = scope.spawn(move || {
                let mut send = |m| tx.send(m).is_ok();
                let mut spare = || spares.try_recv().unwrap_or_else(|_| new_block());
                reader.produce(input, &mut send, &mut spare);
            });
            let mut result = Ok(());
            for msg in rx.iter() {
                match self.take(job, msg, &mut block, settings) {
                    Ok(Some(mut p)) => {
                        p.clear();
                        let _ = back.send(p);
                    }
                    Ok(None) => {}
                    Err(e) => {
                        result = Err(e);
                        break;
                    }
                }
            }
            // The reading side stops at its next send.
            drop(rx);
            if reading.join().is_err() {
                // A panic on the reading side: said by the panic hook already.
                result = Err(Stop::Io);
            }
            result.and_then(|()| self.write_held(job, &mut block))
        })
    }

    /// At the end of the stream: the rows the job held back, converted as the last ones.
    fn write_held<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        block: &mut Block<P::Real>,
    ) -> Result<(), Stop> {
        let Some(mut held) = block.held.take() else {
            return Ok(());
        };
        job.end_of_input();
        self.convert_block(job, block, &mut held)
    }

    /// Writes a text row (a header).
    fn write_text_row(&mut self, names: &[String]) -> Result<(), Stop> {
        match self.out.text_row(names) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.write_failed(e)),
        }
    }

    /// Converts the pending rows and writes them (faults reported, gimbal locks warned, in
    /// line order); empties `pending`.
    fn convert_block<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        block: &mut Block<P::Real>,
        pending: &mut Pending<P::Real>,
    ) -> Result<(), Stop> {
        let arity = job.arity();
        let nfields = self.table.as_ref().map_or(0, |t| t.nfields);
        if let Some(mut held) = block.held.take() {
            // The rows held back go first.
            held.append_rows(pending, 0, arity, nfields);
            std::mem::swap(&mut held, pending);
        }
        let n = pending.lines.len();
        if n == 0 {
            return Ok(());
        }
        let (per_row, width) = job.output_shape();
        block.reset(n, per_row * width);
        block.times.clear();
        block.times.extend_from_slice(&pending.times);
        job.convert(&pending.values, block);
        let ready = n - job.holds_back().min(n);
        if ready < n {
            let mut held = Pending::new(n - ready, arity);
            held.append_rows(pending, ready, arity, nfields);
            block.held = Some(held);
        }
        let table = self.table.take();
        let result = self.write_block(
            job,
            block,
            pending,
            table.as_ref(),
            arity,
            (ready, per_row, width),
        );
        self.table = table;
        pending.clear();
        result
    }

    /// Writes the first `n` rows of a converted block (`per_row` output rows of `width`
    /// numbers each).
    fn write_block<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        block: &Block<P::Real>,
        pending: &Pending<P::Real>,
        table: Option<&Table>,
        arity: usize,
        (n, per_row, width): (usize, usize, usize),
    ) -> Result<(), Stop> {
        let mut faults = block.faults.iter().peekable();
        let rows = block.values.chunks_exact(per_row * width).take(n);
        for (i, out) in rows.enumerate() {
            let line_no = pending.lines[i];
            let line = table.map(|t| pending.line(i, t.nfields));
            if let Some(f) = faults.next_if(|f| f.row == i) {
                if f.message.is_empty() {
                    continue;
                }
                let pos = if f.field == TIME_FIELD {
                    pending.time_starts[i] as usize
                } else {
                    pending.starts[i * arity + f.field.min(arity - 1)] as usize
                };
                // Lines of numbers: everything before a parsed field is ASCII (separators and
                // numbers), so its column is its byte offset + 1.
                let column = match line {
                    Some((text, _)) => input::column(text, pos),
                    None => pos + 1,
                };
                self.bad(line_no, column, format_args!("{}", f.message))?;
                continue;
            }
            if !out.iter().all(|v| v.is_finite()) {
                // The writer prints finite numbers only: a result that overflows (a vector
                // of 1e308 turned, an RSSD of huge vectors) is an error at its line.
                let pos = pending.starts[i * arity] as usize;
                let column = match line {
                    Some((text, _)) => input::column(text, pos),
                    None => pos + 1,
                };
                self.bad(line_no, column, format_args!("{}", not_finite::<P::Real>()))?;
                continue;
            }
            if job.reduces() {
                self.fold_row(job, out, line, table, line_no)?;
                continue;
            }
            for row in out.chunks_exact(width) {
                let r = match (line, table) {
                    (Some((text, spans)), Some(t)) => {
                        self.out.table_row(text, spans, t, row, &self.names)
                    }
                    _ => self.out.row(row, &self.names),
                };
                if let Err(e) = r {
                    return Err(self.write_failed(e));
                }
            }
            self.rows += 1;
            if block.locked[i] {
                self.diag(format_args!(
                    "warning: line {line_no}: gimbal lock, third angle set to 0"
                ));
            }
        }
        Ok(())
    }

    /// `mean`: a row into its group; a new key ends the group before (written).
    fn fold_row<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        row: &[P::Real],
        line: Option<TableLine<'_>>,
        table: Option<&Table>,
        line_no: u64,
    ) -> Result<(), Stop> {
        let key: &[u8] = match (line, table.and_then(|t| t.group)) {
            (Some((text, spans)), Some(g)) => {
                let (a, b) = spans[g];
                &text[a as usize..b as usize]
            }
            _ => b"",
        };
        if self.group.open && self.group.key != key {
            let (key_text, table_copy) = (self.group.key.clone(), table.cloned());
            self.write_group(job, &key_text, table_copy.as_ref())?;
        }
        if !self.group.open && self.group.seen.contains(key) {
            let (text, spans) = line.unwrap_or((b"", &[]));
            let g = table.and_then(|t| t.group).unwrap_or(0);
            let pos = spans.get(g).map_or(0, |s| s.0 as usize);
            return self.bad(
                line_no,
                input::column(text, pos),
                format_args!(
                    "group {} comes back after other groups (groups must be contiguous \
                     lines; sort the input by this column first)",
                    input::quote(key)
                ),
            );
        }
        if !self.group.open {
            self.group.open = true;
            self.group.key.clear();
            self.group.key.extend_from_slice(key);
        }
        self.group.last_line = line_no;
        job.fold(row);
        self.rows += 1;
        Ok(())
    }

    /// Writes the open group's result and closes it.
    fn write_group<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        key: &[u8],
        table: Option<&Table>,
    ) -> Result<(), Stop> {
        self.group.open = false;
        self.group.seen.insert(key.to_vec());
        let last = self.group.last_line;
        let group = table.and_then(|t| t.group);
        let r = match job.emit() {
            Ok((values, _)) if !values.iter().all(|v| v.is_finite()) => {
                return self.bad(last, 1, format_args!("{}", not_finite::<P::Real>()));
            }
            Ok((values, locked)) => {
                let name = group.map(|g| table.map_or(String::new(), |t| t.name(g)));
                let k = name.as_deref().map(|n| (n, key));
                let w = self.out.keyed_row(k, values, &self.names);
                (w, locked)
            }
            Err(msg) => {
                return self.bad(last, 1, format_args!("{msg}"));
            }
        };
        if let Err(e) = r.0 {
            return Err(self.write_failed(e));
        }
        if r.1 {
            self.diag(format_args!(
                "warning: line {last}: gimbal lock, third angle set to 0"
            ));
        }
        Ok(())
    }

    /// At the end of input: the last group of a reduction.
    fn end_group<P: Precision, J: Job<P>>(&mut self, job: &mut J) -> Result<(), Stop> {
        if !self.group.open {
            return Ok(());
        }
        let key = std::mem::take(&mut self.group.key);
        let table = self.table.take();
        let r = self.write_group(job, &key, table.as_ref());
        self.table = table;
        r
    }

    /// A line on stderr, erasing the progress bar first.
    fn diag(&mut self, msg: std::fmt::Arguments<'_>) {
        if let Some(p) = self.progress.as_mut() {
            p.clear(&mut self.err);
        }
        let _ = self.err.write_fmt(msg);
        let _ = self.err.write_all(b"\n");
    }

    /// A bad line: skipped with a warning under `--skip-invalid`, else the end of the run
    /// (everything before it flushed to stdout first).
    fn bad(&mut self, line: u64, column: usize, msg: std::fmt::Arguments<'_>) -> Result<(), Stop> {
        if self.skip_invalid {
            self.skipped += 1;
            self.diag(format_args!(
                "warning: line {line}, column {column}: {msg} (line skipped)"
            ));
            Ok(())
        } else {
            if let Err(e) = self.out.flush() {
                return Err(self.write_failed(e));
            }
            self.diag(format_args!("error: line {line}, column {column}: {msg}"));
            Err(Stop::BadInput)
        }
    }

    fn write_failed(&mut self, e: io::Error) -> Stop {
        if e.kind() == io::ErrorKind::BrokenPipe {
            Stop::BrokenPipe
        } else {
            self.diag(format_args!("error: writing output: {e}"));
            Stop::Io
        }
    }
}

/// The message for a result that is not finite.
fn not_finite<F: Real>() -> String {
    format!(
        "the result is not a finite {} number (it overflows: the input's magnitudes are too \
         large)",
        F::NAME
    )
}

/// The table of `ts`'s sets over a first line of `nfields` fields (with the header's `names`).
fn layout(
    ts: &TableSettings,
    delim: Delim,
    nfields: usize,
    names: Option<Vec<String>>,
    found_in: &str,
) -> Result<Table, String> {
    let single = |spec: &Option<ColumnSpec>| -> Result<Option<usize>, String> {
        match spec {
            Some(spec) => {
                let cols = spec.resolve(names.as_deref(), nfields, found_in)?;
                if cols.len() != 1 {
                    return Err(format!("{} must name one column", spec.what));
                }
                Ok(Some(cols[0]))
            }
            None => Ok(None),
        }
    };
    let group = single(&ts.group_by)?;
    let time = single(&ts.time)?;
    let mut resolved = Vec::new();
    for set in &ts.sets {
        resolved.push(if set.spec.is_others() {
            None
        } else {
            Some(set.spec.resolve(names.as_deref(), nfields, found_in)?)
        });
    }
    let used: Vec<usize> = resolved
        .iter()
        .flatten()
        .flatten()
        .copied()
        .chain(group)
        .chain(time)
        .collect();
    // The sets without a list share the columns nothing else reads, in order: one set takes
    // them all (its count is checked below), several take as many as each needs.
    let mut unused = (0..nfields).filter(|i| !used.contains(i));
    let others: Vec<&ColumnSet> = ts.sets.iter().filter(|s| s.spec.is_others()).collect();
    if others.len() > 1 {
        let have = (0..nfields).filter(|i| !used.contains(i)).count();
        let need: usize = others.iter().map(|s| s.count).sum();
        if have != need {
            let options: Vec<&str> = others
                .iter()
                .map(|s| s.spec.what.split(' ').next().unwrap_or(""))
                .collect();
            return Err(format!(
                "{} (not given) read the columns that nothing else reads: {have} in {found_in}, \
                 they need {need}; give the columns",
                options.join(", ")
            ));
        }
    }
    let mut selected = Vec::new();
    let mut out_first = 0;
    for (k, (set, cols)) in ts.sets.iter().zip(resolved).enumerate() {
        let cols = match cols {
            Some(c) => c,
            None if others.len() > 1 => unused.by_ref().take(set.count).collect(),
            None => unused.by_ref().collect(),
        };
        if cols.len() != set.count {
            return Err(format!(
                "{} selects {} column{}; {} needs {}",
                set.spec.what,
                cols.len(),
                if cols.len() == 1 { "" } else { "s" },
                set.what,
                set.count
            ));
        }
        if k == ts.out_set {
            out_first = selected.len();
        }
        selected.extend(cols);
    }
    let name = |i: usize| match &names {
        Some(n) => format!("{} (\"{}\")", i + 1, n[i].escape_debug()),
        None => (i + 1).to_string(),
    };
    for (a, &i) in selected.iter().enumerate() {
        if selected[..a].contains(&i) {
            return Err(format!("column {} is read twice", name(i)));
        }
        if group == Some(i) {
            return Err(format!(
                "column {} is both read as a number and the group",
                name(i)
            ));
        }
        if time == Some(i) {
            return Err(format!(
                "column {} is both read as a number and the time (--time)",
                name(i)
            ));
        }
    }
    let mut t = Table::new(delim, nfields, selected, out_first, names);
    t.group = group;
    t.time = time;
    Ok(t)
}

/// The byte offset and message for a tokenizer error.
fn describe_field_error<F: Real>(e: &FieldError, line: &[u8], what: &str) -> (usize, String) {
    let field = |pos: usize, len: usize| input::quote(&line[pos..pos + len]);
    match *e {
        FieldError::NotANumber { pos, len } => {
            (pos, format!("{} is not a number", field(pos, len)))
        }
        FieldError::NotFinite { pos, len } => {
            (pos, format!("{} is not a finite number", field(pos, len)))
        }
        FieldError::Overflow { pos, len } => (
            pos,
            format!("{} is too large for {}", field(pos, len), F::NAME),
        ),
        FieldError::Empty { pos } => (pos, "empty field (a number is missing)".to_string()),
        FieldError::TooMany { pos, found } | FieldError::TooFew { pos, found } => {
            (pos, format!("expected {what}, found {found}"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_bar_draws_on_one_line_and_erases_itself() {
        let past = Instant::now() - Duration::from_secs(1);
        let mut p = Progress {
            total: 200,
            start: past,
            last: past,
            shown: false,
        };
        let mut err = Vec::new();
        p.draw(&mut err, 100, 7);
        let text = String::from_utf8(err.clone()).unwrap();
        assert!(text.starts_with("\r\x1b[2K[==============="), "{text:?}");
        assert!(
            text.contains(" 50%") && text.contains(" 7 rows"),
            "{text:?}"
        );
        assert!(!text.contains('\n'));
        // A second draw within 150 ms is skipped.
        p.draw(&mut err, 150, 8);
        assert_eq!(err.len(), text.len());
        p.clear(&mut err);
        assert!(err.ends_with(b"\r\x1b[2K"));
    }
}
